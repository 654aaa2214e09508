#include "engine/mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace bm {
namespace {

std::uint64_t directedKey(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
std::uint64_t undirectedKey(std::uint32_t a, std::uint32_t b) {
  return a < b ? directedKey(a, b) : directedKey(b, a);
}

bool faceValid(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  const std::size_t n = m.positions.size();
  for (int i = 0; i < 4; ++i) {
    if (q[i] >= n) return false;
    for (int j = i + 1; j < 4; ++j)
      if (q[i] == q[j]) return false;
  }
  return true;
}

// Uses of one undirected edge: how many faces, and how many of them run it low -> high.
struct EdgeUse {
  int count = 0;
  int forward = 0;
  std::uint32_t firstFace = 0;
};

std::unordered_map<std::uint64_t, EdgeUse> edgeUses(const QuadMesh& m) {
  std::unordered_map<std::uint64_t, EdgeUse> uses;
  uses.reserve(m.quads.size() * 4);
  for (std::uint32_t f = 0; f < m.quads.size(); ++f) {
    const auto& q = m.quads[f];
    if (!faceValid(m, q)) continue;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = q[i], b = q[(i + 1) % 4];
      EdgeUse& u = uses[undirectedKey(a, b)];
      if (u.count == 0) u.firstFace = f;
      ++u.count;
      if (a < b) ++u.forward;
    }
  }
  return uses;
}

std::string edgeName(std::uint64_t key) {
  return "edge " + std::to_string(key >> 32) + "-" + std::to_string(key & 0xffffffffu);
}

}  // namespace

QuadTopologyReport checkQuadTopology(const QuadMesh& mesh) {
  QuadTopologyReport r;
  auto note = [&r](const std::string& s) {
    if (r.firstProblem.empty()) r.firstProblem = s;
  };
  std::vector<char> used(mesh.positions.size(), 0);
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) {
    const auto& q = mesh.quads[f];
    if (!faceValid(mesh, q)) {
      ++r.badFaces;
      note("quad " + std::to_string(f) + " has a vertex out of range (" +
           std::to_string(mesh.positions.size()) + " vertices) or a repeated vertex");
      continue;
    }
    for (std::uint32_t v : q) used[v] = 1;
  }
  for (char u : used)
    if (!u) ++r.unusedVertices;
  // Sorted keys keep the first reported problem deterministic.
  const auto uses = edgeUses(mesh);
  std::vector<std::pair<std::uint64_t, EdgeUse>> sorted(uses.begin(), uses.end());
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [key, u] : sorted) {
    if (u.count == 1) {
      ++r.boundaryEdges;
    } else if (u.count > 2) {
      ++r.nonManifoldEdges;
      note(edgeName(key) + " is used by " + std::to_string(u.count) + " quads (at most 2 allowed)");
    } else if (u.forward != 1) {
      ++r.misorientedEdges;
      note(edgeName(key) + " is run in the same direction by both its quads (quad " +
           std::to_string(u.firstFace) + " and another): orientation is inconsistent");
    }
  }
  return r;
}

