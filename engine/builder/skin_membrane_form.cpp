// A bat's wing shaped as a membrane rather than a board (contract in skin_detail.h): over the
// hand the sheet is thin between the fingers, rises in a ridge over each finger bone and sags
// between two of them; along the arm the skin is round over
// the bones at the leading edge and thins behind them into the plagiopatagium.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bm::builder::skin_detail {
namespace {

constexpr float kPi = 3.14159265f;

// The skin over a finger bone (its radius over the joints' knobs): a ridge this many bone radii
// half thick (plus kSkinOverBone), about the board's old thickness...
constexpr float kRidgeOfRadius = 1.6f;
// ...and between two fingers a sheet this many (at least the specimen's membrane), still over a
// bone that lies between two columns.
constexpr float kSheetOfRadius = 0.6f;
constexpr float kSkinOverBone = 0.001f;  // metres
// The membrane sags (ventrally) between two fingers by this share of the gap between them, the
// billow that sets each finger off as a ridge, but by at most kMostSagOfSheet of the sheet's half
// thickness: the sheet still holds the plane between two fingers.
constexpr float kBillow = 0.05f;
constexpr float kMostSagOfSheet = 0.6f;
// The hand takes its shaped sheet over this share of its length from the wrist ring (the
// forearm's border, thinned as the arm's rings are).
constexpr float kShapeFromWrist = 0.12f;
// A ridge is about this many of the ring's column spacings wide either side of its finger (a
// finger halfway between two columns lifts both to the mean of a ridge and a sheet), and reaches
// this many bone radii past the finger's last joint (over its end).
constexpr float kRidgeOfColumn = 0.7f;
constexpr float kTipReachOfRadius = 2.0f;
// The arm: skin round over the bones for this many bone half thicknesses behind the bone, then
// thinning to the membrane's sheet over as many again (the leading edge's arm and elbow read
// in front of a thin plagiopatagium).
constexpr float kArmRound = 1.0f;
constexpr float kArmFade = 1.5f;

// The membrane's middle surface and thickness at chord position y of one ring, whose fingers
// cross it at `fingers` (sorted from the leading edge back): through the fingers' own heights,
// sagging between two of them, a ridge of half thickness `ridge` over each finger and a sheet of
// `sheet` between, over `width` (the spacing of the ring's columns) either side.
struct Membrane {
  std::vector<WingPoint> fingers;
  float ridge = 0, sheet = 0, width = 0, ventral = -1;
  float middle(float y) const {
    if (y >= fingers.front().y) return fingers.front().z;
    for (std::size_t i = 0; i + 1 < fingers.size(); ++i) {
      const WingPoint &a = fingers[i], &b = fingers[i + 1];
      if (y < b.y) continue;
      const float t = (a.y - y) / std::max(a.y - b.y, 1e-6f);
      const float sag = std::min(kBillow * (a.y - b.y), kMostSagOfSheet * sheet);
      return a.z + (b.z - a.z) * t + ventral * sag * std::sin(kPi * t);
    }
    return fingers.back().z;
  }
  float half(float y) const {
    float bump = 0;
    for (const WingPoint& f : fingers) bump = std::max(bump, std::exp(-((y - f.y) * (y - f.y)) / (width * width)));
    return sheet + (ridge - sheet) * bump;
  }
};

// The wing's fingers II-V in the wrist's frame, and their widest bone radius.
struct HandFingers {
  std::vector<std::vector<WingPoint>> lines;
  float radius = 0, xTip = 0;
};
HandFingers handFingers(const LimbSpec& l, const RingBasis& basis, const glm::vec3& o, const std::vector<Bone>& manusBones) {
  HandFingers out;
  for (const DigitSpec& dg : l.digits) {
    if (dg.digit < 2) continue;  // the thumb is lifted out of the leading edge, not in the sheet
    const MembraneDigit d = membraneDigit(dg, manusBones);
    if (d.points.size() < 2) continue;
    out.lines.emplace_back();
    for (const glm::vec3& p : d.points)
      out.lines.back().push_back({glm::dot(p - o, basis.tangent), glm::dot(p - o, basis.up), glm::dot(p - o, basis.side)});
    out.radius = std::max(out.radius, d.radius);
    out.xTip = std::max(out.xTip, out.lines.back().back().x);
  }
  return out;
}

float sheetHalf(const LimbSpec& l, float radius) { return std::max(l.membrane / 2, kSheetOfRadius * radius + kSkinOverBone); }

}  // namespace

float membraneSheet(const LimbSpec& l, const std::vector<Bone>& manusBones) {
  float radius = 0;
  for (const DigitSpec& dg : l.digits)
    if (dg.digit >= 2) radius = std::max(radius, membraneDigit(dg, manusBones).radius);
  return sheetHalf(l, radius);
}

