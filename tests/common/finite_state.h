// Whether every coordinate of an evaluated creature is a finite number, and if not, the first
// that is not in words: "no NaN in the result" (issue 11), checked by the random editor
// sequences (tests/app/test_cache_truth.cpp) and the end-to-end fuzz targets.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "engine/creature/creature_state.h"

namespace bm::testutil {

inline bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Empty when all of `points` are finite; else e.g. "vertex 12 is (nan, 0, 1)".
inline std::string firstNonFinite(const std::vector<glm::vec3>& points) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i]))
      return "vertex " + std::to_string(i) + " is (" + std::to_string(points[i].x) + ", " +
             std::to_string(points[i].y) + ", " + std::to_string(points[i].z) + ")";
  return {};
}

// Empty when every skin, bone and locator position of every part is finite; else e.g.
// "Neck: bone Cervical03: vertex 4 is (nan, nan, nan)".
inline std::string firstNonFinite(const CreatureState& s) {
  for (Slot slot : allPartSlots()) {
    const PartState* p = s.part(slot);
    if (!p) continue;
    const std::string at = std::string(slotName(slot)) + ": ";
    if (std::string d = firstNonFinite(p->skin.positions); !d.empty()) return at + "skin: " + d;
    for (const BoneState& b : p->bones)
      if (std::string d = firstNonFinite(b.mesh.positions); !d.empty()) return at + "bone " + b.name + ": " + d;
    for (const Locator& l : p->locators)
      if (!finite(l.position)) return at + "locator " + l.name;
    if (!finite(p->pivot)) return at + "pivot";
  }
  return {};
}

}  // namespace bm::testutil
