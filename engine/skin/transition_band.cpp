// Transition band (contract in transition_band.h).
#include "engine/skin/transition_band.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "engine/skin/cut_rings.h"

namespace bm {
namespace {

// One row joins a ring to one at most this many times finer: the 3-to-1 pattern is the widest
// all-quad step (four quads take three edges to one).
constexpr int kMaxRowRatio = 3;

using Quad = std::array<std::uint32_t, 4>;

std::string str(long long v) { return std::to_string(v); }

// A ring of the band: its vertices in loop order and their parameters along the loop, in [0, 1)
// and increasing (the first vertex at 0).
struct Ring {
  std::vector<std::uint32_t> v;
  std::vector<double> t;
};

// A closed uniform Catmull-Rom curve through `points` at parameters `t` (t[0] = 0, increasing,
// below 1): the curve passes through every point at its parameter, bit for bit.
struct LoopCurve {
  std::vector<glm::vec3> points;
  std::vector<double> t;

  glm::vec3 at(double s) const {
    const std::size_t n = points.size();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin()) - 1;
    const double end = i + 1 < n ? t[i + 1] : 1.0;
    const float u = static_cast<float>((s - t[i]) / std::max(end - t[i], 1e-12));
    const glm::vec3& p0 = points[(i + n - 1) % n];
    const glm::vec3& p1 = points[i];
    const glm::vec3& p2 = points[(i + 1) % n];
    const glm::vec3& p3 = points[(i + 2) % n];
    return 0.5f * (2.0f * p1 + (p2 - p0) * u + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * (u * u) +
                   (3.0f * p1 - p0 - 3.0f * p2 + p3) * (u * u * u));
  }
};

// Where the band's vertices go: parameter t along the loop, height h from the drawn-in border
// (0) to the old border's curve (1).
struct BandShape {
  LoopCurve inner, outer;
  glm::vec3 at(double t, double h) const {
    const float f = static_cast<float>(h);
    return (1.0f - f) * inner.at(t) + f * outer.at(t);
  }
};

// The columns of a ring of q edges that face three edges of the finer ring, d of them: centred
// on the d equal shares of the loop, rounded away from the loop's middle, so the set is its own
// mirror image about the first vertex (column j <-> column q - 1 - j). Only a share centred
// exactly on the middle vertex of an even ring (d odd, q even) has no mirror image; it takes the
// column after that vertex.
std::vector<char> tripleColumns(int q, int d) {
  std::vector<char> triple(static_cast<std::size_t>(q), 0);
  for (int u = 0; u < d; ++u) {
    const long long num = static_cast<long long>(2 * u + 1) * q, den = 2LL * d;  // share centre num / den
    long long j;
    if (2 * u + 1 < d) j = num / den;                    // before the middle: floor
    else if (2 * u + 1 > d) j = (num + den - 1) / den - 1;  // after it: ceil - 1
    else j = q % 2 ? (q - 1) / 2 : q / 2;                // on it
    triple[static_cast<std::size_t>(j)] = 1;
  }
  return triple;
}

// Parameters of the loop's vertices by arc length; empty when the loop has no length.
std::vector<double> arcParameters(const QuadMesh& skin, const std::vector<std::uint32_t>& loop) {
  const std::size_t n = loop.size();
  std::vector<double> t(n, 0.0);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = total;
    total += glm::length(glm::dvec3(skin.positions[loop[(i + 1) % n]]) - glm::dvec3(skin.positions[loop[i]]));
  }
  if (!(total > 0)) return {};
  for (double& x : t) x /= total;
  return t;
}

