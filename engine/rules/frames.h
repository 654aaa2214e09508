// Small rotation helpers shared by the bone rules. Rotations are matrices and quaternions inside
// the engine; Euler angles exist only in the document.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace bm {

// The smallest rotation taking unit vector `from` to unit vector `to` (no twist about either).
// Opposite vectors turn 180 degrees about an axis perpendicular to `from`, preferring `hint`
// when it is not parallel to `from`.
glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to, const glm::vec3& hint = {0, 1, 0});

// Signed angle from a to b about `axis` (radians), both projected on the plane normal to axis
// (thesis 4.5.2: angle = 2 atan(y / (sqrt(x^2 + y^2) + x))). 0 when either projection vanishes.
float signedAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& axis);

}  // namespace bm
