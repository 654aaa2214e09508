// Rings, tubes, caps and smoothing of the quad kit (contracts in quad_kit.h).
#include "engine/quad/quad_kit.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_set>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "engine/quad/quad_kit_detail.h"

namespace bm::quad {
namespace detail {

std::vector<std::vector<std::uint32_t>> edgeNeighbours(const QuadMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> nb(mesh.positions.size());
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i) {
      nb[q[i]].push_back(q[(i + 1) % 4]);
      nb[q[(i + 1) % 4]].push_back(q[i]);
    }
  for (auto& list : nb) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return nb;
}

std::vector<std::vector<std::uint32_t>> vertexFaces(const QuadMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> vf(mesh.positions.size());
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f)
    for (std::uint32_t v : mesh.quads[f]) vf[v].push_back(f);
  return vf;
}

VertexLoop patchBoundary(const QuadMesh& mesh, const std::vector<std::uint32_t>& faces,
                         bool requireInterior) {
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  std::unordered_set<std::uint64_t> inPatch;  // directed half-edges of the patch
  for (std::uint32_t f : faces) {
    const auto& q = mesh.quads[f];
    for (int i = 0; i < 4; ++i) inPatch.insert(key(q[i], q[(i + 1) % 4]));
  }
  std::unordered_set<std::uint64_t> outside;  // directed half-edges of every other quad
  if (requireInterior) {
    std::unordered_set<std::uint32_t> patchSet(faces.begin(), faces.end());
    for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) {
      if (patchSet.count(f)) continue;
      const auto& q = mesh.quads[f];
      for (int i = 0; i < 4; ++i) outside.insert(key(q[i], q[(i + 1) % 4]));
    }
  }
  // Boundary half-edges: run by the patch, reverse not run by the patch. Kept in face order so
  // the loop's start is deterministic.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t f : faces) {
    const auto& q = mesh.quads[f];
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t a = q[i], b = q[(i + 1) % 4];
      if (inPatch.count(key(b, a))) continue;
      if (requireInterior && !outside.count(key(b, a))) return {};
      edges.emplace_back(a, b);
    }
  }
  if (edges.empty()) return {};
  std::vector<std::pair<std::uint32_t, std::uint32_t>> byStart(edges);
  std::sort(byStart.begin(), byStart.end());
  for (std::size_t i = 1; i < byStart.size(); ++i)
    if (byStart[i].first == byStart[i - 1].first) return {};  // pinched: not a simple loop
  VertexLoop loop;
  std::uint32_t cur = edges.front().first;
  for (std::size_t step = 0; step < edges.size(); ++step) {
    loop.push_back(cur);
    auto it = std::lower_bound(byStart.begin(), byStart.end(), std::make_pair(cur, 0u));
    if (it == byStart.end() || it->first != cur) return {};
    cur = it->second;
    if (cur == loop.front()) break;
  }
  if (cur != loop.front() || loop.size() != edges.size()) return {};  // several loops
  return loop;
}

glm::vec3 newellNormal(const QuadMesh& mesh, const VertexLoop& loop) {
  glm::vec3 n(0.0f);
  for (std::size_t k = 0; k < loop.size(); ++k)
    n += glm::cross(mesh.positions[loop[k]], mesh.positions[loop[(k + 1) % loop.size()]]);
  return n;
}

}  // namespace detail

namespace {

constexpr double kPi = 3.14159265358979323846;

// Signed power that keeps the superellipse's quadrant: sign(x) |x|^p.
double spow(double x, double p) { return x < 0 ? -std::pow(-x, p) : std::pow(x, p); }

}  // namespace

RingBasis ringBasis(const RingFrame& frame) {
  RingBasis b;
  b.tangent = glm::normalize(frame.tangent);
  const glm::vec3 u = frame.up - b.tangent * glm::dot(frame.up, b.tangent);
  assert(glm::length(u) > 1e-6f && "ring frame: up is parallel to the tangent");
  b.up = glm::normalize(u);
  b.side = glm::cross(b.up, b.tangent);
  return b;
}

