// Rings along the builder's tubes: how far apart they lie and how many vertices they have round
// (skin_detail.h), so that a whole animal's quads come out near square and near one size
// (issue 12: quad area p95/p5 <= 10, aspect p90 <= 2.5).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/builder/bone_shapes.h"
#include "engine/builder/skin_detail.h"
#include "engine/skin/transition_band.h"

namespace bm::builder::skin_detail {

float perimeter(const CrossSection& c) {
  const float a = c.halfWidth, b = c.halfHeight;
  return 3.14159265f * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

float RingSpacing::step(float edge) const {
  const float lo = closest > 0 ? std::min(spacing, closest) : spacing;
  return std::clamp(bodyEdge, edge * lo, edge * std::max(spacing, kMaxRingSpacingOfEdge));
}

namespace {

// Two stations' ups differing by less than this (radians) about the tube are one frame carried
// along (float rounding); more, and the inserted rings turn through the difference step by step
// (a paw's section levelled across its digits) rather than all of it on the last span.
constexpr float kTwistTolerance = 1e-3f;

// `v` (perpendicular to the unit `axis`) turned about it by `angle` radians.
glm::vec3 turnedAbout(const glm::vec3& v, const glm::vec3& axis, float angle) {
  return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle);
}

// The signed angle from `a`'s up carried onto `b`'s tangent to `b`'s up, about that tangent.
float twistBetween(const RingFrame& a, const RingFrame& b) {
  const glm::vec3 t = glm::normalize(b.tangent);
  const glm::vec3 from = perpendicularTowards(t, a.up), to = perpendicularTowards(t, b.up);
  return std::atan2(glm::dot(glm::cross(from, to), t), glm::dot(from, to));
}

// A tube steps its count no nearer either end than this many rings: its root bends with the
// body (the tail's with the croup) and its end is capped, and a band's poles there would sit
// where an artist sculpts the join or the tip.
constexpr int kStepRingsFromEnds = 3;
// It steps down no nearer its root than this share of its length: mid-tail, past where a tail
// pushed into the abdomen has its rings cut (engine/skin/cut_rings.h stops at a band's poles).
constexpr float kStepFromRootOfLength = 0.2f;
// A step down halves the count (16 to 8 round a tail), to a multiple of 4 (the ring convention)
// no smaller than kMinStepCount: one row of the band.
constexpr int kMinStepCount = 8;
// A tube whose edges round its root are more than this share of the body's (a T. rex's tail,
// 16 round a base half as wide as the trunk) steps up by half (16 to 24) at its root's
// kStepRingsFromEnds-th ring, before it thins: its root's quads were the animal's largest.
constexpr float kStepUpEdgeOfBody = 1.2f;

struct Step {
  int at = -1;  // the ring of the refined stations where the count changes (-1: none)
  int to = 0;
};

// Where `st` (refined for `count`, starting `along0` metres along a tube `total` long) steps
// first: up by half (when `mayStepUp`) where its edges are longer than kStepUpEdgeOfBody of the
// body's, down by half where half as many would still give edges no longer than the body's,
// kStepRingsFromEnds from either end and kStepFromRootOfLength along.
Step nextStep(const std::vector<Station>& st, int count, float bodyEdge, float along0, float total, bool mayStepUp) {
  if (bodyEdge <= 0) return {};
  const int n = static_cast<int>(st.size());
  const int down = std::max(kMinStepCount, (count / 2 + 3) / 4 * 4), up = count * 3 / 2;
  float along = along0;
  for (int i = 1; i + kStepRingsFromEnds < n; ++i) {
    along += glm::length(st[static_cast<std::size_t>(i)].frame.centre - st[static_cast<std::size_t>(i - 1)].frame.centre);
    if (i < kStepRingsFromEnds) continue;
    const float p = perimeter(st[static_cast<std::size_t>(i)].section);
    if (mayStepUp && up % 4 == 0 && p / static_cast<float>(count) > kStepUpEdgeOfBody * bodyEdge) return {i, up};
    if (down < count && along >= kStepFromRootOfLength * total && p / static_cast<float>(down) <= bodyEdge) return {i, down};
  }
  return {};
}

float pathLength(const std::vector<Station>& st) {
  float l = 0;
  for (std::size_t i = 1; i < st.size(); ++i) l += glm::length(st[i].frame.centre - st[i - 1].frame.centre);
  return l;
}

// The quads from `firstQuad` on take `to[k]` wherever they had `from[k]`.
void rewire(QuadMesh& m, std::size_t firstQuad, const VertexLoop& from, const VertexLoop& to) {
  for (std::size_t q = firstQuad; q < m.quads.size(); ++q)
    for (std::uint32_t& v : m.quads[q])
      for (std::size_t k = 0; k < from.size(); ++k)
        if (v == from[k]) v = to[k];
}

}  // namespace

std::vector<Station> refined(const std::vector<Station>& st, int count, const RingSpacing& spacing, int spans,
                             std::vector<int>* keptAt) {
  std::vector<Station> out{st.front()};
  if (keptAt) *keptAt = {0};
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    const Station &a = st[i], &b = st[i + 1];
    const float len = glm::length(b.frame.centre - a.frame.centre);
    const float edge = 0.5f * (perimeter(a.section) + perimeter(b.section)) / static_cast<float>(count);
    const bool refine = spans < 0 || static_cast<int>(i) < spans;
    const int inserted = refine && edge > 0 ? std::max(0, static_cast<int>(std::ceil(len / spacing.step(edge))) - 1) : 0;
    const float twist = twistBetween(a.frame, b.frame);
    const float turnPerRing = std::fabs(twist) > kTwistTolerance ? twist / static_cast<float>(inserted + 1) : 0.0f;
    for (int k = 1; k <= inserted; ++k) {
      const float t = static_cast<float>(k) / static_cast<float>(inserted + 1);
      const glm::vec3 tangent = glm::normalize(a.frame.tangent) * (1 - t) + glm::normalize(b.frame.tangent) * t;
      glm::vec3 up = perpendicularTowards(tangent, out.back().frame.up);
      if (turnPerRing != 0.0f) up = turnedAbout(up, glm::normalize(tangent), turnPerRing);
      Station m;
      m.frame = {a.frame.centre + (b.frame.centre - a.frame.centre) * t, tangent, up};
      m.section = lerpSection(a.section, b.section, t);
      out.push_back(m);
    }
    out.push_back(b);
    if (keptAt) keptAt->push_back(static_cast<int>(out.size()) - 1);
  }
  return out;
}

