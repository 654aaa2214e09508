// Pose mode's commands (contract in pose_commands.h).
#include "app/editor/model/pose_commands.h"

#include <algorithm>
#include <cmath>

namespace bm::app {

namespace {

// A turn brought back by hand to within this many degrees on every axis is rest: the pose drops it.
constexpr float kRestDegrees = 1e-3f;

// "Lt" <-> "Rt" wherever a slot or bone name carries a side.
std::string swapSides(const std::string& name) {
  std::string out = name;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    const bool start = i == 0 || out[i - 1] == '_';
    if (!start) continue;
    if (out.compare(i, 2, "Lt") == 0) out.replace(i, 2, "Rt");
    else if (out.compare(i, 2, "Rt") == 0) out.replace(i, 2, "Lt");
  }
  return out;
}

// The mirror image of a creature-space rotation in the midplane x = 0.
glm::quat mirrored(const glm::quat& q) { return {q.w, q.x, -q.y, -q.z}; }

std::vector<int> childrenOf(const Rig& rig, int joint) {
  std::vector<int> out;
  for (std::size_t j = std::size_t(joint) + 1; j < rig.joints.size(); ++j)
    if (rig.joints[j].parent == joint && !rig.joints[j].helper()) out.push_back(int(j));  // a helper follows its joint
  return out;
}

int jointsOfSlot(const Rig& rig, Slot s) {
  return int(std::count_if(rig.joints.begin(), rig.joints.end(), [&](const RigJoint& j) { return j.slot == s && !j.helper(); }));
}

// Joint j of `turns` (local quaternions per joint) turned by `world` about its posed head.
void turnJoint(const Rig& rig, const std::vector<JointPose>& rest, std::vector<glm::quat>& turns, int j,
               const glm::quat& world) {
  std::vector<JointPose> local = rest;
  for (std::size_t k = 0; k < local.size(); ++k) local[k].rotation = glm::normalize(local[k].rotation * turns[k]);
  const glm::quat g = glm::normalize(glm::quat_cast(glm::mat3(globalTransforms(rig, local)[std::size_t(j)])));
  turns[std::size_t(j)] = glm::normalize(turns[std::size_t(j)] * (glm::inverse(g) * world * g));
}

}  // namespace

int mirrorJoint(const Rig& rig, int joint) {
  if (joint < 0 || std::size_t(joint) >= rig.joints.size()) return -1;
  const std::string& name = rig.joints[std::size_t(joint)].name;
  const std::string other = swapSides(name);
  return other == name ? joint : rig.find(other);
}

std::vector<int> jointChain(const Rig& rig, int joint) {
  std::vector<int> chain;
  for (int j = joint; j >= 0 && std::size_t(j) < rig.joints.size();) {
    chain.push_back(j);
    const std::vector<int> kids = childrenOf(rig, j);
    if (kids.size() != 1) break;
    const Slot here = rig.joints[std::size_t(j)].slot;
    const bool samePart = rig.joints[std::size_t(kids[0])].slot == here;
    if (!samePart && jointsOfSlot(rig, here) != 1) break;
    j = kids[0];
  }
  return chain;
}

Pose turnedPose(const Rig& rig, const Pose& pose, int joint, const glm::quat& world, bool chain, bool mirror) {
  if (joint < 0 || std::size_t(joint) >= rig.joints.size()) return pose;
  const std::vector<JointPose> rest = restPose(rig);
  std::vector<glm::quat> turns(rig.joints.size(), glm::quat(1, 0, 0, 0));
  for (const auto& [name, degrees] : pose)
    if (const int j = rig.find(name); j >= 0) turns[std::size_t(j)] = poseRotation(degrees);
  std::vector<int> touched;
  auto turnAlong = [&](int start, const glm::quat& w) {
    const std::vector<int> joints = chain ? jointChain(rig, start) : std::vector<int>{start};
    const glm::quat share = glm::slerp(glm::quat(1, 0, 0, 0), w, 1.0f / float(joints.size()));
    for (int j : joints) turnJoint(rig, rest, turns, j, share);
    touched.insert(touched.end(), joints.begin(), joints.end());
  };
  turnAlong(joint, world);
  const int other = mirror ? mirrorJoint(rig, joint) : -1;
  if (other >= 0 && other != joint) turnAlong(other, mirrored(world));
  Pose out = pose;  // the joints not turned keep their numbers exactly
  for (int j : touched) {
    const std::string& name = rig.joints[std::size_t(j)].name;
    const glm::vec3 e = poseEulerDegrees(turns[std::size_t(j)]);
    if (glm::all(glm::lessThan(glm::abs(e), glm::vec3(kRestDegrees)))) out.erase(name);
    else out[name] = e;
  }
  return out;
}

CommandResult setPose(EditorModel& m, const Pose& pose, const std::string& label) {
  EditorSnapshot next = m.current;
  next.doc.pose = pose;
  if (!commit(m, std::move(next), label)) return {false, "the pose is already so"};
  return {true, label};
}

CommandResult applyPoseCommand(EditorModel& m, const Rig& rig, const BodyPlan& plan, PosePreset preset) {
  const std::vector<PosePreset> offered = availablePosePresets(plan);
  const std::string label = "pose: " + std::string(posePresetLabel(preset));
  if (std::find(offered.begin(), offered.end(), preset) == offered.end())
    return {false, std::string(posePresetLabel(preset)) + " does not apply: the creature has no " +
                       (preset == PosePreset::RearUp ? "forelegs it stands on" : preset == PosePreset::Walk || preset == PosePreset::Run ? "pair of legs" : "wings")};
  return setPose(m, applyPosePreset(preset, rig, plan, knownJointsOf(rig, m.current.doc.pose)), label);
}

CommandResult resetPose(EditorModel& m) {
  if (m.current.doc.pose.empty()) return {false, "the creature is already at rest"};
  return setPose(m, {}, "reset pose");
}

Pose knownJointsOf(const Rig& rig, const Pose& pose, std::string* firstUnknown) {
  Pose out;
  for (const auto& [name, degrees] : pose) {
    if (rig.find(name) >= 0) out[name] = degrees;
    else if (firstUnknown && firstUnknown->empty()) *firstUnknown = name;
  }
  return out;
}

}  // namespace bm::app
