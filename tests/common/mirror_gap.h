// Mirror measures shared by the tests: a point mirrored in the creature's plane of symmetry
// (x = 0), and how far one point set is from being the mirror image of another.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace bm::mirror_gap {

inline glm::vec3 mirrored(const glm::vec3& p) { return {-p.x, p.y, p.z}; }

// The largest distance from a mirrored vertex of `a` to the nearest vertex of `b`, both ways.
inline float mirrorGap(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  auto oneWay = [](const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to) {
    float worst = 0;
    for (const glm::vec3& v : from) {
      float best = std::numeric_limits<float>::max();
      for (const glm::vec3& w : to) best = std::min(best, glm::distance(mirrored(v), w));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(oneWay(a, b), oneWay(b, a));
}

}  // namespace bm::mirror_gap
