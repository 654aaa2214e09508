#include "engine/builder/skin.h"

#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/builder/bone_shapes.h"
#include "engine/quad/quad_kit.h"
#include "engine/builder/skin_detail.h"
#include "engine/mesh_checks.h"

namespace bm::builder {
namespace {

using skin_detail::Builder;
using skin_detail::Cut;
using skin_detail::FitRing;
using skin_detail::SegmentForm;
using skin_detail::RingSpacing;
using skin_detail::Station;
using skin_detail::kRingSpacingOfEdge;
using skin_detail::lerp;
using skin_detail::perimeter;
using skin_detail::refined;
using skin_detail::tube;
using skin_detail::lerpSection;

glm::vec3 mirrorPoint(const glm::vec3& p) { return {-p.x, p.y, p.z}; }

// Every left vertex's partner takes its mirror image; vertices on the plane get x = 0.
void mirrorLeftHalf(QuadMesh& m, const MirrorPairing& pairing) {
  for (std::uint32_t i = 0; i < m.positions.size(); ++i) {
    const std::uint32_t j = pairing.partner[i];
    if (j == i) m.positions[i].x = 0;
    else if (m.positions[i].x > m.positions[j].x) m.positions[j] = mirrorPoint(m.positions[i]);
  }
}

CrossSection circle(float diameter) {
  CrossSection c;
  c.halfWidth = c.halfHeight = std::max(diameter / 2, 1e-4f);
  return c;
}

float girthAt(const std::vector<GirthStation>& st, float at, float GirthStation::*field) {
  if (at <= st.front().at) return st.front().*field;
  for (std::size_t i = 0; i + 1 < st.size(); ++i)
    if (at <= st[i + 1].at) return lerp(st[i].*field, st[i + 1].*field, (at - st[i].at) / (st[i + 1].at - st[i].at));
  return st.back().*field;
}

// Ring sizes: each tube has the vertex count of the borders it ends in (docs/formats.md).
int trunkRingSize() { return borderVertexCount(BorderKind::ChestAbdomen); }
int neckRingSize() { return borderVertexCount(BorderKind::NeckChest); }  // the head's too
int tailRingSize() { return borderVertexCount(BorderKind::AbdomenTail); }
int limbRingSize() { return borderVertexCount(BorderKind::Shoulder); }
// A limb socket is a square hole in the trunk's side, its sides a quarter of the limb's ring.
int socketSide() { return limbRingSize() / 4; }

void addCut(Builder& b, Slot neighbour, const VertexLoop& loop, const RingFrame& f, float sign, float radius) {
  Cut c;
  c.neighbour = neighbour;
  c.loop = loop;
  c.centre = f.centre;
  c.towardsNeighbour = glm::normalize(f.tangent) * sign;
  c.radius = radius;
  b.cuts.push_back(c);
}

// The frame's up carried along to a new tangent (parallel transport: no twist).
RingFrame carried(const glm::vec3& centre, const glm::vec3& tangent, const glm::vec3& prevUp) {
  return {centre, glm::normalize(tangent), perpendicularTowards(tangent, prevUp)};
}

// The skin ring where the neck meets the head, shared by both parts, before any mane. A skull
// reaching well behind its condyles widens this ring backwards, so the back of the head is
// rounded over the bone rather than drawn to a cone by the enclosure, and its underside reaches
// down to the head's (kThroatUnderHead of it), so the throat runs into the jaw's line without a
// notch or a flap under the jaw's angle (not quite down to it: at the full depth a horse's neck
// pushed into its chest and a bat's stretched left bone vertices outside); a head carried
// upright on the neck (a human's) has its own skin round the occiput and the chin, and keeps
// the neck round.
constexpr float kThroatUnderHead = 0.85f;
CrossSection headRingBare(const Specimen& s, const Layout& L, const RingFrame& headRing) {
  CrossSection c = circle(s.neckTail.neckTop);
  // A head carried on top of the neck covers its own occiput (see the upright head below).
  if (L.headOnTop) return c;
  const float occiput = std::max(0.0f, s.head.baseAt * s.head.length - 0.25f * s.neckTail.neckTop);
  // Backwards over the occiput and forwards to fill the throat under the jaw.
  c.halfHeight += occiput * 0.75f;
  c.offset = -occiput * 0.1f;
  const float below = kThroatUnderHead * skin_detail::throatBelow(s.head, L, headRing);
  const float bottom = c.halfHeight - c.offset;
  if (below > bottom) {
    c.halfHeight += 0.5f * (below - bottom);
    c.offset -= 0.5f * (below - bottom);
  }
  return c;
}

CrossSection headRingSection(const Specimen& s, const Layout& L, const RingFrame& headRing) {
  const CrossSection c = headRingBare(s, L, headRing);
  return L.headOnTop ? c : skin_detail::withMane(c, s.head.mane, 1.0f);
}

// The mane's share over the cranium's first ring (the rest of the head is the face).
constexpr float kManeOverCranium = 0.85f;
// A curved horn (a bull's) grows from the column 30-45 degrees off the top (24 around: column 0
// is astride the midline); a straight horn (ossicone) from the columns 15-45 degrees off it.
constexpr int kCurvedHornColumn = 2;
constexpr int kHornColumn = 1;

// A bat's arm: its rings drawn out backwards into the membrane, from `membraneRoot` along the
// flank to `chord` behind the wrist, bowed out behind the elbow by kPlagioBulge of the chord
// (the plagiopatagium's trailing edge runs on to the hind limb).
constexpr float kPlagioBulge = 0.2f;
void membraneArm(const LimbSpec& l, std::vector<Station>& upper, std::vector<Station>& lower) {
  const float a = l.upper.length, total = l.upper.length + l.lower.length;
  const float along[5] = {0, 0.5f * a / total, a / total, (a + 0.5f * l.lower.length) / total, 1};
  Station* rings[5] = {&upper[0], &upper[1], &upper[2], &lower[1], &lower[2]};
  const float girth[5] = {l.girth.proximal, l.girth.midUpper, l.girth.middle, l.girth.midLower, l.girth.distal};
  for (int i = 0; i < 5; ++i) {
    const float u = along[i];
    const float behind = lerp(l.membraneRoot, l.chord, u) + kPlagioBulge * l.chord * std::sin(3.14159265f * u);
    rings[i]->section = skin_detail::membraneSection(girth[i], behind);
  }
  lower[0].section = upper[2].section;  // the elbow's ring is shared
}

// ----- the limb joint frames (left), shared by neighbouring parts -----------------------------

struct LimbRings {
  std::vector<Station> upper, lower, autopod;  // each starts and ends at a joint ring
};

// A bird's wing is this thick over its bones, of the limb's girth there (the arm under the
// coverts; behind it the wing thins to its trailing edge, taperWing): thicker than the 0.8 it had
// as a uniform plank, short of the whole girth, which spread the quads' sizes further.
constexpr float kWingOverBone = 0.9f;
// A limb's cross-sections: round, a bird's wing widened by its chord behind the bones, an
// autopod flattened across its digits.
struct LimbSections {
  const LimbSpec& l;
  bool wing = false;
  CrossSection section(float dia, float chordFrac) const {
    CrossSection c = circle(dia);
    if (wing && chordFrac > 0) {
      c.halfHeight = std::max(l.chord * chordFrac / 2, c.halfWidth);
      c.offset = -(c.halfHeight - c.halfWidth) * 0.5f;
      c.halfWidth *= kWingOverBone;
    }
    return c;
  }
  CrossSection flat(float width, float height, float chordFrac) const {
    CrossSection c;
    c.halfWidth = width / 2;  // along side: across the digits
    c.halfHeight = height / 2;
    c.exponent = 2.4f;
    if (wing) c = section(l.girth.midAutopod, chordFrac);
    return c;
  }
};

// The autopod's frames from the distal joint of the lower segment (f2) to the tip, and its width
// across the digits.
struct AutopodFrames {
  RingFrame f2, fMidM, f3, fToe, fTip;
  glm::vec3 tip{0};
  float spanAcross = 0;  // the digits' half-spread, offset plus diameter
  float width = 0;
};

AutopodFrames autopodFrames(const LimbSpec& l, const LimbLayout& ly, const RingFrame& f2, bool wing) {
  const glm::vec3* d = ly.dir;
  AutopodFrames a;
  a.f2 = f2;
  for (const DigitSpec& dg : l.digits) a.spanAcross = std::max(a.spanAcross, std::fabs(dg.offset) + dg.diameter);
  a.width = std::max(l.girth.midAutopod, 2 * a.spanAcross + l.girth.midAutopod * 0.3f);
  a.fMidM = carried((ly.joint[2] + ly.joint[3]) * 0.5f, d[2], f2.up);
  a.f3 = carried(ly.joint[3], d[2] + d[3], a.fMidM.up);
  a.tip = wing ? ly.tip + d[3] * l.span : ly.tip;
  a.fToe = carried((ly.joint[3] + a.tip) * 0.5f, d[3], a.f3.up);
  a.fTip = carried(a.tip, d[3], a.fToe.up);
  return a;
}

// A hoof: the pastern slopes down from the fetlock to the coronet, below which the hoof widens
// like a truncated cone to a flat sole on the ground, the toe ahead of the heel. Its rings, as
// shares of the autopod's width across the digits and of its girth (front to back):
struct HoofRing {
  float across, frontBack;
};
// the cannon slim across, deeper with the flexor tendons behind the bone, so the knee above it
// and the fetlock below read as knobs (a cannon as wide as the fetlock read as a pole);
constexpr HoofRing kCannon{0.7f, 0.85f};
// the fetlock a knob, wider and deeper than the cannon and the pastern, swelling behind (the
// sesamoids and the ergot) by this share of its depth;
constexpr HoofRing kFetlock{1.05f, 1.1f};
constexpr float kFetlockBehind = 0.12f;
// the pastern narrower than both the fetlock and the coronet band;
constexpr HoofRing kPastern{0.75f, 0.78f};
// the coronet band, where the hoof wall starts, and the wall's foot at the sole.
constexpr HoofRing kCoronet{1.1f, 1.1f};
constexpr HoofRing kSole{1.4f, 1.55f};

std::vector<Station> hoofStations(const LimbSpec& l, const LimbLayout& ly, const AutopodFrames& a, const LimbSections& x) {
  const glm::vec3* d = ly.dir;
  const LimbGirth& g = l.girth;
  const float w = a.width;
  const glm::vec3 down(0, -1, 0);
  const float soleY = std::min(a.tip.y, ly.joint[3].y) + g.midAutopod * 0.02f;
  const float hoofHeight = g.midAutopod * 1.1f;
  const float drop = std::max(ly.joint[3].y - a.tip.y, 1e-4f);
  const float tc = std::clamp((ly.joint[3].y - (soleY + hoofHeight)) / drop, 0.3f, 0.85f);
  const glm::vec3 along = a.tip - ly.joint[3];
  const RingFrame fPastern = carried(ly.joint[3] + along * (tc * 0.5f), d[3], a.f3.up);
  const glm::vec3 coronet = ly.joint[3] + along * tc;
  const RingFrame fCoronet = carried(coronet, glm::normalize(d[3] + down * 1.5f), fPastern.up);
  const glm::vec3 soleC(a.tip.x, soleY, coronet.z + (a.tip.z - coronet.z) * 0.45f);
  const RingFrame fSole = carried(soleC, down, fCoronet.up);
  auto ring = [&](const HoofRing& h, float exponent) {
    CrossSection c = x.flat(w * h.across, g.midAutopod * h.frontBack, 0);
    c.exponent = exponent;
    return c;
  };
  CrossSection fetlock = ring(kFetlock, 2.4f);
  // The frame's up faces forwards down a hanging leg: the swelling behind is a negative offset.
  fetlock.offset = -kFetlockBehind * fetlock.halfHeight * std::max(0.0f, glm::dot(ringBasis(a.f3).up, glm::vec3(0, 0, 1)));
  return {{a.f2, x.section(g.distal, 1.0f)}, {a.fMidM, ring(kCannon, 2.4f)}, {a.f3, fetlock},
          {fPastern, ring(kPastern, 2.0f)},  {fCoronet, ring(kCoronet, 2.0f)}, {fSole, ring(kSole, 2.0f)}};
}

// The metapodials end in a pad at the toes' bases; the toes themselves are lifted out of the pad
// (liftToes), a bird's hallux backwards. Splayed metapodials (a crocodile's) spread the knuckles
// wider than the digits' offsets.
std::vector<Station> padStations(const LimbSpec& l, const LimbLayout& ly, const AutopodFrames& a, const LimbSections& x) {
  const LimbGirth& g = l.girth;
  float spanMid = a.spanAcross, spanKnuckles = a.spanAcross;
  for (const DigitSpec& dg : l.digits) {
    const float sideways = std::fabs(std::sin(dg.yaw * 3.14159265f / 180.0f)) * dg.metapodial;
    spanMid = std::max(spanMid, std::fabs(dg.offset) + 0.5f * sideways + dg.diameter);
    spanKnuckles = std::max(spanKnuckles, std::fabs(dg.offset) + sideways + 1.2f * dg.diameter);
  }
  const float wMid = std::max(a.width, 2 * spanMid + g.midAutopod * 0.3f), wKnuckles = std::max(a.width, 2 * spanKnuckles + g.midAutopod * 0.3f);
  const RingFrame fPad = carried(ly.joint[3] + ly.dir[3] * (g.midAutopod * 0.3f), ly.dir[3], a.f3.up);
  return {{a.f2, x.section(g.distal, 0.95f)},
          {a.fMidM, x.flat(wMid * 0.9f, g.midAutopod * 0.85f, 0.85f)},
          {a.f3, x.flat(wKnuckles, g.midAutopod * 0.9f, 0.7f)},
          {fPad, x.flat(wKnuckles * 0.9f, g.midAutopod * 0.7f, 0.5f)}};
}

// An autopod ending in a rounded toe (or a wing's tip).
std::vector<Station> toeStations(const LimbSpec& l, const AutopodFrames& a, const LimbSections& x) {
  const LimbGirth& g = l.girth;
  const float w = a.width;
  return {{a.f2, x.section(g.distal, 0.95f)},
          {a.fMidM, x.flat(w * 0.9f, g.midAutopod * 0.85f, 0.85f)},
          {a.f3, x.flat(w, g.midAutopod * 0.8f, 0.7f)},
          {a.fToe, x.flat(w * 1.05f, g.midAutopod * 0.6f, 0.5f)},
          {a.fTip, x.flat(w * 0.8f, g.midAutopod * 0.35f, 0.2f)}};
}

LimbRings limbRings(const Specimen& s, const LimbSpec& l, const LimbLayout& ly, bool fore, const Layout& L) {
  const bool wing = fore && s.plan == BodyPlan::Bird;
  const bool membrane = fore && l.membrane > 0;
  const glm::vec3* d = ly.dir;
  const LimbGirth& g = l.girth;
  const LimbSections x{l, wing};
  // Out of the trunk: mostly lateral, leaning along the bone.
  const glm::vec3 t0 = glm::normalize(glm::vec3(1, 0, 0) * 0.9f + d[0] * 0.6f);
  RingFrame f0{ly.joint[0] + glm::vec3(g.proximal * 0.12f, 0, 0), t0, perpendicularTowards(t0, wing || membrane ? glm::vec3(0, 0, 1) : L.cranial)};
  LimbRings r;
  const RingFrame fMidU = carried((ly.joint[0] + ly.joint[1]) * 0.5f, d[0], f0.up);
  const RingFrame f1 = carried(ly.joint[1], d[0] + d[1], fMidU.up);
  const RingFrame fMidL = carried((ly.joint[1] + ly.joint[2]) * 0.5f, d[1], f1.up);
  const RingFrame f2 = carried(ly.joint[2], d[1] + d[2], fMidL.up);
  // A wing is broadest across the forearm (the secondaries) and tapers to a pointed hand.
  // A quadruped's thigh leaves the trunk broad from front to back, the buttock and the stifle's
  // fold running into the flank, rather than as a round stalk.
  CrossSection root = circle(g.proximal);
  if (!fore && s.plan == BodyPlan::Quadruped) root.halfHeight *= 1.3f;
  r.upper = {{f0, root}, {fMidU, x.section(g.midUpper, 0.75f)}, {f1, x.section(g.middle, 0.95f)}};
  r.lower = {{f1, x.section(g.middle, 0.95f)}, {fMidL, x.section(g.midLower, 1.0f)}, {f2, x.section(g.distal, 0.95f)}};
  if (membrane) membraneArm(l, r.upper, r.lower);
  // The autopod: across the digits, flattened, ending in a rounded toe or hoof.
  const AutopodFrames a = autopodFrames(l, ly, f2, wing);
  if (l.tip == Tip::Hoof) r.autopod = hoofStations(l, ly, a, x);
  else if (l.separateToes && !wing) r.autopod = padStations(l, ly, a, x);
  else r.autopod = toeStations(l, a, x);
  return r;
}

// A paw with claw lumps (LimbSpec::claw) holds its digits: its rings past the wrist or ankle are
// widened across (along the frame's side) and deepened (along its up) to the outermost vertex of
// its bones between them and their neighbour stations (what the fitting asks of a ring), times
// kPawOverDigits plus kPawSkin (a flat section the bones
// stood out of was widened by the fitting, whose scale spread round the ring blew its sides out). A paw narrower than its digits' spread (a bear's broad
// paw, a crocodile's splayed toes) left the outer claws beside it, their lumps grown from a quad a
// neighbour's claw away, and the fitting's widening folded them.
constexpr float kPawOverDigits = 1.1f;
constexpr float kPawSkin = 0.002f;  // metres of skin beside the outer digit
// The first autopod station the paw's digits widen: the knuckles' (f3; the wrist's ring is a border).
constexpr std::size_t kFirstPawStation = 2;

bool hasClawLumps(const Specimen& s, const LimbSpec& l, bool fore) {
  if (l.claw <= 0 || l.separateToes || skin_detail::isCloven(l) || s.plan == BodyPlan::Bird) return false;
  return !(fore && l.membrane > 0);
}

// The direction across a paw's digits: from the first digit's claw (its last phalanx's centre)
// to the last one's; zero with fewer than two digits.
glm::vec3 acrossDigits(const LimbSpec& l, const std::vector<Bone>& autopodBones) {
  std::vector<glm::vec3> claws;
  for (const DigitSpec& dg : l.digits) {
    if (dg.phalanges.empty() || dg.raise > 0) continue;
    const std::string name = formatBoneName({Side::Left, BoneBase::Phalanx, dg.digit, static_cast<int>(dg.phalanges.size())});
    for (const Bone& b : autopodBones)
      if (b.name == name && !b.mesh.positions.empty()) {
        glm::vec3 c(0);
        for (const glm::vec3& v : b.mesh.positions) c += v;
        claws.push_back(c / static_cast<float>(b.mesh.positions.size()));
      }
  }
  if (claws.size() < 2) return glm::vec3(0);
  return claws.back() - claws.front();
}

// The paw's stations from the knuckles on are turned about their tangents so that their width
// runs across the digits (`across`), the mid-autopod station half way; the wrist's or ankle's
// ring (a border) keeps its frame. A leg's up carried down a sprawling limb tilted a crocodile's
// and a bat's flat feet by 50 degrees, the outer toes above and below the flat section.
void levelPaw(std::vector<Station>& st, const glm::vec3& across) {
  if (glm::length(across) < 1e-6f) return;
  for (std::size_t i = 1; i < st.size(); ++i) {
    RingFrame& f = st[i].frame;
    const glm::vec3 t = glm::normalize(f.tangent);
    glm::vec3 side = across - t * glm::dot(across, t);
    if (glm::length(side) < 1e-6f) continue;
    side = glm::normalize(side);
    const RingBasis was = ringBasis(f);
    if (glm::dot(side, was.side) < 0) side = -side;
    const glm::vec3 up = glm::cross(t, side);
    f.up = i < kFirstPawStation ? perpendicularTowards(t, was.up + up) : up;
  }
}

void pawHoldsDigits(std::vector<Station>& st, const LimbSpec& l, const std::vector<Bone>& autopodBones) {
  levelPaw(st, acrossDigits(l, autopodBones));
  for (std::size_t i = 1; i < st.size(); ++i) {
    const RingBasis basis = ringBasis(st[i].frame);
    const float before = glm::length(st[i].frame.centre - st[i - 1].frame.centre);
    const float after = i + 1 < st.size() ? glm::length(st[i + 1].frame.centre - st[i].frame.centre) : before;
    float across = 0, upDown = 0;
    for (const Bone& b : autopodBones) {
      for (const glm::vec3& v : b.mesh.positions) {
        const glm::vec3 q = v - st[i].frame.centre;
        const float along = glm::dot(q, basis.tangent);
        if (along < -before || along > after) continue;
        across = std::max(across, std::fabs(glm::dot(q, basis.side)));
        upDown = std::max(upDown, std::fabs(glm::dot(q, basis.up) - st[i].section.offset));
      }
    }
    st[i].section.halfWidth = std::max(st[i].section.halfWidth, across * kPawOverDigits + kPawSkin);
    st[i].section.halfHeight = std::max(st[i].section.halfHeight, upDown * kPawOverDigits + kPawSkin);
  }
}

// A solid hoof's sole ring lies this far (metres) under its lowest bone vertex (the coffin bone's
// sole), so the sole's cap closes flat under it: a sole ring above the bone's bottom left the
// fitting to push the cap out into a dome, and the hoof read as a blob on a point.
constexpr float kSoleUnderBone = 0.002f;

void soleUnderBones(std::vector<Station>& st, const std::vector<Bone>& autopodBones) {
  float lowest = st.back().frame.centre.y;
  for (const Bone& b : autopodBones)
    for (const glm::vec3& v : b.mesh.positions) lowest = std::min(lowest, v.y - kSoleUnderBone);
  st.back().frame.centre.y = lowest;
}

// A limb joint's skin ring is a border, which the fitting may not widen: a ring narrower than the
// bone heads at the joint left the rings beside it widened and itself a groove, and the limb read
// as beads on a pole. Each joint ring is made at least this much wider than the widest bone
// vertex near its plane (a 12-gon's edge midpoints lie at 0.97 of its radius), plus kJointSkin.
constexpr float kJointRingOverBone = 1.1f;
constexpr float kJointSkin = 0.0015f;  // metres of skin over the bone at a joint, as the fitting keeps
// Bone vertices within this share of the ring's girth of its plane count as the joint's.
constexpr float kJointSlabOfGirth = 0.5f;

// The girth a joint ring needs to hold the bones of `slots` (both parts meeting there) within a
// slab about the plane through `centre` normal to `tangent`.
float girthForBones(const SlotBones& bones, std::initializer_list<Slot> slots, const glm::vec3& centre,
                    const glm::vec3& tangent, float girth) {
  const glm::vec3 t = glm::normalize(tangent);
  float radius = 0;
  for (Slot sl : slots)
    for (const Bone& b : bones[static_cast<int>(sl)])
      for (const glm::vec3& p : b.mesh.positions) {
        const glm::vec3 q = p - centre;
        const float along = glm::dot(q, t);
        if (std::fabs(along) > kJointSlabOfGirth * girth) continue;
        radius = std::max(radius, glm::length(q - t * along));
      }
  return std::max(girth, 2 * (radius * kJointRingOverBone + kJointSkin));
}

// The limb's girths with its elbow or knee and wrist or ankle rings wide enough for their bones
// (a bird's wing keeps its own: its rings are shaped by the chord).
LimbSpec withJointGirths(const Specimen& s, LimbSpec l, const LimbLayout& ly, bool fore, const SlotBones& bones) {
  if (fore && s.plan == BodyPlan::Bird) return l;
  const Slot upper = fore ? Slot::LtUpperArm : Slot::LtThigh, lower = fore ? Slot::LtForearm : Slot::LtLowerLeg;
  const Slot autopod = fore ? Slot::LtManus : Slot::LtPes;
  l.girth.middle = girthForBones(bones, {upper, lower}, ly.joint[1], ly.dir[0] + ly.dir[1], l.girth.middle);
  l.girth.distal = girthForBones(bones, {lower, autopod}, ly.joint[2], ly.dir[1] + ly.dir[2], l.girth.distal);
  return l;
}

// ----- trunk --------------------------------------------------------------------------------

Station trunkStation(const Specimen& s, const Layout& L, const glm::vec3& spinePoint) {
  const glm::vec3 fr = L.trunkFront, re = L.trunkRear;
  const float at = std::clamp(glm::dot(spinePoint - fr, re - fr) / glm::dot(re - fr, re - fr), 0.0f, 1.0f);
  const float w = girthAt(s.trunk, at, &GirthStation::width);
  const float dep = girthAt(s.trunk, at, &GirthStation::depth);
  const float above = girthAt(s.trunk, at, &GirthStation::above);
  Station st;
  st.frame = {spinePoint + L.dorsal * (above - dep / 2), L.cranial, L.dorsal};
  st.section.halfWidth = w / 2;
  st.section.halfHeight = dep / 2;
  st.section.exponent = 2.3f;
  return st;
}

// Picks the a x b cap patch, centred across, whose centre lies nearest the socket's centre.
std::pair<int, int> capPatch(const QuadMesh& m, const Cap& cap, int a, int b, const glm::vec3& target) {
  const int i0 = (cap.n - a) / 2;
  int bestJ = 0;
  float best = 1e30f;
  for (int j0 = 0; j0 + b <= cap.n; ++j0) {
    glm::vec3 c(0);
    int n = 0;
    for (int i = i0; i <= i0 + a; ++i)
      for (int j = j0; j <= j0 + b; ++j, ++n) c += m.positions[cap.at(i, j)];
    const float d = glm::length(c / static_cast<float>(n) - target);
    if (d < best) {
      best = d;
      bestJ = j0;
    }
  }
  return {i0, bestJ};
}

// The two limb sockets of a trunk part (chest: upper arms; abdomen: thighs): 3 x 3 holes cut in
// the tube's sides from ring `ring0`, the left shaped onto the limb's first ring, the left half
// copied onto the right (pairing taken while the part was still symmetric) so the part stays an
// exact mirror image of itself, and the centre hole (neck or tail) put back on its ring after.
// A limb socket's hole is pulled open onto the limb's root, several trunk quads wider than the
// hole: the trunk's vertices this many edges around it follow (two folded quads beside the
// crocodile's thigh with the kit's default of two, on a 40-vertex trunk).
constexpr int kLimbSocketRelaxHops = 4;
constexpr int kLimbSocketRelaxIterations = 80;  // diffusion over the wider band reaches its edge
struct LimbSockets {
  VertexLoop left, right;
  SocketOptions leftSocket;
  RingFrame rightFrame;
};
LimbSockets addLimbSockets(Builder& b, const Tube& t, int ring0, const Station& limbStart, const MirrorPairing& pairing,
                           const VertexLoop& centreHole, const SocketOptions& centre) {
  LimbSockets ls;
  // Columns from the side (ring vertex K/4) downwards, and their mirror image.
  const int k = t.ringSize(), w = socketSide();
  const int col = k / 4;
  ls.left = cutTubeHole(b.mesh, t, ring0, w, col, w);
  ls.right = cutTubeHole(b.mesh, t, ring0, w, k - col - w, w);
  ls.leftSocket.frame = limbStart.frame;
  ls.leftSocket.section = limbStart.section;
  ls.leftSocket.relaxHops = kLimbSocketRelaxHops;
  ls.leftSocket.relaxIterations = kLimbSocketRelaxIterations;
  shapeSocket(b.mesh, ls.left, ls.leftSocket);
  ls.rightFrame = mirrorFrame(ls.leftSocket.frame);
  mirrorLeftHalf(b.mesh, pairing);
  ls.right = mirrorLoop(pairing, ls.left);
  placeRing(b.mesh, ls.left, ls.leftSocket.frame, ls.leftSocket.section);
  for (std::size_t k = 0; k < ls.left.size(); ++k)
    b.mesh.positions[ls.right[k]] = mirrorPoint(b.mesh.positions[ls.left[k]]);
  placeRing(b.mesh, centreHole, centre.frame, centre.section);
  return ls;
}

void finish(Builder& b, PartSkin& out) {
  const auto remap = dropUnusedVertices(b.mesh);
  for (Cut& c : b.cuts) remapLoop(remap, c.loop);
  remapLoop(remap, b.shaped);
  b.shaped.erase(std::remove(b.shaped.begin(), b.shaped.end(), kDropped), b.shaped.end());
  for (FitRing& f : b.fit) {
    remapLoop(remap, f.loop);
    f.loop.erase(std::remove(f.loop.begin(), f.loop.end(), kDropped), f.loop.end());
  }
  out.mesh = b.mesh;
}

// What every part's skin is laid out from: the specimen, the skeleton's layout, the limbs' rings
// and the frames of the rings two parts share (the chest-abdomen border at the thoracolumbar
// junction, the neck's base and top, the tail's socket); one Builder per slot.
struct SkinPlan {
  const Specimen& s;
  const Layout& L;
  SlotBones& bones;
  std::array<Builder, kSlotCount> B{};
  LimbRings fore, hind;
  glm::vec3 tl{0};
  Station border;
  RingFrame neckBase, headRing, tailRing;
  RingSpacing spacing;  // the tubes': their edges, or towards the trunk's edge at the border
  SkinPlan(const Specimen& specimen, const Layout& layout, SlotBones& slotBones)
      : s(specimen), L(layout), bones(slotBones) {}
  Builder& at(Slot sl) { return B[static_cast<int>(sl)]; }
};

// The neck's rings sit this share of their diameters dorsal of the vertebrae (the crest's
// muscles and the nuchal ligament over them).
constexpr float kNeckRise = 0.1f;

SkinPlan planSkins(const Specimen& s, const Layout& L, SlotBones& bones) {
  SkinPlan p(s, L, bones);
  p.fore = limbRings(s, withJointGirths(s, s.fore, L.fore, true, bones), L.fore, true, L);
  if (s.fore.membrane > 0) p.fore.autopod = skin_detail::membraneHand(s.fore, p.fore.lower.back(), bones[static_cast<int>(Slot::LtManus)]);
  p.hind = limbRings(s, withJointGirths(s, s.hind, L.hind, false, bones), L.hind, false, L);
  if (hasClawLumps(s, s.fore, true)) pawHoldsDigits(p.fore.autopod, s.fore, bones[static_cast<int>(Slot::LtManus)]);
  if (hasClawLumps(s, s.hind, false)) pawHoldsDigits(p.hind.autopod, s.hind, bones[static_cast<int>(Slot::LtPes)]);
  if (s.fore.tip == Tip::Hoof && !skin_detail::isCloven(s.fore)) soleUnderBones(p.fore.autopod, bones[static_cast<int>(Slot::LtManus)]);
  if (s.hind.tip == Tip::Hoof && !skin_detail::isCloven(s.hind)) soleUnderBones(p.hind.autopod, bones[static_cast<int>(Slot::LtPes)]);
  // Spine-line points: the chest-abdomen cut at the thoracolumbar junction.
  p.tl = L.thoracolumbar;
  p.border = trunkStation(s, L, p.tl);
  p.spacing.bodyEdge = perimeter(p.border.section) / static_cast<float>(trunkRingSize());
  // Neck rings.
  const float rise = kNeckRise;
  const glm::vec3 neckUp = glm::cross(L.neckDir, glm::vec3(1, 0, 0));
  p.neckBase = {L.neckCut + neckUp * (s.neckTail.neckBase * rise), L.neckDir, neckUp};
  const glm::vec3 headT = L.headCutDir;
  const glm::vec3 headUp = perpendicularTowards(headT, glm::cross(headT, glm::vec3(1, 0, 0)));
  p.headRing = {L.atlas + headUp * (s.neckTail.neckTop * rise), headT, headUp};
  // Tail socket.
  p.tailRing = {L.tailCut, L.tailCutDir, perpendicularTowards(L.tailCutDir, L.dorsal)};
  return p;
}

// The trunk's rings lie as far apart as the edges around them (1.2 and 1.4 folded quads beside
// the bull's, horse's and lion's sockets, whose 4 x 4 holes then open further onto the limbs;
// 0.78 folded quads beside the bull's, eagle's, lion's and T. rex's sockets too).
constexpr float kTrunkRingSpacingOfEdge = 1.0f;
// At least this many rings per trunk part: a socket's rows and a ring either side of them.
constexpr int kMinTrunkRingsBesideSocket = 2;

// How many rings the trunk has from the thoracolumbar border to `end`: spaced by
// kTrunkRingSpacingOfEdge edges of the rings at either end.
int trunkRingCount(const SkinPlan& p, const glm::vec3& end) {
  const Station e = trunkStation(p.s, p.L, end);
  const float edge = 0.5f * (perimeter(p.border.section) + perimeter(e.section)) / static_cast<float>(trunkRingSize());
  const float len = glm::length(end - p.tl);
  const int spans = static_cast<int>(std::ceil(len / std::max(edge * kTrunkRingSpacingOfEdge, 1e-6f)));
  return std::max(spans + 1, socketSide() + kMinTrunkRingsBesideSocket + 1);
}

// Away from its limbs' sockets a trunk's rings lie this share of kTrunkRingSpacingOfEdge apart
// (a stocky trunk, a bear's, has too few quads for issue 12's 4,000); the socket's band and
// kSocketMarginSpans either side keep kTrunkRingSpacingOfEdge, as closer rings there fold quads
// beside the socket and over the pelvis (0.85 everywhere: the bat's chest, the dog's, crocodile's
// and eagle's abdomens). With two spans either side kept, 0.75 left a lip at the cat's and the
// lion's croup and 0.7 folded the dog's abdomen; with four, 0.65 left the cat's lip again.
constexpr float kTrunkRingsAwayFromSocket = 0.75f;
// The socket's shaping reaches kLimbSocketRelaxHops edges round its hole: so many spans either
// side of its band keep their spacing.
constexpr int kSocketMarginSpans = kLimbSocketRelaxHops;

int socketRing(const std::vector<Station>& st, const glm::vec3& joint, const glm::vec3& cranial, int first);

// The first ring a trunk part's limb socket band may start on: a bird's femur leans its thigh's
// ring forwards, and shaping the socket onto it folds a band of fewer than three rows against the
// chest's border ring (the eagle's abdomen).
int firstSocketRing(const Specimen& s, bool chest) { return !chest && s.plan == BodyPlan::Bird ? 3 : 1; }

// Trunk stations at shares `u` (0 .. 1) of the spine line from the thoracolumbar border (exactly
// the shared border ring) to `end`.
std::vector<Station> trunkStationsAt(const SkinPlan& p, const glm::vec3& end, const std::vector<float>& u) {
  std::vector<Station> st;
  for (float x : u) st.push_back(trunkStation(p.s, p.L, p.tl + (end - p.tl) * x));
  st.front() = p.border;
  return st;
}

// The trunk's stations from the thoracolumbar border to `end` (the chest's front or the
// abdomen's rear), `rings` of them evenly along the spine line, then those before and after the
// band round its limbs' socket respaced kTrunkRingsAwayFromSocket closer; the band stays where
// socketRing finds it (else the even stations are kept).
std::vector<Station> trunkStations(const SkinPlan& p, const glm::vec3& end, int rings) {
  std::vector<float> u;
  for (int i = 0; i < rings; ++i) u.push_back(static_cast<float>(i) / static_cast<float>(rings - 1));
  const std::vector<Station> even = trunkStationsAt(p, end, u);
  const bool chest = end == p.L.trunkFront;
  const glm::vec3 joint = chest ? p.L.fore.joint[0] : p.L.hind.joint[0];
  const int first = firstSocketRing(p.s, chest);
  const int r0 = socketRing(even, joint, p.L.cranial, first);
  const int lo = std::max(0, r0 - kSocketMarginSpans), hi = std::min(rings - 1, r0 + socketSide() + kSocketMarginSpans);
  std::vector<float> v{0.0f};
  auto respace = [&](int a, int b, float share) {  // u[a] .. u[b] in spans `share` as long; how many
    const int n = std::max(b - a, static_cast<int>(std::lround(static_cast<float>(b - a) / share)));
    const float ua = u[static_cast<std::size_t>(a)], ub = u[static_cast<std::size_t>(b)];
    for (int k = 1; k <= n; ++k) v.push_back(ua + (ub - ua) * static_cast<float>(k) / static_cast<float>(n));
    return n;
  };
  // A bird's abdomen keeps its rings before the socket too (firstSocketRing: they folded there).
  const int before = respace(0, lo, first > 1 ? 1.0f : kTrunkRingsAwayFromSocket);
  for (int i = lo + 1; i <= hi; ++i) v.push_back(u[static_cast<std::size_t>(i)]);
  respace(hi, rings - 1, kTrunkRingsAwayFromSocket);
  if (v.size() == u.size()) return even;
  std::vector<Station> st = trunkStationsAt(p, end, v);
  return socketRing(st, joint, p.L.cranial, first) == r0 + before - lo ? st : even;
}

// The first ring of the socket band (socketSide() spans) whose middle lies nearest `joint`
// along the trunk, from ring `first` on; the band may end on the trunk's last ring.
int socketRing(const std::vector<Station>& st, const glm::vec3& joint, const glm::vec3& cranial, int first) {
  const int rings = static_cast<int>(st.size()), rows = socketSide();
  int ring0 = std::min(first, rings - 1 - rows);
  float bestD = 1e30f;
  for (int r = ring0; r + rows < rings; ++r) {
    const glm::vec3 mid = (st[static_cast<std::size_t>(r)].frame.centre + st[static_cast<std::size_t>(r + rows)].frame.centre) * 0.5f;
    const float dd = std::fabs(glm::dot(mid - joint, cranial));
    if (dd < bestD) {
      bestD = dd;
      ring0 = r;
    }
  }
  return ring0;
}

// The chest: a tube from the thoracolumbar border to the withers, closed by a cap that holds
// the neck's socket, with the forelimbs' sockets on its sides.
void chestSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  const Station& border = p.border;
  const RingFrame& neckBase = p.neckBase;
  const LimbRings& fore = p.fore;
  Builder& b = p.at(Slot::Chest);
  std::vector<Station> st = trunkStations(p, L.trunkFront, trunkRingCount(p, L.trunkFront));
  Tube t = tube(b, st, trunkRingSize());
  addCut(b, Slot::Abdomen, t.rings.front(), border.frame, -1, border.section.halfWidth);
  Cap cap = addCap(b.mesh, t.rings.back(), {std::max(s.fore.girth.proximal * 0.2f, 0.01f)});
  const MirrorPairing pairing = pairMirrorVertices(b.mesh, 1e-4f);
  const int hole = neckRingSize() / 4;
  const auto [i0, j0] = capPatch(b.mesh, cap, hole, hole, neckBase.centre);
  VertexLoop neckHole = cutCapHole(b.mesh, cap, i0, j0, hole, hole);
  SocketOptions so;
  so.frame = neckBase;
  so.section = circle(s.neckTail.neckBase);
  shapeSocket(b.mesh, neckHole, so);
  addCut(b, Slot::Neck, neckHole, neckBase, 1, so.section.halfWidth);
  const LimbSockets ls = addLimbSockets(b, t, socketRing(st, L.fore.joint[0], L.cranial, 1), fore.upper.front(), pairing, neckHole, so);
  addCut(b, Slot::LtUpperArm, ls.left, ls.leftSocket.frame, 1, ls.leftSocket.section.halfWidth);
  addCut(b, Slot::RtUpperArm, ls.right, ls.rightFrame, 1, ls.leftSocket.section.halfWidth);
}

// The abdomen: a tube from the thoracolumbar border to the rump, closed by a cap that holds the
// tail's socket, with the thighs' sockets on its sides over the hip joints.
void abdomenSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  const Station& border = p.border;
  const RingFrame& tailRing = p.tailRing;
  const LimbRings& hind = p.hind;
  Builder& b = p.at(Slot::Abdomen);
  std::vector<Station> st = trunkStations(p, L.trunkRear, trunkRingCount(p, L.trunkRear));
  Tube t = tube(b, st, trunkRingSize());
  addCut(b, Slot::Chest, t.rings.front(), border.frame, 1, border.section.halfWidth);
  Cap cap = addCap(b.mesh, t.rings.back(), {std::max(s.hind.girth.proximal * (s.plan == BodyPlan::Biped ? 0.3f : 0.15f), 0.01f)});
  const MirrorPairing pairing = pairMirrorVertices(b.mesh, 1e-4f);
  const int hole = tailRingSize() / 4;
  const auto [i0, j0] = capPatch(b.mesh, cap, hole, hole, tailRing.centre);
  VertexLoop tailHole = cutCapHole(b.mesh, cap, i0, j0, hole, hole);
  SocketOptions so;
  so.frame = tailRing;
  so.section = circle(s.neckTail.tailBase);
  so.relaxHops = kLimbSocketRelaxHops;  // a 2 x 2 hole in a 10 x 10 cap opens onto the tail's base
  so.relaxIterations = kLimbSocketRelaxIterations;
  shapeSocket(b.mesh, tailHole, so);
  // Thigh sockets on the sides, over the hip joints, a band of quads behind the chest's ring.
  const int ring0 = socketRing(st, L.hind.joint[0], L.cranial, firstSocketRing(s, false));
  const LimbSockets ls = addLimbSockets(b, t, ring0, hind.upper.front(), pairing, tailHole, so);
  addCut(b, Slot::Tail, tailHole, tailRing, 1, so.section.halfWidth);
  addCut(b, Slot::LtThigh, ls.left, ls.leftSocket.frame, 1, ls.leftSocket.section.halfWidth);
  addCut(b, Slot::RtThigh, ls.right, ls.rightFrame, 1, ls.leftSocket.section.halfWidth);
}