glm::vec3 ringPoint(const RingFrame& frame, const CrossSection& section, int count, int k) {
  assert(count >= 4 && count % 4 == 0);
  assert(section.halfWidth > 0 && section.halfHeight > 0);
  const int n = count / 4;
  k = ((k % count) + count) % count;
  const int quadrant = k / n;
  const int m = k % n;
  // The first quadrant runs from the up axis (phi = 0) to the side axis (phi = pi/2). Sample
  // it densely and place the vertex at an equal share of its arc length; the other quadrants
  // are its reflections, so the axes carry vertices exactly and the ring is symmetric.
  const int j = (quadrant == 1 || quadrant == 3) ? n - m : m;
  const double e = std::clamp(static_cast<double>(section.exponent), 1.0, 16.0);
  const double a = section.halfWidth, b = section.halfHeight;
  auto curve = [&](double phi) {
    return glm::dvec2(a * spow(std::sin(phi), 2.0 / e), b * spow(std::cos(phi), 2.0 / e));
  };
  constexpr int kSamples = 256;
  double total = 0.0;
  glm::dvec2 prev = curve(0.0);
  std::vector<double> cum(kSamples + 1, 0.0);
  for (int s = 1; s <= kSamples; ++s) {
    const glm::dvec2 p = curve(0.5 * kPi * s / kSamples);
    total += glm::length(p - prev);
    cum[static_cast<std::size_t>(s)] = total;
    prev = p;
  }
  glm::dvec2 xy;
  if (j == 0) {
    xy = {0.0, b};
  } else if (j == n) {
    xy = {a, 0.0};
  } else {
    const double target = total * j / n;
    const auto it = std::lower_bound(cum.begin(), cum.end(), target);
    const auto s = static_cast<int>(std::max<std::ptrdiff_t>(1, it - cum.begin()));
    const double c0 = cum[static_cast<std::size_t>(s - 1)], c1 = cum[static_cast<std::size_t>(s)];
    const double t = c1 > c0 ? (target - c0) / (c1 - c0) : 0.0;
    xy = glm::mix(curve(0.5 * kPi * (s - 1) / kSamples), curve(0.5 * kPi * s / kSamples), t);
  }
  if (quadrant == 1 || quadrant == 2) xy.y = -xy.y;
  if (quadrant == 2 || quadrant == 3) xy.x = -xy.x;
  const RingBasis basis = ringBasis(frame);
  return frame.centre + basis.side * static_cast<float>(xy.x) +
         basis.up * static_cast<float>(xy.y + section.offset);
}

VertexLoop addRing(QuadMesh& mesh, const RingFrame& frame, const CrossSection& section, int count) {
  VertexLoop loop;
  loop.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    loop.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
    mesh.positions.push_back(ringPoint(frame, section, count, k));
  }
  ++mesh.version;
  return loop;
}

void placeRing(QuadMesh& mesh, const VertexLoop& loop, const RingFrame& frame,
               const CrossSection& section) {
  const int count = static_cast<int>(loop.size());
  for (int k = 0; k < count; ++k)
    mesh.positions[loop[static_cast<std::size_t>(k)]] = ringPoint(frame, section, count, k);
  ++mesh.version;
}

glm::vec3 loopCentroid(const QuadMesh& mesh, const VertexLoop& loop) {
  glm::dvec3 sum(0.0);
  for (std::uint32_t v : loop) sum += glm::dvec3(mesh.positions[v]);
  return loop.empty() ? glm::vec3(0.0f) : glm::vec3(sum / static_cast<double>(loop.size()));
}

std::uint32_t bridgeRings(QuadMesh& mesh, const VertexLoop& a, const VertexLoop& b) {
  assert(a.size() == b.size() && a.size() >= 3);
  const std::size_t K = a.size();
  const glm::vec3 ca = loopCentroid(mesh, a), cb = loopCentroid(mesh, b);
  const glm::vec3 axis = cb - ca;
  const float axisLen2 = glm::dot(axis, axis);
  // Score the orientation (a_k, b_k, b_k+1, a_k+1): its normals against the way out from the axis.
  double score = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    const glm::vec3& p0 = mesh.positions[a[k]];
    const glm::vec3& p1 = mesh.positions[b[k]];
    const glm::vec3& p2 = mesh.positions[b[(k + 1) % K]];
    const glm::vec3& p3 = mesh.positions[a[(k + 1) % K]];
    const glm::vec3 n = glm::cross(p2 - p0, p3 - p1);
    const glm::vec3 mid = 0.25f * (p0 + p1 + p2 + p3);
    const float t = axisLen2 > 0.0f ? glm::dot(mid - ca, axis) / axisLen2 : 0.0f;
    score += glm::dot(n, mid - (ca + axis * t));
  }
  const auto first = static_cast<std::uint32_t>(mesh.quads.size());
  for (std::size_t k = 0; k < K; ++k) {
    const std::size_t k1 = (k + 1) % K;
    if (score >= 0.0)
      mesh.quads.push_back({a[k], b[k], b[k1], a[k1]});
    else
      mesh.quads.push_back({a[k], a[k1], b[k1], b[k]});
  }
  ++mesh.version;
  return first;
}

