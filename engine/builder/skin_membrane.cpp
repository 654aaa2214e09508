// A bat's wing (contract in skin_detail.h): the arm's rings drawn out backwards into the
// plagiopatagium, the hand a thin tube whose sections run from the leading digits (II, III) to a
// trailing edge scalloped between the tips of digits V, IV and III, and a clawed thumb lifted out
// of the leading edge at the wrist.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"

namespace bm::builder::skin_detail {
namespace {

constexpr float kPi = 3.14159265f;

// The arm's sections: an ellipse, thick over the bone at its leading edge and thinning to the
// trailing edge (an aerofoil, as the arm reads under a bat's skin).
constexpr float kArmExponent = 2.0f;
// The hand's sections: boxier, so the membrane keeps its thickness over digits IV and V in it.
constexpr float kHandExponent = 8.0f;
// Skin over a finger bone at the membrane's edges and in its thickness, metres, and the edges'
// distance from a finger in its radii (the section rounds off towards its edges).
constexpr float kMembraneOverBone = 0.0015f;
constexpr float kEdgeOfRadius = 3.0f;
// The trailing edge bows in towards the leading edge between two finger tips by this share of
// the distance between them (the scallops of a bat's wing).
constexpr float kScallop = 0.12f;
// Rings across the hand, wrist to tip (refined() adds more where they lie far apart).
constexpr int kHandStations = 12;
// The wing tip's last section lies this many finger radii past the tip of digit III.
constexpr float kTipPast = 2.0f;
// The thumb: its root this much wider than its bone, its claw this share of its root.
constexpr float kThumbOverBone = 2.2f;
constexpr float kThumbClaw = 0.25f;

const Bone* findBone(const std::vector<Bone>& bones, const std::string& name) {
  for (const Bone& bn : bones)
    if (bn.name == name) return &bn;
  return nullptr;
}

// A digit's joints from its metapodial's base to its tip, and its widest bone radius.
struct DigitLine {
  std::vector<glm::vec3> points;
  float radius = 0;
};
DigitLine digitLine(const DigitSpec& dg, const std::vector<Bone>& bones) {
  DigitLine out;
  std::vector<const Bone*> chain;
  if (const Bone* mc = findBone(bones, formatBoneName({Side::Left, BoneBase::Metacarpal, dg.digit, -1}))) chain.push_back(mc);
  for (int k = 1; k <= static_cast<int>(dg.phalanges.size()); ++k)
    if (const Bone* ph = findBone(bones, formatBoneName({Side::Left, BoneBase::Phalanx, dg.digit, k}))) chain.push_back(ph);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Bone& bn = *chain[k];
    if (k == 0) out.points.push_back(bn.jointPosition(*bn.findJoint("proximal")));
    out.points.push_back(bn.jointPosition(*bn.findJoint("distal")));
    const glm::vec3 a = bn.jointPosition(*bn.findJoint("proximal")), ax = glm::normalize(out.points.back() - a);
    for (const glm::vec3& p : bn.mesh.positions) {
      const glm::vec3 q = p - a;
      out.radius = std::max(out.radius, glm::length(q - ax * glm::dot(q, ax)));
    }
  }
  return out;
}

// A point in the wing's frame: x out along the wrist's tangent, y forwards (the ring's up), z
// across the membrane (the ring's side).
struct WingPoint {
  float x = 0, y = 0, z = 0;
};
struct WingFrame {
  glm::vec3 origin, out, forward, across;
  WingPoint at(const glm::vec3& p) const {
    return {glm::dot(p - origin, out), glm::dot(p - origin, forward), glm::dot(p - origin, across)};
  }
};

// The polyline's point at x (between its first and last point's x), if it reaches x.
bool pointAt(const std::vector<WingPoint>& line, float x, WingPoint& out) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const WingPoint a = line[i], b = line[i + 1];
    if ((x - a.x) * (x - b.x) > 0 || std::fabs(b.x - a.x) < 1e-7f) continue;
    const float t = (x - a.x) / (b.x - a.x);
    out = {x, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
    return true;
  }
  return false;
}

// The trailing edge at x: straight from the wrist ring's trailing end to the first tip, then
// bowed in between each pair of tips.
float trailingAt(const std::vector<WingPoint>& tips, float x) {
  for (std::size_t i = 0; i + 1 < tips.size(); ++i) {
    const WingPoint a = tips[i], b = tips[i + 1];
    if (x > b.x && i + 2 < tips.size()) continue;
    const float s = std::clamp((x - a.x) / std::max(b.x - a.x, 1e-6f), 0.0f, 1.0f);
    const float bow = i == 0 ? 0.0f : kScallop * std::hypot(b.x - a.x, b.y - a.y) * std::sin(kPi * s);
    return a.y + (b.y - a.y) * s + bow;
  }
  return tips.back().y;
}

}  // namespace

CrossSection membraneSection(float thickness, float behind) {
  CrossSection c;
  c.halfWidth = std::max(thickness / 2, 1e-4f);
  c.halfHeight = std::max((behind + c.halfWidth) / 2, c.halfWidth);
  c.offset = c.halfWidth - c.halfHeight;  // the leading edge just ahead of the bone
  c.exponent = kArmExponent;
  return c;
}