// The neck: a tube from the chest's socket to the head's ring, blending towards the head ring's
// section, with a mane or a dewlap where the specimen has one.
// The neck's stations between its base and the head ring (the ring spacing then refines them);
// its sections are this much taller than round (a neck is deeper than wide, with its muscles
// over the cervicals and the throat below).
constexpr int kNeckInnerStations = 3;
constexpr float kNeckDepthOverWidth = 1.1f;

void neckSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  const RingFrame& neckBase = p.neckBase;
  const RingFrame& headRing = p.headRing;
  Builder& b = p.at(Slot::Neck);
  std::vector<Station> st;
  st.push_back({neckBase, circle(s.neckTail.neckBase)});
  const int inner = kNeckInnerStations;
  RingFrame prev = neckBase;
  const CrossSection top = headRingSection(s, L, headRing);
  for (int i = 1; i <= inner; ++i) {
    const float u = static_cast<float>(i) / (inner + 1);
    const glm::vec3 c = neckBase.centre + (headRing.centre - neckBase.centre) * u;
    prev = carried(c, L.neckDir, prev.up);
    CrossSection cs = circle(lerp(s.neckTail.neckBase, s.neckTail.neckTop, u));
    if (top.halfHeight > top.halfWidth) {  // blend towards a widened head ring
      cs.halfHeight = lerp(s.neckTail.neckBase / 2, top.halfHeight, u);
      cs.offset = top.offset * u;
    }
    cs.halfHeight *= kNeckDepthOverWidth;
    cs = skin_detail::withMane(cs, s.head.mane, skin_detail::maneShareAlongNeck(u));
    cs = skin_detail::withDewlap(cs, s.neckTail.dewlap, u);
    st.push_back({prev, cs});
  }
  st.push_back({headRing, top});
  st = refined(st, neckRingSize(), p.spacing);
  Tube t = tube(b, st, neckRingSize());
  addCut(b, Slot::Chest, t.rings.front(), neckBase, -1, st.front().section.halfWidth);
  addCut(b, Slot::Head, t.rings.back(), headRing, 1, st.back().section.halfWidth);
}

