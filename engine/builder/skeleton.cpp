#include "engine/builder/skeleton.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/builder/bone_shapes.h"

namespace bm::builder {
namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

// A bone end stays back from a joint by this share of its radius, and more where the joint bends
// (the bisecting plane cuts the bones' ends at a slant); the bend counts as at most about 140
// degrees, so a folded joint does not push its bones' ends away without bound.
constexpr float kJointGapOfRadius = 0.35f, kLeastHalfBendCos = 0.35f;
// The lowest toe tip rests on a pad of skin this share of the autopod's girth thick.
constexpr float kFootPadOfGirth = 0.12f;
// A quadruped's trunk slopes at most this share of its length between hips and shoulders
// (steeper would stand it on its hind legs).
constexpr float kMostTrunkSlope = 0.9f;
// The neck's cut sits up the neck from the C/T point by this share of its length, or this share
// of the shoulder's girth if less; ahead of a scapula's top within this many neck radii of the
// neck's axis, by half the girdle's diameter and this share of the neck's girth; at most this
// share of the neck's length.
constexpr float kNeckCutOfNeck = 0.12f, kNeckCutOfShoulder = 0.35f, kScapulaNearNeck = 1.6f;
constexpr float kNeckCutPastScapula = 0.02f, kMostNeckCut = 0.4f;
// The skull's condyles sit this share of one cervical's length ahead of the atlas.
constexpr float kCondylesAheadOfAtlas = 0.1f;
// The head's cut turns from the skull's axis towards the neck's by this share of how far under
// the cranium the neck enters (a human's faces along the neck, level under the head).
constexpr float kHeadCutTurn = 0.8f;
// The tail's cut sits this far along its first vertebra (share of its length, capped at this
// share of a centrum); without a tail part the closing ring lies this many centra past the
// coccyx.
constexpr float kTailCutAlongCaudal = 0.03f, kMostTailCutOfCentrum = 0.2f, kRingPastCoccyx = 0.3f;
// The trunk's skin reaches this share of the shoulder's girth ahead of the C/T point, and this
// share of the thigh's girth behind the sacrum or the pubis (which sits this share of the
// pelvis' rise below the hip).
constexpr float kTrunkAheadOfShoulder = 0.25f, kTrunkBehindHip = 0.3f, kPubisBelowHip = 0.45f;

glm::vec3 unit(const glm::vec3& v) { return glm::normalize(v); }

// Rotates v about the vertical by `deg` (positive turns +Z towards +X, i.e. laterally on the left).
glm::vec3 yawed(const glm::vec3& v, float deg) {
  const float c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {v.x * c + v.z * s, v.y, -v.x * s + v.z * c};
}

std::string twoDigits(const char* base, int i) {
  return std::string(base) + (i < 10 ? "0" : "") + std::to_string(i);
}

// How far a bone end stays back from the joint so the two bones meeting there lie on their own
// sides of the cut through the joint (the bisecting plane of the two segments).
float jointGap(float endRadius, const glm::vec3& a, const glm::vec3& b) {
  const float cosTheta = std::clamp(glm::dot(a, b), -1.0f, 1.0f);
  const float halfCos = std::max(std::sqrt((1 + cosTheta) / 2), kLeastHalfBendCos);
  return endRadius * (kJointGapOfRadius + (1 / halfCos - 1));
}

// The reference digit: the one reaching furthest (it touches the ground).
float digitReach(const LimbSpec& l, const DigitSpec& d) {
  float r = d.metapodial;
  for (float p : d.phalanges) r += p;
  return r + l.fused.length;
}

// A limb chain from its proximal joint at the origin, for the ground solve.
LimbLayout chain(const LimbSpec& l) {
  LimbLayout out;
  out.dir[0] = unit(l.upperDir);
  out.dir[1] = unit(l.lowerDir);
  out.dir[2] = unit(l.metapodialDir);
  out.dir[3] = unit(l.phalanxDir);
  const DigitSpec* ref = &l.digits.front();
  for (const DigitSpec& d : l.digits)
    if (digitReach(l, d) > digitReach(l, *ref)) ref = &d;
  float phal = 0;
  for (float p : ref->phalanges) phal += p;
  out.joint[0] = glm::vec3(0);
  out.joint[1] = out.joint[0] + out.dir[0] * l.upper.length;
  out.joint[2] = out.joint[1] + out.dir[1] * l.lower.length;
  out.joint[3] = out.joint[2] + out.dir[2] * (l.carpal + l.fused.length + ref->metapodial);
  out.tip = out.joint[3] + out.dir[3] * phal;
  return out;
}

void shift(LimbLayout& l, const glm::vec3& by) {
  for (glm::vec3& j : l.joint) j += by;
  l.tip += by;
  l.girdleTop += by;
}

}  // namespace