void shapeMembraneHand(QuadMesh& m, const Tube& hand, const LimbSpec& l, const Station& wrist,
                       const std::vector<Bone>& manusBones) {
  const RingBasis basis = ringBasis(wrist.frame);
  const glm::vec3 o = wrist.frame.centre;
  auto at = [&](const glm::vec3& p) {
    return WingPoint{glm::dot(p - o, basis.tangent), glm::dot(p - o, basis.up), glm::dot(p - o, basis.side)};
  };
  HandFingers hf = handFingers(l, basis, o, manusBones);
  std::vector<std::vector<WingPoint>>& lines = hf.lines;
  const float radius = hf.radius, xTip = hf.xTip;
  if (lines.empty() || xTip <= 0) return;
  Membrane mb;
  mb.ridge = kRidgeOfRadius * radius + kSkinOverBone;
  mb.sheet = std::min(mb.ridge, sheetHalf(l, radius));
  // The sag goes ventrally: against the world's up, whichever way the frame's side faces.
  mb.ventral = basis.side.y >= 0 ? -1.0f : 1.0f;
  // Each finger runs on past its last joint over the end of its bone.
  for (auto& line : lines) {
    const WingPoint a = line[line.size() - 2], e = line.back();
    const float len = std::max(std::hypot(e.x - a.x, e.y - a.y), 1e-6f), reach = kTipReachOfRadius * radius;
    line.back() = {e.x + (e.x - a.x) / len * reach, e.y + (e.y - a.y) / len * reach, e.z};
  }
  for (std::size_t r = 1; r < hand.rings.size(); ++r) {
    const VertexLoop& ring = hand.rings[r];
    const int K = static_cast<int>(ring.size()), H = K / 2;
    std::vector<WingPoint> p;
    float x = 0;
    for (std::uint32_t v : ring) p.push_back(at(m.positions[v])), x += p.back().x / static_cast<float>(K);
    mb.fingers.clear();
    for (const auto& line : lines)
      if (WingPoint f; pointAt(line, x, f)) mb.fingers.push_back(f);
    const float yLead = p[0].y, yTrail = p[static_cast<std::size_t>(H)].y;
    if (mb.fingers.empty() || yLead - yTrail <= 2 * mb.ridge) continue;
    std::sort(mb.fingers.begin(), mb.fingers.end(), [](const WingPoint& a, const WingPoint& b) { return a.y > b.y; });
    mb.width = kRidgeOfColumn * (yLead - yTrail) / static_cast<float>(H);
    const float w = std::clamp(x / (kShapeFromWrist * xTip), 0.0f, 1.0f), blend = w * w * (3 - 2 * w);
    const float zMid = 0.5f * (p[0].z + p[static_cast<std::size_t>(H)].z);
    for (int k = 0; k < K; ++k) {
      WingPoint& q = p[static_cast<std::size_t>(k)];
      // The edges' vertices lie on the middle surface; the faces' either side of it.
      const float side = k == 0 || k == H ? 0.0f : q.z >= zMid ? 1.0f : -1.0f;
      const float want = mb.middle(q.y) + side * mb.half(q.y);
      q.z += (want - q.z) * blend;
      m.positions[ring[static_cast<std::size_t>(k)]] = o + basis.tangent * q.x + basis.up * q.y + basis.side * q.z;
    }
  }
}

void shapeMembraneArm(QuadMesh& m, const Tube& arm, const std::vector<Station>& stations, float sheet, std::size_t first) {
  for (std::size_t r = first; r < arm.rings.size() && r < stations.size(); ++r) {
    const RingBasis basis = ringBasis(stations[r].frame);
    const CrossSection& c = stations[r].section;
    const float bone = c.halfWidth, half = std::min(sheet, bone);
    if (c.halfHeight <= 2 * bone) continue;  // no membrane behind this ring
    for (std::uint32_t v : arm.rings[r]) {
      glm::vec3& q = m.positions[v];
      const glm::vec3 d = q - stations[r].frame.centre;
      const float y = glm::dot(d, basis.up), z = glm::dot(d, basis.side);
      // Behind the bone (y < 0) the round skin over it fades into the thin sheet.
      const float u = std::clamp((-y / bone - kArmRound) / kArmFade, 0.0f, 1.0f);
      const float want = bone + (half - bone) * u * u * (3 - 2 * u);
      if (std::fabs(z) > want) q -= basis.side * (z - std::copysign(want, z));
    }
  }
}

}  // namespace bm::builder::skin_detail