std::vector<Station> membraneHand(const LimbSpec& l, const Station& wrist, const std::vector<Bone>& manusBones) {
  const RingBasis basis = ringBasis(wrist.frame);
  const WingFrame wf{wrist.frame.centre, basis.tangent, basis.up, basis.side};
  std::vector<std::vector<WingPoint>> lines;
  std::vector<WingPoint> tips;  // the trailing edge's corners: the wrist ring's end, then tips V..III
  tips.push_back({0, wrist.section.offset - wrist.section.halfHeight});
  float radius = 0;
  for (int digit : {5, 4, 3, 2}) {
    for (const DigitSpec& dg : l.digits) {
      if (dg.digit != digit) continue;
      const DigitLine dl = digitLine(dg, manusBones);
      if (dl.points.size() < 2) continue;
      std::vector<WingPoint> line;
      for (const glm::vec3& p : dl.points) line.push_back(wf.at(p));
      lines.push_back(line);
      radius = std::max(radius, dl.radius);
      if (digit >= 3) tips.push_back(line.back());
    }
  }
  const float xTip = tips.back().x;
  const float half = std::max(l.membrane / 2, radius + kMembraneOverBone);
  const float edge = kEdgeOfRadius * radius + kMembraneOverBone;
  std::vector<Station> st{wrist};
  for (int k = 1; k <= kHandStations; ++k) {
    const float x = k == kHandStations ? xTip + kTipPast * radius : xTip * static_cast<float>(k) / kHandStations;
    float front = -1e30f, back = trailingAt(tips, x), zLo = 1e30f, zHi = -1e30f;
    for (const auto& line : lines) {
      WingPoint p;
      if (!pointAt(line, x, p)) continue;
      front = std::max(front, p.y + edge);
      back = std::min(back, p.y - edge);
      zLo = std::min(zLo, p.z), zHi = std::max(zHi, p.z);
    }
    if (zLo > zHi) zLo = zHi = tips.back().z;
    if (front < -1e29f) front = back + edge, back -= edge;  // past the tip: round the last finger
    if (front < back + 2 * half) front = back + 2 * half;  // as long as it is thick
    // Centred on the section (no offset): the fitting widens a ring about its frame's centre,
    // and one far off a long flat section would blow it up across the membrane's plane.
    Station s;
    // Across the membrane the section holds every finger at x (the fingers need not lie in the
    // wrist ring's plane).
    s.frame = {wf.origin + wf.out * x + wf.forward * (0.5f * (front + back)) + wf.across * (0.5f * (zLo + zHi)), wf.out,
               wf.forward};
    s.section.halfWidth = half + 0.5f * (zHi - zLo);
    s.section.halfHeight = 0.5f * (front - back);
    s.section.exponent = kHandExponent;
    st.push_back(s);
  }
  return st;
}

void thumbClaw(Builder& b, const Tube& hand, const LimbSpec& l, const std::vector<Bone>& manusBones) {
  const DigitSpec* thumb = nullptr;
  for (const DigitSpec& dg : l.digits)
    if (dg.digit == 1) thumb = &dg;
  if (!thumb) return;
  const DigitLine dl = digitLine(*thumb, manusBones);
  if (dl.points.size() < 2) return;
  QuadMesh& m = b.mesh;
  // The two quads either side of the leading edge's vertex (0) in the span out of the wrist.
  const int n = hand.ringSize();
  const std::vector<std::uint32_t> faces = tubeFaces(m, hand, 0, 1, n - 1, 2);
  auto verts = [&]() {
    std::vector<std::uint32_t> vs;
    for (std::uint32_t q : faces) vs.insert(vs.end(), m.quads[q].begin(), m.quads[q].end());
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    return vs;
  };
  auto centre = [&](const std::vector<std::uint32_t>& vs) {
    glm::vec3 c(0);
    for (std::uint32_t v : vs) c += m.positions[v];
    return c / static_cast<float>(vs.size());
  };
  std::vector<std::uint32_t> vs = verts();
  glm::vec3 c = centre(vs);
  float width = 0;
  for (std::uint32_t v : vs) width += 2 * glm::length(m.positions[v] - c);
  width /= static_cast<float>(vs.size());
  glm::vec3 facing(0);
  for (std::uint32_t q : faces) {
    const auto& f = m.quads[q];
    facing += glm::cross(m.positions[f[2]] - m.positions[f[0]], m.positions[f[3]] - m.positions[f[1]]);
  }
  facing = glm::normalize(facing);
  const float root = kThumbOverBone * 2 * dl.radius;
  const std::size_t steps = dl.points.size() - 1;
  for (std::size_t k = 1; k <= steps; ++k) {
    const glm::vec3 to = dl.points[k];
    const glm::vec3 dir = glm::normalize(to - c);
    ExtrudeOptions e;
    e.direction = dir;
    e.distance = std::max(glm::dot(to - c, dir), 1e-4f);
    const float want = k == steps ? root * kThumbClaw : root * (1.0f - 0.3f * static_cast<float>(k) / static_cast<float>(steps));
    e.scale = std::clamp(want / std::max(width, 1e-5f), 0.05f, 1.0f);
    if (extrudePatch(m, faces, e).newVertices.empty()) return;
    vs = verts();
    const glm::vec3 cNow = centre(vs);
    const glm::quat q = rotationBetween(facing, dir);
    for (std::uint32_t v : vs) m.positions[v] = cNow + q * (m.positions[v] - cNow);
    b.shaped.insert(b.shaped.end(), vs.begin(), vs.end());
    facing = dir;
    c = cNow;
    width *= e.scale;
  }
}

}  // namespace bm::builder::skin_detail