// The limbs' chains and the spine's line: the hips over the hind feet, the cervicothoracic point
// over the forefeet (quadrupeds) or along the trunk's pitch; the limbs moved to their girdles.
// Returns the hip joint.
glm::vec3 layoutTrunk(const Specimen& s, Layout& L) {
  const SpineSpec& sp = s.spine;
  L.fore = chain(s.fore);
  L.hind = chain(s.hind);
  const float trunkLen = sp.thoracicLength + sp.lumbarLength;
  // Ground: the lowest toe tip (or knuckle) rests on a pad of skin.
  auto lowest = [](const LimbLayout& l) { return std::min({l.tip.y, l.joint[3].y, l.joint[2].y}); };
  const float hindPad = s.hind.girth.midAutopod * kFootPadOfGirth;
  const float hipHeight = -lowest(L.hind) + hindPad;
  glm::vec3 hip(s.hind.lateral, hipHeight, 0);
  L.lumbosacral = glm::vec3(0, hipHeight + sp.pelvisRise, 0);
  // Without lumbar vertebrae (birds, theropods) the hips sit under the middle of a long sacrum,
  // well behind the last ribs: a bird's femur runs forwards from there, and its thigh and knee
  // then lie beside the abdomen instead of inside the chest (hips at the synsacrum's front put
  // the eagle's thighs 4 cm inside its chest's skin, its femur and last ribs under two skins).
  constexpr float kHipAlongSacrum = 0.5f;
  const float sacrumAhead = sp.lumbar == 0 ? kHipAlongSacrum * sp.sacrumLength : 0.0f;
  if (s.plan == BodyPlan::Quadruped) {
    const float forePad = s.fore.girth.midAutopod * kFootPadOfGirth;
    const float shoulderHeight = -lowest(L.fore) + forePad;
    const float ctHeight = shoulderHeight + sp.shoulderDrop;
    const float dy = std::clamp(ctHeight - L.lumbosacral.y, -kMostTrunkSlope * trunkLen, kMostTrunkSlope * trunkLen);
    const float dz = std::sqrt(trunkLen * trunkLen - dy * dy);
    L.cervicothoracic = L.lumbosacral + glm::vec3(0, dy, dz);
  } else {
    const float p = sp.trunkPitch * kDeg;
    L.lumbosacral += glm::vec3(0, std::sin(p), std::cos(p)) * sacrumAhead;
    L.cervicothoracic = L.lumbosacral + glm::vec3(0, std::sin(p), std::cos(p)) * trunkLen;
  }
  L.cranial = unit(L.cervicothoracic - L.lumbosacral);
  L.dorsal = perpendicularTowards(L.cranial, glm::cross(L.cranial, glm::vec3(1, 0, 0)));
  const glm::vec3 shoulder = glm::vec3(s.fore.lateral, 0, 0) + L.cervicothoracic - L.dorsal * sp.shoulderDrop -
                             L.cranial * sp.shoulderBack;
  shift(L.hind, hip);
  shift(L.fore, glm::vec3(shoulder.x, shoulder.y, shoulder.z));
  L.fore.girdleTop = L.fore.joint[0] + unit(s.fore.girdleDir) * s.fore.girdle.length;
  L.sacrumEnd = L.lumbosacral - L.cranial * sp.sacrumLength;
  L.thoracolumbar = L.cervicothoracic - L.cranial * sp.thoracicLength;
  return hip;
}

// The neck's direction, the atlas, and the neck's cut on the chest.
void layoutNeck(const Specimen& s, Layout& L) {
  const SpineSpec& sp = s.spine;
  const float np = sp.neckPitch * kDeg;
  L.neckDir = glm::vec3(0, std::sin(np), std::cos(np));
  L.atlas = L.cervicothoracic + L.neckDir * sp.neckLength;
  // The neck leaves the chest a little up from the C/T point, and always ahead of the scapulae's
  // tops where they lie within reach of the neck's ring.
  float neckCut = std::min(sp.neckLength * kNeckCutOfNeck, s.fore.girth.proximal * kNeckCutOfShoulder);
  {
    const glm::vec3 q = L.fore.girdleTop - L.cervicothoracic;
    const glm::vec3 radial = q - L.neckDir * glm::dot(q, L.neckDir);
    if (glm::length(radial) < kScapulaNearNeck * 0.5f * s.neckTail.neckBase)
      neckCut = std::max(neckCut, glm::dot(q, L.neckDir) + 0.5f * s.fore.girdle.diameter + kNeckCutPastScapula * s.neckTail.neckBase);
  }
  neckCut = std::min(neckCut, kMostNeckCut * sp.neckLength);
  L.neckCut = L.cervicothoracic + L.neckDir * neckCut;
}

// The skull's axes, its base on the atlas and the head's cut.
void layoutHead(const Specimen& s, Layout& L) {
  const SpineSpec& sp = s.spine;
  const float hp = s.head.pitch * kDeg;
  L.skullAxis = glm::vec3(0, -std::sin(hp), std::cos(hp));
  L.skullUp = perpendicularTowards(L.skullAxis, glm::vec3(0, 1, 0));
  // The occipital condyles sit a little over one intervertebral gap ahead of the atlas, so the
  // skull joint is spaced like the joints of the neck; the head's cut falls in that gap (at
  // L.atlas, the atlas' front end).
  const float cervicalLength = glm::length(L.atlas - L.neckCut) / static_cast<float>(std::max(sp.cervical, 1));
  L.skullBase = L.atlas + L.neckDir * (kCondylesAheadOfAtlas * cervicalLength);
  // The head's cut faces between the neck and the skull; where the neck enters from below the
  // cranium (condyles far along the skull: a human) it faces along the neck, level under the head.
  const float under = std::clamp(s.head.baseAt / kHeadOnTopBaseAt, 0.0f, 1.0f);
  L.headOnTop = under > 0.5f;
  L.headCutDir = unit(L.neckDir + L.skullAxis * (1 - kHeadCutTurn * under));
  L.skullRear = L.skullBase - L.skullAxis * (s.head.baseAt * s.head.length) +
                L.skullUp * (s.head.baseDrop * s.head.craniumHeight);
}

// The tail: backwards from the sacrum, pitched down and curling; its cut (or, without a tail
// part, the ring beyond the coccyx).
void layoutTail(const Specimen& s, Layout& L) {
  const SpineSpec& sp = s.spine;
  glm::vec3 dir = -L.cranial;
  const glm::vec3 down = -L.dorsal;
  auto pitchDown = [&](const glm::vec3& d, float deg) {
    const float a = deg * kDeg;
    const glm::vec3 dn = perpendicularTowards(d, down);
    return unit(d * std::cos(a) + dn * std::sin(a));
  };
  dir = pitchDown(dir, -sp.tailPitch);
  L.tail.push_back(L.sacrumEnd);
  const int n = std::max(sp.caudal, 1);
  const float seg = sp.tailLength / static_cast<float>(n);
  for (int i = 0; i < n; ++i) {
    L.tail.push_back(L.tail.back() + dir * seg);
    dir = pitchDown(dir, sp.tailCurl / static_cast<float>(n));
  }
  L.tailCutDir = unit(L.tail[1] - L.tail[0]);
  if (s.hasTailPart) {
    const float seg = glm::length(L.tail[1] - L.tail[0]);
    L.tailCut = L.tail[0] + L.tailCutDir * std::min(kTailCutAlongCaudal * seg, kMostTailCutOfCentrum * sp.centrum);
  } else {
    // The ring keeps the tail root's direction and moves out beyond the coccyx's tip.
    float beyond = 0;
    for (const glm::vec3& p : L.tail) beyond = std::max(beyond, glm::dot(p - L.tail[0], L.tailCutDir));
    L.tailCut = L.tail[0] + L.tailCutDir * (beyond + kRingPastCoccyx * sp.centrum);
  }
}

