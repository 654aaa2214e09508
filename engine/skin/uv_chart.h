// Internal to the UV unwrap (engine/skin/uv_unwrap.h): a piece of one part's quads, the cut that
// makes it a disc, and its flattening. Not part of the engine's API.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::uv {

using Edge = std::pair<std::uint32_t, std::uint32_t>;  // mesh vertices, smaller first
inline Edge edgeOf(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

// A connected piece of one part: mesh quads, and the edges it is cut along (its open borders are
// cut by nature and not listed).
struct Piece {
  std::vector<std::uint32_t> quads;  // mesh quad indices, ascending
  std::set<Edge> cut;
  int extraCuts = 0;  // paths added for distortion (uv_unwrap.h step 3)
};

// A piece cut open: each quad corner's chart vertex, and each chart vertex's mesh vertex.
struct Chart {
  std::vector<std::array<std::uint32_t, 4>> corners;  // parallel to Piece::quads
  std::vector<std::uint32_t> meshVertex;              // chart vertex -> mesh vertex
  std::vector<bool> onBorder;                         // chart vertex lies on the cut or an open border
  std::vector<glm::dvec2> uv;                         // the flattening (metres, before packing)
};

// The pieces of `quads` (mesh indices) joined across edges that exactly two of them share.
std::vector<Piece> connectedPieces(const QuadMesh& mesh, const std::vector<std::uint32_t>& quads);

// The direction a viewer sees a piece from (dorsal, and lateral for a piece off the midline);
// seams are put on the far side.
glm::vec3 viewerSide(const QuadMesh& mesh, const Piece& piece);

// Step 1: the piece's cut set to the edges outside a spanning tree of its faces, pruned of every
// edge that dangles at an inner vertex. A closed piece keeps one edge cut.
void cutToDisc(const QuadMesh& mesh, Piece& piece);

// The chart of the piece as cut (corners joined across uncut inner edges).
Chart chartOf(const QuadMesh& mesh, const Piece& piece);

// Step 3: adds the cheapest path of edges from the cut (or an open border) to `target` (a mesh
// vertex inside the piece) to the cut. False when no path exists.
bool cutTowards(const QuadMesh& mesh, Piece& piece, std::uint32_t target);

// Step 4: the piece split in two, each quad going to the nearer (across the surface) of quads
// `a` and `b` (indices into piece.quads; when they are one quad, the quad farthest from it is the
// second). Each half may fall into several pieces.
std::vector<Piece> splitPiece(const QuadMesh& mesh, const Piece& piece, std::uint32_t a, std::uint32_t b);

// Step 2. Conformal flattening of the chart (false when it has no area to flatten), then the
// as-rigid-as-possible iterations starting from it.
bool flattenConformal(const QuadMesh& mesh, Chart& chart);
// Each round is kept only while `keep` (when given) accepts the chart it makes; the first round it
// refuses is undone and ends the iterations. Returns the rounds kept.
int relaxRigid(const QuadMesh& mesh, Chart& chart, const std::function<bool(const Chart&)>& keep = {});

// Per chart vertex: the UV area of its triangles over their surface area, divided by the same
// ratio over the whole chart (1 everywhere for a map that keeps areas).
std::vector<double> areaRatios(const QuadMesh& mesh, const Chart& chart);

// When some triangle (a, b, c), (a, c, d) of the chart has no positive UV area, or two of them
// overlap: the quads (indices into Piece::quads) they belong to, the folded one twice.
std::optional<std::array<std::uint32_t, 2>> foldsOrOverlaps(const Chart& chart);

// A chart laid out by the packer: its UVs in metres, to be turned, moved and scaled.
struct PackItem {
  std::vector<glm::dvec2> uv;
};
// Step 5: every item's UVs turned to its smallest bounding box and moved onto shelves, then all
// scaled by one factor into [0, 1]^2 with a gutter (kIslandGutter) between islands and at the edges.
void packIslands(std::vector<PackItem>& items);

}  // namespace bm::uv
