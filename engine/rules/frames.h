// Small rotation helpers shared by the bone rules. Rotations are matrices and quaternions inside
// the engine; Euler angles exist only in the document.
#pragma once

#include <vector>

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

// A rotation about a centre, then a move: p -> to + rotation * (p - from).
struct RigidMotion {
  glm::quat rotation{1, 0, 0, 0};
  glm::vec3 from{0}, to{0};  // the point set's centroid before and after
  glm::vec3 apply(const glm::vec3& p) const { return to + rotation * (p - from); }
};

// The rigid motion that best takes `before[i]` to `after[i]` in the least-squares sense (Horn
// 1987, closed form by unit quaternions; the 4x4 eigenproblem solved by Jacobi rotations in
// double precision). Exact for points that did move rigidly. Sizes must match. Fewer than three
// points give the centroid's move with no rotation; for points on one line the turn about that
// line is undetermined (a deterministic one is returned). Cost: O(n).
RigidMotion fitRigidMotion(const std::vector<glm::vec3>& before, const std::vector<glm::vec3>& after);

}  // namespace bm
