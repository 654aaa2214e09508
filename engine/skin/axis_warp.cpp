#include "engine/skin/axis_warp.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace bm {

glm::vec3 closestOnPolyline(const std::vector<glm::vec3>& line, const glm::vec3& p) {
  if (line.size() < 2) return line.empty() ? p : line.front();
  glm::vec3 best = line.front();
  float bestD = glm::dot(p - best, p - best);
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const glm::vec3 a = line[i], d = line[i + 1] - a;
    const float dd = glm::dot(d, d);
    const float t = dd > 0 ? std::clamp(glm::dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 c = a + d * t;
    const float cd = glm::dot(p - c, p - c);
    if (cd < bestD) bestD = cd, best = c;
  }
  return best;
}

glm::vec3 stretchAlongAxis(const std::vector<glm::vec3>& line, float factor, const glm::vec3& p) {
  if (line.empty()) return p;
  return p + (factor - 1.0f) * (closestOnPolyline(line, p) - line.front());
}

glm::vec3 scaleAcrossAxis(const std::vector<glm::vec3>& line, float factor, const glm::vec3& p) {
  if (line.empty()) return p;
  const glm::vec3 c = closestOnPolyline(line, p);
  return c + factor * (p - c);
}

}  // namespace bm
