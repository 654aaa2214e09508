#include "engine/skin/skin_graph.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace bm::skin {

Adjacency edgeAdjacency(const QuadMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<std::uint32_t> count(n + 1, 0);
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      count[q[i]] += 2;  // each vertex of the quad has two edge partners in it
    }
  Adjacency a;
  a.offsets.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) a.offsets[v + 1] = a.offsets[v] + count[v];
  a.items.assign(a.offsets[n], 0);
  std::vector<std::uint32_t> fill(a.offsets.begin(), a.offsets.end() - 1);
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      a.items[fill[q[i]]++] = q[(i + 1) % 4];
      a.items[fill[q[i]]++] = q[(i + 3) % 4];
    }
  // Sort and deduplicate each list, compacting in place.
  std::uint32_t out = 0;
  std::vector<std::uint32_t> offsets(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) {
    auto b = a.items.begin() + a.offsets[v], e = a.items.begin() + a.offsets[v + 1];
    std::sort(b, e);
    e = std::unique(b, e);
    offsets[v] = out;
    for (auto it = b; it != e; ++it) a.items[out++] = *it;
  }
  offsets[n] = out;
  a.items.resize(out);
  a.offsets = std::move(offsets);
  return a;
}

}  // namespace bm::skin

namespace bm::skin {

LoopFrame loopFrame(const QuadMesh& mesh, const std::vector<std::uint32_t>& loop, const glm::vec3& awayFrom) {
  LoopFrame f;
  if (loop.empty()) return f;
  glm::dvec3 c(0.0), nrm(0.0);
  for (std::uint32_t v : loop) c += glm::dvec3(mesh.positions[v]);
  c /= static_cast<double>(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k)
    nrm += glm::cross(glm::dvec3(mesh.positions[loop[k]]) - c,
                      glm::dvec3(mesh.positions[loop[(k + 1) % loop.size()]]) - c);
  f.centre = glm::vec3(c);
  const double l = glm::length(nrm);
  if (!(l > 0)) return f;
  f.normal = glm::vec3(nrm / l);
  if (glm::dot(f.normal, f.centre - awayFrom) < 0) f.normal = -f.normal;
  return f;
}

glm::vec3 meshCentroid(const QuadMesh& mesh) {
  glm::dvec3 s(0.0);
  for (const auto& p : mesh.positions) s += glm::dvec3(p);
  return mesh.positions.empty() ? glm::vec3(0) : glm::vec3(s / static_cast<double>(mesh.positions.size()));
}

}  // namespace bm::skin
