// The Catmull-Clark limit surface (contract in limit_surface.h).
#include "engine/skin/limit_surface.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/skin/subdivide.h"

namespace bm {

void moveToLimit(QuadMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<glm::dvec3> sides(n, glm::dvec3(0)), diagonals(n, glm::dvec3(0));
  std::vector<int> faces(n, 0);
  std::unordered_map<std::uint64_t, int> edgeUse;
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t v = q[k], next = q[(k + 1) % 4], opposite = q[(k + 2) % 4], prev = q[(k + 3) % 4];
      // Each edge neighbour of an interior vertex is seen from both quads on that edge.
      sides[v] += glm::dvec3(mesh.positions[next]) + glm::dvec3(mesh.positions[prev]);
      diagonals[v] += glm::dvec3(mesh.positions[opposite]);
      ++faces[v];
      ++edgeUse[key(v, next)];
    }
  // Open-border neighbours: the other ends of a vertex's edges that only one quad uses.
  std::vector<std::vector<std::uint32_t>> border(n);
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = q[k], b = q[(k + 1) % 4];
      if (edgeUse[key(a, b)] != 1) continue;
      border[a].push_back(b);
      border[b].push_back(a);
    }
  std::vector<glm::vec3> limit = mesh.positions;
  for (std::size_t v = 0; v < n; ++v) {
    const glm::dvec3 p(mesh.positions[v]);
    if (faces[v] == 0) continue;
    if (!border[v].empty()) {
      if (border[v].size() != 2) continue;  // two borders touch here: kept
      limit[v] = glm::vec3((glm::dvec3(mesh.positions[border[v][0]]) + 4.0 * p + glm::dvec3(mesh.positions[border[v][1]])) / 6.0);
      continue;
    }
    const double valence = faces[v];
    limit[v] = glm::vec3((valence * valence * p + 2.0 * sides[v] + diagonals[v]) / (valence * (valence + 5.0)));
  }
  mesh.positions = std::move(limit);
  ++mesh.version;
}

QuadMesh limitSurface(const QuadMesh& cage, int levels) {
  levels = std::clamp(levels, 0, kMaxSmoothLevels);
  if (levels == 0) return cage;
  SubdivideStats stats;
  QuadMesh smooth = subdivideCatmullClark(cage, levels, nullptr, &stats);
  if (stats.levels != levels) return cage;
  moveToLimit(smooth);
  return smooth;
}

}  // namespace bm
