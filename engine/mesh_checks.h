// Public validators for skin meshes (style.md habit 6): tests and the builder call them after
// every move; the part validator calls them on loaded skins. None of them modifies the mesh,
// prints or throws. Each report carries a human-readable first problem (naming face and vertex
// indices) for the caller to put into its own error message.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm {

using BorderLoops = std::vector<std::vector<std::uint32_t>>;

struct QuadTopologyReport {
  int badFaces = 0;            // a quad with a vertex out of range or a repeated vertex
  int nonManifoldEdges = 0;    // an edge used by more than two faces
  int misorientedEdges = 0;    // an edge two faces run in the same direction
  int boundaryEdges = 0;       // an edge used by one face (allowed: open borders)
  int unusedVertices = 0;      // vertices no quad references (allowed; reported for builders)
  std::string firstProblem;    // empty when ok()
  bool ok() const { return badFaces == 0 && nonManifoldEdges == 0 && misorientedEdges == 0; }
};

// All faces are quads of 4 distinct in-range vertices; every edge lies in 1 or 2 faces, and two
// faces sharing an edge run it in opposite directions (consistent orientation). O(F log F).
QuadTopologyReport checkQuadTopology(const QuadMesh& mesh);

// The open boundary loops: each loop follows its edges in the direction the faces run them (so a
// hole in a CCW-from-outside surface comes out clockwise seen from outside), starting at its
// smallest vertex index; loops sorted by that index. Precondition for a meaningful answer:
// checkQuadTopology ok and no vertex on two boundary loops (such a vertex ends the walk and its
// loop is returned open-ended, which checkClosedExceptBorders reports).
BorderLoops boundaryLoops(const QuadMesh& mesh);

struct ClosednessReport {
  int strayBoundaryEdges = 0;   // open edges that are not on any given border
  int borderEdgesNotOpen = 0;   // border edges that are interior or missing
  int badBorders = 0;           // borders with < 3 vertices or a repeated vertex
  std::string firstProblem;
  bool ok() const { return strayBoundaryEdges == 0 && borderEdgesNotOpen == 0 && badBorders == 0; }
};

// The mesh is closed except at exactly the given border loops: every open edge is an edge of a
// border (consecutive entries, closing entry included) and every border edge is open. Border
// direction does not matter.
ClosednessReport checkClosedExceptBorders(const QuadMesh& mesh, const BorderLoops& borders);

// Indices of quads whose area (sum of the two triangle areas (a,b,c), (a,c,d)) is <= minArea,
// or whose two triangles face opposite ways (a folded quad). Skips bad faces.
std::vector<std::uint32_t> degenerateQuads(const QuadMesh& mesh, float minArea = 1e-10f);

// How evenly a quad mesh is sized, as a sculptor judges a base mesh (issue 12): the spread of quad
// areas and how far quads are from square. A quad's area is that of its two triangles (0-1-2,
// 0-2-3); its aspect is the longer over the shorter of its two mean opposite-edge lengths.
struct QuadQuality {
  std::size_t quads = 0;
  double areaP95OverP5 = 0;       // 95th over 5th percentile of quad area
  double areaLargestOverSmallest = 0;
  double aspectP90 = 0;           // 90th percentile of aspect (1: square)
};
QuadQuality quadQuality(const QuadMesh& mesh);

// The skin as a closed triangle surface: the quads' triangles (the (a,b,c), (a,c,d) split)
// plus, for each border loop, a fan to the loop's centroid (one appended vertex per loop),
// oriented against the faces beside it so the surface stays consistently oriented.
TriMesh capBorders(const QuadMesh& mesh, const BorderLoops& borders);

// Generalized winding number of a closed, consistently oriented triangle surface around p
// (sum of signed solid angles, Van Oosterom & Strackee 1983): ~1 inside a CCW-from-outside
// surface, ~0 outside, robust to small gaps. O(triangles).
double windingNumber(const TriMesh& surface, const glm::vec3& p);

// p is inside when |winding number| > 0.5.
bool pointInside(const TriMesh& surface, const glm::vec3& p);

// Indices of `points` lying outside the surface ("no bone vertex outside the skin").
std::vector<std::uint32_t> pointsOutside(const TriMesh& surface,
                                         const std::vector<glm::vec3>& points);

// Volume and centre of volume of a closed surface (the divergence theorem over the triangles);
// a zero volume gives a zero centroid.
struct VolumeMoments {
  double volume = 0;
  glm::dvec3 centroid{0.0};
};
VolumeMoments volumeMoments(const TriMesh& surface);
// Signed enclosed volume by the divergence theorem, sum of p0 . (p1 x p2) / 6 over triangles:
// positive when the faces point outward. For a skin with borders use capBorders first.
double enclosedVolume(const TriMesh& surface);
double enclosedVolume(const QuadMesh& mesh, const BorderLoops& borders);

}  // namespace bm
