#include "engine/rules/frames.h"

#include <array>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm {
namespace {

using Mat4d = std::array<std::array<double, 4>, 4>;

// Jacobi rotations until the off-diagonal mass is negligible: eigenvalues on the diagonal of
// `a`, eigenvectors in the columns of the returned matrix.
constexpr int kJacobiSweeps = 32;       // 4x4 converges in well under ten; a hard bound
constexpr double kJacobiOffDiag = 1e-30;  // squared off-diagonal mass counted as zero
Mat4d jacobiEigen(Mat4d& a) {
  Mat4d v{};
  for (int i = 0; i < 4; ++i) v[i][i] = 1;
  for (int sweep = 0; sweep < kJacobiSweeps; ++sweep) {
    double off = 0;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    if (off < kJacobiOffDiag) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {  // a <- a J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // a <- J^T a (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  return v;
}

}  // namespace


glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to, const glm::vec3& hint) {
  // The half-way quaternion is exact down to the smallest angles (no snap to identity: a snap at
  // 4e-4 rad turned a vertebra whose tilt sat on either side of it by that much); only nearly
  // opposite vectors, whose cross product vanishes, need an axis of their own.
  float c = glm::dot(from, to);
  if (c < -1.0f + 1e-7f) {
    glm::vec3 axis = glm::cross(from, hint);
    if (glm::length(axis) < 1e-4f) axis = glm::cross(from, glm::vec3(1, 0, 0));
    if (glm::length(axis) < 1e-4f) axis = glm::cross(from, glm::vec3(0, 0, 1));
    return glm::angleAxis(3.14159265358979f, glm::normalize(axis));
  }
  glm::vec3 axis = glm::cross(from, to);
  float s = std::sqrt((1.0f + c) * 2.0f);
  return glm::normalize(glm::quat(s * 0.5f, axis.x / s, axis.y / s, axis.z / s));
}

float signedAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& axisIn) {
  float al = glm::length(axisIn);
  if (!(al > 0)) return 0;
  glm::vec3 axis = axisIn / al;
  glm::vec3 pa = a - axis * glm::dot(a, axis), pb = b - axis * glm::dot(b, axis);
  float la = glm::length(pa), lb = glm::length(pb);
  if (la < 1e-9f || lb < 1e-9f) return 0;
  pa /= la;
  pb /= lb;
  float x = glm::dot(pa, pb);
  float y = glm::dot(axis, glm::cross(pa, pb));
  float r = std::sqrt(x * x + y * y);
  if (r + x < 1e-12f) return 3.14159265358979f;  // opposite
  return 2.0f * std::atan(y / (r + x));
}

RigidMotion fitRigidMotion(const std::vector<glm::vec3>& before, const std::vector<glm::vec3>& after) {
  assert(before.size() == after.size());
  RigidMotion m;
  const size_t n = std::min(before.size(), after.size());
  if (n == 0) return m;
  glm::dvec3 ca(0), cb(0);
  for (size_t i = 0; i < n; ++i) ca += glm::dvec3(before[i]), cb += glm::dvec3(after[i]);
  ca /= double(n);
  cb /= double(n);
  m.from = glm::vec3(ca);
  m.to = glm::vec3(cb);
  if (n < 3) return m;
  // Cross-covariance S[r][c] = sum of a_r b_c over the centred points.
  double S[3][3] = {};
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 a = glm::dvec3(before[i]) - ca, b = glm::dvec3(after[i]) - cb;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) S[r][c] += a[r] * b[c];
  }
  const double xx = S[0][0], xy = S[0][1], xz = S[0][2], yx = S[1][0], yy = S[1][1], yz = S[1][2],
               zx = S[2][0], zy = S[2][1], zz = S[2][2];
  Mat4d N{{{xx + yy + zz, yz - zy, zx - xz, xy - yx},
           {yz - zy, xx - yy - zz, xy + yx, zx + xz},
           {zx - xz, xy + yx, -xx + yy - zz, yz + zy},
           {xy - yx, zx + xz, yz + zy, -xx - yy + zz}}};
  const Mat4d v = jacobiEigen(N);
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (N[k][k] > N[best][best]) best = k;
  glm::dquat q(v[0][best], v[1][best], v[2][best], v[3][best]);  // (w, x, y, z)
  const double len = glm::length(q);
  if (!(len > 0)) return m;
  m.rotation = glm::quat(glm::normalize(q));
  return m;
}

}  // namespace bm