// +1 when the loop's quads run loop[i] -> loop[i + 1], -1 when they run it backwards; 0 with
// `error` set when the loop is not a simple open boundary of the skin run one way.
int boundaryDirection(const QuadMesh& skin, const std::vector<std::uint32_t>& loop, std::string& error) {
  std::set<std::uint32_t> seen;
  for (std::uint32_t v : loop) {
    if (v >= skin.positions.size()) {
      error = "border vertex " + str(v) + " is out of range (skin has " + str(skin.positions.size()) + " vertices)";
      return 0;
    }
    if (!seen.insert(v).second) {
      error = "border repeats vertex " + str(v);
      return 0;
    }
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> runs;  // directed edge -> quads running it
  for (const Quad& q : skin.quads)
    for (int k = 0; k < 4; ++k)
      if (seen.count(q[k]) && seen.count(q[(k + 1) % 4])) ++runs[{q[k], q[(k + 1) % 4]}];
  int dir = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
    const int fwd = runs[{a, b}], back = runs[{b, a}];
    const int here = fwd == 1 && back == 0 ? 1 : (back == 1 && fwd == 0 ? -1 : 0);
    if (here == 0 || (dir != 0 && here != dir)) {
      error = "border edge " + str(a) + "-" + str(b) + " is not on the skin's open boundary";
      return 0;
    }
    dir = here;
  }
  return dir;
}

// Each loop vertex's neighbours off the loop (the ring before it), or, when it has none (a
// corner of a grid's hole), its quads' corners off the loop.
std::vector<std::vector<std::uint32_t>> ringBefore(const QuadMesh& skin, const std::vector<std::uint32_t>& loop) {
  const std::set<std::uint32_t> onLoop(loop.begin(), loop.end());
  std::map<std::uint32_t, std::set<std::uint32_t>> inner, corners;
  for (const Quad& q : skin.quads)
    for (int k = 0; k < 4; ++k) {
      if (!onLoop.count(q[k])) continue;
      for (int c = 0; c < 4; ++c)
        if (!onLoop.count(q[c])) corners[q[k]].insert(q[c]);
      for (std::uint32_t nb : {q[(k + 1) % 4], q[(k + 3) % 4]})
        if (!onLoop.count(nb)) inner[q[k]].insert(nb);
    }
  std::vector<std::vector<std::uint32_t>> out;
  for (std::uint32_t v : loop) {
    const std::set<std::uint32_t>& from = inner[v].empty() ? corners[v] : inner[v];
    out.emplace_back(from.begin(), from.end());
  }
  return out;
}

glm::vec3 meanOf(const QuadMesh& skin, const std::vector<std::uint32_t>& vs) {
  glm::vec3 c(0.0f);
  for (std::uint32_t v : vs) c += skin.positions[v];
  return c / static_cast<float>(std::max<std::size_t>(vs.size(), 1));
}

// Draws each loop vertex the share `depth` of the way to the ring before it, making room for
// the band.
void drawIn(QuadMesh& skin, const std::vector<std::uint32_t>& loop, const std::vector<std::vector<std::uint32_t>>& before,
            float depth) {
  std::vector<glm::vec3> target(loop.size());
  for (std::size_t i = 0; i < loop.size(); ++i) target[i] = meanOf(skin, before[i]);
  for (std::size_t i = 0; i < loop.size(); ++i)
    skin.positions[loop[i]] += depth * (target[i] - skin.positions[loop[i]]);
}

// Why the ring before `loop` cannot frame a band: a loop vertex whose quads have no corner off
// the loop would be drawn nowhere. Empty when it can.
std::string ringBeforeProblem(const QuadMesh& skin, const std::vector<std::uint32_t>& loop) {
  const std::vector<std::vector<std::uint32_t>> before = ringBefore(skin, loop);
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (before[i].empty()) return "border vertex " + str(loop[i]) + " has no quad behind the border to draw it into";
  return {};
}

// The band as it is built: its quads and the place of every vertex it makes.
struct BandBuilder {
  QuadMesh& skin;
  const BandShape& shape;
  std::vector<Quad> quads;
  std::vector<TransitionBand::Place> places;  // share = height for now

  std::uint32_t add(double t, double h) {
    t -= std::floor(t);  // a parameter run on past the last vertex
    skin.positions.push_back(shape.at(t, h));
    const auto v = static_cast<std::uint32_t>(skin.positions.size() - 1);
    places.push_back({v, t, static_cast<float>(h)});
    return v;
  }
};

