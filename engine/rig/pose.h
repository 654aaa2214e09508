// Posing the rig (issue 14 item 4): a Pose (engine/document.h: a turn per joint, by the joint's
// default name) applied by forward kinematics to the rig's rest joints (engine/rig/joints.h), the
// welded skin deformed by the rigged export's own weights and linear blend skinning
// (skin_weights.h, skinning.h), every bone carried rigidly by its joint. What the editor shows in
// pose mode, what `render` and `assemble` draw and export posed, and what an importer of the
// rigged glb shows when its joints are turned the same way.
//
// A joint's posed local transform is its rest local transform followed by its pose turn in its
// own frame (rest rotation * pose rotation, translation kept), as a Blender pose bone's rotation
// is: children follow their parents. The rest state is never changed: posing makes a new state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/creature/creature_state.h"
#include "engine/document.h"
#include "engine/rig/joints.h"
#include "engine/rig/skin_weights.h"
#include "engine/rig/skinning.h"

namespace bm {

// XYZ Euler degrees (about X, then Y, then Z: R = Rz Ry Rx) to a unit quaternion, and back
// (each angle in [-180, 180], Y in [-90, 90]).
glm::quat poseRotation(glm::vec3 eulerDegrees);
glm::vec3 poseEulerDegrees(const glm::quat& q);

// Whether every turn of `pose` is zero (an empty pose is): the creature stands at rest.
bool isRestPose(const Pose& pose);

// The first joint name of `pose` that `rig` lacks, empty when it has them all.
std::string unknownPoseJoint(const Rig& rig, const Pose& pose);

// The rig's local transforms with `pose` applied. Joints `pose` does not name keep their rest;
// names the rig lacks are ignored (check them with unknownPoseJoint). A helper joint (joints.h)
// takes kHelperTurnShare of its joint's turn, whatever `pose` says of it.
std::vector<JointPose> posedLocals(const Rig& rig, const Pose& pose);

// What posing needs of one evaluated state, made once (the rig, the welded skin and its weights:
// about 25 ms for an example creature) and reused for every pose of that state.
struct PoseRig {
  Rig rig;
  MergedSurface welded;     // mergeCreature(state): the rest skin
  std::vector<Slot> slots;  // the merged surface's parts, in its order
  SkinWeights weights;      // computeSkinWeights(rig, welded): the rigged export's, on the cage
  std::vector<glm::mat4> inverseBind;
  std::string error;        // non-empty: no rig or no weights (a creature without bones)
  bool ok() const { return error.empty(); }
};
PoseRig makePoseRig(const CreatureState& state);

struct PosedCreature {
  // The state posed: each part's skin vertices where the welded skin's skinned vertex is, each
  // bone moved rigidly by its joint's skinning matrix, each locator by that of the nearest joint
  // of its part (no joint in the part: it stays). Connections and statistics are the rest state's.
  std::shared_ptr<const CreatureState> state;
  MergedSurface welded;            // the rest welded skin, every vertex skinned
  std::vector<glm::mat4> globals;  // each joint's posed transform (joint space -> creature space)
  std::string error;               // non-empty: the pose names a joint the rig lacks, or no rig
  bool ok() const { return error.empty(); }
};

// `state` posed by `pose`, with `rig` = makePoseRig(state). A rest pose (isRestPose) gives `state`
// itself and rig.welded, bit for bit; and whatever the pose does not move (skin weighted only to
// joints neither turned nor below a turned one, their bones and locators) stays bit for bit where
// it was. Cost O(skin vertices x 4 + bone vertices).
PosedCreature poseCreature(const PoseRig& rig, const std::shared_ptr<const CreatureState>& state, const Pose& pose);

// The joints in the subtree of `joint` (itself first, then its descendants in rig order).
std::vector<int> jointSubtree(const Rig& rig, int joint);

}  // namespace bm
