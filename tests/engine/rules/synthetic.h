// Small hand-made parts for the bone-rule tests: lathe "long bones" and box "vertebrae" with the
// joints, binding and locators of docs/formats.md, built in code (no files).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/part.h"

namespace bm::test {

// A lathe bone from `proximal` to `distal`: rings along the axis with flared ends. Joints:
// proximal, shaft, distal and two alignment joints at each end; binding 0 / 1 / 2 for the
// proximal end, shaft and distal end. Target entries are added by the caller.
Bone longBone(const std::string& name, glm::vec3 proximal, glm::vec3 distal, float radius);

// A box vertebra centred at `mid`, `length` long along `axis` (front towards +axis), joints
// front / mid / back, all bound to mid.
Bone vertebra(const std::string& name, glm::vec3 mid, glm::vec3 axis, float length, float size);

// A skull with base and tip joints.
Bone skull(glm::vec3 base, glm::vec3 tip, float size);

// A library with one animal "synth": LtUpperArm (LtHumerus), LtForearm (LtRadius),
// Neck (Cervical01..07 along +Z ending at z = 0), Chest (Thoracic01..10 from z = 0 backwards)
// and Head (Skull in front of the neck), with connection lists, targets and locators.
Library synthLibrary();

}  // namespace bm::test
