// A bird's wing and tail (contract in skin_detail.h): the arm's rings as an aerofoil, thick and
// round over the bones at the leading edge and thinning to the feathers' trailing edge, which is
// scalloped into separate feather lobes (secondaries along the forearm, primaries along the hand);
// the tail a flat fan of rectrices, thicker along its middle, its end scalloped into feather tips.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/builder/bone_shapes.h"

namespace bm::builder::skin_detail {
namespace {

// Behind the bone the wing thins from its thickness over the bone to this share of it at the
// trailing edge (the flight feathers' vanes, a few millimetres on an eagle, against the arm's
// centimetres under the coverts).
constexpr float kTrailingThickness = 0.2f;

// A bird's tail: thick over its coverts for this share of its length from the base, thinning to
// the tail's tip diameter, the vanes that thick on to the end (thinner, the end's quads spread
// the eagle's quad sizes past what it had); a flat, square-edged section.
constexpr float kTailCoverts = 0.35f, kTailFanExponent = 3.0f;
// The fan's end bowed out: its middle this share of the fan's width further back than its
// corners (a spread tail's rounded end).
constexpr float kFanRound = 0.2f;
// The fan's end: this many rectrix tips across it, the notches between them this share of the
// fan's width deep (an eagle's twelve rectrices, grouped as the cage's vertices across allow).
constexpr int kRectrixLobes = 5;
constexpr float kRectrixNotch = 0.1f;
constexpr float kHalfTurn = 3.14159265f;

// The stations resampled to `count` rings evenly by arc length along their centres, the first
// and last kept exactly (they are borders shared with the neighbouring parts).
std::vector<Station> resampled(const std::vector<Station>& st, int count) {
  std::vector<float> along{0};
  for (std::size_t i = 1; i < st.size(); ++i) along.push_back(along.back() + glm::length(st[i].frame.centre - st[i - 1].frame.centre));
  std::vector<Station> out{st.front()};
  std::size_t seg = 0;
  for (int k = 1; k + 1 < count; ++k) {
    const float s = along.back() * static_cast<float>(k) / static_cast<float>(count - 1);
    while (seg + 2 < st.size() && along[seg + 1] < s) ++seg;
    const Station &a = st[seg], &b = st[seg + 1];
    const float t = std::clamp((s - along[seg]) / std::max(along[seg + 1] - along[seg], 1e-9f), 0.0f, 1.0f);
    Station m;
    const glm::vec3 tangent = glm::normalize(glm::normalize(a.frame.tangent) * (1 - t) + glm::normalize(b.frame.tangent) * t);
    m.frame = {a.frame.centre + (b.frame.centre - a.frame.centre) * t, tangent,
               perpendicularTowards(tangent, a.frame.up * (1 - t) + b.frame.up * t)};
    m.section = lerpSection(a.section, b.section, t);
    out.push_back(m);
  }
  out.push_back(st.back());
  return out;
}

}  // namespace

WingRings featherLobes(const std::vector<Station>& st, const FeatherLobes& f) {
  WingRings out{st, std::vector<float>(st.size(), 1.0f)};
  if (st.size() < 3 || f.depth <= 0) return out;
  float length = 0, chord = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (i > 0) length += glm::length(st[i].frame.centre - st[i - 1].frame.centre);
    chord += 2 * st[i].section.halfHeight / static_cast<float>(st.size());
  }
  // Whole lobes of about f.width chords along the part, each an even number of ring spans (its
  // notch on a ring), the ring count kept near the refined one.
  const int spans = static_cast<int>(st.size()) - 1;
  const int lobes = std::clamp(static_cast<int>(std::lround(length / std::max(f.width * chord, 1e-6f))), 1, spans / 2);
  const int perLobe = std::max(2, 2 * static_cast<int>(std::lround(0.5 * spans / lobes)));
  out.stations = resampled(st, lobes * perLobe + 1);
  out.lobe.assign(out.stations.size(), 1.0f);
  for (std::size_t i = 0; i < out.lobe.size(); ++i) {
    // 0 at the lobe's tips, 1 at its notch; squared, the tip is round and the notch sharp.
    const float g = 1 - std::fabs(2 * static_cast<float>(i % static_cast<std::size_t>(perLobe)) / static_cast<float>(perLobe) - 1);
    out.lobe[i] = 1 - f.depth * g * g;
  }
  return out;
}

void taperWing(QuadMesh& mesh, const Tube& t, const WingRings& w, std::size_t firstRing, bool capped) {
  const std::size_t end = std::min(t.rings.size(), w.stations.size()) - (capped ? 1 : 0);
  for (std::size_t i = firstRing; i < end; ++i) {
    const RingBasis basis = ringBasis(w.stations[i].frame);
    const CrossSection& c = w.stations[i].section;
    const float back = c.offset - c.halfHeight;
    if (back >= 0) continue;
    // The section's half thickness at u along the chord (u = 0: the bone).
    auto thickness = [&](float u) {
      const float v = std::min(std::fabs((u - c.offset) / c.halfHeight), 1.0f);
      return c.halfWidth * std::pow(1 - std::pow(v, c.exponent), 1 / c.exponent);
    };
    const float atBone = thickness(0);
    for (std::uint32_t v : t.rings[i]) {
      glm::vec3& p = mesh.positions[v];
      const glm::vec3 d = p - w.stations[i].frame.centre;
      const float u = glm::dot(d, basis.up);
      if (u >= 0) continue;  // the leading edge keeps its round
      const float want = atBone * lerp(1, kTrailingThickness, std::min(u / back, 1.0f));
      const float has = thickness(u);
      const float s = glm::dot(d, basis.side);
      if (has > 1e-9f && want < has) p -= basis.side * (s * (1 - want / has));
      p += basis.up * (u * (w.lobe[i] - 1));  // drawn in towards the bone at a notch
    }
  }
}

CrossSection tailFanSection(const NeckTailSpec& t, float u) {
  CrossSection c;
  // Spread: in proportion to u, the fan's sides straight from the base to its end (a wedge; with
  // sqrt they ran nearly parallel, and from above the tail read as a square paddle).
  c.halfWidth = std::max(0.5f * t.tailFan * u, 0.5f * t.tailBase);
  const float thick = lerp(t.tailBase, t.tailTip, std::min(u / kTailCoverts, 1.0f));
  c.halfHeight = std::max(0.5f * thick, 1e-4f);
  c.exponent = kTailFanExponent;
  return c;
}

void rectrixTips(QuadMesh& mesh, const Cap& end, const Station& last, float fan) {
  const RingBasis basis = ringBasis(last.frame);
  const float half = std::max(last.section.halfWidth, 1e-6f);
  for (std::uint32_t v : end.grid) {
    glm::vec3& p = mesh.positions[v];
    const float s = std::clamp(glm::dot(p - last.frame.centre, basis.side) / half, -1.0f, 1.0f);
    // 0 at a tip, 1 at a notch: kRectrixLobes tips across the width, the middle one on the
    // midline (so the fan stays its own mirror image), the outermost at the fan's corners.
    const float phase = 0.5f * (s + 1) * static_cast<float>(kRectrixLobes - 1);
    const float g = std::fabs(std::sin(kHalfTurn * phase));
    p -= basis.tangent * (kRectrixNotch * fan * g * g + kFanRound * fan * s * s);
  }
}

}  // namespace bm::builder::skin_detail
