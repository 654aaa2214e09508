#include "engine/rules/frames.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace bm {

glm::quat rotationBetween(const glm::vec3& from, const glm::vec3& to, const glm::vec3& hint) {
  float c = glm::dot(from, to);
  if (c > 1.0f - 1e-7f) return glm::quat(1, 0, 0, 0);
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

}  // namespace bm