// A head carried on top of the neck (a human's, its condyles under the middle of the cranium):
// the skin rises from the neck as an upright tube round the whole skull, closed by the crown;
// the face is the tube's front. Its rings, at these shares of the cranium's height above the
// skull's middle: the chin, the mouth, the eyes and cheekbones, the cranium's equator, the
// vault, and the crown's dome over it.
constexpr float kChinLevel = -0.52f, kMouthLevel = -0.35f, kEyeLevel = -0.05f, kEquatorLevel = 0.1f;
// The vault's ring above the equator (this share of its size) keeps the forehead upright; the
// crown's dome closes it.
constexpr float kVaultLevel = 0.3f, kVaultOfCranium = 0.85f;
constexpr float kCrownHeight = 0.25f;
// The chin is this share of the jaw's width; the face's rings reach forwards of the skull's middle
// (shares of its half length: the face stands in front of the braincase).
constexpr float kChinOfJaw = 0.85f;
// The chin's ring stands well forward of the skull's middle, its back over the nape (deeper
// and further back, it made a shelf behind the neck's top, level with it).
constexpr float kChinFrontBack = 0.7f, kChinForward = 0.3f;
constexpr float kMouthFrontBack = 0.75f, kMouthForward = 0.3f;
constexpr float kEyeForward = 0.05f, kEquatorForward = 0.04f;
constexpr float kHeadExponent = 2.2f;

