// Internal helpers shared by the quad kit's translation units (not part of the kit's API).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/quad/quad_kit.h"

namespace bm::quad::detail {

// For each vertex, the vertices it shares a quad edge with (sorted, unique).
std::vector<std::vector<std::uint32_t>> edgeNeighbours(const QuadMesh& mesh);

// For each vertex, the quads that use it (ascending).
std::vector<std::vector<std::uint32_t>> vertexFaces(const QuadMesh& mesh);

// The boundary of a patch of quads as one loop in the direction the patch runs it, or empty if
// the patch's boundary is not a single simple loop. Also empty if `requireInterior` and a
// boundary edge is not shared with a quad outside the patch (the patch touches an open border).
VertexLoop patchBoundary(const QuadMesh& mesh, const std::vector<std::uint32_t>& faces,
                         bool requireInterior);

// Area-weighted vertex normals (zero for unreferenced vertices), from the quads' two triangles.

// Newell normal of a closed polygon (length = twice its vector area).
glm::vec3 newellNormal(const QuadMesh& mesh, const VertexLoop& loop);

}  // namespace bm::quad::detail
