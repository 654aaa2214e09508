// Cutting edge loops behind a border for removed vertebrae (contract in cut_rings.h).
#include "engine/skin/cut_rings.h"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <glm/geometric.hpp>

#include "engine/skin/skin_graph.h"

namespace bm {
namespace {

using Ring = std::vector<std::uint32_t>;

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Quads on each undirected edge.
std::unordered_map<std::uint64_t, std::vector<std::size_t>> quadsByEdge(const QuadMesh& m) {
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> e;
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    for (int i = 0; i < 4; ++i) e[edgeKey(m.quads[q][i], m.quads[q][(i + 1) % 4])].push_back(q);
  return e;
}

// One strip of the walk: the ring beyond `prev` and the quads between them.
struct Strip {
  Ring ring;
  std::vector<std::size_t> quads;
};

// The vertex of quad q next to `a` that is not `b` (q holds the edge a-b).
std::uint32_t across(const std::array<std::uint32_t, 4>& q, std::uint32_t a, std::uint32_t b) {
  int ia = 0;
  while (q[ia] != a) ++ia;
  const std::uint32_t n1 = q[(ia + 1) % 4], n3 = q[(ia + 3) % 4];
  return n1 == b ? n3 : n1;
}

// The next ring beyond `prev`, through quads not in `used`; false when it is not a clean loop.
bool nextStrip(const QuadMesh& m, const std::unordered_map<std::uint64_t, std::vector<std::size_t>>& edges,
               const Ring& prev, const std::unordered_set<std::size_t>& used,
               const std::unordered_set<std::uint32_t>& taken, Strip& out) {
  const std::size_t K = prev.size();
  out.ring.assign(K, kCutVertex);
  out.quads.clear();
  for (std::size_t k = 0; k < K; ++k) {
    const std::uint32_t a = prev[k], b = prev[(k + 1) % K];
    auto it = edges.find(edgeKey(a, b));
    if (it == edges.end()) return false;
    std::size_t found = 0, q = 0;
    for (std::size_t c : it->second)
      if (!used.count(c)) {
        ++found;
        q = c;
      }
    if (found != 1) return false;
    const std::uint32_t na = across(m.quads[q], a, b), nb = across(m.quads[q], b, a);
    // Neighbouring quads must agree on the ring vertex they share.
    for (auto [i, v] : {std::pair<std::size_t, std::uint32_t>{k, na}, {(k + 1) % K, nb}}) {
      if (out.ring[i] != kCutVertex && out.ring[i] != v) return false;
      out.ring[i] = v;
    }
    out.quads.push_back(q);
  }
  std::unordered_set<std::uint32_t> seen;
  for (std::uint32_t v : out.ring)
    if (v == kCutVertex || taken.count(v) || !seen.insert(v).second) return false;
  return true;
}

// Whether every quad on ring `r`'s vertices is one of the two strips on either side of it (so
// the ring can go without leaving a quad that points at a cut vertex).
bool onlyInStrips(const QuadMesh& m, const Ring& ring, const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::unordered_set<std::uint32_t> vs(ring.begin(), ring.end());
  std::unordered_set<std::size_t> ok(a.begin(), a.end());
  ok.insert(b.begin(), b.end());
  for (std::size_t q = 0; q < m.quads.size(); ++q)
    for (std::uint32_t v : m.quads[q])
      if (vs.count(v) && !ok.count(q)) return false;
  return true;
}

// Removes the cut vertices and quads, re-wires ring m to the border and renumbers.
void applyCut(QuadMesh& skin, const Ring& border, const std::vector<Strip>& strips, std::size_t m,
              const std::vector<std::vector<std::uint32_t>*>& loops, std::vector<std::uint32_t>* renumber) {
  const Ring& last = strips[m - 1].ring;
  for (std::size_t k = 0; k < border.size(); ++k) skin.positions[border[k]] = skin.positions[last[k]];
  std::unordered_set<std::size_t> gone;
  std::vector<std::uint32_t> map(skin.positions.size());
  for (std::uint32_t v = 0; v < map.size(); ++v) map[v] = v;
  for (std::size_t i = 0; i < m; ++i) {
    gone.insert(strips[i].quads.begin(), strips[i].quads.end());
    for (std::uint32_t v : strips[i].ring) map[v] = kCutVertex;
  }
  for (std::size_t k = 0; k < border.size(); ++k) map[last[k]] = border[k];  // re-wired, then cut
  std::vector<std::array<std::uint32_t, 4>> quads;
  quads.reserve(skin.quads.size() - gone.size());
  for (std::size_t q = 0; q < skin.quads.size(); ++q) {
    if (gone.count(q)) continue;
    std::array<std::uint32_t, 4> nq = skin.quads[q];
    for (std::uint32_t& v : nq) v = map[v];
    quads.push_back(nq);
  }
  for (std::uint32_t v : last) map[v] = kCutVertex;
  // Compact: the kept vertices in their order.
  std::vector<std::uint32_t> next(skin.positions.size(), kCutVertex);
  std::vector<glm::vec3> positions;
  for (std::uint32_t v = 0; v < map.size(); ++v)
    if (map[v] != kCutVertex) {
      next[v] = static_cast<std::uint32_t>(positions.size());
      positions.push_back(skin.positions[v]);
    }
  for (auto& q : quads)
    for (std::uint32_t& v : q) v = next[v];
  for (std::vector<std::uint32_t>* loop : loops)
    for (std::uint32_t& v : *loop) v = next[v];
  skin.positions = std::move(positions);
  skin.quads = std::move(quads);
  ++skin.version;
  if (renumber) *renumber = std::move(next);
}

// A ring is cut once the border was pushed past this share of the way from the ring before it
// (a half: the nearest ring; the border is then moved the rest of the way, in or out).
constexpr float kRoundShare = 0.5f;

}  // namespace

RingCutStats cutRings(QuadMesh& skin, const std::vector<std::vector<std::uint32_t>*>& loops, std::size_t which,
                      float distance, std::vector<std::uint32_t>* renumber) {
  RingCutStats st;
  if (renumber) renumber->clear();
  if (which >= loops.size() || loops[which]->size() < 3) {
    st.error = "no border to cut behind";
    return st;
  }
  const Ring border = *loops[which];
  for (std::uint32_t v : border)
    if (v >= skin.positions.size()) {
      st.error = "border vertex " + std::to_string(v) + " is out of range";
      return st;
    }
  if (!(distance > 0)) return st;
  const skin::LoopFrame f = skin::loopFrame(skin, border, skin::meshCentroid(skin));
  if (!(glm::length(f.normal) > 0.5f)) {
    st.error = "the border is degenerate (no normal)";
    return st;
  }
  auto behind = [&](const Ring& r) {
    double d = 0;
    for (std::uint32_t v : r) d -= double(glm::dot(skin.positions[v] - f.centre, f.normal));
    return static_cast<float>(d / double(r.size()));
  };
  const auto edges = quadsByEdge(skin);
  std::unordered_set<std::uint32_t> taken;
  for (const auto* loop : loops) taken.insert(loop->begin(), loop->end());
  std::unordered_set<std::size_t> used;
  std::vector<Strip> strips;
  std::vector<float> depth;
  Ring prev = border;
  int beyond = 0;
  for (;;) {
    Strip s;
    if (!nextStrip(skin, edges, prev, used, taken, s)) break;
    const float d = behind(s.ring);
    if (d <= (depth.empty() ? 0.0f : depth.back())) break;
    used.insert(s.quads.begin(), s.quads.end());
    taken.insert(s.ring.begin(), s.ring.end());
    strips.push_back(std::move(s));
    depth.push_back(d);
    prev = strips.back().ring;
    if (d > distance) ++beyond;
    if (beyond == 2) break;  // the first ring past `distance` may round to a cut: one more behind it
  }
  // Rings to cut: those within `distance`, one ring kept behind them; every cut ring but the last
  // (which is re-wired) must lie only on the strips beside it.
  std::size_t m = 0;
  while (m + 1 < strips.size() && depth[m] - kRoundShare * (depth[m] - (m ? depth[m - 1] : 0.0f)) <= distance) {
    if (m > 0 && !onlyInStrips(skin, strips[m - 1].ring, strips[m - 1].quads, strips[m].quads)) break;
    ++m;
  }
  if (m == 0) return st;
  applyCut(skin, border, strips, m, loops, renumber);
  st.ringsCut = static_cast<int>(m);
  st.depth = depth[m - 1];
  return st;
}

}  // namespace bm