// The lower face drawn in towards the chin: the chin's ring narrows to kChinTaper of its width
// at its front and the mouth's to kMouthTaper (the jaw's horseshoe seen from below), the rings
// between them and the neck's border and the eyes blending; the back of each ring keeps its
// width. As wide at the front as at the cheeks, the face sat on the neck as a box.
constexpr float kChinTaper = 0.6f, kMouthTaper = 0.8f;

float jawTaperAt(int ring, const skin_detail::UprightFace& f) {
  const float r = static_cast<float>(ring);
  if (ring <= f.chin) return lerp(1.0f, kChinTaper, r / static_cast<float>(std::max(f.chin, 1)));
  if (ring <= f.mouth) return lerp(kChinTaper, kMouthTaper, (r - f.chin) / static_cast<float>(std::max(f.mouth - f.chin, 1)));
  if (ring <= f.eyes) return lerp(kMouthTaper, 1.0f, (r - f.mouth) / static_cast<float>(std::max(f.eyes - f.mouth, 1)));
  return 1.0f;
}

// Each ring of the upright head below the eyes narrowed across towards its front (the ring's
// vertices furthest forward along the skull by the whole taper, the back not at all).
void drawInJaw(QuadMesh& m, const Tube& t, const std::vector<Station>& st, const Layout& L, const skin_detail::UprightFace& f) {
  for (int r = 1; r < f.eyes; ++r) {
    const float taper = jawTaperAt(r, f);
    const VertexLoop& ring = t.rings[static_cast<std::size_t>(r)];
    const glm::vec3 c = st[static_cast<std::size_t>(r)].frame.centre;
    float front = 1e-6f;
    for (std::uint32_t v : ring) front = std::max(front, glm::dot(m.positions[v] - c, L.skullAxis));
    for (std::uint32_t v : ring) {
      const float fwd = std::clamp(glm::dot(m.positions[v] - c, L.skullAxis) / front, 0.0f, 1.0f);
      const float k = lerp(1.0f, taper, fwd * fwd * (3 - 2 * fwd));
      m.positions[v].x = c.x + (m.positions[v].x - c.x) * k;
    }
  }
}