// Where the trunk's skin ends in front and behind: behind the sacrum, and (erect bipeds) below
// the pubis.
void layoutTrunkEnds(const Specimen& s, const glm::vec3& hip, Layout& L) {
  const SpineSpec& sp = s.spine;
  L.trunkFront = L.cervicothoracic + L.cranial * (kTrunkAheadOfShoulder * s.fore.girth.proximal);
  const glm::vec3 pubis = hip - L.dorsal * (kPubisBelowHip * sp.pelvisRise);
  const float behind = glm::dot(L.sacrumEnd - pubis, L.cranial);
  L.trunkRear = L.sacrumEnd - L.cranial * std::max(kTrunkBehindHip * s.hind.girth.proximal, behind + kTrunkBehindHip * s.hind.girth.proximal);
}

Layout layoutSkeleton(const Specimen& s) {
  Layout L;
  const glm::vec3 hip = layoutTrunk(s, L);
  layoutNeck(s, L);
  layoutHead(s, L);
  layoutTail(s, L);
  layoutTrunkEnds(s, hip, L);
  return L;
}

std::string mirroredName(const std::string& name) {
  if (name.rfind("Lt", 0) == 0) return "Rt" + name.substr(2);
  if (name.rfind("Rt", 0) == 0) return "Lt" + name.substr(2);
  return name;
}

Bone mirroredBone(const Bone& b) {
  Bone r = b;
  r.name = mirroredName(b.name);
  r.mesh = mirrored(b.mesh);
  for (Joint& j : r.joints) j.name = mirroredName(j.name);
  for (JointDiameter& j : r.jointDiameters) j.joint = mirroredName(j.joint);
  return r;
}

