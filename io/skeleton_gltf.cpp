#include "io/skeleton_gltf.h"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <tiny_gltf.h>

#include "io/gltf_mesh.h"
#include "io/part_gltf.h"

namespace bm::io {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The principal direction of the points about `centre` by power iteration on their covariance,
// started from the widest box axis so that the result does not depend on anything but the points.
glm::vec3 principalAxis(const std::vector<glm::vec3>& points, const glm::vec3& centre) {
  glm::mat3 cov(0.0f);
  Aabb box;
  for (const glm::vec3& p : points) {
    glm::vec3 d = p - centre;
    cov += glm::outerProduct(d, d);
    box.extend(p);
  }
  glm::vec3 size = box.size();
  glm::vec3 v = size.x >= size.y && size.x >= size.z ? glm::vec3(1, 0, 0)
                : size.y >= size.z                  ? glm::vec3(0, 1, 0)
                                                    : glm::vec3(0, 0, 1);
  for (int i = 0; i < 64; ++i) {
    glm::vec3 w = cov * v;
    float n = glm::length(w);
    if (!(n > 1e-20f)) break;
    v = w / n;
  }
  // Sign: the largest component positive, so mirrored bones get mirrored axes except along x.
  int big = std::fabs(v.x) >= std::fabs(v.y) && std::fabs(v.x) >= std::fabs(v.z) ? 0
            : std::fabs(v.y) >= std::fabs(v.z)                                  ? 1
                                                                                : 2;
  if (v[big] < 0) v = -v;
  return v;
}

struct JointPair {
  const char* from;
  const char* to;
  bool midpointBase;
};
constexpr JointPair kPairs[] = {
    {"proximal", "distal", false}, {"back", "front", true},      {"base", "tip", false},
    {"head", "tip", false},        {"dorsal", "glenoid", false},
};

// Adds the bone's mesh, positions relative to `base`; returns the mesh index.
int addBoneMesh(tinygltf::Model& m, const std::string& name, const TriMesh& mesh, const glm::vec3& base) {
  std::vector<glm::vec3> rel;
  rel.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) rel.push_back(p - base);
  return gltf::addTriangleMesh(m, name, rel, gltf::triangleIndices(mesh), false);
}

// Why the bone's mesh cannot be written; empty when it can.
std::string meshProblem(const BoneState& b) {
  for (size_t i = 0; i < b.mesh.positions.size(); ++i)
    if (!finite(b.mesh.positions[i])) return "vertex " + std::to_string(i) + " is not a finite number";
  for (size_t t = 0; t < b.mesh.triangles.size(); ++t)
    for (std::uint32_t v : b.mesh.triangles[t])
      if (v >= b.mesh.positions.size())
        return "triangle " + std::to_string(t) + " names vertex " + std::to_string(v) + " of " +
               std::to_string(b.mesh.positions.size());
  return {};
}

}  // namespace

BoneFrame boneFrame(const BoneState& bone) {
  BoneFrame f;
  const std::vector<glm::vec3>& pts = bone.mesh.positions;
  if (pts.empty()) return f;
  for (const JointPair& jp : kPairs) {
    if (!bone.hasJoint(jp.from) || !bone.hasJoint(jp.to)) continue;
    glm::vec3 a = bone.joint(jp.from), b = bone.joint(jp.to);
    float len = glm::length(b - a);
    if (!(len > 1e-9f) || !finite(a) || !finite(b)) break;  // coincident joints: fall back below
    f.base = jp.midpointBase ? (a + b) * 0.5f : a;
    f.axis = (b - a) / len;
    f.length = len;
    return f;
  }
  glm::dvec3 sum(0);
  for (const glm::vec3& p : pts) sum += glm::dvec3(p);
  f.base = glm::vec3(sum / double(pts.size()));
  f.axis = principalAxis(pts, f.base);
  float lo = 1e30f, hi = -1e30f;
  for (const glm::vec3& p : pts) {
    float s = glm::dot(p - f.base, f.axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  f.length = hi - lo;
  return f;
}

bool encodeSkeletonGlb(const CreatureState& state, std::string& bytes, std::string& error,
                       SkeletonGlbStats* stats) {
  SkeletonGlbStats st;
  bool anyPart = false;
  for (Slot s : allPartSlots()) anyPart = anyPart || state.part(s) != nullptr;
  if (!anyPart) {
    error = "the creature has no parts";  // a glTF scene needs at least one node
    return false;
  }
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "beastmaster";
  m.buffers.emplace_back();
  tinygltf::Scene scene;
  scene.name = "skeleton";

  for (Slot s : allPartSlots()) {
    const PartState* part = state.part(s);
    if (!part) continue;
    const std::string slotStr(slotName(s));
    int rootIndex = static_cast<int>(m.nodes.size());
    tinygltf::Node root;
    root.name = slotStr;
    tinygltf::Value::Object rootExtras;
    rootExtras["animal"] = tinygltf::Value(part->animal);
    root.extras = tinygltf::Value(rootExtras);
    m.nodes.push_back(root);
    scene.nodes.push_back(rootIndex);
    ++st.parts;

    for (const BoneState& b : part->bones) {
      const std::string name = slotStr + "/" + b.name;
      if (std::string why = meshProblem(b); !why.empty()) {
        error = "bone " + name + ": " + why;
        return false;
      }
      BoneFrame f = boneFrame(b);
      tinygltf::Node n;
      n.name = name;
      if (f.base != glm::vec3(0)) n.translation = {f.base.x, f.base.y, f.base.z};
      // glTF refuses empty accessors: a bone without triangles is a node without a mesh.
      if (!b.mesh.positions.empty() && !b.mesh.triangles.empty()) n.mesh = addBoneMesh(m, name, b.mesh, f.base);
      tinygltf::Value::Object extras;
      extras["length"] = tinygltf::Value(double(f.length));
      extras["axis"] = tinygltf::Value(tinygltf::Value::Array{
          tinygltf::Value(double(f.axis.x)), tinygltf::Value(double(f.axis.y)), tinygltf::Value(double(f.axis.z))});
      extras["animal"] = tinygltf::Value(part->animal);
      extras["inserted"] = tinygltf::Value(b.inserted);
      n.extras = tinygltf::Value(extras);
      m.nodes[rootIndex].children.push_back(static_cast<int>(m.nodes.size()));
      m.nodes.push_back(n);
      ++st.bones;
    }
  }
  if (m.buffers[0].data.size() > kMaxBufferBytes) {
    error = "skeleton is too large: " + std::to_string(m.buffers[0].data.size()) +
            " bytes of geometry, at most 64 MiB";
    return false;
  }
  // An empty buffer is not valid glTF; a skeleton without meshes has no buffer at all.
  if (m.buffers[0].data.empty()) m.buffers.clear();
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  if (!gltf::encodeGlb(m, bytes, error)) return false;
  st.bytes = bytes.size();
  if (stats) *stats = st;
  return true;
}

WriteResult writeSkeletonGlb(const std::filesystem::path& file, const CreatureState& state,
                             SkeletonGlbStats* stats) {
  std::string bytes, error;
  if (!encodeSkeletonGlb(state, bytes, error, stats)) return {false, file.string() + ": " + error};
  return writeFileAtomic(file, bytes);
}

}  // namespace bm::io
