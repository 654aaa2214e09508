#include "engine/skin/trunk_socket.h"

#include <array>
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm {
namespace {

struct Cell {
  int u, v;
};

// The lattice points of the square [a, a + side]^2's perimeter, in order: along v = a, up
// u = a + side, back along v = a + side, down u = a.
std::vector<Cell> perimeter(int a, int side) {
  std::vector<Cell> out;
  for (int i = 0; i < side; ++i) out.push_back({a + i, a});
  for (int i = 0; i < side; ++i) out.push_back({a + side, a + i});
  for (int i = 0; i < side; ++i) out.push_back({a + side - i, a + side});
  for (int i = 0; i < side; ++i) out.push_back({a, a + side - i});
  return out;
}

// The perimeter parameter (0 .. 4 side) of a point on the square [0, side]^2's boundary.
double perimeterParam(double x, double y, int side) {
  const double s = side, e = 1e-9;
  if (y <= e) return x;
  if (x >= s - e) return s + y;
  if (y >= s - e) return 2 * s + (s - x);
  return 3 * s + (s - y);
}

// Draws `loop` out `length` along `normal` into rings about an edge apart, tapering to `waist`
// about `c`; returns the last ring (the loop itself when there is nothing to draw out).
std::vector<std::uint32_t> drawOut(QuadMesh& skin, const std::vector<std::uint32_t>& loop, const glm::vec3& c,
                                   const glm::vec3& normal, float length, float waist) {
  if (!(length > 0)) return loop;
  float edge = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    edge += glm::length(skin.positions[loop[(i + 1) % loop.size()]] - skin.positions[loop[i]]);
  edge /= float(loop.size());
  const int rings = std::max(1, int(std::lround(length / std::max(edge, 1e-6f))));
  bool skinRuns = false;  // the skin's quads run loop[i] -> loop[i + 1]
  for (const auto& q : skin.quads)
    for (int i = 0; i < 4; ++i) skinRuns |= q[i] == loop[0] && q[(i + 1) % 4] == loop[1];
  std::vector<std::uint32_t> prev = loop;
  for (int r = 1; r <= rings; ++r) {
    const float t = float(r) / float(rings);
    std::vector<std::uint32_t> ring;
    for (std::uint32_t v : loop) {
      ring.push_back(std::uint32_t(skin.positions.size()));
      skin.positions.push_back(c + (1 + (waist - 1) * t) * (skin.positions[v] - c) + length * t * normal);
    }
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::size_t j = (i + 1) % loop.size();
      if (skinRuns) skin.quads.push_back({prev[j], prev[i], ring[i], ring[j]});
      else skin.quads.push_back({prev[i], prev[j], ring[j], ring[i]});
    }
    prev = std::move(ring);
  }
  return prev;
}

// Turns the hole's vertices `hole` (normal `normal`) to face `facing`, about the line through its
// vertex farthest against the turn (the hinge), perpendicular to both normals.
void turnHole(QuadMesh& skin, const std::vector<std::uint32_t>& hole, const glm::vec3& normal, glm::vec3 facing) {
  if (!(glm::length(facing) > 0)) return;
  facing = glm::normalize(facing);
  const glm::vec3 axis = glm::cross(normal, facing);
  const float s = glm::length(axis), c = glm::dot(normal, facing);
  if (s < 1e-6f || c < 0) return;  // already facing it, or asked to turn back over the tube
  const glm::vec3 k = axis / s, away = glm::normalize(facing - normal * c);
  std::uint32_t hinge = hole.front();
  for (std::uint32_t v : hole)
    if (glm::dot(skin.positions[v], away) > glm::dot(skin.positions[hinge], away)) hinge = v;
  const glm::vec3 h = skin.positions[hinge];
  for (std::uint32_t v : hole) {  // Rodrigues: p' = p c + (k x p) s + k (k . p)(1 - c)
    const glm::vec3 p = skin.positions[v] - h;
    skin.positions[v] = h + p * c + glm::cross(k, p) * s + k * glm::dot(k, p) * (1 - c);
  }
}

}  // namespace

