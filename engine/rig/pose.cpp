// Posing the rig (contract in pose.h).
#include "engine/rig/pose.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/skin/creature_surface.h"

namespace bm {

namespace {

// Past this |sin| of the Y angle the X and Z axes line up (gimbal lock): the turn is given to X.
constexpr float kGimbalSine = 0.99999f;

// Posed meshes get versions from one counter, so a GPU cache keyed on a mesh's address never
// takes a new pose of the same mesh object for the last one (the tail turning leaves most
// sampled vertices where they were).
std::uint64_t nextPoseVersion() {
  static std::atomic<std::uint64_t> counter{1ull << 40};
  return counter.fetch_add(1);
}

}  // namespace

glm::quat poseRotation(glm::vec3 d) {
  const glm::vec3 r = glm::radians(d);
  const glm::quat qx = glm::angleAxis(r.x, glm::vec3(1, 0, 0));
  const glm::quat qy = glm::angleAxis(r.y, glm::vec3(0, 1, 0));
  const glm::quat qz = glm::angleAxis(r.z, glm::vec3(0, 0, 1));
  return glm::normalize(qz * qy * qx);
}

glm::vec3 poseEulerDegrees(const glm::quat& q) {
  const glm::mat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
  const float s = std::clamp(-m[0][2], -1.0f, 1.0f);     // R20 = -sin(y)
  float x, y = std::asin(s), z;
  if (std::abs(s) < kGimbalSine) {
    x = std::atan2(m[1][2], m[2][2]);  // R21, R22
    z = std::atan2(m[0][1], m[0][0]);  // R10, R00
  } else {
    x = std::atan2(-m[2][1], m[1][1]);  // -R12, R11: X and Z together, all on X
    z = 0;
  }
  return glm::degrees(glm::vec3(x, y, z));
}

bool isRestPose(const Pose& pose) {
  return std::all_of(pose.begin(), pose.end(), [](const auto& e) { return e.second == glm::vec3(0); });
}

std::string unknownPoseJoint(const Rig& rig, const Pose& pose) {
  for (const auto& [name, turn] : pose)
    if (rig.find(name) < 0) return name;
  return {};
}

std::vector<JointPose> posedLocals(const Rig& rig, const Pose& pose) {
  std::vector<JointPose> local = restPose(rig);
  for (const auto& [name, turn] : pose) {
    const int j = rig.find(name);
    if (j < 0 || turn == glm::vec3(0)) continue;
    local[std::size_t(j)].rotation = glm::normalize(local[std::size_t(j)].rotation * poseRotation(turn));
  }
  // A helper takes its share of its joint's turn (it has that joint's rest, so the same frame).
  const std::vector<JointPose> rest = restPose(rig);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const int of = rig.joints[j].halfOf;
    if (of < 0) continue;
    const glm::quat turn = glm::inverse(rest[std::size_t(of)].rotation) * local[std::size_t(of)].rotation;
    local[j].rotation = glm::normalize(rest[j].rotation * glm::slerp(glm::quat(1, 0, 0, 0), glm::normalize(turn), kHelperTurnShare));
  }
  return local;
}

PoseRig makePoseRig(const CreatureState& state) {
  PoseRig r;
  r.rig = buildRig(state);
  if (!r.rig.ok()) return r.error = r.rig.error, r;
  r.welded = mergeCreature(state);
  if (!r.welded.ok()) return r.error = r.welded.error, r;
  for (Slot s : allPartSlots())
    if (state.part(s)) r.slots.push_back(s);
  r.weights = computeSkinWeights(r.rig, r.welded);
  if (!r.weights.ok()) return r.error = r.weights.error, r;
  r.inverseBind = inverseBindMatrices(r.rig);
  return r;
}

std::vector<int> jointSubtree(const Rig& rig, int joint) {
  std::vector<int> out;
  if (joint < 0 || std::size_t(joint) >= rig.joints.size()) return out;
  std::vector<char> in(rig.joints.size(), 0);
  in[std::size_t(joint)] = 1;
  out.push_back(joint);
  for (std::size_t j = std::size_t(joint) + 1; j < rig.joints.size(); ++j) {
    const int p = rig.joints[j].parent;
    if (p >= 0 && in[std::size_t(p)]) {
      in[j] = 1;
      out.push_back(int(j));
    }
  }
  return out;
}

namespace {

// The nearest joint of `slot` to p (by its head), -1 when the slot has none.
int nearestJointOfSlot(const Rig& rig, Slot slot, const glm::vec3& p) {
  int best = -1;
  float bestD = std::numeric_limits<float>::max();
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    if (rig.joints[j].slot != slot) continue;
    const float d = glm::length(rig.joints[j].head - p);
    if (d < bestD) bestD = d, best = int(j);
  }
  return best;
}

