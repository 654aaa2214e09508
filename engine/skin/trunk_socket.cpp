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

}  // namespace

SocketCut capRingWithSocket(QuadMesh& skin, std::vector<Border>& borders, Slot from, Slot neighbour,
                            const RingCapOptions& o) {
  SocketCut out;
  const auto ring = std::find_if(borders.begin(), borders.end(), [&](const Border& b) { return b.neighbour == from; });
  if (ring == borders.end() || ring->loop.size() < 12 || ring->loop.size() % 4 != 0) {
    out.error = "no " + std::string(slotName(from)) + " border of 4n vertices (n >= 3) to close with a socket";
    return out;
  }
  const std::vector<std::uint32_t> loop = ring->loop;
  const int n = int(loop.size()) / 4;
  for (std::uint32_t v : loop)
    if (v >= skin.positions.size()) {
      out.error = "the " + std::string(slotName(from)) + " border names a vertex the skin lacks";
      return out;
    }
  // The ring's frame: centre, mean radius, outward normal (away from the skin's centroid).
  glm::vec3 c(0), centroid(0), normal(0);
  for (std::uint32_t v : loop) c += skin.positions[v];
  c /= float(loop.size());
  for (const glm::vec3& p : skin.positions) centroid += p;
  centroid /= float(skin.positions.size());
  float radius = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    radius += glm::length(skin.positions[loop[i]] - c);
    normal += glm::cross(skin.positions[loop[i]] - c, skin.positions[loop[(i + 1) % loop.size()]] - c);
  }
  radius /= float(loop.size());
  if (glm::dot(normal, c - centroid) < 0) normal = -normal;
  if (glm::length(normal) > 0) normal = glm::normalize(normal);
  // Outer lattice point k is ring vertex k - n/2: the ring's first vertex (its dorsal one) falls
  // in the middle of a side, the grid's corners between the ring's axes.
  const std::vector<Cell> outer = perimeter(0, n), inner = perimeter(1, n - 2);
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
  for (const Cell& p : inner) {
    const double du = p.u - half, dv = p.v - half, m = std::max(std::fabs(du), std::fabs(dv));
    const glm::vec3 q = outerAt(perimeterParam(half + du * half / m, half + dv * half / m, n));
    at(p) = std::uint32_t(skin.positions.size());
    skin.positions.push_back(c + o.waist * (q - c) + o.drop * radius * normal);
  }
  // The band: every cell with a side on the outer square, wound against the skin's quads on the ring.
  const std::uint32_t e0 = at(outer[0]), e1 = at(outer[1]);
  bool skinRunsLattice = false;
  for (const auto& q : skin.quads)
    for (int i = 0; i < 4; ++i) skinRunsLattice |= q[i] == e0 && q[(i + 1) % 4] == e1;
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      if (u != 0 && v != 0 && u != n - 1 && v != n - 1) continue;
      std::array<std::uint32_t, 4> q{at({u, v}), at({u + 1, v}), at({u + 1, v + 1}), at({u, v + 1})};
      if (skinRunsLattice) std::reverse(q.begin(), q.end());
      skin.quads.push_back(q);
    }
  ++skin.version;
  for (const Cell& p : inner) out.loop.push_back(at(p));
  orderLikeRing(skin, out.loop, normal, o.up);
  borders.erase(ring);
  borders.push_back({neighbour, out.loop});
  out.ok = true;
  return out;
}

}  // namespace bm
