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
