// The skin features the chimeras' animals need (contract in skin_detail.h): a lion's mane and
// tail tuft, a bull's dewlap and curved horns, and the two claws of a cloven hoof. Each keeps the
// part all quads and closed: the mane, dewlap and tuft only reshape rings, the horns and claws are
// extrusions of quads (engine/quad/quad_kit.h).
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/rules/frames.h"

namespace bm::builder::skin_detail {
namespace {

constexpr float kPi = 3.14159265f;

// A mane stands over the crest of the neck and its sides, not under the throat: its section
// grows by the full thickness sideways, this share of it up and down, and its centre rises by
// kManeRise of it, as much, so its underside stays where it was (hung under the throat, the
// mane's ruff ended as a flap under the jaw, the lion's).
constexpr float kManeHeightShare = 0.6f;
constexpr float kManeRise = 0.6f;
// The mane is full from this far along the neck (chest 0, head 1) and grows from the chest's
// border there, which stays the neck's own size.
constexpr float kManeFullAt = 0.7f;

// A dewlap hangs deepest halfway down the neck and meets both borders at the neck's own size.
constexpr float kDewlapPeakAt = 0.5f;

// A tail tuft: the tip swells to this share of the tuft, which reaches past the last caudal by
// kTuftPast tuft diameters and closes over a ring of kTuftEnd of it.
constexpr float kTuftAtTip = 0.7f;
constexpr float kTuftPast = 1.6f;
constexpr float kTuftEnd = 0.45f;

// A curved horn: this many segments (enough for a smooth arc under subdivision), rising by
// kHornRise of its length as it turns, its point kHornTip of its root's width.
constexpr int kHornSegments = 6;
constexpr float kHornRise = 0.35f;
constexpr float kHornTip = 0.18f;

// A cloven hoof's claws hang this share of the hoof's height below the sole, in two steps, their
// points drawn forwards by kClawToe of it.
constexpr float kClawDrop = 0.3f;
constexpr float kClawToe = 0.25f;

// The distinct vertices of a patch of quads.
std::vector<std::uint32_t> patchVertices(const QuadMesh& m, const std::vector<std::uint32_t>& faces) {
  std::vector<std::uint32_t> vs;
  for (std::uint32_t q : faces) vs.insert(vs.end(), m.quads[q].begin(), m.quads[q].end());
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  return vs;
}

glm::vec3 centreOf(const QuadMesh& m, const std::vector<std::uint32_t>& vs) {
  glm::vec3 c(0);
  for (std::uint32_t v : vs) c += m.positions[v];
  return c / static_cast<float>(vs.size());
}

// Turns the patch's vertices about their centre so that `from` points along `to` (a horn's top
// faces the way the horn grows next).
void turnPatch(QuadMesh& m, const std::vector<std::uint32_t>& vs, const glm::vec3& from, const glm::vec3& to) {
  const glm::quat q = rotationBetween(glm::normalize(from), glm::normalize(to));
  const glm::vec3 c = centreOf(m, vs);
  for (std::uint32_t v : vs) m.positions[v] = c + q * (m.positions[v] - c);
}

// One horn from `faces`; `side` is +1 for the left horn, -1 for its mirror image.
void oneHorn(Builder& b, const std::vector<std::uint32_t>& faces, const HeadSpec& h, const glm::vec3& forward,
             const glm::vec3& up, float side) {
  QuadMesh& m = b.mesh;
  const std::vector<std::uint32_t> base = patchVertices(m, faces);
  float width = 0;
  const glm::vec3 c0 = centreOf(m, base);
  for (std::uint32_t v : base) width += 2 * glm::length(m.positions[v] - c0);
  width /= static_cast<float>(base.size());
  glm::vec3 normal(0);
  for (std::uint32_t q : faces) {
    const auto& f = m.quads[q];
    normal += glm::cross(m.positions[f[2]] - m.positions[f[0]], m.positions[f[3]] - m.positions[f[1]]);
  }
  const glm::vec3 lateral(side, 0, 0);
  const float seg = h.hornLength / kHornSegments;
  const float taper = std::pow(kHornTip, 1.0f / (kHornSegments - 1));
  glm::vec3 dir = glm::normalize(normal);  // the way the patch's top faces
  for (int k = 0; k < kHornSegments; ++k) {
    const float turn = h.hornCurve * kPi / 180.0f * (static_cast<float>(k) + 0.5f) / kHornSegments;
    const glm::vec3 next = glm::normalize(lateral * std::cos(turn) + forward * std::sin(turn) +
                                          up * (kHornRise * static_cast<float>(k + 1) / kHornSegments));
    ExtrudeOptions e;
    e.direction = next;
    e.distance = seg;
    e.scale = k == 0 ? std::clamp(h.hornBase / std::max(width, 1e-5f), 0.3f, 3.0f) : taper;
    const ExtrudeResult r = extrudePatch(m, faces, e);
    if (r.newVertices.empty()) return;
    const std::vector<std::uint32_t> top = patchVertices(m, faces);
    turnPatch(m, top, dir, next);
    b.shaped.insert(b.shaped.end(), top.begin(), top.end());
    dir = next;
  }
}

}  // namespace

CrossSection withMane(const CrossSection& c, float mane, float share) {
  CrossSection out = c;
  const float t = mane * std::clamp(share, 0.0f, 1.0f);
  out.halfWidth += t;
  out.halfHeight += t * kManeHeightShare;
  out.offset += t * kManeRise;
  return out;
}

float maneShareAlongNeck(float u) { return std::sin(0.5f * kPi * std::clamp(u / kManeFullAt, 0.0f, 1.0f)); }

CrossSection withDewlap(const CrossSection& c, float dewlap, float u) {
  CrossSection out = c;
  const float d = dewlap * std::sin(kPi * std::clamp(u, 0.0f, 1.0f)) / std::sin(kPi * kDewlapPeakAt);
  out.halfHeight += 0.5f * d;
  out.offset -= 0.5f * d;
  return out;
}

std::vector<Station> withTailTuft(const std::vector<Station>& st, float tuft, const glm::vec3& tipDir) {
  std::vector<Station> out = st;
  Station& tip = out.back();
  tip.section.halfWidth = std::max(tip.section.halfWidth, 0.5f * kTuftAtTip * tuft);
  tip.section.halfHeight = std::max(tip.section.halfHeight, 0.5f * kTuftAtTip * tuft);
  const glm::vec3 d = glm::normalize(tipDir);
  Station full = tip, end = tip;
  full.frame.centre = tip.frame.centre + d * (0.5f * kTuftPast * tuft);
  full.section.halfWidth = full.section.halfHeight = 0.5f * tuft;
  end.frame.centre = tip.frame.centre + d * (kTuftPast * tuft);
  end.section.halfWidth = end.section.halfHeight = 0.5f * kTuftEnd * tuft;
  out.push_back(full);
  out.push_back(end);
  return out;
}

void curvedHorns(Builder& b, const Tube& head, int ring, int column, const HeadSpec& h, const glm::vec3& forward,
                 const glm::vec3& up) {
  const int n = head.ringSize();
  // Both patches chosen before either is lifted (face indices stay valid: extrusion appends).
  const std::vector<std::uint32_t> left = tubeFaces(b.mesh, head, ring, 1, column, 1);
  const std::vector<std::uint32_t> right = tubeFaces(b.mesh, head, ring, 1, n - 1 - column, 1);
  oneHorn(b, left, h, forward, up, 1.0f);
  oneHorn(b, right, h, glm::vec3(-forward.x, forward.y, forward.z), glm::vec3(-up.x, up.y, up.z), -1.0f);
}

bool isCloven(const LimbSpec& l) {
  if (l.tip != Tip::Hoof || !l.cloven) return false;
  int bearing = 0;
  for (const DigitSpec& d : l.digits)
    if (!d.phalanges.empty() && d.raise <= 0) ++bearing;
  return bearing == 2;
}

void clovenClaws(Builder& b, const Cap& cap, const LimbSpec& l, float hoofHeight) {
  QuadMesh& m = b.mesh;
  // The two outer strips of the sole's grid that lie furthest apart across the foot (x): one
  // claw each, the strip between them the cleft's roof.
  const int last = cap.n - 1;
  std::vector<std::uint32_t> a = capFaces(m, cap, 0, 0, 1, cap.n), c = capFaces(m, cap, last, 0, 1, cap.n);
  std::vector<std::uint32_t> a2 = capFaces(m, cap, 0, 0, cap.n, 1), c2 = capFaces(m, cap, 0, last, cap.n, 1);
  auto acrossOf = [&](const std::vector<std::uint32_t>& p, const std::vector<std::uint32_t>& q) {
    return std::fabs(centreOf(m, patchVertices(m, p)).x - centreOf(m, patchVertices(m, q)).x);
  };
  if (acrossOf(a2, c2) > acrossOf(a, c)) {
    a.swap(a2);
    c.swap(c2);
  }
  glm::vec3 toe = glm::vec3(l.phalanxDir.x, 0, l.phalanxDir.z);
  toe = glm::length(toe) > 1e-6f ? glm::normalize(toe) : glm::vec3(0, 0, 1);
  for (const auto* claw : {&a, &c}) {
    ExtrudeOptions e;
    e.direction = glm::vec3(0, -1, 0);
    e.distance = 0.5f * kClawDrop * hoofHeight;
    e.scale = 0.95f;
    for (std::uint32_t v : extrudePatch(m, *claw, e).newVertices) b.shaped.push_back(v);
    e.scale = 0.8f;
    e.shift = toe * (kClawToe * hoofHeight);
    for (std::uint32_t v : extrudePatch(m, *claw, e).newVertices) b.shaped.push_back(v);
    for (std::uint32_t v : patchVertices(m, *claw)) b.shaped.push_back(v);
  }
}

}  // namespace bm::builder::skin_detail