Tube addTube(QuadMesh& mesh, const std::vector<RingFrame>& frames,
             const std::vector<CrossSection>& sections, int count) {
  assert(frames.size() == sections.size() && frames.size() >= 2);
  Tube tube;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    tube.rings.push_back(addRing(mesh, frames[i], sections[i], count));
    if (i > 0) bridgeRings(mesh, tube.rings[i - 1], tube.rings[i]);
  }
  return tube;
}

namespace {

// Quads holding all four vertices, looked up through one vertex's face list.
std::optional<std::uint32_t> quadWith(const QuadMesh& mesh,
                                      const std::vector<std::vector<std::uint32_t>>& vf,
                                      std::array<std::uint32_t, 4> v) {
  std::sort(v.begin(), v.end());
  for (std::uint32_t f : vf[v[0]]) {
    auto q = mesh.quads[f];
    std::sort(q.begin(), q.end());
    if (q == v) return f;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::uint32_t> findQuad(const QuadMesh& mesh, std::array<std::uint32_t, 4> vertices) {
  std::sort(vertices.begin(), vertices.end());
  for (std::uint32_t f = 0; f < mesh.quads.size(); ++f) {
    auto q = mesh.quads[f];
    std::sort(q.begin(), q.end());
    if (q == vertices) return f;
  }
  return std::nullopt;
}

std::vector<std::uint32_t> tubeFaces(const QuadMesh& mesh, const Tube& tube, int firstRing,
                                     int ringSpans, int firstColumn, int columnSpans) {
  const int K = tube.ringSize();
  const auto vf = detail::vertexFaces(mesh);
  std::vector<std::uint32_t> out;
  if (K == 0) return out;
  const int lastRing = std::min(firstRing + ringSpans, static_cast<int>(tube.rings.size()) - 1);
  for (int r = std::max(firstRing, 0); r < lastRing; ++r)
    for (int c = firstColumn; c < firstColumn + columnSpans; ++c) {
      const auto j0 = static_cast<std::size_t>(((c % K) + K) % K);
      const auto j1 = (j0 + 1) % static_cast<std::size_t>(K);
      const auto& r0 = tube.rings[static_cast<std::size_t>(r)];
      const auto& r1 = tube.rings[static_cast<std::size_t>(r + 1)];
      if (auto f = quadWith(mesh, vf, {r0[j0], r0[j1], r1[j1], r1[j0]})) out.push_back(*f);
    }
  return out;
}

Cap addCap(QuadMesh& mesh, const VertexLoop& ring, const CapOptions& options) {
  const int K = static_cast<int>(ring.size());
  assert(K >= 4 && K % 4 == 0);
  const int n = K / 4;
  const int offset = options.cornerOffset < 0 ? n / 2 : options.cornerOffset;
  Cap cap;
  cap.n = n;
  cap.grid.assign(static_cast<std::size_t>((n + 1) * (n + 1)), 0);
  auto cell = [&](int i, int j) -> std::uint32_t& {
    return cap.grid[static_cast<std::size_t>(j * (n + 1) + i)];
  };
  auto ringAt = [&](int t) { return ring[static_cast<std::size_t>(((offset + t) % K + K) % K)]; };
  for (int t = 0; t < n; ++t) {
    cell(t, 0) = ringAt(t);
    cell(n, t) = ringAt(n + t);
    cell(n - t, n) = ringAt(2 * n + t);
    cell(0, n - t) = ringAt(3 * n + t);
  }
  // The walk order above is the faces' natural orientation; flip it if the faces already on
  // the ring run its edges the same way (they must run them opposite), or, on a bare ring, if
  // it would face away from `outward`.
  std::unordered_set<std::uint64_t> runs;
  for (const auto& q : mesh.quads)
    for (int i = 0; i < 4; ++i)
      runs.insert((static_cast<std::uint64_t>(q[i]) << 32) | q[(i + 1) % 4]);
  int same = 0, opposite = 0;
  for (int t = 0; t < K; ++t) {
    const std::uint64_t a = ringAt(t), b = ringAt(t + 1);
    if (runs.count((a << 32) | b)) ++same;
    if (runs.count((b << 32) | a)) ++opposite;
  }
  VertexLoop walk;
  for (int t = 0; t < K; ++t) walk.push_back(ringAt(t));
  const glm::vec3 walkNormal = detail::newellNormal(mesh, walk);
  bool flip;
  if (same + opposite > 0)
    flip = same > opposite;
  else
    flip = glm::dot(walkNormal, options.outward) < 0.0f;
  const glm::vec3 normal = glm::length(walkNormal) > 0.0f
                               ? glm::normalize(flip ? -walkNormal : walkNormal)
                               : glm::vec3(0.0f);

  // Interior: Coons patch of the boundary, smoothed with the ring fixed, then lifted.
  auto P = [&](int i, int j) { return mesh.positions[cell(i, j)]; };
  std::vector<std::uint32_t> interior;
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
      const glm::vec3 p = (1 - v) * P(i, 0) + v * P(i, n) + (1 - u) * P(0, j) + u * P(n, j) -
                          ((1 - u) * (1 - v) * P(0, 0) + u * (1 - v) * P(n, 0) +
                           (1 - u) * v * P(0, n) + u * v * P(n, n));
      cell(i, j) = static_cast<std::uint32_t>(mesh.positions.size());
      interior.push_back(cell(i, j));
      mesh.positions.push_back(p);
    }
  for (int it = 0; it < options.relaxIterations; ++it) {
    std::vector<glm::vec3> next;
    next.reserve(interior.size());
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i)
        next.push_back(0.25f * (P(i - 1, j) + P(i + 1, j) + P(i, j - 1) + P(i, j + 1)));
    for (std::size_t k = 0; k < interior.size(); ++k) mesh.positions[interior[k]] = next[k];
  }
  if (options.height != 0.0f) {
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) {
        const float u = 2.0f * i / n - 1.0f, v = 2.0f * j / n - 1.0f;
        const float rho2 = std::clamp(u * u + v * v - u * u * v * v, 0.0f, 1.0f);
        mesh.positions[cell(i, j)] += normal * (options.height * std::sqrt(1.0f - rho2));
      }
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = cell(i, j), b = cell(i + 1, j), c = cell(i + 1, j + 1),
                          d = cell(i, j + 1);
      if (flip)
        mesh.quads.push_back({a, d, c, b});
      else
        mesh.quads.push_back({a, b, c, d});
    }
  ++mesh.version;
  return cap;
}

