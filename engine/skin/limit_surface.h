// The smooth view of a skin (issue 12): the Catmull-Clark limit surface of the quad cage, as the
// editor and `render` show it and the exports can write it. `levels` subdivisions
// (engine/skin/subdivide.h: original vertices keep their indices, quad k's children are 4k..4k+3),
// then every vertex moved to its limit position, the point the surface converges to under
// endless subdivision:
//   interior vertex of valence n: (n^2 v + 4 sum(edge neighbours) + sum(diagonal neighbours)) / (n (n + 5))
//   open-border vertex:           (previous + 4 v + next) / 6 along its border
// so level 1 already lies on the surface that level 3 approximates more densely (an original
// vertex's limit is the same at every level). A vertex where two borders touch keeps its place.
// Deterministic; O(quads x 4^levels).
#pragma once

#include "engine/mesh.h"

namespace bm {

// Levels the smooth view offers: 0 is the cage; each level quadruples the quads.
inline constexpr int kMaxSmoothLevels = 3;

// `levels` is clamped to [0, kMaxSmoothLevels]; 0 returns the cage as it is (no limit
// projection). A mesh the subdivision refuses (see subdivide.h) comes back as its cage.
QuadMesh limitSurface(const QuadMesh& cage, int levels);

// Every vertex of `mesh` moved to its Catmull-Clark limit position (the stencils above).
void moveToLimit(QuadMesh& mesh);

}  // namespace bm