// The parameter along the loop at fractional vertex index x of `ring` (0 <= x <= its size),
// linear between its vertices; past the last vertex it runs on to 1 (the first again).
double paramAt(const Ring& ring, double x) {
  const std::size_t n = ring.t.size();
  const std::size_t i = std::min(static_cast<std::size_t>(x), n - 1);
  const double end = i + 1 < n ? ring.t[i + 1] : 1.0;
  return ring.t[i] + (x - static_cast<double>(i)) * (end - ring.t[i]);
}

// The new ring of a row: b vertices at height h, evenly spaced by `lo`'s vertices (so the band's
// last ring, the new border, is as even as a ring of its own), the first where `lo`'s first is.
Ring evenRing(BandBuilder& band, const Ring& lo, int b, double h) {
  Ring hi;
  const double step = static_cast<double>(lo.t.size()) / b;
  for (int j = 0; j < b; ++j) {
    hi.t.push_back(paramAt(lo, j * step));
    hi.v.push_back(band.add(hi.t.back(), h));
  }
  return hi;
}

// The parameters of a 3-to-1 column's two inner vertices: a third and two thirds of the way along
// it, midway between where the finer ring and the coarser ring have them. `fine` holds the finer
// ring's four parameters, `coarse` the coarser ring's two (each past the last vertex: +1).
std::array<double, 2> innerParams(const std::array<double, 4>& fine, const std::array<double, 2>& coarse) {
  return {0.5 * (fine[1] + (2.0 * coarse[0] + coarse[1]) / 3.0), 0.5 * (fine[2] + (coarse[0] + 2.0 * coarse[1]) / 3.0)};
}

// Parameter of ring vertex i, running on past the last vertex (i up to twice the size).
double runningParam(const Ring& r, int i) {
  const int n = static_cast<int>(r.t.size());
  return r.t[static_cast<std::size_t>(i % n)] + static_cast<double>(i / n);
}

// A row from the finer ring `lo` to a coarser one of b vertices at height h1: each of its edges
// faces one edge of `lo` or three (the 3-to-1 pattern). Quads run `lo` forwards.
Ring reducingRow(BandBuilder& band, const Ring& lo, int b, double h0, double h1) {
  const int a = static_cast<int>(lo.v.size());
  const std::vector<char> triple = tripleColumns(b, (a - b) / 2);
  const Ring hi = evenRing(band, lo, b, h1);
  auto L = [&](int i) { return lo.v[i % a]; };
  const double hm = 0.5 * (h0 + h1);
  for (int j = 0, f = 0; j < b; f += triple[j] ? 3 : 1, ++j) {
    const std::uint32_t u0 = hi.v[j], u1 = hi.v[(j + 1) % b];
    if (!triple[j]) {
      band.quads.push_back({L(f), L(f + 1), u1, u0});
      continue;
    }
    const auto [t1, t2] = innerParams({runningParam(lo, f), runningParam(lo, f + 1), runningParam(lo, f + 2),
                                       runningParam(lo, f + 3)},
                                      {runningParam(hi, j), runningParam(hi, j + 1)});
    const std::uint32_t m1 = band.add(t1, hm), m2 = band.add(t2, hm);
    band.quads.push_back({L(f), L(f + 1), m1, u0});
    band.quads.push_back({L(f + 1), L(f + 2), m2, m1});
    band.quads.push_back({L(f + 2), L(f + 3), u1, m2});
    band.quads.push_back({m1, m2, u1, u0});
  }
  return hi;
}

