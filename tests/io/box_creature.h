// A rigged model this project did not make, for the import tests: a four-legged creature of
// boxes (a trunk, a neck, a head, a tail and four legs of voxels), its surface the voxels'
// outside faces smoothed a little, rigged with Blender Rigify metarig joint names (spine ...
// spine.006, shoulder.L, upper_arm.L, thigh.L, ...), each joint's +Y along its bone as Blender
// exports them, weights falling off with the distance to each bone, and written as glTF writers
// do: triangles (no quad pairing), no extras. Options make it bad in each way import refuses.
#pragma once

#include <array>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

namespace bm::testmodel {

struct BoxCreatureOptions {
  float voxel = 0.04f;          // metres per voxel: a creature about 1.3 m long
  float scale = 1.0f;           // every coordinate times this (1000: modelled in millimetres)
  glm::vec3 meshOffset{0};      // the mesh moved away from its joints
  bool skinned = true;          // false: the mesh is not bound to the joints
  bool secondMesh = false;      // a second skinned mesh
  bool openHole = false;        // one face removed
  bool duplicateFace = false;   // one face twice: edges in more than two faces
  bool leftArm = true;          // false: no joints for the left foreleg
  float rightForelegShift = 0;  // voxels the right foreleg's vertices move outwards (asymmetry)
  bool mixamo = false;          // Mixamo's joint names (mixamorig:Hips, ...) instead of Rigify's
  bool split = false;           // every quad split in four: every edge loop has twice its kind's count
};

// The Rigify name's Mixamo counterpart; Mixamo rigs have no tail, so its joints get names of
// no known scheme (TailBone1, TailBone2), which a mapping file has to name.
inline std::string mixamoName(const std::string& rigify) {
  static const std::map<std::string, std::string> centre = {
      {"spine", "Hips"},        {"spine.001", "Spine"}, {"spine.002", "Spine1"}, {"spine.003", "Spine2"},
      {"spine.004", "Neck"},    {"spine.005", "Neck1"}, {"spine.006", "Head"}};
  static const std::map<std::string, std::string> sided = {
      {"shoulder", "Shoulder"}, {"upper_arm", "Arm"}, {"forearm", "ForeArm"}, {"hand", "Hand"},
      {"thigh", "UpLeg"},       {"shin", "Leg"},      {"foot", "Foot"}};
  if (auto it = centre.find(rigify); it != centre.end()) return "mixamorig:" + it->second;
  if (rigify == "tail") return "TailBone1";
  if (rigify == "tail.001") return "TailBone2";
  const auto dot = rigify.find('.');
  if (dot != std::string::npos)
    if (auto it = sided.find(rigify.substr(0, dot)); it != sided.end())
      return "mixamorig:" + std::string(rigify[dot + 1] == 'L' ? "Left" : "Right") + it->second;
  return rigify;
}

struct BoxJoint {
  std::string name, parent;
  glm::vec3 head;  // voxel units
};

inline std::vector<BoxJoint> boxJoints(bool leftArm) {
  std::vector<BoxJoint> j = {
      {"spine", "", {0, 12.5f, 2}},           {"spine.001", "spine", {0, 12.5f, 6.5f}},
      {"spine.002", "spine.001", {0, 12.5f, 12}}, {"spine.003", "spine.002", {0, 12.5f, 15}},
      {"spine.004", "spine.003", {0, 12.5f, 18}}, {"spine.005", "spine.004", {0, 12.5f, 19.5f}},
      {"spine.006", "spine.005", {0, 12.5f, 21.5f}}, {"tail", "spine", {0, 13.5f, 0}},
      {"tail.001", "tail", {0, 13.5f, -2.5f}},
  };
  for (const char* sd : {"L", "R"}) {
    const float x = sd[0] == 'L' ? 3.5f : -3.5f;
    const std::string s = std::string(".") + sd;
    if (leftArm || sd[0] == 'R') {
      j.push_back({"shoulder" + s, "spine.003", {x * 0.25f, 12, 16}});
      j.push_back({"upper_arm" + s, "shoulder" + s, {x, 8, 16}});
      j.push_back({"forearm" + s, "upper_arm" + s, {x, 5, 16}});
      j.push_back({"hand" + s, "forearm" + s, {x, 2, 16}});
    }
    j.push_back({"thigh" + s, "spine", {x, 8, 2}});
    j.push_back({"shin" + s, "thigh" + s, {x, 5, 2}});
    j.push_back({"foot" + s, "shin" + s, {x, 2, 2}});
  }
  return j;
}

// Voxel (i, y, z) with i = -2..8 across (x from -5.5 to 5.5 voxels), y up, z forward. Each
// part's cross-section has the edges around it of its border kind (borderVertexCount): the
// trunk 11 x 9 (40), the neck 5 x 7 (24), the tail 3 x 5 (16), each leg 4 x 4 (16).
inline bool boxFilled(int i, int y, int z) {
  auto in = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (in(i, -2, 8) && in(y, 8, 16) && in(z, 0, 17)) return true;                        // trunk
  if ((in(i, -2, 1) || in(i, 5, 8)) && in(y, 0, 7) && (in(z, 14, 17) || in(z, 0, 3))) return true;  // legs
  if (in(i, 1, 5) && in(y, 9, 15) && in(z, 18, 20)) return true;                         // neck
  if (in(i, 0, 6) && in(y, 8, 16) && in(z, 21, 25)) return true;                         // head
  return in(i, 2, 4) && in(y, 11, 15) && in(z, -5, -1);                                  // tail
}

struct BoxSurface {
  std::vector<glm::vec3> positions;  // voxel units
  std::vector<std::array<std::uint32_t, 4>> quads;
};

// Every quad in four, through its edges' midpoints and its centre (shared between neighbours).
inline void splitQuads(BoxSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    auto [it, added] = mid.emplace(std::minmax(a, b), static_cast<std::uint32_t>(s.positions.size()));
    if (added) s.positions.push_back((s.positions[a] + s.positions[b]) * 0.5f);
    return it->second;
  };
  std::vector<std::array<std::uint32_t, 4>> quads;
  for (const auto& q : s.quads) {
    const auto c = static_cast<std::uint32_t>(s.positions.size());
    s.positions.push_back((s.positions[q[0]] + s.positions[q[1]] + s.positions[q[2]] + s.positions[q[3]]) * 0.25f);
    std::array<std::uint32_t, 4> m;
    for (int k = 0; k < 4; ++k) m[k] = midpoint(q[k], q[(k + 1) % 4]);
    for (int k = 0; k < 4; ++k) quads.push_back({q[k], m[k], c, m[(k + 3) % 4]});
  }
  s.quads = std::move(quads);
}