namespace {

float girthAt(const std::vector<GirthStation>& st, float at, float GirthStation::*field) {
  if (at <= st.front().at) return st.front().*field;
  for (std::size_t i = 0; i + 1 < st.size(); ++i)
    if (at <= st[i + 1].at) {
      const float u = (at - st[i].at) / (st[i + 1].at - st[i].at);
      return st[i].*field + (st[i + 1].*field - st[i].*field) * u;
    }
  return st.back().*field;
}

// Long-bone ends as multiples of the shaft's diameter (the epiphyses: head and tubercles,
// condyles), from the dog's and the human's humerus, femur, radius and tibia (anatomy.md).
constexpr float kUpperHeadOfShaft = 2.0f;      // humerus or femur head with its tubercles
constexpr float kUpperCondylesOfShaft = 1.9f;  // its condyles at the elbow or knee
constexpr float kLowerEndsOfShaft = 1.8f;      // radius or tibia, both ends
constexpr float kFusedHeadOfShaft = 1.8f, kFusedEndOfShaft = 1.9f;  // carpo- or tarsometatarsus
// The fused bone's distal end leaves this share of its width before the first phalanx.
constexpr float kFusedGapOfEnd = 0.3f;

// The ulna or fibula beside the radius or tibia: its half width for spacing (of its diameter),
// the way it lies from the main bone (behind and beside: the ulna behind the radius, the fibula
// beside the tibia), the main bone's half width it clears, its start a little below the main
// bone's (of the length), and its ends (of its diameter).
constexpr float kSecondRadiusOfDiameter = 0.8f;
constexpr float kUlnaCaudal = 0.7f, kUlnaSide = 0.5f, kFibulaSide = 0.8f, kFibulaCaudal = 0.4f;
constexpr float kMainHalfWidth = 0.55f;
constexpr float kSecondBelowOfLength = 0.02f;
constexpr float kSecondHeadOfShaft = 1.6f, kSecondEndOfShaft = 1.5f;

// The kneecap: its thickness (of its length); how far in front of the knee's axis it sits, a
// share of the thicker of the femur's and tibia's half ends plus a share of its own thickness;
// its top below the joint (of its thickness); its ends (of its thickness).
constexpr float kPatellaThicknessOfLength = 0.6f;
constexpr float kPatellaReachOfEnds = 0.8f, kPatellaFemurEnd = 0.95f, kPatellaTibiaEnd = 0.9f;
constexpr float kPatellaReachOfThickness = 0.4f, kPatellaBelowJoint = 0.25f;
constexpr float kPatellaTopOfThickness = 0.9f, kPatellaBottomOfThickness = 0.7f;

// The limb bones of a left limb from its proximal joint down, into the three limb slots.
// The humerus or femur between the girdle's joint and the middle joint.
void upperLimbBone(const LimbSpec& l, const LimbLayout& ly, bool fore, const glm::vec3& girdleDir, std::vector<Bone>& out) {
  const glm::vec3 lateral(1, 0, 0);
  const glm::vec3* d = ly.dir;
  const float dp = l.upper.diameter * kUpperHeadOfShaft, dd = l.upper.diameter * kUpperCondylesOfShaft;
  const glm::vec3 a = ly.joint[0] + d[0] * jointGap(dp / 2, -girdleDir, d[0]);
  const glm::vec3 b = ly.joint[1] - d[0] * jointGap(dd / 2, d[0], d[1]);
  out.push_back(
      longBone(fore ? "LtHumerus" : "LtFemur", a, b, dp, l.upper.diameter, dd, lateral));
}

// Radius and ulna, or tibia (tibiotarsus) and fibula; and the kneecap in front of the knee, just
// below the cut through it (it belongs to the lower leg, whose ligament holds it), a short knob
// facing forwards.
void lowerLimbBones(const Specimen& s, const LimbSpec& l, const LimbLayout& ly, bool fore, std::vector<Bone>& out) {
  const bool bird = s.plan == BodyPlan::Bird;
  const glm::vec3 lateral(1, 0, 0);
  const glm::vec3* d = ly.dir;
  const glm::vec3 caudal = perpendicularTowards(d[1], glm::vec3(0, 0, -1));
  const glm::vec3 side = perpendicularTowards(d[1], lateral);
  const float dp = l.lower.diameter * kLowerEndsOfShaft, dd = l.lower.diameter * kLowerEndsOfShaft;
  const glm::vec3 a = ly.joint[1] + d[1] * jointGap(dp / 2, d[0], d[1]);
  const glm::vec3 b = ly.joint[2] - d[1] * jointGap(dd / 2, d[1], d[2]);
  const char* name = fore ? "LtRadius" : (bird ? "LtTibiotarsus" : "LtTibia");
  out.push_back(longBone(name, a, b, dp, l.lower.diameter, dd, lateral));
  if (l.second.length > 0) {
    const float r2 = l.second.diameter * kSecondRadiusOfDiameter;
    const glm::vec3 off = (fore ? caudal * kUlnaCaudal + side * kUlnaSide : side * kFibulaSide + caudal * kFibulaCaudal) *
                          (l.lower.diameter * kMainHalfWidth + r2);
    const float len = std::min(l.second.length, glm::length(b - a));
    const glm::vec3 a2 = a + off + d[1] * (kSecondBelowOfLength * len);
    out.push_back(longBone(fore ? "LtUlna" : "LtFibula", a2, a2 + d[1] * len, l.second.diameter * kSecondHeadOfShaft,
                           l.second.diameter, l.second.diameter * kSecondEndOfShaft, lateral));
  }
  if (!fore && l.patella > 0) {
    const glm::vec3 front = unit(d[0] - d[1]);  // the knee's convex side
    const float len = l.patella, dia = kPatellaThicknessOfLength * l.patella;
    const float reach = kPatellaReachOfEnds * std::max(l.upper.diameter * kPatellaFemurEnd, l.lower.diameter * kPatellaTibiaEnd) +
                        kPatellaReachOfThickness * dia;
    // Along the tibia from just below the joint, so the whole knob lies on the lower leg's side.
    const glm::vec3 top = ly.joint[1] + front * reach + d[1] * (kPatellaBelowJoint * dia);
    out.push_back(longBone("LtPatella", top, top + d[1] * len, dia * kPatellaTopOfThickness, dia,
                           dia * kPatellaBottomOfThickness, lateral));
  }
}

// Where a digit's chain starts: at the distal joint, or past a fused carpometacarpus or
// tarsometatarsus.
struct DigitRoot {
  glm::vec3 base{0};
  float gap = 0;  // left after the fused bone before the first phalanx
};

// A digit's bones, of its diameter unless said: the carpal row's offsets (of the digits' spread:
// the row is narrower), the carpal or tarsal (at least this share of the mean digit's diameter
// too; its length a share of the row's depth, leaving room to the metapodial; its end); the
// metapodial's distal fan (of the offset), its start past the carpal, its joint gap, its ends;
// the first phalanx (of the digit), each phalanx's gap at a joint and its ends, and each next
// phalanx thinner.
constexpr float kCarpalRowOfSpread = 0.55f;
constexpr float kCarpalOfDigit = 1.9f, kCarpalOfMeanDigit = 1.6f, kCarpalLengthOfRow = 0.92f, kCarpalEnd = 0.8f;
constexpr float kMetapodialFanOfOffset = 0.45f, kMetapodialStart = 0.3f, kMetapodialJoint = 0.8f;
constexpr float kMetapodialEnds = 1.6f;
constexpr float kFirstPhalanxOfDigit = 0.9f, kPhalanxGap = 0.35f;
constexpr float kPhalanxHead = 1.6f, kPhalanxEnd = 1.5f, kPhalanxTaper = 0.85f;

// One digit: its carpal or tarsal in the row, its metapodial and its phalanges, the last ending
// in a claw, a hoof or a nail.
void digitBones(const LimbSpec& l, const LimbLayout& ly, bool fore, const DigitSpec& dg, const DigitRoot& root,
                std::vector<Bone>& ap) {
  const glm::vec3 lateral(1, 0, 0);
  const glm::vec3* d = ly.dir;
  const glm::vec3 across = perpendicularTowards(d[2], lateral);
  const glm::vec3& digitBase = root.base;
  const float lastGap = root.gap;
  const float meanD = l.digits.front().diameter;
  const glm::vec3 md = unit(yawed(d[2], dg.yaw));
  const glm::vec3 pd = unit(yawed(d[3], dg.yaw));
  // The carpal row is narrower than the spread of the digits: offsets fan out distally.
  // A raised digit (a dewclaw) keeps its carpal in the row at the wrist, which is the cut, and
  // rises along its metapodial; without a carpal row it starts raised.
  const glm::vec3 raise(0, dg.raise, 0);
  glm::vec3 lift = l.carpal > 0 ? raise : glm::vec3(0);
  glm::vec3 at = digitBase + across * (dg.offset * (l.carpal > 0 ? kCarpalRowOfSpread : 1.0f)) + (raise - lift);
  const float dia = dg.diameter;
  if (l.carpal > 0) {
    const float cd = std::max(dia * kCarpalOfDigit, meanD * kCarpalOfMeanDigit);
    const glm::vec3 a = at + md * jointGap(cd / 2, d[1], md);
    const glm::vec3 b = at + md * l.carpal * kCarpalLengthOfRow;
    const std::string name = formatBoneName({Side::Left, fore ? BoneBase::Carpal : BoneBase::Tarsal, dg.digit, -1});
    ap.push_back(longBone(name, a, b, cd, cd * kCarpalEnd, cd, lateral));
    at = at + md * l.carpal;
  } else {
    at = at + pd * lastGap;
  }
  if (dg.metapodial > 0) {
    const glm::vec3 fan = l.carpal > 0 ? across * (dg.offset * kMetapodialFanOfOffset) : glm::vec3(0);
    const glm::vec3 a = at + md * (dia * kMetapodialStart);
    const glm::vec3 b = at + fan + lift + md * dg.metapodial - md * jointGap(dia * kMetapodialJoint, md, pd);
    const std::string name = formatBoneName({Side::Left, fore ? BoneBase::Metacarpal : BoneBase::Metatarsal, dg.digit, -1});
    ap.push_back(longBone(name, a, b, dia * kMetapodialEnds, dia, dia * kMetapodialEnds, lateral));
    at = at + fan + lift + md * dg.metapodial;
    lift = glm::vec3(0);
  }
  at += lift;
  float pdia = dia * kFirstPhalanxOfDigit;
  for (std::size_t k = 0; k < dg.phalanges.size(); ++k) {
    const bool last = k + 1 == dg.phalanges.size();
    const float len = dg.phalanges[k];
    const glm::vec3 a = at + pd * (pdia * kPhalanxGap);
    const glm::vec3 b = at + pd * (len - (last ? 0.0f : pdia * kPhalanxGap));
    const std::string name = formatBoneName({Side::Left, BoneBase::Phalanx, dg.digit, static_cast<int>(k + 1)});
    LongBoneEnd end = LongBoneEnd::Knob;
    if (last) end = l.tip == Tip::Claw ? LongBoneEnd::Claw : (l.tip == Tip::Hoof ? LongBoneEnd::Hoof : LongBoneEnd::Nail);
    ap.push_back(longBone(name, a, b, pdia * kPhalanxHead, pdia, pdia * kPhalanxEnd, lateral, end));
    at = at + pd * len;
    pdia *= kPhalanxTaper;
  }
}

// The autopod: a fused bone if the limb has one, then every digit.
void autopodBones(const LimbSpec& l, const LimbLayout& ly, bool fore, std::vector<Bone>& ap) {
  const glm::vec3 lateral(1, 0, 0);
  const glm::vec3* d = ly.dir;
  DigitRoot root{ly.joint[2], 0};
  if (l.fused.length > 0) {
    const float dp = l.fused.diameter * kFusedHeadOfShaft, dd = l.fused.diameter * kFusedEndOfShaft;
    const glm::vec3 a = ly.joint[2] + d[2] * jointGap(dp / 2, d[1], d[2]);
    const glm::vec3 b = ly.joint[2] + d[2] * l.fused.length;
    ap.push_back(longBone(fore ? "LtCarpometacarpus" : "LtTarsometatarsus", a, b, dp, l.fused.diameter, dd, lateral));
    root.base = ly.joint[2] + d[2] * l.fused.length;
    root.gap = dd * kFusedGapOfEnd;
  }
  for (const DigitSpec& dg : l.digits) digitBones(l, ly, fore, dg, root, ap);
}

void limbBones(const Specimen& s, const LimbSpec& l, const LimbLayout& ly, bool fore, SlotBones& out) {
  const Slot upperSlot = fore ? Slot::LtUpperArm : Slot::LtThigh;
  const Slot lowerSlot = fore ? Slot::LtForearm : Slot::LtLowerLeg;
  const Slot autoSlot = fore ? Slot::LtManus : Slot::LtPes;
  const glm::vec3 girdleDir = fore ? unit(s.fore.girdleDir) : glm::vec3(0, 1, 0);
  upperLimbBone(l, ly, fore, girdleDir, out[static_cast<int>(upperSlot)]);
  lowerLimbBones(s, l, ly, fore, out[static_cast<int>(lowerSlot)]);
  autopodBones(l, ly, fore, out[static_cast<int>(autoSlot)]);
}

}  // namespace

