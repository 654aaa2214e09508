#include "engine/skin/limb_socket.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include <glm/geometric.hpp>

namespace bm {
namespace {

// A patch vertex this close to the midline (metres) counts as on it: the two sides' sockets
// must keep at least one column of quads between them.
constexpr float kMidlineMargin = 1e-5f;
constexpr double kPi = 3.14159265358979323846;

glm::vec3 quadCentre(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  return 0.25f * (m.positions[q[0]] + m.positions[q[1]] + m.positions[q[2]] + m.positions[q[3]]);
}

glm::vec3 quadNormal(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  const glm::vec3 n = glm::cross(m.positions[q[2]] - m.positions[q[0]], m.positions[q[3]] - m.positions[q[1]]);
  const float l = glm::length(n);
  return l > 0 ? n / l : glm::vec3(0);
}

struct Patch {
  std::vector<std::uint32_t> quads;  // sorted
  std::vector<std::uint32_t> inner;  // vertices used only by the patch
  std::vector<std::uint32_t> loop;   // boundary, in the patch's own winding
};

// The quads within `rings` vertex-sharing steps of the `seed` quads (one quad for an odd k, the
// four around a vertex for an even k), checked to be a regular k x k grid whose boundary is one
// simple loop of 4k vertices.
std::optional<Patch> gridPatch(const QuadMesh& m, const std::vector<std::vector<std::uint32_t>>& vertexQuads,
                               const std::vector<std::uint32_t>& seed, int rings, std::size_t k) {
  std::set<std::uint32_t> set(seed.begin(), seed.end());
  for (int r = 0; r < rings; ++r) {
    std::set<std::uint32_t> grown = set;
    for (std::uint32_t f : set)
      for (std::uint32_t v : m.quads[f])
        for (std::uint32_t g : vertexQuads[v]) grown.insert(g);
    set = std::move(grown);
  }
  if (set.size() != k * k) return std::nullopt;
  Patch p;
  p.quads.assign(set.begin(), set.end());
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::uint32_t f : p.quads)
    for (int i = 0; i < 4; ++i) ++directed[{m.quads[f][i], m.quads[f][(i + 1) % 4]}];
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [e, n] : directed) {
    if (n != 1) return std::nullopt;  // a quad used twice or folded
    if (directed.count({e.second, e.first})) continue;  // inner edge
    if (next.count(e.first)) return std::nullopt;  // the boundary touches itself
    next[e.first] = e.second;
  }
  if (next.size() != 4 * k) return std::nullopt;
  std::uint32_t v = next.begin()->first;
  for (std::size_t i = 0; i < next.size(); ++i) {
    p.loop.push_back(v);
    auto it = next.find(v);
    if (it == next.end()) return std::nullopt;
    v = it->second;
  }
  if (v != p.loop.front() || std::set<std::uint32_t>(p.loop.begin(), p.loop.end()).size() != p.loop.size())
    return std::nullopt;
  std::set<std::uint32_t> onLoop(p.loop.begin(), p.loop.end());
  for (std::uint32_t f : p.quads)
    for (std::uint32_t w : m.quads[f])
      if (!onLoop.count(w) && std::find(p.inner.begin(), p.inner.end(), w) == p.inner.end()) p.inner.push_back(w);
  if (p.inner.size() != (k - 1) * (k - 1)) return std::nullopt;
  for (std::uint32_t w : p.inner)
    for (std::uint32_t g : vertexQuads[w])
      if (!set.count(g)) return std::nullopt;  // an inner vertex of another quad: not a grid
  // Every boundary edge must have a quad outside the patch on its other side (no open boundary).
  for (const auto& [a, b] : next) {
    bool outside = false;
    for (std::uint32_t g : vertexQuads[a])
      if (!set.count(g) && std::find(m.quads[g].begin(), m.quads[g].end(), b) != m.quads[g].end()) outside = true;
    if (!outside) return std::nullopt;
  }
  std::sort(p.inner.begin(), p.inner.end());
  return p;
}

// Removes the patch's quads and inner vertices; returns old -> new vertex indices.
std::vector<std::uint32_t> removePatch(QuadMesh& m, const Patch& p) {
  std::vector<std::uint32_t> renumber(m.positions.size());
  std::uint32_t kept = 0;
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    if (std::binary_search(p.inner.begin(), p.inner.end(), v)) {
      renumber[v] = SocketCut::kRemoved;
      continue;
    }
    renumber[v] = kept;
    m.positions[kept++] = m.positions[v];
  }
  m.positions.resize(kept);
  std::size_t w = 0;
  for (std::size_t f = 0; f < m.quads.size(); ++f) {
    if (std::binary_search(p.quads.begin(), p.quads.end(), std::uint32_t(f))) continue;
    for (std::uint32_t& v : m.quads[f]) v = renumber[v];
    m.quads[w++] = m.quads[f];
  }
  m.quads.resize(w);
  ++m.version;
  return renumber;
}

}  // namespace