// A section `halfWidth` wide and `frontBack` deep, shifted `forward` metres towards the face.
CrossSection faceSection(const RingFrame& f, const Layout& L, float halfWidth, float frontBack, float forward) {
  CrossSection c;
  c.halfWidth = halfWidth;
  c.halfHeight = frontBack;
  c.exponent = kHeadExponent;
  c.offset = glm::dot(ringBasis(f).up, L.skullAxis) >= 0 ? forward : -forward;
  return c;
}

void uprightHeadSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  Builder& b = p.at(Slot::Head);
  const HeadSpec& h = s.head;
  const float m = h.margin;
  const glm::vec3 mid = L.skullRear + L.skullAxis * (0.5f * h.length);
  const float halfLength = 0.5f * h.length + m, H = h.craniumHeight;
  const float jawW = std::max(h.snoutWidth, 0.8f * h.craniumWidth) / 2 + m;
  const float cheekW = (h.zygomatic > 0 ? h.zygomatic : h.craniumWidth) / 2 + m;
  std::vector<Station> st{{p.headRing, headRingSection(s, L, p.headRing)}};
  RingFrame prev = p.headRing;
  auto add = [&](float level, float halfWidth, float frontBack, float forward) {
    prev = carried(mid + L.skullUp * (level * H), L.skullUp, prev.up);
    st.push_back({prev, faceSection(prev, L, halfWidth, frontBack, forward)});
  };
  add(kChinLevel, kChinOfJaw * jawW, kChinFrontBack * halfLength, kChinForward * halfLength);
  add(kMouthLevel, jawW, kMouthFrontBack * halfLength, kMouthForward * halfLength);
  add(kEyeLevel, cheekW, halfLength, kEyeForward * halfLength);
  add(kEquatorLevel, h.craniumWidth / 2 + m, halfLength, kEquatorForward * halfLength);
  add(kVaultLevel, kVaultOfCranium * (h.craniumWidth / 2 + m), kVaultOfCranium * halfLength, 0);
  std::vector<int> kept;
  // The face's rings as far apart as the edges round them (the body's longer edges left a face
  // of three rows).
  st = refined(st, neckRingSize(), RingSpacing{kRingSpacingOfEdge, 0}, -1, &kept);
  Tube t = tube(b, st, neckRingSize());
  addCut(b, Slot::Neck, t.rings.front(), p.headRing, -1, st.front().section.halfWidth);
  const Cap crown = addCap(b.mesh, t.rings.back(), {kCrownHeight * H + m});
  skin_detail::UprightFace face{kept[1], kept[2], kept[3], mid};
  drawInJaw(b.mesh, t, st, L, face);
  skin_detail::uprightHeadFeatures(b, t, crown, st, h, L, face);
  if (h.nose > 0) {
    // The nose: the two front columns of the face from above the mouth to the eyes, either side
    // of the midline vertex furthest forward, lifted forwards and down.
    const int from = std::min(kept[2] + 1, kept[3] - 1);
    const VertexLoop& ring = t.rings[static_cast<std::size_t>(from)];
    const int n = static_cast<int>(ring.size());
    int front = 0;
    for (int k = 1; k < n; ++k)
      if (glm::dot(b.mesh.positions[ring[static_cast<std::size_t>(k)]], L.skullAxis) >
          glm::dot(b.mesh.positions[ring[static_cast<std::size_t>(front)]], L.skullAxis))
        front = k;
    ExtrudeOptions e;
    e.direction = glm::normalize(L.skullAxis - L.skullUp * 0.35f);
    e.distance = h.nose;
    e.scale = 0.45f;
    e.shift = -L.skullUp * (h.nose * 0.4f);
    extrudePatch(b.mesh, tubeFaces(b.mesh, t, from, kept[3] - from, (front + n - 1) % n, 2), e);
  }
  if (h.earLength > 0) skin_detail::uprightEars(b, t, st, h, L, face);
}

