// Rigged glTF export (contract in rig_gltf.h).
#include "io/rig_gltf.h"

#include <chrono>
#include <cmath>

#include <tiny_gltf.h>

#include "engine/rig/skin_weights.h"
#include "engine/rig/pose.h"
#include "engine/rig/skinning.h"
#include "engine/skin/creature_surface.h"
#include "io/gltf_mesh.h"
#include "io/part_gltf.h"

namespace bm::io {
namespace {

tinygltf::Value number(double v) { return tinygltf::Value(v); }

void addJointNodes(tinygltf::Model& m, const CreatureState& state, const Rig& rig, const std::vector<JointPose>& pose) {
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const RigJoint& r = rig.joints[j];
    tinygltf::Node n;
    n.name = r.name;
    const glm::vec3 t = pose[j].translation;
    const glm::quat q = pose[j].rotation;
    if (t != glm::vec3(0)) n.translation = {t.x, t.y, t.z};
    if (q != glm::quat(1, 0, 0, 0)) n.rotation = {q.x, q.y, q.z, q.w};
    tinygltf::Value::Object extras;
    extras["slot"] = tinygltf::Value(std::string(slotName(r.slot)));
    extras["bone"] = tinygltf::Value(r.bone);
    extras["length"] = number(r.length);
    const glm::vec3 axis(r.rest[1]);
    extras["axis"] = tinygltf::Value(tinygltf::Value::Array{number(axis.x), number(axis.y), number(axis.z)});
    const PartState* part = state.part(r.slot);
    const BoneState* bone = part ? part->findBone(r.bone) : nullptr;
    extras["animal"] = tinygltf::Value(part ? part->animal : std::string());
    extras["inserted"] = tinygltf::Value(bone && bone->inserted);
    if (r.helper()) extras["halfOf"] = tinygltf::Value(rig.joints[std::size_t(r.halfOf)].name);
    n.extras = tinygltf::Value(extras);
    m.nodes.push_back(n);
    if (r.parent >= 0) m.nodes[std::size_t(r.parent)].children.push_back(int(j));
  }
}

void addSkin(tinygltf::Model& m, const Rig& rig, const std::vector<glm::mat4>& inverseBind) {
  std::vector<std::array<float, 16>> ibm;
  for (const glm::mat4& g : inverseBind) {
    std::array<float, 16> a{};
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) a[std::size_t(c * 4 + r)] = g[c][r];
    ibm.push_back(a);
  }
  tinygltf::Skin skin;
  skin.name = "rig";
  for (std::size_t j = 0; j < rig.joints.size(); ++j) skin.joints.push_back(int(j));
  skin.skeleton = 0;
  skin.inverseBindMatrices = gltf::addMatrixAccessor(m, ibm);
  m.skins.push_back(skin);
}

// Each bone's triangles as a child of its joint, in the joint's space.
int addBoneMeshes(tinygltf::Model& m, const CreatureState& state, const Rig& rig, const std::vector<glm::mat4>& inverseBind) {
  int count = 0;
  for (const RigBone& rb : rig.bones) {
    const BoneState* b = state.part(rb.slot)->findBone(rb.bone);
    if (!b || b->mesh.positions.empty() || b->mesh.triangles.empty()) continue;
    std::vector<glm::vec3> local;
    for (const glm::vec3& p : b->mesh.positions) local.push_back(glm::vec3(inverseBind[std::size_t(rb.joint)] * glm::vec4(p, 1)));
    tinygltf::Node n;
    n.name = rigSlotName(rb.slot) + "_" + rb.bone + "_mesh";
    n.mesh = gltf::addTriangleMesh(m, n.name, local, gltf::triangleIndices(b->mesh), false);
    m.nodes[std::size_t(rb.joint)].children.push_back(int(m.nodes.size()));
    m.nodes.push_back(n);
    ++count;
  }
  return count;
}

