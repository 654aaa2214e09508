// The evaluated creature's skin as one surface for export (product.md, "Output contracts"):
// every placed part in slot order, each connection's seam pairs welded (engine/skin/merge.h).
#pragma once

#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/skin/merge.h"

namespace bm {

struct CreatureSurfaceInput {
  std::vector<Slot> slots;         // the parts, in slot order
  std::vector<MergeInput> parts;   // their skins (pointing into the state), named by slot
  std::vector<Weld> welds;         // every connection's seam pairs
};

// Points into `state`, which must outlive the result. O(parts + seam pairs).
CreatureSurfaceInput creatureSurfaceInput(const CreatureState& state);

// mergeParts over creatureSurfaceInput: the welded skin with one group per part. A border whose
// neighbouring slot holds no part (a human's abdomen towards the tail it lacks) is closed by a
// flat quad grid in that part's group, so a creature missing a part has no hole there; borders
// towards a part that is present but not connected stay open. Cost O(V + F).
MergedSurface mergeCreature(const CreatureState& state);

// A library animal's parts as they sit, in slot order, welded wherever two neighbours' borders
// meet: each vertex of a part's border to a neighbour is welded to the neighbour's border vertex
// within `tolerance` metres of it (at rest the built-in animals' borders coincide vertex for
// vertex). O(parts x border vertices^2), border loops being a few dozen vertices.
MergedSurface mergeAnimal(const Animal& animal, float tolerance = 1e-5f);

}  // namespace bm
