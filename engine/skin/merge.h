// Merging connected parts into one creature surface (product.md, "Output contracts"): the
// parts' skins are concatenated, each seam pair becomes one vertex (at the pair's mean
// position), every other vertex and every quad is kept, and each part's quads stay one
// contiguous range (its OBJ group / ZBrush polygroup). Open borders (slots with no neighbour)
// can then be closed: with quads where the loop allows it, with a triangle fan otherwise.
//
// All functions are deterministic, O(V + F) (plus a sort of the weld list), never throw and
// never print.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/mesh.h"
#include "engine/mesh_checks.h"

namespace bm {

struct MergeInput {
  std::string name;            // group name (e.g. the slot)
  const QuadMesh* mesh = nullptr;
};

// Vertex `vertexA` of part `partA` and vertex `vertexB` of part `partB` become one vertex.
struct Weld {
  std::uint32_t partA = 0, vertexA = 0;
  std::uint32_t partB = 0, vertexB = 0;
};

struct MergedGroup {
  std::string name;
  std::uint32_t firstQuad = 0;
  std::uint32_t quadCount = 0;
};

struct MergedSurface {
  QuadMesh mesh;
  std::vector<MergedGroup> groups;                   // one per input part, in input order
  std::vector<std::vector<std::uint32_t>> vertexOf;  // vertexOf[part][v]: merged vertex index
  int weldedVertices = 0;     // input vertices that were folded into another
  int droppedQuads = 0;       // quads that lost a corner to a weld (two corners welded together)
  float largestWeldGap = 0;   // metres, largest distance of a welded vertex from its merged place
  std::string error;          // non-empty: bad input (null mesh, index out of range); mesh empty
  bool ok() const { return error.empty(); }
};

// Merged vertices are numbered in input order: part 0's vertices first, then each part's
// vertices that were not welded to an earlier one.
MergedSurface mergeParts(const std::vector<MergeInput>& parts, const std::vector<Weld>& welds);

// Welds from a seam pairing between part `outPart` and part `inPart` (engine/skin/seam.h pairs).
template <class Pairs>
void appendWelds(std::vector<Weld>& welds, std::uint32_t outPart, std::uint32_t inPart, const Pairs& pairs) {
  for (const auto& p : pairs) welds.push_back({outPart, p.out, inPart, p.in});
}

struct CapStats {
  int loops = 0;          // open loops found
  int quadCaps = 0;       // closed with a quad grid (loops of 4n vertices)
  int fanCaps = 0;        // closed with a triangle fan (closedTriangles only)
  int stripCaps = 0;      // even loops not 4n: closed with a quad strip
  int leftOpen = 0;       // loops capWithQuads could not close (odd length)
};

// Closes every open boundary loop of `mesh` with quads: a flat, relaxed n x n grid for loops of
// 4n vertices (engine/quad/quad_kit.h addCap), a strip of quads zipping the loop from both
// ends for other even loops. Odd loops (no quad disc has an odd boundary) are left open and
// counted in leftOpen. New vertices are appended; quads appended after the existing ones (add
// them to a group of their own). Precondition: checkQuadTopology(mesh).ok().
CapStats capWithQuads(QuadMesh& mesh);

// The surface as closed triangles for printing: the quads' triangles plus, for every loop left
// open, a fan to its centroid (engine/mesh_checks.h capBorders). Call capWithQuads first to keep
// quads in the caps; this then only fans what remains.
TriMesh closedTriangles(const QuadMesh& mesh, CapStats* stats = nullptr);

}  // namespace bm
