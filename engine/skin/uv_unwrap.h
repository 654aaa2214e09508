// Automatic UV unwrap of the welded skin for the exports (issue 15): every part's quads become one
// or more islands that do not overlap, packed into the unit square at one texel density, so an
// artist can paint on the export at once.
//
// Method, per part (docs/formats.md names it and its limits):
//  1. Cut to a disc. Each connected piece of the part's quads is cut along the edges that are not
//     in a spanning tree of its faces (grown by distance from the most dorsal-lateral face, so
//     the cuts fall where the growth fronts meet, on the hidden ventral-medial side), then every
//     cut edge that dangles at an inner vertex is glued back. What stays joins the piece's open
//     borders into one: a limb tube is cut once along its length.
//  2. Flatten: least squares conformal maps (Levy et al. 2002, two pinned boundary vertices), then
//     as-rigid-as-possible iterations (Liu et al. 2008) that even out the area. Every quad counts
//     as its four triangles over both diagonals, so neither diagonal is preferred. Where the
//     rigid map overlaps itself and the conformal one does not, the furthest unfolded map on the
//     way from the conformal to the rigid one is taken, then relaxed while it stays unfolded.
//  3. Cut more where the map squeezes or stretches (Gu, Gortler and Hoppe 2002, "Geometry
//     images"): while some vertex's area ratio is past kMaxAreaStretch, the cheapest path from the
//     cut to it (edges facing away from the viewer cost less) is cut and the piece flattened again;
//     closed tips (a snout, a tail, a toe) get a seam this way.
//  4. A piece whose map still folds or overlaps itself is split in two across its longest extent
//     and each half is flattened on its own.
//  5. Pack: every island scaled to the same texels per metre, turned to its smallest bounding box
//     and placed on shelves, with a gutter between islands, into [0, 1]^2.
// Deterministic (no hashing order, no threads), O(quads^1.5) per part at worst in the sparse solves.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/mesh.h"
#include "engine/skin/merge.h"

namespace bm {

struct UvIsland {
  std::uint32_t group = 0;  // the part (index into the groups given)
  std::uint32_t quads = 0;  // how many quads it holds
  int cuts = 0;             // seam paths added beyond the cut to a disc (step 3)
};

struct UvLayout {
  std::vector<glm::vec2> uvs;                       // every UV coordinate, inside [0, 1]^2
  std::vector<std::array<std::uint32_t, 4>> quads;  // per mesh quad, the UV index of each corner
  std::vector<UvIsland> islands;
  int splits = 0;  // pieces split in two because their map overlapped itself (step 4)
  bool empty() const { return quads.empty(); }
};

// The layout of `mesh`'s quads, each group its own islands (quads outside every group get none:
// their corners take UV 0). A degenerate piece (no area) is laid out as a point.
UvLayout unwrapGroups(const QuadMesh& mesh, const std::vector<MergedGroup>& groups);

// Distortion of a layout against its mesh, over the triangles (a, b, c), (a, c, d) of every
// quad, area-weighted. Per triangle, s1 >= s2 are the singular values of the map from the
// surface to UV, with UV scaled so that the whole layout's area equals the surface's.
struct UvDistortion {
  double angleP95 = 0, angleMax = 0;  // s1 / s2 (1: shapes kept)
  double areaP5 = 0, areaP95 = 0;     // s1 * s2 (1: sizes kept)
  int flipped = 0;                    // triangles with zero or negative UV area
  int degenerate = 0;                 // surface triangles with no area (left out above)
};
UvDistortion measureUvDistortion(const QuadMesh& mesh, const UvLayout& layout);

// Pairs of UV triangles (over all quads, triangulated as above) whose interiors overlap by more
// than `tolerance` (UV units); at most `limit` are listed. A triangle with a non-finite UV is
// listed alone, paired with itself. O(triangles) with a uniform grid.
std::vector<std::array<std::uint32_t, 2>> overlappingUvTriangles(const std::vector<glm::vec2>& uvs,
                                                                 const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                                                 double tolerance = 1e-9, std::size_t limit = 16);

}  // namespace bm
