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
  return std::clamp(bodyEdge, edge * spacing, edge * std::max(spacing, kMaxRingSpacingOfEdge));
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

// A tube steps its count down no nearer either end than this many rings: its root bends with
// the body (the tail's with the croup) and its end is capped, and a band's poles there would
// sit where an artist sculpts the join or the tip.
constexpr int kStepRingsFromEnds = 3;
// ... and no nearer its root than this share of its length: mid-tail, past where a tail pushed
// into the abdomen has its rings cut (engine/skin/cut_rings.h stops at a band's poles).
constexpr float kStepFromRootOfLength = 0.2f;
// The count a step takes a ring to: half (16 to 8 round a tail), one row of the band.
constexpr int kStepDivisor = 2;

// The first ring of `st` (refined for `count`) at which half as many vertices round would give
// edges no longer than the body's, kStepRingsFromEnds from either end and kStepFromRootOfLength
// along; -1 when there is none.
int stepRing(const std::vector<Station>& st, int count, float bodyEdge) {
  if (bodyEdge <= 0) return -1;
  const int n = static_cast<int>(st.size());
  std::vector<float> along{0};
  for (int i = 1; i < n; ++i)
    along.push_back(along.back() + glm::length(st[static_cast<std::size_t>(i)].frame.centre - st[static_cast<std::size_t>(i - 1)].frame.centre));
  const float coarser = static_cast<float>(count / kStepDivisor);
  for (int i = kStepRingsFromEnds; i + kStepRingsFromEnds < n; ++i)
    if (along[static_cast<std::size_t>(i)] >= kStepFromRootOfLength * along.back() &&
        perimeter(st[static_cast<std::size_t>(i)].section) / coarser <= bodyEdge)
      return i;
  return -1;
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

Tube taperingTube(Builder& b, const std::vector<Station>& given, int count, const RingSpacing& spacing) {
  std::vector<int> kept;
  const std::vector<Station> st = refined(given, count, spacing, -1, &kept);
  const int to = count / kStepDivisor, at = stepRing(st, count, spacing.bodyEdge);
  if (at < 0 || bandRingCounts(count, to).size() != 2) return tube(b, st, count);
  // The span before the step is two refined spans long (unless the ring between them was given),
  // the band drawing the step's ring back to its middle and filling the far half.
  std::vector<Station> before(st.begin(), st.begin() + at + 1);
  if (std::find(kept.begin(), kept.end(), at - 1) == kept.end()) before.erase(before.end() - 2);
  std::vector<Station> after{st[static_cast<std::size_t>(at)]};
  for (std::size_t k = 0; k < given.size(); ++k)
    if (kept[k] > at) after.push_back(given[k]);
  after = refined(after, to, spacing);
  Tube t = tube(b, before, count);
  const std::size_t drawn = b.fit.size() - 1;
  VertexLoop border = t.rings.back();
  addTransitionBand(b.mesh, border, to);  // counts checked above, on an open ring: cannot fail
  b.fit[drawn].frame.centre = loopCentroid(b.mesh, b.fit[drawn].loop);
  b.fit[drawn].reach *= 0.5f;  // no longer the tube's end ring, half its span drawn in
  // The rest of the tube starts on the band's border: its first ring's quads take its vertices.
  const std::size_t firstQuad = b.mesh.quads.size(), first = b.fit.size();
  const Tube rest = tube(b, after, to);
  rewire(b.mesh, firstQuad, rest.rings.front(), border);
  b.fit[first].loop = border;
  b.fit[first].prev = static_cast<int>(drawn);
  b.fit[drawn].next = static_cast<int>(first);
  t.rings.push_back(border);
  t.rings.insert(t.rings.end(), rest.rings.begin() + 1, rest.rings.end());
  return t;
}

}  // namespace bm::builder::skin_detail
