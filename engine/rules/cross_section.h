// Cross-section centres of a bone along an axis (thesis 4.4.3, "Procedural Center Point
// Determination"): the bone is sliced by the plane through a vertex, normal to the shaft axis;
// the loop of the slice that passes through the vertex is a polygon whose area centroid
// (Bourke 1988) is the centre the vertex is scaled from.
//
// Instead of one cut per vertex (O(n^2)), vertices are grouped by their height along the axis
// (heights equal within `heightTolerance` share one slice) and the slices are taken in one sweep
// over triangles sorted by height: O(n log n + total slice size).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm {

struct CrossSectionOptions {
  float heightTolerance = 1e-5f;  // metres: vertices this close in height share a slice
};

struct CrossSectionResult {
  std::vector<glm::vec3> centres;  // one per vertex: the centroid of its slice loop
  std::vector<bool> fromSlice;     // false where no loop was found (the axis point is used)
  int slices = 0;                  // distinct slice planes evaluated
};

// `axisOrigin` and unit `axisDir` define the shaft axis. Only vertices with `selected[i]` true
// (all when empty) are evaluated; the others get the axis point at their height.
CrossSectionResult crossSectionCentres(const TriMesh& mesh, const glm::vec3& axisOrigin,
                                       const glm::vec3& axisDir,
                                       const std::vector<bool>& selected = {},
                                       const CrossSectionOptions& options = {});

// Area centroid of a planar polygon given in 3D (its plane normal `normal`); falls back to the
// vertex mean for a degenerate polygon.
glm::vec3 polygonCentroid(const std::vector<glm::vec3>& loop, const glm::vec3& normal);

}  // namespace bm
