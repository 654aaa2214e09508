#include "engine/skin/creature_surface.h"

#include <algorithm>

namespace bm {

CreatureSurfaceInput creatureSurfaceInput(const CreatureState& state) {
  CreatureSurfaceInput in;
  for (Slot s : allSlots())
    if (const PartState* p = state.part(s)) {
      in.slots.push_back(s);
      in.parts.push_back({std::string(slotName(s)), &p->skin});
    }
  auto index = [&](Slot s) -> int {
    auto it = std::find(in.slots.begin(), in.slots.end(), s);
    return it == in.slots.end() ? -1 : int(it - in.slots.begin());
  };
  for (const ConnectionStats& c : state.connections) {
    int a = index(c.connection.out), b = index(c.connection.in);
    if (a < 0 || b < 0) continue;
    for (const auto& pr : c.skin.seamPairs)
      in.welds.push_back({std::uint32_t(a), pr[0], std::uint32_t(b), pr[1]});
  }
  return in;
}

MergedSurface mergeCreature(const CreatureState& state) {
  CreatureSurfaceInput in = creatureSurfaceInput(state);
  return mergeParts(in.parts, in.welds);
}

}  // namespace bm
