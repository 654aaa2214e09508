// Linear blend skinning over the rig (engine/rig/joints.h) with its weights (skin_weights.h): what
// a glTF viewer, Blender or a game engine does with the rigged export, so that our tests can pose
// the skin the way they do and compare.
//
// Transforms are joint space -> creature space. A joint's local transform is relative to its
// parent's joint space (the root's to creature space); the skinning matrix of joint j is
// global_j * inverseBind_j, the identity at rest.
#pragma once

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/rig/joints.h"
#include "engine/rig/skin_weights.h"

namespace bm {

// A joint's local transform as translation and rotation (what glTF nodes carry).
struct JointPose {
  glm::vec3 translation{0};
  glm::quat rotation{1, 0, 0, 0};
  glm::mat4 matrix() const;
};

// Every joint's rest transform relative to its parent, as translation and unit rotation.
std::vector<JointPose> restPose(const Rig& rig);
// Global transforms from local ones, parents first (Rig::joints is in that order).
std::vector<glm::mat4> globalTransforms(const Rig& rig, const std::vector<JointPose>& local);
// The inverse of each joint's global rest transform, computed from restPose as an importer would
// (so rest skins to rest): rigid, last row exactly (0, 0, 0, 1).
std::vector<glm::mat4> inverseBindMatrices(const Rig& rig);

// The skin posed: each vertex the weighted sum of its joints' skinning matrices applied to it.
std::vector<glm::vec3> skinPositions(const std::vector<glm::vec3>& rest, const SkinWeights& weights,
                                     const std::vector<glm::mat4>& globals, const std::vector<glm::mat4>& inverseBind);

}  // namespace bm
