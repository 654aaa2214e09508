// Skin for removed vertebrae (thesis 4.5.2, the reverse of the extrusion in extrude.h): when a
// type B connection removed vertebrae because the part was pushed into its neighbour, the edge
// loops behind the out border that now lie inside the neighbour are cut away, so that the skin
// loses length with the bones instead of folding (a tail pushed 4 cm into the abdomen looped
// its skin and left 59 bone vertices outside it).
//
// The loops are found by topology: ring 1 is the far edge of the quads on the border, ring r+1
// the far edge of the quads on ring r that are not between rings r-1 and r. Walking stops at a
// ring that is not a clean loop of K new vertices (a pole, another border, a ring already seen),
// at one no deeper than the one before (the part turned back), and past `distance` behind the
// border (measured along the border's outward normal). With m rings to cut, the border takes
// ring m's place (its vertices move there), the quads between the border and ring m go, and the
// quads behind ring m are re-wired to the border. The vertices are then renumbered to close the
// gaps (in their old order), every loop passed in with them (the part's borders, the cut one
// included); a caller holding other vertex indices of this skin maps them with `renumber`. At
// least one ring always stays behind the border.
//
// O(V + F), deterministic; bad input or nothing to cut leaves the mesh untouched.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh.h"

namespace bm {

struct RingCutStats {
  int ringsCut = 0;
  float depth = 0;  // metres behind the border of the last ring cut (where the border is now)
  std::string error;
};

// Marks a vertex that was cut in the renumbering.
constexpr std::uint32_t kCutVertex = 0xffffffffu;

// `loops`: every border loop of the part; `which` is the one the rings are cut behind.
// `renumber` (optional) receives old index -> new index, kCutVertex for cut vertices; it is left
// empty when nothing was cut.
RingCutStats cutRings(QuadMesh& skin, const std::vector<std::vector<std::uint32_t>*>& loops, std::size_t which,
                      float distance, std::vector<std::uint32_t>* renumber = nullptr);

}  // namespace bm