// A row from the coarser ring `lo` to a finer one of b vertices at height h1: each edge of `lo`
// faces one edge of the new ring or three (the 3-to-1 pattern upside down).
Ring growingRow(BandBuilder& band, const Ring& lo, int b, double h0, double h1) {
  const int a = static_cast<int>(lo.v.size());
  const std::vector<char> triple = tripleColumns(a, (b - a) / 2);
  const Ring hi = evenRing(band, lo, b, h1);
  auto U = [&](int i) { return hi.v[i % b]; };
  const double hm = 0.5 * (h0 + h1);
  for (int j = 0, g = 0; j < a; g += triple[j] ? 3 : 1, ++j) {
    const std::uint32_t l0 = lo.v[j], l1 = lo.v[(j + 1) % a];
    if (!triple[j]) {
      band.quads.push_back({l0, l1, U(g + 1), U(g)});
      continue;
    }
    const auto [t1, t2] = innerParams({runningParam(hi, g), runningParam(hi, g + 1), runningParam(hi, g + 2),
                                       runningParam(hi, g + 3)},
                                      {runningParam(lo, j), runningParam(lo, j + 1)});
    const std::uint32_t m1 = band.add(t1, hm), m2 = band.add(t2, hm);
    band.quads.push_back({l0, m1, U(g + 1), U(g)});
    band.quads.push_back({m1, m2, U(g + 2), U(g + 1)});
    band.quads.push_back({m2, l1, U(g + 3), U(g + 2)});
    band.quads.push_back({l0, l1, m2, m1});
  }
  return hi;
}

// Counts from `from` to `to` in `rows` steps, geometrically, each `from` plus a multiple of
// `step` (2 keeps the parity; 4, when both ends allow it, makes every row's difference a multiple
// of 4, so each row has an even number of 3-to-1 columns and can be its own mirror image).
std::vector<int> geometricCounts(int from, int to, int rows, int step) {
  std::vector<int> c{from};
  for (int k = 1; k < rows; ++k) {
    const double x = from * std::pow(double(to) / from, double(k) / rows);
    c.push_back(from + step * static_cast<int>(std::lround((x - from) / step)));
  }
  c.push_back(to);
  return c;
}

bool rowsJoin(const std::vector<int>& c) {
  for (std::size_t k = 0; k + 1 < c.size(); ++k)
    if (std::max(c[k], c[k + 1]) > kMaxRowRatio * std::min(c[k], c[k + 1])) return false;
  return true;
}

}  // namespace

std::vector<int> bandRingCounts(int from, int to, std::string* error) {
  auto fail = [&](std::string e) {
    if (error) *error = std::move(e);
    return std::vector<int>{};
  };
  const std::string counts = str(from) + " and " + str(to) + " vertices";
  if (from < kMinBandCount || to < kMinBandCount)
    return fail("cannot join rings of " + counts + ": a transition band joins rings of at least " +
                str(kMinBandCount) + " vertices");
  if ((from + to) % 2 != 0)
    return fail("cannot join rings of " + counts + " with quads only: an all-quad band joins two even or two odd "
                "counts (a quad mesh's boundary has an even number of edges)");
  if (from == to) return {from};
  for (int step : {4, 2}) {
    if ((to - from) % step != 0) continue;
    for (int rows = 1; rows <= kMaxBandRows; ++rows)
      if (std::vector<int> c = geometricCounts(from, to, rows, step); rowsJoin(c)) return c;
  }
  return fail("cannot join rings of " + counts + ": a transition band of at most " + str(kMaxBandRows) +
              " rows joins counts up to " + str(static_cast<long long>(std::pow(kMaxRowRatio, kMaxBandRows))) +
              " times apart");
}

