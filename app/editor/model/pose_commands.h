// Pose mode's commands (issue 14 item 4; README, "Pose mode"): turning a joint by the rotate
// gizmo (forward kinematics: its subtree follows), optionally spread along its chain, mirrored
// onto the other side's joint in mirror mode; the one-click poses; Reset pose. Each is one undo
// step on the document's pose (engine/document.h Pose). No GLFW, no ImGui.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include "app/editor/model/editor_model.h"
#include "engine/rig/pose.h"
#include "engine/rig/pose_presets.h"

namespace bm::app {

// The joint on the other side (LtThigh_Femur <-> RtThigh_Femur, Chest_LtScapula <->
// Chest_RtScapula), the joint itself for a centre joint, -1 when the other side has none.
int mirrorJoint(const Rig& rig, int joint);

// The joints a chain turn spreads over: `joint`, then down its line while each joint has one
// child and that child is in the same part, or the joint is its part's only one (a limb segment:
// thigh, lower leg, into the foot), so a chain is a tail, a neck, a spine run or a whole leg.
std::vector<int> jointChain(const Rig& rig, int joint);

// `pose` with joint `joint` turned by `world` (a rotation in creature space about the joint's
// posed head): with `chain` the turn is shared out evenly over jointChain, each joint turned by its
// part about the same creature-space axis; with `mirror` the other side's joint (and chain) turns
// by the mirror image of the turn. Turns are kept within -180..180 degrees per axis.
Pose turnedPose(const Rig& rig, const Pose& pose, int joint, const glm::quat& world, bool chain, bool mirror);

// The document's pose replaced by `pose` as one undo step named `label` (no-op when equal).
CommandResult setPose(EditorModel& m, const Pose& pose, const std::string& label);
// A one-click pose over the current pose (engine/rig/pose_presets.h).
CommandResult applyPoseCommand(EditorModel& m, const Rig& rig, const BodyPlan& plan, PosePreset preset);
// Every joint back to rest.
CommandResult resetPose(EditorModel& m);

// The pose with only the joints `rig` has, and the first one it lacks (empty: none), so the
// editor still shows what it can of a pose whose joints a part change removed.
Pose knownJointsOf(const Rig& rig, const Pose& pose, std::string* firstUnknown = nullptr);

}  // namespace bm::app