namespace {

// The bones of every slot as they are built, and what the series share.
struct BoneBuild {
  const Specimen& s;
  const Layout& L;
  SlotBones out;
  std::vector<glm::vec3> sternalTips;  // the sternal ribs' ventral ends, front to back
  glm::vec3 manubrium{0};
  BoneBuild(const Specimen& specimen, const Layout& layout) : s(specimen), L(layout) {}
  std::vector<Bone>& slotVec(Slot sl) { return out[static_cast<int>(sl)]; }
};

// Cervicals, of the centrum unless said: the atlas this share of it, each next one wider by an
// even step to the last, which is this much wider; the axis's tall spine and the others' (of the neural spine); each body
// this share of its spacing (the rest is the discs); its transverse processes (of its width).
constexpr float kAtlasOfCentrum = 0.85f, kCervicalWidening = 0.15f;
constexpr float kAxisSpine = 0.9f, kCervicalSpine = 0.35f;
constexpr float kVertebraOfSpacing = 0.92f, kCervicalTransverse = 0.7f;

// Neck: Cervical01 (atlas) at the head end, the last cervical ending at the neck's cut.
void cervicalBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const SpineSpec& sp = s.spine;
  const float len = glm::length(L.atlas - L.neckCut) / static_cast<float>(sp.cervical);
  for (int i = 1; i <= sp.cervical; ++i) {
    const glm::vec3 centre = L.atlas - L.neckDir * (len * (static_cast<float>(i) - 0.5f));
    const float dia = c * (kAtlasOfCentrum + kCervicalWidening * static_cast<float>(i) / static_cast<float>(sp.cervical));
    const float spine = (i == 2 ? kAxisSpine : kCervicalSpine) * dia * sp.neuralSpine;
    slotVec(Slot::Neck).push_back(vertebra(twoDigits("Cervical", i), centre, L.neckDir,
                                           glm::cross(L.neckDir, glm::vec3(1, 0, 0)), len * kVertebraOfSpacing, dia,
                                           spine, dia * kCervicalTransverse));
  }
}

// A rib's path: the soft tissue outside the ribs (of the trunk's width, plus metres); the
// floating ribs' ends rising to this many degrees above the sternal ones' (-90, straight down);
// the head's place by its vertebra (of the centrum, sideways and up); the angle the path starts
// at; its samples; the slant back towards the ventral end (of the half depth); the room it keeps
// to the trunk's cut (of the centrum); a sternal rib's end beside the midline (of the centrum).
constexpr float kSoftOfWidth = 0.1f, kSoftLeast = 0.004f;
constexpr float kFloatingRise = 60.0f, kRibStartDegrees = 70.0f;
constexpr float kRibHeadSide = 0.55f, kRibHeadUp = 0.2f;
constexpr int kRibSamples = 8;
constexpr float kRibSlantOfDepth = 0.45f, kRibSlantRoomOfCentrum = 0.45f, kSternalEndSide = 0.35f;

