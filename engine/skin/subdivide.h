// Catmull-Clark subdivision of part skins, for `beastmaster assemble --subdivide N` (issue 5):
// sculpting resolution, and a way to measure how the connection stages' cost grows with the
// vertex count.
//
// One level turns each quad (a, b, c, d) into four quads around its face point and splits every
// edge at its edge point. The original vertices KEEP their indices (they only move); edge points
// follow them, then face points, so anything that indexes original vertices stays valid:
//   [0, V)            original vertices, moved by the vertex rule
//   [V, V + E)        edge points, one per edge, edges ordered by (smaller index, larger index)
//   [V + E, V + E + F) face points, one per quad, in quad order
// Quad k's four children are quads 4k .. 4k + 3, the corner at its vertex 0 first, then the
// corner at vertex 2, then the corners at vertices 1 and 3 (the smaller vertex index first). That
// order, and the edge order, depend on no face's orientation, so subdividing a mesh and mirroring
// it (engine/mesh.h `mirrored`) commute: a Lt/Rt pair stays an exact mirror pair.
//
// Rules: face point = quad centroid; interior edge point = (a + b + f1 + f2) / 4; interior vertex
// = (F + 2R + (n - 3) v) / n (F: mean of its face points, R: mean of its edge midpoints, n: its
// valence). Open borders use the boundary rules, edge point = (a + b) / 2 and vertex =
// (prev + 6 v + next) / 8, which read only border positions, summed symmetrically in double
// precision: two parts whose borders coincide before subdivision still coincide after, vertex
// for vertex and bit for bit. A vertex with more than one open fan (two borders touching) and an
// unused vertex keep their positions.
//
// Border loops of K vertices become loops of 2K: each original vertex, then the edge point of
// the edge to the next, in the same order from the same starting vertex (loop[0] stays the
// dorsal-most original vertex). Border vertex counts are then 2^levels times docs/formats.md's
// table: fine for in-memory assembly, not for writing an animal.
//
// The topology is held in an OpenMesh PolyMesh while a level is computed (OpenMesh's own
// CatmullClarkT moves boundary vertices by (prev + 4 v + next) / 6 and numbers new vertices by
// its edge order, so the rules are written here). Deterministic; O(F log F) per level.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/part.h"

namespace bm {

// Each level multiplies the face count by 4; beyond this the skins stop fitting a frame, let
// alone memory. Larger requests are clamped (and reported in SubdivideStats).
constexpr int kMaxSubdivideLevels = 4;

struct SubdivideStats {
  int levels = 0;  // levels actually applied
  std::size_t verticesBefore = 0, verticesAfter = 0;
  std::size_t quadsBefore = 0, quadsAfter = 0;
  // Empty on success. Otherwise why the mesh was returned unsubdivided (a quad OpenMesh cannot
  // link: a repeated or out-of-range vertex, an edge in three faces, a vertex whose fans cannot
  // be joined), or that the level count was clamped.
  std::string problem;
};

// `levels` <= 0 returns a copy. `borderLoops` (may be null) is remapped in place; each loop's
// consecutive entries must be joined by a mesh edge (a loop with an entry pair that is not an
// edge is left as it was and reported). On a mesh that cannot be subdivided, the mesh and the
// loops are returned unchanged and stats->problem says why. Never throws.
QuadMesh subdivideCatmullClark(const QuadMesh& mesh, int levels,
                               std::vector<std::vector<std::uint32_t>>* borderLoops,
                               SubdivideStats* stats = nullptr);

// The part with its skin subdivided and its border loops remapped; bones, locators and
// connection lists unchanged.
PartAsset subdividedPart(const PartAsset& part, int levels, SubdivideStats* stats = nullptr);

// Every part of every animal subdivided (parts are copied; the input library is untouched).
// `problems` (may be null) gets one line per part that could not be subdivided, naming the
// animal and slot; such a part is kept at its original resolution.
Library subdividedLibrary(const Library& lib, int levels, std::vector<std::string>* problems = nullptr);

}  // namespace bm