// Where on the head tube a lump grows: ring spans [ring, ring + spans), columns [col, col + cols)
// on the left and their mirror image.
struct TubePatch {
  int ring, spans, col, cols;
};

// A small extrusion on the cranium, and its mirror: an ear or a straight horn, `len` long,
// tapering to a point or, for a round ear, to a blunt top in two steps.
void cranialLump(Builder& b, const Tube& t, const Layout& L, const TubePatch& at, float len, float widthScale,
                 const glm::vec3& dir, float pitchBack, float round) {
  const int col = at.col;
  for (int c2 : {col, t.ringSize() - col - at.cols}) {
    const auto faces = tubeFaces(b.mesh, t, at.ring, at.spans, c2, at.cols);
    glm::vec3 d = dir;
    if (c2 != col) d.x = -d.x;
    ExtrudeOptions e;
    e.direction = glm::normalize(d);
    e.distance = len * 0.55f;
    e.scale = widthScale;
    ExtrudeResult r = extrudePatch(b.mesh, faces, e);
    // Tapering to a point (a triangular ear, a pointed horn) or, for a round ear, to a
    // blunt top in two steps.
    e.distance = len * 0.45f * (1 - 0.55f * round);
    e.scale = 0.2f + 0.6f * round;
    e.shift = -L.skullAxis * (len * pitchBack);
    extrudePatch(b.mesh, faces, e);
    if (round > 0) {
      e.distance = len * 0.2f * round;
      e.scale = 0.45f;
      e.shift = glm::vec3(0);
      extrudePatch(b.mesh, faces, e);
    }
    (void)r;
  }
}

// Ears: cupped blades (skin_head.cpp) out of one ring span of the cranium this far along it,
// kEarColumns columns centred kEarAngle degrees round from the top (kEarBesideHorns under a horn's
// root: a bull's ears stand out sideways), growing up and out (the x lean) and pitched back by
// HeadSpec::earPitch, their tips swept back by kEarSweep of their length, their cups facing the
// way the body faces (not down a pitched skull's axis) and out (kEarCupOut).
constexpr float kEarAtOfCranium = 0.62f;
constexpr int kEarColumns = 3;
constexpr float kEarAngle = 50, kEarBesideHorns = 80;
constexpr float kEarLean = 0.45f, kEarSweep = 0.15f, kEarCupOut = 1.0f;

void longHeadEars(Builder& b, const Tube& t, const std::vector<Station>& st, const HeadSpec& h, const Layout& L) {
  const int ring = skin_detail::headRingNear(st, L, h, kEarAtOfCranium * h.cranium);
  const int n = t.ringSize();
  const float angle = h.hornLength > 0 ? kEarBesideHorns : kEarAngle;
  const int col = std::clamp(static_cast<int>(std::lround(angle / 360.0f * static_cast<float>(n) - 0.5f * kEarColumns)), 1,
                             n / 2 - kEarColumns - 1);
  const int r = std::min(ring, static_cast<int>(t.rings.size()) - 2);
  const std::vector<std::uint32_t> left = tubeFaces(b.mesh, t, r, 1, col, kEarColumns);
  const std::vector<std::uint32_t> right = tubeFaces(b.mesh, t, r, 1, n - col - kEarColumns, kEarColumns);
  const float pitch = h.earPitch * 3.14159265f / 180.0f;
  skin_detail::EarBlade e;
  e.dir = L.skullUp * std::cos(pitch) + glm::vec3(kEarLean, 0, 0) - L.skullAxis * std::sin(pitch);
  e.front = L.cranial + glm::vec3(kEarCupOut, 0, 0);
  e.across = glm::cross(e.front, e.dir);
  e.sweep = -L.skullAxis * (kEarSweep * h.earLength);
  e.length = h.earLength;
  e.width = h.earWidth;
  e.round = h.earRound;
  skin_detail::cuppedEar(b, left, e);
  auto mirror = [](glm::vec3 v) { return glm::vec3(-v.x, v.y, v.z); };
  e.dir = mirror(e.dir);
  e.across = mirror(e.across);
  e.front = mirror(e.front);
  e.sweep = mirror(e.sweep);
  skin_detail::cuppedEar(b, right, e);
}