BorderLoops boundaryLoops(const QuadMesh& mesh) {
  const auto uses = edgeUses(mesh);
  // Boundary half-edges in the direction their face runs them, by start vertex.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> half;
  for (const auto& q : mesh.quads) {
    if (!faceValid(mesh, q)) continue;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = q[i], b = q[(i + 1) % 4];
      if (uses.at(undirectedKey(a, b)).count == 1) half.emplace_back(a, b);
    }
  }
  std::sort(half.begin(), half.end());
  std::vector<char> done(half.size(), 0);
  auto nextUnused = [&](std::uint32_t from) -> int {
    auto it = std::lower_bound(half.begin(), half.end(), std::make_pair(from, 0u));
    for (; it != half.end() && it->first == from; ++it) {
      const auto idx = static_cast<std::size_t>(it - half.begin());
      if (!done[idx]) return static_cast<int>(idx);
    }
    return -1;
  };
  BorderLoops loops;
  for (std::size_t s = 0; s < half.size(); ++s) {
    if (done[s]) continue;
    std::vector<std::uint32_t> loop;
    const std::uint32_t start = half[s].first;
    int cur = static_cast<int>(s);
    while (cur >= 0) {
      done[static_cast<std::size_t>(cur)] = 1;
      loop.push_back(half[static_cast<std::size_t>(cur)].first);
      const std::uint32_t to = half[static_cast<std::size_t>(cur)].second;
      if (to == start) break;
      cur = nextUnused(to);
    }
    loops.push_back(std::move(loop));
  }
  // Start each loop at its smallest vertex (stable order for callers and tests).
  for (auto& l : loops) std::rotate(l.begin(), std::min_element(l.begin(), l.end()), l.end());
  std::sort(loops.begin(), loops.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return loops;
}

ClosednessReport checkClosedExceptBorders(const QuadMesh& mesh, const BorderLoops& borders) {
  ClosednessReport r;
  auto note = [&r](const std::string& s) {
    if (r.firstProblem.empty()) r.firstProblem = s;
  };
  const auto uses = edgeUses(mesh);
  std::unordered_set<std::uint64_t> borderEdges;
  for (std::size_t b = 0; b < borders.size(); ++b) {
    const auto& loop = borders[b];
    std::vector<std::uint32_t> sorted(loop);
    std::sort(sorted.begin(), sorted.end());
    if (loop.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      ++r.badBorders;
      note("border " + std::to_string(b) + " has fewer than 3 vertices or repeats a vertex");
      continue;
    }
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const std::uint64_t key = undirectedKey(loop[k], loop[(k + 1) % loop.size()]);
      borderEdges.insert(key);
      auto it = uses.find(key);
      if (it == uses.end() || it->second.count != 1) {
        ++r.borderEdgesNotOpen;
        note("border " + std::to_string(b) + " entries " + std::to_string(k) + ", " +
             std::to_string((k + 1) % loop.size()) + ": " + edgeName(key) +
             (it == uses.end() ? " is not an edge of the skin" : " is not on the open boundary"));
      }
    }
  }
  std::vector<std::uint64_t> stray;
  for (const auto& [key, u] : uses)
    if (u.count == 1 && !borderEdges.count(key)) stray.push_back(key);
  std::sort(stray.begin(), stray.end());
  r.strayBoundaryEdges = static_cast<int>(stray.size());
  if (!stray.empty())
    note(edgeName(stray.front()) + " is open but on no border (" + std::to_string(stray.size()) +
         " such edges): the skin has a hole");
  return r;
}

std::vector<std::uint32_t> degenerateQuads(const QuadMesh& mesh, float minArea) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) {
    const auto& q = mesh.quads[f];
    if (!faceValid(mesh, q)) continue;
    const glm::vec3& a = mesh.positions[q[0]];
    const glm::vec3 n1 = glm::cross(mesh.positions[q[1]] - a, mesh.positions[q[2]] - a);
    const glm::vec3 n2 = glm::cross(mesh.positions[q[2]] - a, mesh.positions[q[3]] - a);
    const float area = 0.5f * (glm::length(n1) + glm::length(n2));
    if (area <= minArea || glm::dot(n1, n2) < 0.0f) out.push_back(f);
  }
  return out;
}