// The path of thoracic `i`'s left rib (its vertebra centred at `centre`, `at` along the trunk)
// from its head round the trunk's section; sternal ribs end at the sternum, floating ones higher.
std::vector<glm::vec3> ribPath(const Specimen& s, const Layout& L, int i, const glm::vec3& centre, float at, bool sternal) {
  const float c = s.spine.centrum;
  const float width = girthAt(s.trunk, at, &GirthStation::width);
  const float depth = girthAt(s.trunk, at, &GirthStation::depth);
  const float above = girthAt(s.trunk, at, &GirthStation::above);
  const float soft = kSoftOfWidth * width + kSoftLeast;
  const float a = width / 2 - soft;
  const float b = (depth - above - soft) / 2;
  const glm::vec3 ctr = centre - L.dorsal * b;
  // Ribs that float end higher; the front ones are shorter and more upright.
  const float endPhi = sternal ? -90.0f : -90.0f + kFloatingRise * static_cast<float>(i - s.sternalRibs) /
                                                       std::max(s.ribPairs - s.sternalRibs, 1);
  const float slantRoom = std::max(0.0f, glm::dot(centre - L.thoracolumbar, L.cranial) - c * kRibSlantRoomOfCentrum);
  std::vector<glm::vec3> path;
  path.push_back(centre + glm::vec3(c * kRibHeadSide, 0, 0) + L.dorsal * (c * kRibHeadUp));
  const int samples = kRibSamples;
  for (int k = 0; k < samples; ++k) {
    const float phi = (kRibStartDegrees + (endPhi - kRibStartDegrees) * static_cast<float>(k) / (samples - 1)) * kDeg;
    // Ribs slant back towards their ventral ends, the last ones no further than the cut.
    const float slant = std::min(b * kRibSlantOfDepth * (1 - std::sin(phi)) / 2, slantRoom);
    glm::vec3 p = ctr + glm::vec3(a * std::cos(phi), 0, 0) + L.dorsal * (b * std::sin(phi)) - L.cranial * slant;
    if (sternal && k == samples - 1) p.x = c * kSternalEndSide;
    path.push_back(p);
  }
  return path;
}

// Thoracics, of the centrum unless said: the first spine's height (of the withers'), how much
// it rises to the withers' and the share of the series over which it does; the first spines' lean and how fast it drops
// over that share, then the lean of the next and the share over which it fades to upright; the
// transverse processes; a rib's thickness.
constexpr float kFirstSpineHeight = 0.6f, kSpineRise = 0.4f, kSpineRiseShare = 0.2f;
constexpr float kFirstLean = 0.9f, kFirstLeanDrop = 2.0f, kMidLean = 0.5f, kLeanFadeShare = 0.6f;
constexpr float kVertebraOfThoracicSpacing = 0.9f, kThoracicTransverse = 0.5f, kRibOfCentrum = 0.45f;

// Thoracic series from the neck's cut back to the chest-abdomen cut, with a rib pair each. The
// spines lean back as far as the anticlinal vertebra near the end of the series, and the last
// ones stand upright, so none reaches across the cut behind.
void thoracicBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const SpineSpec& sp = s.spine;
  const float c = sp.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const glm::vec3 thoracicAxis = unit(L.neckCut - L.thoracolumbar);
  const float tlen = glm::length(L.neckCut - L.thoracolumbar) / static_cast<float>(sp.thoracic);
  const glm::vec3 fr = L.trunkFront, re = L.trunkRear;
  auto atOf = [&](const glm::vec3& p) {
    return std::clamp(glm::dot(p - fr, re - fr) / glm::dot(re - fr, re - fr), 0.0f, 1.0f);
  };
  for (int i = 1; i <= sp.thoracic; ++i) {
    const glm::vec3 centre = L.neckCut - thoracicAxis * (tlen * (static_cast<float>(i) - 0.5f));
    const float u = static_cast<float>(i - 1) / std::max(sp.thoracic - 1, 1);
    // The withers peak a few vertebrae back; the first spines, under the neck's cut, are shorter
    // and lean back steeply.
    const float rise = std::min(1.0f, kFirstSpineHeight + kSpineRise * u / kSpineRiseShare);
    const float spine = c * rise * (sp.withers * (1 - u) + sp.neuralSpine * u);
    const float lean = u < kSpineRiseShare ? kFirstLean - kFirstLeanDrop * u
                                           : kMidLean * std::max(0.0f, 1 - (u - kSpineRiseShare) / kLeanFadeShare);
    slotVec(Slot::Chest).push_back(vertebra(twoDigits("Thoracic", i), centre, thoracicAxis, L.dorsal,
                                            tlen * kVertebraOfThoracicSpacing, c, spine, c * kThoracicTransverse, lean));
    if (i > s.ribPairs) continue;
    const bool sternal = i <= s.sternalRibs;
    const std::vector<glm::vec3> path = ribPath(s, L, i, centre, atOf(centre), sternal);
    if (sternal) bb.sternalTips.push_back(path.back());
    Bone r = rib(twoDigits("LtRib", i), path, c * kRibOfCentrum, L.cranial);
    slotVec(Slot::Chest).push_back(mirroredBone(r));
    slotVec(Slot::Chest).push_back(std::move(r));
  }
}

// The sternum, of the centrum: the manubrium ahead of the first sternal ribs, its width; a bird's
// keel, of the head's length.
constexpr float kManubriumAhead = 0.5f, kSternumWidth = 0.9f, kKeelOfHead = 0.3f;

// The sternum along the sternal ribs' ends, from the manubrium a little ahead of the first.
void sternumBone(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  const bool bird = s.plan == BodyPlan::Bird;
  const std::vector<glm::vec3>& sternalTips = bb.sternalTips;
  if (sternalTips.size() >= 2) {
    glm::vec3 f = sternalTips.front(), b = sternalTips.back();
    f.x = b.x = 0;
    f += L.cranial * (c * kManubriumAhead);
    bb.manubrium = f;
    bb.slotVec(Slot::Chest).push_back(
        sternum("Sternum", f, b, c * kSternumWidth, -L.dorsal, bird ? s.head.length * kKeelOfHead : 0.0f));
  }
}

// The shoulder girdle: the scapula's blade thickness (of the centrum, at least metres); a bird's
// coracoid foot ahead of the first sternal rib (of the centrum) and beside the midline (of the
// shoulder's lateral offset), its ends (of the humerus); the acromion above and inside the
// shoulder (of the humerus); the furcula's apex ahead and below the manubrium (of the centrum)
// and its ends; a clavicle's medial end beside and above the manubrium (of the centrum), its ends.
constexpr float kBladeOfCentrum = 0.25f, kLeastBlade = 0.002f;
constexpr float kCoracoidAhead = 0.8f, kCoracoidFootSide = 0.35f;
constexpr float kCoracoidTop = 1.4f, kCoracoidShaft = 0.8f, kCoracoidFoot = 1.6f;
constexpr float kAcromionUp = 1.2f, kAcromionIn = 0.3f;
constexpr float kFurculaAhead = 1.5f, kFurculaBelow = 0.5f, kFurculaHead = 1.6f, kFurculaEnd = 1.2f;
constexpr float kClavicleSide = 0.8f, kClavicleUp = 0.3f, kClavicleHead = 1.5f, kClavicleEnd = 1.4f;

