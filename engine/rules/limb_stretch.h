// Type A deformation (thesis 4.4.1.1), for connection types 1 (limb bones) and 2 (scapula to
// humerus): the bone's base stays put, its shaft aims at and stretches to the in bone's
// connection locator, the shaft thickens allometrically (4.4.3), and its end is scaled to the
// in bone's joint size and oriented by the two alignment locators (aim, then signed-angle roll).
// Type 2 first moves the whole scapula rigidly so that its end meets the humerus, so the blade
// is not stretched across a large gap.
//
// Joint names (docs/formats.md): long bones `proximal`, `shaft`, `distal` and
// `<end>Align1/2`; the scapula `dorsal`, `shaft`, `glenoid`, `glenoidAlign1/2`. The chain
// direction decides which end is the base. Binding: vertices bound to the base joint or the shaft
// joint form the base end and shaft; vertices bound to the end joint form the end.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"
#include "engine/rules/allometry.h"

namespace bm {

struct LimbJointNames {
  std::string base, shaft, end, endAlign1, endAlign2;
};
// The joints of `bone` for a chain direction; nullopt when the bone lacks base or end joints.
std::optional<LimbJointNames> limbJointNames(const Bone& bone, ChainDirection chain);

struct LimbStretchInput {
  ChainDirection chain = ChainDirection::ProximalToDistal;
  glm::vec3 connect{0};                 // where the end joint must go (creature space)
  std::optional<glm::vec3> align1, align2;  // where the end's alignment joints must point
  bool rigidMoveFirst = false;          // type 2 (scapula)
  AllometryOptions allometry;
};

struct LimbStretchResult {
  bool ok = false;
  std::string error;  // why nothing was done
  BoneChange change;
  float gap = 0;      // distance from the end joint to `connect` afterwards
};

// Deforms bone.mesh in place. No-op with an error when the bone has no usable joints.
// Cost: O(n log n) in the bone's vertices.
LimbStretchResult stretchLimbBone(BoneState& bone, const LimbStretchInput& in);

}  // namespace bm
