// Symmetry: each left part against its right part mirrored in the chest's midplane (contract in
// plausibility.h).
#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "engine/advice/plausibility.h"
#include "engine/query/mesh_query.h"

namespace bm {
namespace {

// The largest distance from a mirrored vertex of `one` to the surface of `other` (Embree's
// closest-point query; 0 when the surface cannot be built).
float largestGap(const PartState& one, const PartState& other, const Midplane& plane) {
  const std::unique_ptr<MeshQuery> surface = MeshQuery::build(triangulate(other.skin));
  if (!surface) return 0;
  float worst = 0;
  for (const glm::vec3& v : one.skin.positions)
    if (const ClosestPoint c = surface->closest(plane.reflect(v)); c.found) worst = std::max(worst, c.distance);
  return worst;
}

}  // namespace

std::vector<SideDifference> sideDifferences(const CreatureState& state) {
  const Midplane plane = midplaneOf(state);
  std::vector<SideDifference> out;
  for (Slot s : allPartSlots()) {
    if (slotSide(s) != Side::Left) continue;
    const PartState* l = state.part(s);
    const PartState* r = state.part(mirrorSlot(s));
    if (!l || !r || l->skin.positions.empty() || r->skin.positions.empty()) continue;
    out.push_back({s, std::max(largestGap(*l, *r, plane), largestGap(*r, *l, plane)), l->animal == r->animal});
  }
  return out;
}

}  // namespace bm