// Scapulae (and coracoids for birds), and clavicles or a furcula.
void shoulderBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const bool bird = s.plan == BodyPlan::Bird;
  const std::vector<glm::vec3>& sternalTips = bb.sternalTips;
  const glm::vec3& manubrium = bb.manubrium;
  const glm::vec3 gdir = unit(s.fore.girdleDir);
  const glm::vec3 glen = L.fore.joint[0] + gdir * jointGap(s.fore.upper.diameter, gdir, L.fore.dir[0]);
  Bone sc = scapula("LtScapula", glen, L.fore.girdleTop, s.fore.girdleAcross, glm::vec3(1, 0, 0),
                    s.fore.girdle.diameter, std::max(c * kBladeOfCentrum, kLeastBlade));
  slotVec(Slot::Chest).push_back(mirroredBone(sc));
  slotVec(Slot::Chest).push_back(std::move(sc));
  if (bird && !sternalTips.empty()) {
    glm::vec3 foot = sternalTips.front() + L.cranial * (c * kCoracoidAhead);
    foot.x = s.fore.lateral * kCoracoidFootSide;
    const glm::vec3 top = glen + glm::vec3(-s.fore.upper.diameter, 0, 0);
    Bone co = longBone("LtCoracoid", top, foot, s.fore.upper.diameter * kCoracoidTop, s.fore.upper.diameter * kCoracoidShaft,
                       s.fore.upper.diameter * kCoracoidFoot, glm::vec3(1, 0, 0));
    slotVec(Slot::Chest).push_back(mirroredBone(co));
    slotVec(Slot::Chest).push_back(std::move(co));
  }
  // Clavicles from the manubrium to the acromion, above and a little inside the shoulder; a
  // bird's are fused into the furcula, whose arms meet in front of the keel.
  const float cd = s.fore.clavicle;
  if (cd > 0 && sternalTips.size() >= 2) {
    const glm::vec3 acromion = glen + L.dorsal * (kAcromionUp * s.fore.upper.diameter) -
                               glm::vec3(kAcromionIn * s.fore.upper.diameter, 0, 0);
    if (bird) {
      const glm::vec3 apex = manubrium + L.cranial * (c * kFurculaAhead) - L.dorsal * (c * kFurculaBelow);
      Bone half = longBone("Furcula", acromion, apex, cd * kFurculaHead, cd, cd * kFurculaEnd, glm::vec3(1, 0, 0));
      Bone furcula = half;
      appendMesh(furcula.mesh, mirrored(half.mesh));
      furcula.binding.insert(furcula.binding.end(), half.binding.begin(), half.binding.end());
      slotVec(Slot::Chest).push_back(std::move(furcula));
    } else {
      const glm::vec3 medial = manubrium + glm::vec3(c * kClavicleSide, 0, 0) + L.dorsal * (c * kClavicleUp);
      Bone cl = longBone("LtClavicle", medial, acromion, cd * kClavicleHead, cd, cd * kClavicleEnd, L.dorsal);
      slotVec(Slot::Chest).push_back(mirroredBone(cl));
      slotVec(Slot::Chest).push_back(std::move(cl));
    }
  }
}

// Lumbars and the sacrum, of the centrum: a lumbar's body share of its spacing, its width, its
// transverse processes (long in the lumbar region) and its spine's forward lean; the sacrum's
// share of its length, its width, its spine (of the neural spine), its wings.
constexpr float kLumbarOfSpacing = 0.9f, kLumbarWidth = 1.05f, kLumbarTransverse = 1.1f, kLumbarLean = -0.1f;
constexpr float kSacrumOfLength = 0.92f, kSacrumWidth = 1.1f, kSacrumSpine = 0.8f, kSacrumWings = 0.9f;

// Abdomen: the lumbar series and the sacrum.
void lumbosacralBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const SpineSpec& sp = s.spine;
  const bool bird = s.plan == BodyPlan::Bird;
  if (sp.lumbar > 0) {
    const float llen = sp.lumbarLength / static_cast<float>(sp.lumbar);
    for (int i = 1; i <= sp.lumbar; ++i) {
      // Lumbar spines lean a little forwards, the first one upright next to the cut.
      const glm::vec3 centre = L.thoracolumbar - L.cranial * (llen * (static_cast<float>(i) - 0.5f));
      slotVec(Slot::Abdomen).push_back(vertebra(twoDigits("Lumbar", i), centre, L.cranial, L.dorsal, llen * kLumbarOfSpacing,
                                                c * kLumbarWidth, c * sp.neuralSpine, c * kLumbarTransverse,
                                                i == 1 ? 0.0f : kLumbarLean));
    }
  }
  {
    const glm::vec3 centre = (L.lumbosacral + L.sacrumEnd) * 0.5f;
    Bone sacrum = vertebra(bird ? "Synsacrum" : "Sacrum", centre, L.cranial, L.dorsal, sp.sacrumLength * kSacrumOfLength,
                           c * kSacrumWidth, c * sp.neuralSpine * kSacrumSpine, c * kSacrumWings);
    slotVec(Slot::Abdomen).push_back(std::move(sacrum));
  }
}