SocketCut capRingWithSocket(QuadMesh& skin, std::vector<Border>& borders, Slot from, Slot neighbour,
                            const RingCapOptions& o) {
  SocketCut out;
  const auto ring = std::find_if(borders.begin(), borders.end(), [&](const Border& b) { return b.neighbour == from; });
  if (ring == borders.end() || ring->loop.size() < 12 || ring->loop.size() % 4 != 0) {
    out.error = "no " + std::string(slotName(from)) + " border of 4n vertices (n >= 3) to close with a socket";
    return out;
  }
  const int n = int(ring->loop.size()) / 4;
  const int band = o.hole > 0 ? (4 * n - o.hole) / 8 : 1;  // cells from the ring to the hole
  if (band < 1 || 8 * band + (o.hole > 0 ? o.hole : 4 * n - 8) != 4 * n || n - 2 * band < 1) {
    out.error = "a " + std::to_string(4 * n) + "-vertex " + std::string(slotName(from)) + " border cannot frame a hole of " +
                std::to_string(o.hole) + " vertices with whole cells";
    return out;
  }
  for (std::uint32_t v : ring->loop)
    if (v >= skin.positions.size()) {
      out.error = "the " + std::string(slotName(from)) + " border names a vertex the skin lacks";
      return out;
    }
  // The ring's frame: centre, mean radius, outward normal (away from the skin's centroid).
  glm::vec3 c(0), centroid(0), normal(0);
  const std::vector<std::uint32_t>& first = ring->loop;
  for (std::uint32_t v : first) c += skin.positions[v];
  c /= float(first.size());
  for (const glm::vec3& p : skin.positions) centroid += p;
  centroid /= float(skin.positions.size());
  for (std::size_t i = 0; i < first.size(); ++i)
    normal += glm::cross(skin.positions[first[i]] - c, skin.positions[first[(i + 1) % first.size()]] - c);
  if (glm::dot(normal, c - centroid) < 0) normal = -normal;
  if (glm::length(normal) > 0) normal = glm::normalize(normal);
  // The tube first (its rings tapering to the waist), then the band closes its last ring.
  const std::vector<std::uint32_t> loop = drawOut(skin, first, c, normal, o.length, o.length > 0 ? o.waist : 1.0f);
  const float waist = o.length > 0 ? 1.0f : o.waist;
  c = glm::vec3(0);
  for (std::uint32_t v : loop) c += skin.positions[v];
  c /= float(loop.size());
  float radius = 0;
  for (std::uint32_t v : loop) radius += glm::length(skin.positions[v] - c);
  radius /= float(loop.size());
  // Outer lattice point k is ring vertex k - n/2: the ring's first vertex (its dorsal one) falls
  // in the middle of a side, the grid's corners between the ring's axes.
  const std::vector<Cell> outer = perimeter(0, n), inner = perimeter(band, n - 2 * band);
  auto ringVertex = [&](int k) { return loop[std::size_t(((k - n / 2) % (4 * n) + 4 * n) % (4 * n))]; };
  auto outerAt = [&](double t) {
    const int k = int(std::floor(t));
    const float f = float(t - k);
    return (1 - f) * skin.positions[ringVertex(k)] + f * skin.positions[ringVertex(k + 1)];
  };
  std::vector<std::uint32_t> index((n + 1) * (n + 1), 0);
  auto at = [&](Cell p) -> std::uint32_t& { return index[std::size_t(p.v * (n + 1) + p.u)]; };
  for (std::size_t k = 0; k < outer.size(); ++k) at(outer[k]) = ringVertex(int(k));
  const double half = n / 2.0;
  glm::vec3 dorsal = o.up - normal * glm::dot(o.up, normal);  // `up` in the ring's plane
  dorsal = glm::length(dorsal) > 0 ? glm::normalize(dorsal) : glm::vec3(0);
  // Perimeter j of the band (1 .. band) lies a share j / band of the way to the hole.
  for (int j = 1; j <= band; ++j)
    for (const Cell& p : perimeter(j, n - 2 * j)) {
      const double du = p.u - half, dv = p.v - half, m = std::max(std::fabs(du), std::fabs(dv));
      const glm::vec3 q = outerAt(perimeterParam(half + du * half / m, half + dv * half / m, n));
      const float t = float(j) / float(band);
      at(p) = std::uint32_t(skin.positions.size());
      skin.positions.push_back(c + (1 + (waist - 1) * t) * (q - c) + t * radius * (o.drop * normal + o.dorsalShift * dorsal));
    }
  // The band: every cell with a side on the outer square, wound against the skin's quads on the ring.
  const std::uint32_t e0 = at(outer[0]), e1 = at(outer[1]);
  bool skinRunsLattice = false;
  for (const auto& q : skin.quads)
    for (int i = 0; i < 4; ++i) skinRunsLattice |= q[i] == e0 && q[(i + 1) % 4] == e1;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      if (std::min(std::min(u, v), std::min(n - 1 - u, n - 1 - v)) >= band) continue;
      std::array<std::uint32_t, 4> q{at({u, v}), at({u + 1, v}), at({u + 1, v + 1}), at({u, v + 1})};
      if (skinRunsLattice) std::reverse(q.begin(), q.end());
      skin.quads.push_back(q);
    }
  ++skin.version;
  for (const Cell& p : inner) out.loop.push_back(at(p));
  if (o.facing) turnHole(skin, out.loop, normal, *o.facing);
  orderLikeRing(skin, out.loop, o.facing ? glm::normalize(*o.facing) : normal, o.up);
  borders.erase(ring);
  borders.push_back({neighbour, out.loop});
  out.ok = true;
  return out;
}

}  // namespace bm
