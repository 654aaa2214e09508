// An inside test that shares no code with the engine's (its own triangle split, ray-triangle
// intersection and parity vote), so the engine's own count of bone vertices outside the skin is
// checked against something independent; and a count of open edges.
#pragma once

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "engine/mesh.h"

namespace bm::parity {

// Moller-Trumbore, double precision: the ray o + t d (t > 0) crosses triangle (a, b, c).
inline bool rayCrosses(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (std::fabs(det) < 1e-18) return false;
  const double inv = 1.0 / det;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) * inv;
  if (v < 0 || u + v > 1) return false;
  return glm::dot(e2, q) * inv > 0;
}

// The fixed rays of both counts, away from every axis and mirror plane.
inline const std::array<glm::dvec3, 5>& voteDirections() {
  static const std::array<glm::dvec3, 5> dirs{glm::normalize(glm::dvec3(0.31, 0.87, 0.38)),
                                              glm::normalize(glm::dvec3(-0.83, 0.21, 0.52)),
                                              glm::normalize(glm::dvec3(0.12, -0.41, -0.90)),
                                              glm::normalize(glm::dvec3(0.66, -0.59, 0.46)),
                                              glm::normalize(glm::dvec3(-0.44, -0.71, -0.55))};
  return dirs;
}

// Points of `points` that a majority of the rays finds outside: per ray, `insideOf` turns the
// crossings (+1 leaving through a triangle's front, -1 entering through it) into a verdict.
template <class Verdict>
int outsideByVote(const QuadMesh& surface, const std::vector<glm::vec3>& points, Verdict insideOf) {
  std::vector<std::array<glm::dvec3, 3>> tris;
  for (const auto& q : surface.quads) {
    const glm::dvec3 a(surface.positions[q[0]]), b(surface.positions[q[1]]), c(surface.positions[q[2]]),
        d(surface.positions[q[3]]);
    tris.push_back({a, b, c});
    tris.push_back({a, c, d});
  }
  const auto& dirs = voteDirections();
  int outside = 0;
  for (const glm::vec3& pf : points) {
    const glm::dvec3 p(pf);
    int insideVotes = 0;
    for (const glm::dvec3& dir : dirs) {
      int crossings = 0, winding = 0;
      for (const auto& t : tris) {
        // Cheap rejection: a triangle wholly behind the ray's origin.
        if (glm::dot(t[0] - p, dir) < 0 && glm::dot(t[1] - p, dir) < 0 && glm::dot(t[2] - p, dir) < 0) continue;
        if (!rayCrosses(p, dir, t[0], t[1], t[2])) continue;
        ++crossings;
        winding += glm::dot(glm::cross(t[1] - t[0], t[2] - t[0]), dir) > 0 ? 1 : -1;
      }
      insideVotes += insideOf(crossings, winding) ? 1 : 0;
    }
    if (insideVotes * 2 < int(dirs.size())) ++outside;
  }
  return outside;
}

// Points of `points` outside the closed quad surface: five fixed rays each, the crossings'
// parity per ray (odd = inside), majority vote.
inline int outsideByParity(const QuadMesh& surface, const std::vector<glm::vec3>& points) {
  return outsideByVote(surface, points, [](int crossings, int) { return crossings % 2 == 1; });
}

// The same by winding number (inside: the ray leaves the outward-facing surface more often than
// it enters), so a point where two parts' skins overlap by design (a thigh root inside the
// trunk) counts as inside, where parity would call it outside.
inline int outsideByWinding(const QuadMesh& surface, const std::vector<glm::vec3>& points) {
  return outsideByVote(surface, points, [](int, int winding) { return winding > 0; });
}

// Edges used by one quad only.
inline int boundaryEdgeCount(const QuadMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i) ++uses[std::minmax(q[i], q[(i + 1) % 4])];
  int open = 0;
  for (const auto& [e, n] : uses) open += n == 1 ? 1 : 0;
  return open;
}

}  // namespace bm::parity
