// Where a pose may not put skin: the trunk's volume at rest (its chest's and abdomen's skins, each
// closed by a fan over every border), with a quick inside test, for the one-click poses that lay
// a limb against the body (pose_presets.h: a folded wing outside the trunk).
//
// Inside: a ray from the point, up and leaning a little off the vertical (a skew lean, so no ray
// runs along the skin's midline edges), crosses the part's closed surface an odd number of times
// (each part tested on its own, so the chest's and the abdomen's shared border, fanned in both,
// does not cancel). The triangles are binned on a grid over the ground plane, so a query costs
// the triangles over its cell, not the whole trunk's. Deterministic; never throws.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

class TrunkVolume {
 public:
  TrunkVolume() = default;
  // The rest skins of `slots`' parts in `state` (missing parts skipped).
  TrunkVolume(const CreatureState& state, const std::vector<Slot>& slots);
  bool empty() const { return parts_.empty(); }
  bool inside(const glm::vec3& p) const;

 private:
  struct Part {
    std::vector<glm::vec3> a, b, c;             // the closed surface's triangles
    glm::vec2 lo{0}, cell{1};                   // the grid's corner (x, z) and cell size
    int nx = 0, nz = 0;
    std::vector<std::vector<std::uint32_t>> bins;  // triangle indices per cell, row-major in z
  };
  std::vector<Part> parts_;
  static bool insidePart(const Part& part, const glm::vec3& p);
};

}  // namespace bm