inline BoxSurface boxSurface(bool split = false) {
  BoxSurface s;
  std::map<std::array<int, 3>, std::uint32_t> index;
  auto vertex = [&](int i, int y, int z) {
    auto [it, added] = index.emplace(std::array<int, 3>{i, y, z}, static_cast<std::uint32_t>(s.positions.size()));
    if (added) s.positions.push_back({static_cast<float>(i) - 3.5f, static_cast<float>(y), static_cast<float>(z)});
    return it->second;
  };
  for (int i = -3; i <= 9; ++i)
    for (int y = -1; y <= 17; ++y)
      for (int z = -6; z <= 26; ++z) {
        if (!boxFilled(i, y, z)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int dir : {-1, 1}) {
            std::array<int, 3> n{i, y, z};
            n[axis] += dir;
            if (boxFilled(n[0], n[1], n[2])) continue;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<std::array<int, 3>, 4> c;
            for (int k = 0; k < 4; ++k) {
              c[k] = {i, y, z};
              c[k][axis] += dir > 0 ? 1 : 0;
              c[k][u] += (k == 1 || k == 2) ? 1 : 0;
              c[k][v] += (k >= 2) ? 1 : 0;
            }
            std::array<std::uint32_t, 4> q;
            for (int k = 0; k < 4; ++k) q[k] = vertex(c[k][0], c[k][1], c[k][2]);
            // (u, v) runs counter-clockwise about +axis; flip for the faces looking along -axis.
            if (dir < 0) std::swap(q[1], q[3]);
            s.quads.push_back(q);
          }
      }
  if (split) splitQuads(s);
  // Rounded a little, as a modelled surface would be (keeps every vertex's mirror image).
  constexpr int kSmoothing = 2;
  constexpr float kSmoothStep = 0.3f;
  for (int it = 0; it < kSmoothing; ++it) {
    std::vector<glm::vec3> sum(s.positions.size(), glm::vec3(0));
    std::vector<float> n(s.positions.size(), 0);
    for (const auto& q : s.quads)
      for (int k = 0; k < 4; ++k) sum[q[k]] += s.positions[q[(k + 1) % 4]], n[q[k]] += 1;
    for (std::size_t v = 0; v < s.positions.size(); ++v)
      s.positions[v] += kSmoothStep * (sum[v] / n[v] - s.positions[v]);
  }
  return s;
}