// The pelvis: the acetabulum inside the hip joint (of the femur); the ilium's blade (of the
// pelvis's rise, at least this many centra); its crest ahead of the lumbosacral joint (of the
// sacrum) and above it (of the centrum), and beside the midline (of the acetabulum's offset); the
// room the blade keeps to the chest's cut (of itself); the ischium below the acetabulum (of the
// rise), clear of the tail's cut (of the blade), reaching back (of the rise and the sacrum,
// at most past the sacrum's end by a share of the rise, at least half that), inside the
// acetabulum (of its offset); the pubis below and ahead (of the rise); the acetabulum's cup
// (of the femur).
constexpr float kAcetabulumIn = 1.35f;
constexpr float kBladeOfRise = 0.9f, kLeastBladeOfCentrum = 1.5f;
constexpr float kCrestAhead = 0.6f, kCrestUp = 0.6f, kCrestSide = 0.75f, kBladeRoom = 0.6f;
constexpr float kIschiumBelow = 0.2f, kIschiumClear = 0.35f;
constexpr float kIschiumOfRise = 1.1f, kIschiumOfSacrum = 0.5f, kIschiumPastSacrum = 0.3f, kLeastIschium = 0.5f;
constexpr float kIschiumSide = 0.6f, kPubisBelow = 0.45f, kPubisAhead = 0.1f, kAcetabulumCup = 1.8f;

// The pelvis: ilium to the crest, ischium back towards the tail, pubis below.
void pelvisBone(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const SpineSpec& sp = s.spine;
  const glm::vec3 acet = L.hind.joint[0] - glm::vec3(s.hind.upper.diameter * kAcetabulumIn, 0, 0);
  const float blade = std::max(sp.pelvisRise * kBladeOfRise, c * kLeastBladeOfCentrum);
  glm::vec3 crest = L.lumbosacral + L.cranial * (sp.sacrumLength * kCrestAhead) + L.dorsal * (c * kCrestUp);
  crest.x = std::max(acet.x * kCrestSide, c);
  // The ilium's blade stays behind the chest's cut (long in birds and theropods).
  const float room = glm::dot(L.thoracolumbar - crest, L.cranial) - kBladeRoom * blade;
  if (room < 0) crest += L.cranial * room;
  // The ischium reaches back to about the end of the sacrum (the rump's skin ends behind it),
  // never past the tail's cut.
  const float towardsTail = -glm::dot(L.cranial, L.tailCutDir);
  const float k = glm::dot(acet - L.dorsal * (sp.pelvisRise * kIschiumBelow) - L.tailCut, L.tailCutDir);
  const float ischLimit = towardsTail > 1e-3f ? (-kIschiumClear * blade - k) / towardsTail : 1e30f;
  const float ischRest = std::min(sp.pelvisRise * kIschiumOfRise + sp.sacrumLength * kIschiumOfSacrum,
                                  glm::dot(acet - L.sacrumEnd, L.cranial) + kIschiumPastSacrum * sp.pelvisRise);
  const float ischBack = std::clamp(ischLimit, kLeastIschium * ischRest, ischRest);
  glm::vec3 isch = acet - L.cranial * ischBack - L.dorsal * (sp.pelvisRise * kIschiumBelow);
  isch.x = acet.x * kIschiumSide;
  glm::vec3 pub = acet - L.dorsal * (sp.pelvisRise * kPubisBelow) + L.cranial * (sp.pelvisRise * kPubisAhead);
  pub.x = 0.0f;
  slotVec(Slot::Abdomen).push_back(
      pelvis("Pelvis", acet, crest, isch, pub, blade, s.hind.upper.diameter * kAcetabulumCup));
}

// Caudals, of the centrum: the first's width and how much narrower the last is; each body's share
// of its spacing; spines (of the width) on the first share of the tail, transverse processes
// (of the width) on a shorter first share (both vanish along a real tail).
constexpr float kFirstCaudal = 0.85f, kCaudalNarrowing = 0.55f, kCaudalOfSpacing = 0.88f;
constexpr float kCaudalSpine = 0.5f, kCaudalSpineShare = 0.4f, kCaudalTransverse = 0.6f, kCaudalTransverseShare = 0.3f;

// Tail (or coccyx).
void caudalBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  const float c = s.spine.centrum;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const bool bird = s.plan == BodyPlan::Bird;
  const int n = static_cast<int>(L.tail.size()) - 1;
  const Slot tailSlot = s.hasTailPart ? Slot::Tail : Slot::Abdomen;
  for (int i = 1; i <= n; ++i) {
    const glm::vec3 a = L.tail[static_cast<std::size_t>(i - 1)], b = L.tail[static_cast<std::size_t>(i)];
    const float u = static_cast<float>(i - 1) / std::max(n - 1, 1);
    const float dia = c * (kFirstCaudal - kCaudalNarrowing * u);
    const float len = glm::length(b - a);
    const glm::vec3 cr = unit(a - b);
    const bool last = i == n;
    const std::string name = bird && last ? "Pygostyle" : twoDigits("Caudal", i);
    slotVec(tailSlot).push_back(vertebra(name, (a + b) * 0.5f, cr, L.dorsal, len * kCaudalOfSpacing, dia,
                                         (u < kCaudalSpineShare ? dia * kCaudalSpine : 0.0f) + (bird && last ? len : 0.0f),
                                         u < kCaudalTransverseShare ? dia * kCaudalTransverse : 0.0f));
  }
}

// Head: the skull and the mandible.
void headBones(BoneBuild& bb) {
  const Specimen& s = bb.s;
  const Layout& L = bb.L;
  auto slotVec = [&](Slot sl) -> std::vector<Bone>& { return bb.slotVec(sl); };
  const SkullShape k = skullShapeOf(s.head);
  slotVec(Slot::Head).push_back(skull("Skull", L.skullRear, L.skullAxis, L.skullUp, k, L.skullBase, L.headCutDir));
  slotVec(Slot::Head).push_back(mandible("Mandible", L.skullRear, L.skullAxis, L.skullUp, k));
}

}  // namespace

SlotBones buildBones(const Specimen& s, const Layout& L) {
  BoneBuild bb(s, L);
  cervicalBones(bb);
  thoracicBones(bb);
  sternumBone(bb);
  shoulderBones(bb);
  lumbosacralBones(bb);
  pelvisBone(bb);
  caudalBones(bb);
  headBones(bb);
  SlotBones& out = bb.out;
  limbBones(s, s.fore, L.fore, true, out);
  limbBones(s, s.hind, L.hind, false, out);
  for (Slot sl : allSlots()) {
    if (slotSide(sl) != Side::Right) continue;
    for (const Bone& b : out[static_cast<int>(mirrorSlot(sl))]) out[static_cast<int>(sl)].push_back(mirroredBone(b));
  }
  if (!s.hasTailPart) out[static_cast<int>(Slot::Tail)].clear();
  return out;
}

}  // namespace bm::builder