Tube tube(Builder& b, const std::vector<Station>& st, int count) {
  std::vector<RingFrame> frames;
  std::vector<CrossSection> secs;
  for (const Station& s : st) {
    frames.push_back(s.frame);
    secs.push_back(s.section);
  }
  Tube t = addTube(b.mesh, frames, secs, count);
  const int base = static_cast<int>(b.fit.size());
  const int n = static_cast<int>(st.size());
  for (std::size_t i = 0; i < st.size(); ++i) {
    float reach = 0;
    if (i > 0) reach = std::max(reach, glm::length(st[i].frame.centre - st[i - 1].frame.centre) * 0.5f);
    if (i + 1 < st.size()) reach = std::max(reach, glm::length(st[i + 1].frame.centre - st[i].frame.centre) * 0.5f);
    if (i == 0 || i + 1 == st.size()) reach *= 2.0f;
    const int ii = static_cast<int>(i);
    b.fit.push_back({t.rings[i], st[i].frame, reach, ii > 0 ? base + ii - 1 : -1, ii + 1 < n ? base + ii + 1 : -1});
  }
  return t;
}

// One segment of a tapering tube: the stations `st` up to ring `at` (all when -1), the span
// before a step two refined spans long unless the ring between them was given (the band draws
// the step's ring back to its middle and fills the far half), started on `border` (the last
// band's, empty at the tube's root) and ending in a band to `to` vertices round. `border` then
// holds the band's border; the segment's rings go onto `out`.
void segment(Builder& b, const std::vector<Station>& st, const std::vector<int>& kept, int count, const Step& step,
             VertexLoop& border, Tube& out) {
  std::vector<Station> seg = st;
  if (step.at >= 0) {
    seg.assign(st.begin(), st.begin() + step.at + 1);
    if (std::find(kept.begin(), kept.end(), step.at - 1) == kept.end()) seg.erase(seg.end() - 2);
  }
  const std::size_t firstQuad = b.mesh.quads.size(), first = b.fit.size();
  Tube t = tube(b, seg, count);
  if (!border.empty()) {  // its first ring's quads take the band's border's vertices
    rewire(b.mesh, firstQuad, t.rings.front(), border);
    b.fit[first].loop = border;
    b.fit[first].prev = static_cast<int>(first) - 1;
    b.fit[first - 1].next = static_cast<int>(first);
    t.rings.front() = border;
  }
  out.rings.insert(out.rings.end(), t.rings.begin(), t.rings.end());
  if (step.at < 0) return;
  const std::size_t drawn = b.fit.size() - 1;
  border = t.rings.back();
  addTransitionBand(b.mesh, border, step.to);  // counts checked by bandRingCounts: cannot fail
  b.fit[drawn].frame.centre = loopCentroid(b.mesh, b.fit[drawn].loop);
  b.fit[drawn].reach *= 0.5f;  // no longer a segment's end ring, half its span drawn in
}

Tube taperingTube(Builder& b, const std::vector<Station>& given, int count, const RingSpacing& spacing) {
  Tube out;
  VertexLoop border;
  std::vector<Station> rest = given;
  const float total = pathLength(given);
  float along0 = 0;
  for (int c = count;;) {
    std::vector<int> kept;
    const std::vector<Station> st = refined(rest, c, spacing, -1, &kept);
    Step step = nextStep(st, c, spacing.bodyEdge, along0, total, c == count && border.empty());
    if (step.at >= 0 && bandRingCounts(c, step.to).size() != 2) step = {};
    segment(b, st, kept, c, step, border, out);
    if (step.at < 0) return out;
    along0 += pathLength(std::vector<Station>(st.begin(), st.begin() + step.at + 1));
    std::vector<Station> next{st[static_cast<std::size_t>(step.at)]};
    for (std::size_t k = 0; k < rest.size(); ++k)
      if (kept[k] > step.at) next.push_back(rest[k]);
    rest = next;
    c = step.to;
  }
}

}  // namespace bm::builder::skin_detail