std::vector<std::uint32_t> capFaces(const QuadMesh& mesh, const Cap& cap, int i0, int j0, int a,
                                    int b) {
  const auto vf = detail::vertexFaces(mesh);
  std::vector<std::uint32_t> out;
  for (int j = std::max(j0, 0); j < std::min(j0 + b, cap.n); ++j)
    for (int i = std::max(i0, 0); i < std::min(i0 + a, cap.n); ++i)
      if (auto f = quadWith(mesh, vf,
                            {cap.at(i, j), cap.at(i + 1, j), cap.at(i + 1, j + 1), cap.at(i, j + 1)}))
        out.push_back(*f);
  return out;
}

std::vector<std::uint32_t> vertexNeighbourhood(const QuadMesh& mesh,
                                               const std::vector<std::uint32_t>& seeds, int hops) {
  const auto nb = detail::edgeNeighbours(mesh);
  std::vector<int> dist(mesh.positions.size(), -1);
  std::vector<std::uint32_t> frontier;
  for (std::uint32_t s : seeds) {
    if (dist[s] < 0) frontier.push_back(s);
    dist[s] = 0;
  }
  std::vector<std::uint32_t> out;
  for (int h = 1; h <= hops; ++h) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t v : frontier)
      for (std::uint32_t w : nb[v])
        if (dist[w] < 0) {
          dist[w] = h;
          next.push_back(w);
          out.push_back(w);
        }
    frontier.swap(next);
  }
  std::sort(out.begin(), out.end());
  return out;
}

RelaxStats relaxVertices(QuadMesh& mesh, const std::vector<std::uint32_t>& movable,
                         const RelaxOptions& options) {
  RelaxStats stats;
  if (movable.empty()) return stats;
  const auto nb = detail::edgeNeighbours(mesh);
  std::vector<glm::vec3> start;
  for (std::uint32_t v : movable) start.push_back(mesh.positions[v]);
  for (int it = 0; it < options.iterations; ++it) {
    const std::vector<glm::vec3> normals =
        options.tangentialOnly ? bm::vertexNormals(mesh) : std::vector<glm::vec3>{};
    std::vector<glm::vec3> next;
    next.reserve(movable.size());
    for (std::uint32_t v : movable) {
      const glm::vec3& p = mesh.positions[v];
      if (nb[v].empty()) {
        next.push_back(p);
        continue;
      }
      glm::vec3 avg(0.0f);
      for (std::uint32_t w : nb[v]) avg += mesh.positions[w];
      avg /= static_cast<float>(nb[v].size());
      glm::vec3 step = (avg - p) * options.weight;
      if (options.tangentialOnly) step -= normals[v] * glm::dot(step, normals[v]);
      next.push_back(p + step);
    }
    for (std::size_t k = 0; k < movable.size(); ++k) mesh.positions[movable[k]] = next[k];
  }
  for (std::size_t k = 0; k < movable.size(); ++k)
    stats.maxMove = std::max(stats.maxMove, glm::length(mesh.positions[movable[k]] - start[k]));
  ++mesh.version;
  return stats;
}

}  // namespace bm::quad
