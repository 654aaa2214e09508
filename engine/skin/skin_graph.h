// Small topology helpers shared by the skin stages (internal to engine/skin; not a public
// operation). Compressed (CSR) adjacency so per-vertex loops touch contiguous memory.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::skin {

// offsets.size() == vertexCount + 1; the neighbours of v are items[offsets[v] .. offsets[v+1]).
struct Adjacency {
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> items;
  std::size_t size(std::uint32_t v) const { return offsets[v + 1] - offsets[v]; }
  const std::uint32_t* begin(std::uint32_t v) const { return items.data() + offsets[v]; }
  const std::uint32_t* end(std::uint32_t v) const { return items.data() + offsets[v + 1]; }
};

// Vertices joined by a quad edge, sorted and unique per vertex. O(V + F log).
Adjacency edgeAdjacency(const QuadMesh& mesh);

// Area-weighted vertex normals of the quads (unit; zero for unused vertices).

inline double millisecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace bm::skin

namespace bm::skin {

// A border loop's centroid and unit normal (Newell), turned to point away from `awayFrom`
// (the part's skin centroid: outward). Zero normal for a degenerate loop.
struct LoopFrame {
  glm::vec3 centre{0};
  glm::vec3 normal{0};
};
LoopFrame loopFrame(const QuadMesh& mesh, const std::vector<std::uint32_t>& loop, const glm::vec3& awayFrom);
glm::vec3 meshCentroid(const QuadMesh& mesh);

}  // namespace bm::skin