inline float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = b - a;
  const float t = glm::dot(d, d) > 0 ? glm::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0f, 1.0f) : 0.0f;
  return glm::length(a + d * t - p);
}

inline int addBuffer(tinygltf::Model& m, const void* data, std::size_t bytes, int type, int component, std::size_t count,
                     int target) {
  tinygltf::Buffer& b = m.buffers[0];
  const std::size_t offset = b.data.size();
  b.data.resize(offset + bytes);
  std::memcpy(b.data.data() + offset, data, bytes);
  while (b.data.size() % 4) b.data.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  v.target = target;
  m.bufferViews.push_back(v);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m.bufferViews.size() - 1);
  a.componentType = component;
  a.type = type;
  a.count = count;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

// The box creature as glTF bytes (binary).
inline std::string boxCreatureGlb(const BoxCreatureOptions& o) {
  const BoxSurface s = boxSurface(o.split);
  const std::vector<BoxJoint> joints = boxJoints(o.leftArm);
  std::map<std::string, int> jointIndex;
  for (std::size_t j = 0; j < joints.size(); ++j) jointIndex[joints[j].name] = static_cast<int>(j);
  // Each joint's bone runs to its first child (a leaf: on along its parent's direction).
  std::vector<glm::vec3> tail(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    tail[j] = joints[j].head + glm::vec3(0, -1.5f, 0);
    if (!joints[j].parent.empty()) {
      const glm::vec3 p = joints[jointIndex[joints[j].parent]].head;
      tail[j] = joints[j].head + (joints[j].head - p) * 0.5f;
    }
    for (std::size_t c = 0; c < joints.size(); ++c)
      if (joints[c].parent == joints[j].name) {
        tail[j] = joints[c].head;
        break;
      }
  }
  const float k = o.voxel * o.scale;
  std::vector<glm::vec3> pos = s.positions;
  for (glm::vec3& p : pos)
    if (p.x < -1.4f && p.z > 13.9f && p.z < 18.1f && p.y < 7.5f) p.x -= o.rightForelegShift;
  // Weights: the four nearest bones, falling off with the fourth power of the distance.
  std::vector<std::array<std::uint16_t, 4>> jw(pos.size());
  std::vector<std::array<float, 4>> ww(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) {
    std::vector<std::pair<float, int>> d;
    for (std::size_t j = 0; j < joints.size(); ++j) d.push_back({segmentDistance(pos[v], joints[j].head, tail[j]), int(j)});
    std::sort(d.begin(), d.end());
    float sum = 0;
    for (int q = 0; q < 4; ++q) sum += ww[v][q] = 1.0f / std::pow(d[q].first + 0.05f, 4.0f), jw[v][q] = std::uint16_t(d[q].second);
    for (float& w : ww[v]) w /= sum;
  }
  std::vector<float> flat;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (glm::vec3 p : pos) {
    p = p * k + o.meshOffset;
    lo = glm::min(lo, p), hi = glm::max(hi, p);
    flat.insert(flat.end(), {p.x, p.y, p.z});
  }
  std::vector<std::uint32_t> idx;
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    if (o.openHole && q == 0) continue;
    const auto& f = s.quads[q];
    idx.insert(idx.end(), {f[0], f[1], f[3], f[1], f[2], f[3]});  // the other diagonal than ours
    if (o.duplicateFace && q == 0) idx.insert(idx.end(), {f[0], f[1], f[3]});
  }
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "box creature (test)";
  m.buffers.emplace_back();
  const int ap = addBuffer(m, flat.data(), flat.size() * 4, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, pos.size(),
                           TINYGLTF_TARGET_ARRAY_BUFFER);
  m.accessors[ap].minValues = {lo.x, lo.y, lo.z};
  m.accessors[ap].maxValues = {hi.x, hi.y, hi.z};
  const int aj = addBuffer(m, jw.data(), jw.size() * 8, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                           jw.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  const int aw = addBuffer(m, ww.data(), ww.size() * 16, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, ww.size(),
                           TINYGLTF_TARGET_ARRAY_BUFFER);
  const int ai = addBuffer(m, idx.data(), idx.size() * 4, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                           idx.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Primitive prim;
  prim.attributes = {{"POSITION", ap}};
  if (o.skinned) prim.attributes["JOINTS_0"] = aj, prim.attributes["WEIGHTS_0"] = aw;
  prim.indices = ai;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = "Creature";
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);
  // Joints: each +Y along its bone, translation and rotation relative to its parent.
  std::vector<glm::mat4> world(joints.size());
  std::vector<std::array<float, 16>> ibm;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const glm::vec3 h = joints[j].head * k, dir = glm::normalize(tail[j] - joints[j].head);
    world[j] = glm::translate(glm::mat4(1.0f), h) * glm::mat4_cast(glm::rotation(glm::vec3(0, 1, 0), dir));
    const glm::mat4 inv = glm::inverse(world[j]);
    std::array<float, 16> a;
    for (int e = 0; e < 16; ++e) a[e] = inv[e / 4][e % 4];
    a[3] = a[7] = a[11] = 0, a[15] = 1;
    ibm.push_back(a);
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const glm::mat4 local =
        joints[j].parent.empty() ? world[j] : glm::inverse(world[jointIndex[joints[j].parent]]) * world[j];
    tinygltf::Node n;
    n.name = o.mixamo ? mixamoName(joints[j].name) : joints[j].name;
    n.translation = {local[3].x, local[3].y, local[3].z};
    const glm::quat q = glm::quat_cast(glm::mat3(local));
    n.rotation = {q.x, q.y, q.z, q.w};
    for (std::size_t c = 0; c < joints.size(); ++c)
      if (joints[c].parent == joints[j].name) n.children.push_back(static_cast<int>(c));
    m.nodes.push_back(n);
  }
  tinygltf::Skin skin;
  skin.name = "Armature";
  for (std::size_t j = 0; j < joints.size(); ++j) skin.joints.push_back(static_cast<int>(j));
  skin.skeleton = 0;
  skin.inverseBindMatrices = addBuffer(m, ibm.data(), ibm.size() * 64, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                       ibm.size(), 0);
  m.skins.push_back(skin);
  tinygltf::Scene scene;
  scene.nodes = {0};
  for (int copy = 0; copy < (o.secondMesh ? 2 : 1); ++copy) {
    tinygltf::Node n;
    n.name = copy ? "Creature.001" : "Creature";
    n.mesh = 0;
    if (o.skinned) n.skin = 0;
    scene.nodes.push_back(static_cast<int>(m.nodes.size()));
    m.nodes.push_back(n);
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  m.buffers[0].uri.clear();
  std::ostringstream out;
  tinygltf::TinyGLTF().WriteGltfSceneToStream(&m, out, false, true);
  return out.str();
}

}  // namespace bm::testmodel
