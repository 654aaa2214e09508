// Where a bone starts, which way it runs and how long it is (docs/formats.md, "Skeleton glTF"):
// the skeleton export places its bone nodes with it and the rig (engine/rig/joints.h) aims its
// joints along it.
#pragma once

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

// From the bone's deform joints, first match wins:
//   proximal -> distal   long bones (base at proximal)
//   back -> front        vertebrae and sternum (base at the midpoint of back and front)
//   base -> tip          skull, mandible (base at the occipital condyles)
//   head -> tip          ribs
//   dorsal -> glenoid    scapula
// Any other bone (pelvis, a bone without those joints, or one whose two joints coincide): base at
// the vertex centroid, axis along the vertices' principal direction (sign: its largest component
// positive), length the vertices' extent along it. `axis` is always unit; a mesh without vertices
// gives base 0, axis +Z, length 0.
struct BoneFrame {
  glm::vec3 base{0};
  glm::vec3 axis{0, 0, 1};
  float length = 0;
};
BoneFrame boneFrame(const BoneState& bone);

}  // namespace bm