// Where on the skull the horns grow (fractions of the cranium): a curved horn (a bull's) from the
// back of the cranium, straight ones (ossicones) over its front, a patch of 2 x 2 quads each
// (ossicones grown from the orbits to the muzzle's base were blades along the face).
constexpr float kCurvedHornAtOfCranium = 0.55f;
constexpr float kStraightHornAtOfCranium = 0.8f;
constexpr int kStraightHornSpans = 2, kStraightHornColumns = 2;

constexpr float kBeakRingSpacingOfEdge = 1.5f;

// A head carried in front of the neck: rings along the skull laid on its masses (skin_head.cpp),
// the face capped, its features, a nose, ears and horns lifted out of it.
void longHeadSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  const RingFrame& headRing = p.headRing;
  Builder& b = p.at(Slot::Head);
  const HeadSpec& h = s.head;
  std::vector<Station> st{{headRing, headRingSection(s, L, headRing)}};
  for (const Station& x : skin_detail::longHeadStations(h, L, headRing)) st.push_back(x);
  // A mane covers the back of the cranium and ends in a ruff before the eyes.
  st[1].section = skin_detail::withMane(st[1].section, h.mane, kManeOverCranium);
  std::vector<int> kept;
  // A beak's rings kBeakRingSpacingOfEdge of the edges round them apart: spaced towards the body's
  // longer edges, its narrow ridge's quads came out long (the eagle's aspect p90 past 2.6).
  st = refined(st, neckRingSize(), h.hook > 0 ? RingSpacing{kBeakRingSpacingOfEdge, 0} : p.spacing, -1, &kept);
  Tube t = tube(b, st, neckRingSize());
  skin_detail::shapeLongHead(b, t, st, h, L, kept[1], kManeOverCranium);
  addCut(b, Slot::Neck, t.rings.front(), headRing, -1, st.front().section.halfWidth);
  const Cap face = addCap(b.mesh, t.rings.back(), {st.back().section.halfHeight * 0.6f});
  skin_detail::longHeadFeatures(b.mesh, t, face, st, h, L);
  if (h.nose > 0) {
    // A wedge out of the middle of the face, a little below the skull axis, tapering forwards
    // and down. The patch is centred across, so the head stays its own mirror image.
    const glm::vec3 target = st.back().frame.centre - L.skullUp * (st.back().section.halfHeight * 0.25f);
    const auto [i0, j0] = capPatch(b.mesh, face, 2, 1, target);
    ExtrudeOptions e;
    e.direction = glm::normalize(L.skullAxis - L.skullUp * 0.35f);
    e.distance = h.nose;
    e.scale = 0.45f;
    e.shift = -L.skullUp * (h.nose * 0.4f);
    extrudePatch(b.mesh, capFaces(b.mesh, face, i0, j0, 2, 1), e);
  }
  if (h.earLength > 0) longHeadEars(b, t, st, h, L);
  if (h.hornLength > 0 && h.hornCurve > 0)
    skin_detail::curvedHorns(b, t, skin_detail::headRingNear(st, L, h, kCurvedHornAtOfCranium * h.cranium), kCurvedHornColumn, h,
                             glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
  else if (h.hornLength > 0) {
    const int at = std::min(skin_detail::headRingNear(st, L, h, kStraightHornAtOfCranium * h.cranium),
                            static_cast<int>(t.rings.size()) - 1 - kStraightHornSpans);
    cranialLump(b, t, L, {at, kStraightHornSpans, kHornColumn, kStraightHornColumns}, h.hornLength, 0.6f,
                L.skullUp + glm::vec3(0.15f, 0, 0) - L.skullAxis * 0.3f, 0.05f, 0.0f);
  }
}

// The tail: rings along the caudal vertebrae's path, fanned or tufted, capped at the tip.
void tailSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  const Layout& L = p.L;
  const RingFrame& tailRing = p.tailRing;
  Builder& b = p.at(Slot::Tail);
  std::vector<Station> st;
  st.push_back({tailRing, circle(s.neckTail.tailBase)});
  const int n = static_cast<int>(L.tail.size()) - 1;
  const int rings = std::min(std::max(n / 2, 3), 10);
  RingFrame prev = tailRing;
  for (int i = 1; i <= rings; ++i) {
    const float u = static_cast<float>(i) / rings;
    const float fi = u * static_cast<float>(n);
    const int k = std::min(static_cast<int>(fi), n - 1);
    const float f = fi - static_cast<float>(k);
    glm::vec3 c = L.tail[static_cast<std::size_t>(k)] + (L.tail[static_cast<std::size_t>(k + 1)] - L.tail[static_cast<std::size_t>(k)]) * f;
    const glm::vec3 dir = glm::normalize(L.tail[static_cast<std::size_t>(k + 1)] - L.tail[static_cast<std::size_t>(k)]);
    if (i == rings) c += dir * (s.neckTail.tailTip * 0.5f + s.neckTail.tailFan * 0.6f);
    prev = carried(c, dir, prev.up);
    CrossSection x = circle(lerp(s.neckTail.tailBase, s.neckTail.tailTip, u));
    if (s.neckTail.tailFan > 0) x = skin_detail::tailFanSection(s.neckTail, u);
    st.push_back({prev, x});
  }
  if (s.neckTail.tailTuft > 0) st = skin_detail::withTailTuft(st, s.neckTail.tailTuft, st.back().frame.tangent);
  // Its count follows its girth (the given stations' ends are the tube's ends); a thick root's
  // rings close up towards the body's edge, a fan's keep their spacing (its width, not its
  // girth, makes its edges long).
  RingSpacing spacing = p.spacing;
  if (s.neckTail.tailFan <= 0) spacing.closest = skin_detail::kMinRingSpacingOfEdge;
  Tube t = skin_detail::taperingTube(b, st, tailRingSize(), spacing);
  addCut(b, Slot::Abdomen, t.rings.front(), tailRing, -1, st.front().section.halfWidth);
  const Cap end = addCap(b.mesh, t.rings.back(), {st.back().section.halfHeight * 0.5f});
  if (s.neckTail.tailFan > 0) skin_detail::rectrixTips(b.mesh, end, st.back(), s.neckTail.tailFan);
}

// A wing (a bird's, or a bat's membrane) is a flat section as wide as its chord round 16 ring
// vertices, its edges much longer than a limb's: rings half as far apart keep its quads near the
// body's size (2:1 along the chord, as flight feathers and a membrane's fingers run).
constexpr float kWingRingSpacingOfEdge = 0.5f;
// A bird wing's trailing edge in feather lobes (width of the chord, notch depth of the chord
// behind the bone): the primaries' tips (the hand) narrow and standing apart, an eagle's slotted
// "fingers"; the secondaries' (the forearm) broad, only scalloping the edge.
// (Narrower lobes, or more rings to place them, made the wing's quads longer than 2.6:1 or
// spread their sizes further, issue 12's numbers.)
constexpr skin_detail::FeatherLobes kPrimaries{0.4f, 0.22f}, kSecondaries{0.35f, 0.1f};

// The limbs' muscles (skin_limb_form.cpp; belly, at, half width; slim, at, half width; bias
// behind): a forearm's flexors and extensors swell below the elbow and run into tendons above
// the wrist; a calf's (a gaskin's, a drumstick's) belly lies high and behind the shin, over the
// tendons above the ankle; an upper arm or a thigh narrows above the elbow or knee, but swells no
// belly: next to the trunk it would cover the trunk's bones a second time (a T. rex's last ribs
// inside its thigh). Each joint then reads between two masses rather than along a blended tube.
constexpr SegmentForm kForearmForm{0.14f, 0.3f, 0.3f, 0.12f, 0.8f, 0.2f, 0.0f};
constexpr SegmentForm kShankForm{0.16f, 0.28f, 0.28f, 0.14f, 0.8f, 0.2f, 0.8f};
constexpr SegmentForm kUpperForm{0.0f, 0.45f, 0.35f, 0.08f, 0.88f, 0.12f, 0.0f};
// The animal faces +Z: a calf's belly lies towards -Z.
constexpr glm::vec3 kBehind{0, 0, -1};

void shapeMuscles(SkinPlan& p, Slot sl, const Tube& t) {
  const Region r = slotRegion(sl);
  const bool fore = r == Region::UpperArm || r == Region::Forearm;
  const LimbLayout& ly = fore ? p.L.fore : p.L.hind;
  if (r == Region::UpperArm || r == Region::Thigh)
    skin_detail::shapeSegment(p.at(sl).mesh, t, ly.joint[0], ly.joint[1], kUpperForm, kBehind);
  else if (r == Region::Forearm || r == Region::LowerLeg)
    skin_detail::shapeSegment(p.at(sl).mesh, t, ly.joint[1], ly.joint[2], fore ? kForearmForm : kShankForm, kBehind);
}