std::string checkInputs(const CreatureState& state, const ExportSurface& s) {
  if (!s.ok()) return s.error;
  if (s.surface.mesh.positions.empty() || s.surface.mesh.quads.empty()) return "the creature has an empty skin";
  for (const glm::vec3& p : s.surface.mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return "a skin vertex is not a finite number";
  for (const auto& q : s.surface.mesh.quads)
    for (std::uint32_t v : q)
      if (v >= s.surface.mesh.positions.size()) return "a skin quad uses a vertex out of range";
  for (const auto& q : s.uv.quads)
    for (std::uint32_t t : q)
      if (t >= s.uv.uvs.size()) return "a quad uses UV " + std::to_string(t) + ", out of range";
  return {};
}

}  // namespace

bool encodeRigGlb(const CreatureState& state, const ExportSurface& s, const RigGlbOptions& options,
                  std::string& bytes, std::string& error, RigGlbStats* stats) {
  if (std::string e = checkInputs(state, s); !e.empty()) return error = e, false;
  const Rig rig = buildRig(state, options.naming);
  if (!rig.ok()) return error = rig.error, false;
  const auto t0 = std::chrono::steady_clock::now();
  // The weights are made on the cage and carried to a smooth surface's levels (as its UVs are).
  const SkinWeights weights = s.smoothLevels > 0 ? smoothSkinWeights(rig, mergeCreature(state), s.smoothLevels)
                                                 : computeSkinWeights(rig, s.surface);
  if (weights.ok() && weights.vertices.size() != s.surface.mesh.positions.size())
    return error = "the skin is not the creature's welded skin", false;
  if (!weights.ok()) return error = weights.error, false;
  RigGlbStats st;
  st.weightMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "beastmaster";
  m.buffers.emplace_back();
  // The pose names joints by their default names; the joints are the same, in the same order, under either naming.
  const Rig named = options.naming == RigNaming::Default ? Rig{} : buildRig(state, RigNaming::Default);
  const Rig& byName = options.naming == RigNaming::Default ? rig : named;
  if (const std::string bad = unknownPoseJoint(byName, options.pose); !bad.empty())
    return error = "the pose names joint \"" + bad + "\", which this creature does not have", false;
  addJointNodes(m, state, rig, posedLocals(byName, options.pose));
  const std::vector<glm::mat4> inverseBind = inverseBindMatrices(rig);

  gltf::SurfaceVertices v;
  std::vector<gltf::PartIndices> parts;
  for (std::size_t i = 0; i < s.surface.groups.size(); ++i) parts.push_back({s.surface.groups[i].name, i, v.triangles(s, s.surface.groups[i])});
  const int mesh = gltf::addPartedMesh(m, "skin", v.positions, v.normals, v.uvs, parts);
  std::vector<std::array<std::uint16_t, 4>> joints(v.positions.size());
  std::vector<std::array<float, 4>> w(v.positions.size());
  for (std::size_t i = 0; i < v.source.size(); ++i) {
    const VertexWeights& vw = weights.vertices[v.source[i]];
    joints[i] = vw.joint;
    w[i] = vw.weight;
  }
  gltf::addSkinAttributes(m, mesh, joints, w);
  addSkin(m, rig, inverseBind);
  tinygltf::Node skinNode;
  skinNode.name = "skin";
  skinNode.mesh = mesh;
  skinNode.skin = 0;
  const int skinNodeIndex = int(m.nodes.size());
  m.nodes.push_back(skinNode);
  if (options.boneMeshes) st.boneMeshes = addBoneMeshes(m, state, rig, inverseBind);
  if (m.buffers[0].data.size() > kMaxBufferBytes)
    return error = "the rig is too large: " + std::to_string(m.buffers[0].data.size()) + " bytes, at most 64 MiB", false;

  tinygltf::Scene scene;
  scene.name = "rig";
  scene.nodes = {0, skinNodeIndex};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  if (!gltf::encodeGlb(m, bytes, error)) return false;
  st.joints = int(rig.joints.size());
  st.vertices = int(v.positions.size());
  if (stats) *stats = st;
  return true;
}

WriteResult writeRigGlb(const std::filesystem::path& file, const CreatureState& state, const ExportSurface& surface,
                        const RigGlbOptions& options, RigGlbStats* stats) {
  std::string bytes, error;
  if (!encodeRigGlb(state, surface, options, bytes, error, stats)) {
    WriteResult r;
    r.ok = false;
    r.error = file.string() + ": " + error + "; nothing written";
    return r;
  }
  return writeFileAtomic(file, bytes);
}

}  // namespace bm::io