void orderLikeRing(const QuadMesh& m, std::vector<std::uint32_t>& loop, const glm::vec3& normal, glm::vec3 up) {
  glm::vec3 c(0);
  for (std::uint32_t v : loop) c += m.positions[v];
  c /= float(loop.size());
  up -= normal * glm::dot(up, normal);
  if (glm::length(up) < 1e-9f) return;
  up = glm::normalize(up);
  const glm::vec3 s = glm::cross(up, normal);
  auto angle = [&](std::uint32_t v) {
    const glm::vec3 d = m.positions[v] - c;
    return std::atan2(double(glm::dot(d, s)), double(glm::dot(d, up)));
  };
  double turn = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    double d = angle(loop[(i + 1) % loop.size()]) - angle(loop[i]);
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    turn += d;
  }
  if (turn < 0) std::reverse(loop.begin(), loop.end());
  std::size_t start = 0;
  double best = -1e300;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const glm::vec3 d = m.positions[loop[i]] - c;
    const double l = glm::length(d);
    const double cosine = l > 0 ? glm::dot(d, up) / l : -1.0;
    if (cosine > best + 1e-9) best = cosine, start = i;
  }
  std::rotate(loop.begin(), loop.begin() + std::ptrdiff_t(start), loop.end());
}

SocketCut cutLimbSocket(QuadMesh& skin, std::vector<Border>& borders, Slot neighbour, const SocketCutOptions& o) {
  SocketCut out;
  if (o.patch < 1) {
    out.error = "a socket patch needs at least one quad a side";
    return out;
  }
  // An odd patch is centred on a quad, an even one on a vertex with four quads round it.
  const bool even = o.patch % 2 == 0;
  std::vector<std::vector<std::uint32_t>> vertexQuads(skin.positions.size());
  for (std::uint32_t f = 0; f < skin.quads.size(); ++f)
    for (std::uint32_t v : skin.quads[f])
      if (v < skin.positions.size()) vertexQuads[v].push_back(f);
  std::vector<char> onBorder(skin.positions.size(), 0);
  for (const Border& b : borders)
    for (std::uint32_t v : b.loop)
      if (v < onBorder.size()) onBorder[v] = 1;
  const glm::vec3 facing = glm::length(o.facing) > 0 ? glm::normalize(o.facing) : glm::vec3(0, 1, 0);
  std::vector<std::pair<float, std::vector<std::uint32_t>>> candidates;  // distance, seed quads
  if (!even)
    for (std::uint32_t f = 0; f < skin.quads.size(); ++f) {
      const glm::vec3 c = quadCentre(skin, skin.quads[f]);
      if (c.x * o.side <= 0 || glm::dot(quadNormal(skin, skin.quads[f]), facing) <= o.minFacing) continue;
      candidates.push_back({glm::length(c - o.target), {f}});
    }
  else
    for (std::uint32_t v = 0; v < skin.positions.size(); ++v) {
      if (vertexQuads[v].size() != 4) continue;
      const glm::vec3 c = skin.positions[v];
      glm::vec3 n(0);
      for (std::uint32_t f : vertexQuads[v]) n += quadNormal(skin, skin.quads[f]);
      if (c.x * o.side <= 0 || glm::length(n) <= 0 || glm::dot(glm::normalize(n), facing) <= o.minFacing) continue;
      candidates.push_back({glm::length(c - o.target), vertexQuads[v]});
    }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d, seed] : candidates) {
    std::optional<Patch> p = gridPatch(skin, vertexQuads, seed, even ? o.patch / 2 - 1 : o.patch / 2, std::size_t(o.patch));
    if (!p) continue;
    bool fits = true;
    for (std::uint32_t q : p->quads)
      for (std::uint32_t v : skin.quads[q])
        if (onBorder[v] || !(skin.positions[v].x * o.side > kMidlineMargin)) fits = false;
    if (!fits) continue;
    glm::vec3 normal(0);
    for (std::uint32_t q : p->quads) normal += quadNormal(skin, skin.quads[q]);
    if (glm::length(normal) <= 0) continue;
    normal = glm::normalize(normal);
    // The remaining faces run the hole's boundary the other way round; orderLikeRing decides
    // the direction by the convention alone, so the patch's winding is not needed.
    orderLikeRing(skin, p->loop, normal, o.up);
    out.renumber = removePatch(skin, *p);
    for (Border& b : borders)
      for (std::uint32_t& v : b.loop) v = out.renumber[v];
    for (std::uint32_t v : p->loop) out.loop.push_back(out.renumber[v]);
    borders.push_back({neighbour, out.loop});
    out.ok = true;
    return out;
  }
  out.error = "no " + std::to_string(o.patch) + " x " + std::to_string(o.patch) +
              " patch of regular quads clear of the borders and the midline near the attachment point";
  return out;
}

}  // namespace bm