// One limb part's tube between its proximal and distal borders (or capped, for an autopod, whose
// last two spans, the toes' pad or a hoof, keep their rings: toes and claws are lifted out of
// them).
std::pair<Tube, Cap> limbSkin(SkinPlan& p, Slot sl, const std::vector<Station>& given, Slot prox, Slot dist,
                              float capScale = 0.8f) {
  Builder& b = p.at(sl);
  const Region r = slotRegion(sl);
  const bool fore = r == Region::UpperArm || r == Region::Forearm || r == Region::Manus;
  // A bat's hand keeps the stations membraneHand laid out across its chord.
  const bool wing = fore && (p.s.plan == BodyPlan::Bird || (p.s.fore.membrane > 0 && r != Region::Manus));
  // A wing's hand lifts no toes: all its spans are refined.
  const int spans = dist == sl && !wing ? static_cast<int>(given.size()) - 3 : -1;
  // A thick leg's rings close up towards the body's edge; a wing's and a membrane hand's keep
  // their spacing (their chord, not their girth, makes their edges long).
  const bool membrane = fore && p.s.fore.membrane > 0;
  const RingSpacing spacing{wing ? kWingRingSpacingOfEdge : kRingSpacingOfEdge, p.spacing.bodyEdge,
                            wing || membrane ? 0.0f : skin_detail::kMinRingSpacingOfEdge};
  const bool bird = fore && p.s.plan == BodyPlan::Bird;
  const skin_detail::FeatherLobes lobes = !bird || r == Region::UpperArm ? skin_detail::FeatherLobes{}
                                          : r == Region::Manus ? kPrimaries : kSecondaries;
  const skin_detail::WingRings w = skin_detail::featherLobes(refined(given, limbRingSize(), spacing, spans), lobes);
  const std::vector<Station>& st = w.stations;
  Tube t = tube(b, st, limbRingSize());
  // The shoulder's ring is round (the chest's socket's), the others an aerofoil.
  if (bird) skin_detail::taperWing(b.mesh, t, w, r == Region::UpperArm ? 1 : 0, dist == sl);
  if (wing && !bird && fore) skin_detail::shapeMembraneArm(b.mesh, t, st, skin_detail::membraneSheet(p.s.fore, p.bones[static_cast<int>(Slot::LtManus)]),
                                  r == Region::UpperArm ? 1 : 0);
  addCut(b, prox, t.rings.front(), st.front().frame, -1, st.front().section.halfWidth);
  if (!wing) shapeMuscles(p, sl, t);
  Cap cap;
  if (dist != sl) addCut(b, dist, t.rings.back(), st.back().frame, 1, st.back().section.halfWidth);
  else cap = addCap(b.mesh, t.rings.back(), {st.back().section.halfHeight * capScale});
  return std::make_pair(t, cap);
}

// The left fore autopod: a membrane hand, a cloven hoof, separate toes or claw lumps.
void manusSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  SlotBones& bones = p.bones;
  const auto [t, cap] =
      limbSkin(p, Slot::LtManus, p.fore.autopod, Slot::LtForearm, Slot::LtManus, s.fore.tip == Tip::Hoof ? 0.12f : 0.8f);
  if (s.fore.membrane > 0) {
    const float sheet = skin_detail::membraneSheet(s.fore, bones[static_cast<int>(Slot::LtManus)]);
    skin_detail::shapeMembraneArm(p.at(Slot::LtManus).mesh, t, {p.fore.autopod.front()}, sheet, 0);
    skin_detail::shapeMembraneHand(p.at(Slot::LtManus).mesh, t, s.fore, p.fore.autopod.front(), bones[static_cast<int>(Slot::LtManus)]);
    skin_detail::thumbClaw(p.at(Slot::LtManus), t, s.fore, bones[static_cast<int>(Slot::LtManus)]);
    // The hand's rings are laid around its finger bones already; the fitting's widening and
    // pushes, made for round tubes, would blow a long flat section up across its plane.
    Builder& hand = p.at(Slot::LtManus);
    hand.fit.clear();
    for (std::uint32_t v = 0; v < hand.mesh.positions.size(); ++v) hand.shaped.push_back(v);
  } else if (skin_detail::isCloven(s.fore)) skin_detail::clovenClaws(p.at(Slot::LtManus), cap, s.fore, s.fore.girth.midAutopod);
  else if (s.fore.separateToes && s.plan != BodyPlan::Bird)
    skin_detail::liftToes(p.at(Slot::LtManus), t, cap, s.fore, bones[static_cast<int>(Slot::LtManus)]);
  else if (s.fore.claw > 0 && s.plan != BodyPlan::Bird) {
    skin_detail::clawLumps(p.at(Slot::LtManus), t, cap, s.fore, bones[static_cast<int>(Slot::LtManus)]);
    p.at(Slot::LtManus).flatRings = true;
  }
}

// The left hind autopod: a cloven hoof, separate toes or claw lumps.
void pesSkin(SkinPlan& p) {
  const Specimen& s = p.s;
  SlotBones& bones = p.bones;
  const auto [t, cap] =
      limbSkin(p, Slot::LtPes, p.hind.autopod, Slot::LtLowerLeg, Slot::LtPes, s.hind.tip == Tip::Hoof ? 0.12f : 0.8f);
  if (skin_detail::isCloven(s.hind)) skin_detail::clovenClaws(p.at(Slot::LtPes), cap, s.hind, s.hind.girth.midAutopod);
  else if (s.hind.separateToes) skin_detail::liftToes(p.at(Slot::LtPes), t, cap, s.hind, bones[static_cast<int>(Slot::LtPes)]);
  else if (s.hind.claw > 0) {
    skin_detail::clawLumps(p.at(Slot::LtPes), t, cap, s.hind, bones[static_cast<int>(Slot::LtPes)]);
    p.at(Slot::LtPes).flatRings = true;
  }
}

// Each left and centre part finished (unused vertices dropped, its bones enclosed) into `out`
// with its borders in neighbour order; then the right parts as mirrors of the left, their bones
// re-mirrored after the left ones were fitted.
// The bone vertices of a limb's three parts (the left's and their mirror images), which the
// trunk part it hangs from keeps out of its wall.
std::vector<glm::vec3> limbBonePoints(const SlotBones& bones, std::initializer_list<Slot> leftParts) {
  std::vector<glm::vec3> pts;
  for (Slot sl : leftParts)
    for (const Bone& b : bones[static_cast<int>(sl)])
      for (const glm::vec3& v : b.mesh.positions) {
        pts.push_back(v);
        pts.push_back(mirrorPoint(v));
      }
  return pts;
}

void finishParts(SkinPlan& p, std::array<PartSkin, kSlotCount>& out, SkinStats& stats) {
  // The limbs are fitted first: the chest and abdomen then keep out of their fitted bones.
  auto trunk = [](Slot sl) { return sl == Slot::Chest || sl == Slot::Abdomen; };
  std::vector<Slot> order;
  for (Slot sl : allSlots())
    if (!trunk(sl)) order.push_back(sl);
  order.push_back(Slot::Chest);
  order.push_back(Slot::Abdomen);
  for (Slot sl : order) {
    if (slotSide(sl) == Side::Right) continue;
    if (sl == Slot::Tail && !p.s.hasTailPart) continue;
    Builder& b = p.at(sl);
    finish(b, out[static_cast<int>(sl)]);
    std::vector<glm::vec3> keepOut;
    if (sl == Slot::Chest) keepOut = limbBonePoints(p.bones, {Slot::LtUpperArm, Slot::LtForearm, Slot::LtManus});
    if (sl == Slot::Abdomen) keepOut = limbBonePoints(p.bones, {Slot::LtThigh, Slot::LtLowerLeg, Slot::LtPes});
    skin_detail::enclose(b, sl, p.bones[static_cast<int>(sl)], stats, keepOut);
    PartSkin& ps = out[static_cast<int>(sl)];
    ps.mesh = b.mesh;
    for (Slot n : neighbours(sl))
      for (const Cut& c : b.cuts)
        if (c.neighbour == n) ps.borders.push_back({n, c.loop});
  }
  for (Slot sl : allSlots()) {
    if (slotSide(sl) != Side::Right) continue;
    const PartSkin& left = out[static_cast<int>(mirrorSlot(sl))];
    PartSkin& ps = out[static_cast<int>(sl)];
    ps.mesh = mirrored(left.mesh);
    for (const Border& bd : left.borders) ps.borders.push_back({mirrorSlot(bd.neighbour), bd.loop});
    std::vector<Bone>& rb = p.bones[static_cast<int>(sl)];
    rb.clear();
    for (const Bone& lb : p.bones[static_cast<int>(mirrorSlot(sl))]) rb.push_back(mirroredBone(lb));
  }
}

}  // namespace

std::array<PartSkin, kSlotCount> buildSkins(const Specimen& s, const Layout& L, SlotBones& bones, SkinStats* statsOut) {
  SkinPlan p = planSkins(s, L, bones);
  chestSkin(p);
  abdomenSkin(p);
  neckSkin(p);
  if (L.headOnTop) uprightHeadSkin(p);
  else longHeadSkin(p);
  if (s.hasTailPart) tailSkin(p);
  // Limbs: the left ones; the right are mirrors.
  limbSkin(p, Slot::LtUpperArm, p.fore.upper, Slot::Chest, Slot::LtForearm);
  limbSkin(p, Slot::LtForearm, p.fore.lower, Slot::LtUpperArm, Slot::LtManus);
  manusSkin(p);
  limbSkin(p, Slot::LtThigh, p.hind.upper, Slot::Abdomen, Slot::LtLowerLeg);
  limbSkin(p, Slot::LtLowerLeg, p.hind.lower, Slot::LtThigh, Slot::LtPes);
  pesSkin(p);
  std::array<PartSkin, kSlotCount> out;
  SkinStats stats;
  finishParts(p, out, stats);
  if (statsOut) *statsOut = stats;
  return out;
}

}  // namespace bm::builder