// Which joints the pose moves: those turned and every joint below one. The others keep their
// rest exactly (their skinning matrix is the identity only to within rounding).
std::vector<char> movedJoints(const Rig& rig, const Pose& pose) {
  std::vector<char> moved(rig.joints.size(), 0);
  for (const auto& [name, turn] : pose)
    if (const int j = rig.find(name); j >= 0 && turn != glm::vec3(0)) moved[std::size_t(j)] = 1;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const int p = rig.joints[j].parent, of = rig.joints[j].halfOf;
    if ((p >= 0 && moved[std::size_t(p)]) || (of >= 0 && moved[std::size_t(of)])) moved[j] = 1;
  }
  return moved;
}

// The welded skin skinned, vertices weighted only to joints the pose does not move kept as they were.
std::vector<glm::vec3> skinnedWelded(const PoseRig& r, const std::vector<glm::mat4>& globals, const std::vector<char>& moved) {
  std::vector<glm::vec3> out = skinPositions(r.welded.mesh.positions, r.weights, globals, r.inverseBind);
  for (std::size_t v = 0; v < out.size() && v < r.weights.vertices.size(); ++v) {
    const VertexWeights& w = r.weights.vertices[v];
    bool any = false;
    for (int k = 0; k < w.count; ++k) any |= moved[w.joint[std::size_t(k)]] != 0;
    if (!any) out[v] = r.welded.mesh.positions[v];
  }
  return out;
}

// Each part's skin from the skinned welded surface, its bones by their joints, its locators by
// the nearest joint of the part; what the pose does not move is left untouched.
void poseParts(const PoseRig& r, const std::vector<glm::mat4>& skinning, const std::vector<char>& moved,
               const MergedSurface& welded, CreatureState& out) {
  for (std::size_t i = 0; i < r.slots.size(); ++i) {
    const std::vector<std::uint32_t>& map = r.welded.vertexOf[i];
    const auto changed = [&](std::uint32_t m) { return welded.mesh.positions[m] != r.welded.mesh.positions[m]; };
    if (std::none_of(map.begin(), map.end(), changed)) continue;
    PartState* p = out.edit(r.slots[i]);
    for (std::size_t v = 0; v < p->skin.positions.size() && v < map.size(); ++v)
      if (changed(map[v])) p->skin.positions[v] = welded.mesh.positions[map[v]];
    p->skin.version = nextPoseVersion();
    for (Locator& l : p->locators)
      if (const int j = nearestJointOfSlot(r.rig, p->slot, l.position); j >= 0 && moved[std::size_t(j)])
        l.position = glm::vec3(skinning[std::size_t(j)] * glm::vec4(l.position, 1));
    ++p->version;
  }
  for (const RigBone& rb : r.rig.bones) {
    if (!moved[std::size_t(rb.joint)]) continue;
    PartState* p = out.edit(rb.slot);
    BoneState* b = p ? p->findBone(rb.bone) : nullptr;
    if (!b) continue;
    const glm::mat4& m = skinning[std::size_t(rb.joint)];
    for (glm::vec3& q : b->mesh.positions) q = glm::vec3(m * glm::vec4(q, 1));
    b->mesh.version = nextPoseVersion();
  }
}

}  // namespace

PosedCreature poseCreature(const PoseRig& r, const std::shared_ptr<const CreatureState>& state, const Pose& pose) {
  PosedCreature out;
  if (!r.ok()) return out.error = r.error, out;
  if (const std::string bad = unknownPoseJoint(r.rig, pose); !bad.empty())
    return out.error = "the pose names joint \"" + bad + "\", which this creature does not have", out;
  const std::vector<JointPose> local = posedLocals(r.rig, pose);
  out.globals = globalTransforms(r.rig, local);
  if (isRestPose(pose) || !state) {
    out.state = state;
    out.welded = r.welded;
    return out;
  }
  const std::vector<char> moved = movedJoints(r.rig, pose);
  out.welded = r.welded;
  out.welded.mesh.positions = skinnedWelded(r, out.globals, moved);
  out.welded.mesh.version = nextPoseVersion();
  std::vector<glm::mat4> skinning(r.rig.joints.size());
  for (std::size_t j = 0; j < skinning.size(); ++j) skinning[j] = out.globals[j] * r.inverseBind[j];
  auto posed = std::make_shared<CreatureState>(*state);
  poseParts(r, skinning, moved, out.welded, *posed);
  out.state = posed;
  return out;
}

}  // namespace bm