TransitionBand addTransitionBand(QuadMesh& skin, std::vector<std::uint32_t>& loop, int count) {
  TransitionBand st;
  const int m = static_cast<int>(loop.size());
  const std::vector<int> counts = bandRingCounts(m, count, &st.error);
  if (counts.size() < 2) return st;  // equal counts, or an error
  const int dir = boundaryDirection(skin, loop, st.error);
  if (dir == 0) return st;
  if (const std::string e = ringBeforeProblem(skin, loop); !e.empty()) {
    st.error = e;
    return st;
  }
  Ring ring{loop, arcParameters(skin, loop)};
  if (ring.t.empty()) {
    st.error = "the border has no length";
    return st;
  }
  const int rows = static_cast<int>(counts.size()) - 1;
  BandShape shape;
  for (std::uint32_t v : loop) shape.outer.points.push_back(skin.positions[v]);
  shape.outer.t = ring.t;
  st.ringBefore = ringBefore(skin, loop);
  st.oldT = ring.t;
  drawIn(skin, loop, st.ringBefore, static_cast<float>(rows) / static_cast<float>(rows + 1));
  for (std::uint32_t v : loop) shape.inner.points.push_back(skin.positions[v]);
  shape.inner.t = ring.t;

  const std::size_t firstVertex = skin.positions.size();
  BandBuilder band{skin, shape, {}, {}};
  for (std::size_t i = 0; i < loop.size(); ++i) band.places.push_back({loop[i], ring.t[i], 0.0f});
  for (int k = 0; k < rows; ++k) {
    const double h0 = double(k) / rows, h1 = double(k + 1) / rows;
    ring = counts[k + 1] < counts[k] ? reducingRow(band, ring, counts[k + 1], h0, h1)
                                     : growingRow(band, ring, counts[k + 1], h0, h1);
  }
  // The band runs the old border against the way the part's own quads run it.
  if (dir > 0)
    for (Quad& q : band.quads) q = {q[0], q[3], q[2], q[1]};
  skin.quads.insert(skin.quads.end(), band.quads.begin(), band.quads.end());
  ++skin.version;
  // Heights in the band become shares of the old last span (the drawn-in ring at 1 / (rows + 1));
  // the new border's vertices move with the snap itself.
  const std::set<std::uint32_t> border(ring.v.begin(), ring.v.end());
  for (const TransitionBand::Place& p : band.places)
    if (!border.count(p.vertex)) st.places.push_back({p.vertex, p.t, (1.0f + p.share * rows) / float(rows + 1)});
  loop = ring.v;
  st.borderT = ring.t;
  st.rows = rows;
  st.quadsAdded = static_cast<int>(band.quads.size());
  st.verticesAdded = static_cast<int>(skin.positions.size() - firstVertex);
  return st;
}

void carrySnap(QuadMesh& skin, const TransitionBand& band, const std::vector<std::uint32_t>& border,
               const std::vector<glm::vec3>& before) {
  const std::size_t n = border.size();
  if (band.rows == 0 || n != band.borderT.size()) return;
  std::vector<glm::vec3> move(n);
  for (std::size_t j = 0; j < n; ++j) move[j] = skin.positions[border[j]] - before[border[j]];
  for (const TransitionBand::Place& p : band.places) {
    const std::size_t j = static_cast<std::size_t>(
        std::upper_bound(band.borderT.begin(), band.borderT.end(), p.t) - band.borderT.begin() - 1);
    const double end = j + 1 < n ? band.borderT[j + 1] : 1.0;
    const float u = static_cast<float>((p.t - band.borderT[j]) / std::max(end - band.borderT[j], 1e-12));
    skin.positions[p.vertex] += p.share * ((1.0f - u) * move[j] + u * move[(j + 1) % n]);
  }
  ++skin.version;
}

void relayBand(QuadMesh& skin, const TransitionBand& band, const std::vector<std::uint32_t>& border) {
  if (band.rows == 0 || border.size() != band.borderT.size() || band.ringBefore.size() != band.oldT.size()) return;
  LoopCurve before{{}, band.oldT}, outer{{}, band.borderT};
  for (const auto& vs : band.ringBefore) before.points.push_back(meanOf(skin, vs));
  for (std::uint32_t v : border) outer.points.push_back(skin.positions[v]);
  for (const TransitionBand::Place& p : band.places)
    skin.positions[p.vertex] = (1.0f - p.share) * before.at(p.t) + p.share * outer.at(p.t);
  ++skin.version;
}

std::optional<TransitionBand> renumberedBand(const TransitionBand& band, const std::vector<std::uint32_t>& renumber) {
  TransitionBand out = band;
  auto map = [&](std::uint32_t& v) {
    if (v >= renumber.size() || renumber[v] == kCutVertex) return false;
    v = renumber[v];
    return true;
  };
  for (TransitionBand::Place& p : out.places)
    if (!map(p.vertex)) return std::nullopt;
  for (std::vector<std::uint32_t>& vs : out.ringBefore)
    for (std::uint32_t& v : vs)
      if (!map(v)) return std::nullopt;
  return out;
}

}  // namespace bm