TriMesh capBorders(const QuadMesh& mesh, const BorderLoops& borders) {
  TriMesh t = triangulate(mesh);
  // The directed half-edges the quads run between two border vertices: only those can be border
  // edges, and there are few of them (a set over every half-edge cost more than the BVH built
  // from the result).
  std::vector<bool> onBorder(mesh.positions.size(), false);
  for (const auto& loop : borders)
    for (std::uint32_t v : loop)
      if (v < onBorder.size()) onBorder[v] = true;
  std::unordered_set<std::uint64_t> runs;
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = q[i], b = q[(i + 1) % 4];
      if (a < onBorder.size() && b < onBorder.size() && onBorder[a] && onBorder[b]) runs.insert(directedKey(a, b));
    }
  for (const auto& loop : borders) {
    if (loop.size() < 3) continue;
    glm::dvec3 sum(0.0);
    for (std::uint32_t v : loop) sum += glm::dvec3(mesh.positions[v]);
    const auto c = static_cast<std::uint32_t>(t.positions.size());
    t.positions.push_back(glm::vec3(sum / static_cast<double>(loop.size())));
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
      // Run the edge against the quad beside it, whichever way the loop is listed.
      if (runs.count(directedKey(a, b)))
        t.triangles.push_back({b, a, c});
      else
        t.triangles.push_back({a, b, c});
    }
  }
  return t;
}

double windingNumber(const TriMesh& surface, const glm::vec3& p) {
  const glm::dvec3 q(p);
  double total = 0.0;
  for (const auto& tri : surface.triangles) {
    const glm::dvec3 a = glm::dvec3(surface.positions[tri[0]]) - q;
    const glm::dvec3 b = glm::dvec3(surface.positions[tri[1]]) - q;
    const glm::dvec3 c = glm::dvec3(surface.positions[tri[2]]) - q;
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * 3.14159265358979323846);
}

bool pointInside(const TriMesh& surface, const glm::vec3& p) {
  return std::abs(windingNumber(surface, p)) > 0.5;
}

std::vector<std::uint32_t> pointsOutside(const TriMesh& surface,
                                         const std::vector<glm::vec3>& points) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (!pointInside(surface, points[i])) out.push_back(i);
  return out;
}

double enclosedVolume(const TriMesh& surface) {
  double v = 0.0;
  for (const auto& tri : surface.triangles) {
    const glm::dvec3 a(surface.positions[tri[0]]), b(surface.positions[tri[1]]),
        c(surface.positions[tri[2]]);
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

VolumeMoments volumeMoments(const TriMesh& surface) {
  VolumeMoments m;
  glm::dvec3 moment(0.0);
  for (const auto& tri : surface.triangles) {
    const glm::dvec3 a(surface.positions[tri[0]]), b(surface.positions[tri[1]]), c(surface.positions[tri[2]]);
    const double v = glm::dot(a, glm::cross(b, c)) / 6.0;  // the tetrahedron (origin, a, b, c)
    m.volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  if (m.volume != 0) m.centroid = moment / m.volume;
  return m;
}

double enclosedVolume(const QuadMesh& mesh, const BorderLoops& borders) {
  return enclosedVolume(capBorders(mesh, borders));
}

namespace {
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}
}  // namespace

QuadQuality quadQuality(const QuadMesh& mesh) {
  QuadQuality q;
  q.quads = mesh.quads.size();
  if (mesh.quads.empty()) return q;
  std::vector<double> area, aspect;
  for (const auto& f : mesh.quads) {
    const glm::dvec3 p[4] = {mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]], mesh.positions[f[3]]};
    area.push_back(0.5 * (glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) + glm::length(glm::cross(p[2] - p[0], p[3] - p[0]))));
    const double u = 0.5 * (glm::length(p[1] - p[0]) + glm::length(p[2] - p[3]));
    const double v = 0.5 * (glm::length(p[3] - p[0]) + glm::length(p[2] - p[1]));
    aspect.push_back(std::max(u, v) / std::max(std::min(u, v), 1e-12));
  }
  const double p5 = percentile(area, 0.05), p95 = percentile(area, 0.95);
  q.areaP95OverP5 = p95 / std::max(p5, 1e-18);
  q.areaLargestOverSmallest = *std::max_element(area.begin(), area.end()) / std::max(*std::min_element(area.begin(), area.end()), 1e-18);
  q.aspectP90 = percentile(aspect, 0.90);
  return q;
}

}  // namespace bm
