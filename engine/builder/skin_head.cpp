// The head's form (contract in skin_detail.h): a long head's rings laid on the masses of the skull
// (a cranium dome, the cheekbones' width, a muzzle, the lower jaw's line from its angle to the
// chin), the face's features as bumps and dents on that surface (eye sockets under a brow, the
// mouth's line back to its corners, a nose pad with nostrils) and ears as cupped blades with
// thickness, lifted out of the cranium. Everything keeps the head all quads and closed, its border
// ring untouched, and the left and right halves mirror images.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "engine/builder/bone_shapes.h"

namespace bm::builder::skin_detail {
namespace {

constexpr float kPi = 3.14159265f;
constexpr float kDeg = kPi / 180.0f;

// ----- the skull's masses, where the specimen gives no measurement ---------------------------

// The mandible's joint sits this far along the cranium (as the bone does: bone_shapes.cpp).
constexpr float kJawJointOfCranium = 0.75f;
// The mandible's angle hangs this many half cranium heights below the skull axis (the bone's
// lowest point there is 1.26 of them down).
constexpr float kJawAngleDepth = 1.3f;
// The orbit: at the cranium's front, its diameter this share of the cranium's height, looking
// out this many degrees round from the top of the head.
constexpr float kOrbitAtOfCranium = 0.92f;
constexpr float kOrbitOfCraniumHeight = 0.4f;
constexpr float kOrbitAngle = 55.0f;
// The lips meet a quarter of the way along the muzzle.
constexpr float kMouthCornerOfMuzzle = 0.25f;
// The muzzle has its own width from this share of the way from the cranium to the tip on.
constexpr float kMuzzleStartOfFace = 0.25f;

// ----- the section's shape --------------------------------------------------------------------

// The skull's roof: lower over the occiput (this share of the cranium's height) rising to its full
// height halfway along the cranium, a little lower again (kForeheadTop) over the orbits.
constexpr float kOcciputTop = 0.8f;
constexpr float kForeheadTop = 0.95f;
// The cranium's width over its first half: from this share at the occiput to its full width.
constexpr float kOcciputWidth = 0.75f;
// Under the skull behind the jaw: the throat, this share of the cranium's half height down, and
// filled kThroatFill of the way down to the jaw's angle (a throat higher than the jaw's angle
// left a notch behind it where the neck's ring meets the head).
constexpr float kThroatDepth = 0.85f;
constexpr float kThroatFill = 0.8f;
// The chin: the muzzle's underside at the tip, this share of the muzzle's half height.
constexpr float kChinDepth = 0.9f;
// The cheeks behind the jaw joint narrow to this share of the cranium's width at the occiput.
constexpr float kCheekAtOcciput = 0.85f;
// The masseter over the jaw's angle: this share of the cheekbones' width; the lower jaw in the
// muzzle this share of the muzzle's, narrowing to kChinWidth of that at the chin.
constexpr float kMasseterOfCheek = 0.85f;
constexpr float kLowerJawOfMuzzle = 0.8f;
constexpr float kChinWidth = 0.75f;
// The muzzle's widest level (the upper lip) a little wider than its bridge.
constexpr float kUpperLipOfMuzzle = 1.05f;
// Heights in the section (0: the jaw's underside, 1: the roof) where the jaw's, the cheeks' and
// the brow's widths hold.
constexpr float kJawLevel = 0.15f, kCheekLevel = 0.45f, kBrowLevel = 0.8f;
// Superellipse exponents: a round cranium, a boxier muzzle.
constexpr float kCraniumExponent = 2.2f, kMuzzleExponent = 2.3f;
// The forehead slopes down to the muzzle from this share of the skull's length behind the
// orbits (over the orbits alone it was a step: a box stuck on a box).
constexpr float kForeheadSlope = 0.12f;
// The tip's ring: the muzzle rounded off to this share of its size before the face's cap.
constexpr float kTipTaper = 0.55f;
// A beak (HeadSpec::hook > 0) is horn over the bone, its sheath this share of the head's soft
// tissue; it leaves the feathered face in a step over this share of the skull's length either
// side of the cranium's front.
constexpr float kBeakSheath = 0.75f;
// The beak's bone stations (as bone_shapes.cpp: its base a quarter, its middle 0.7 of the way),
// its base's width kBeakBaseOfCranium (bone_shapes.h) of the cranium's.
constexpr float kBeakBoneBase = 0.25f, kBeakBoneMid = 0.7f;
constexpr float kBeakOverBone = 1.1f;
constexpr float kCereRise = 0.3f, kCereLength = 0.4f;
// The culmen (the beak's ridge) is this share of the beak's width: it is compressed side to side.
constexpr float kCulmenOfBeak = 1.0f;
constexpr float kBeakStep = 0.04f;
// Stations closer than this share of the skull's length are one (the jaw joint and the mouth
// corner keep theirs: the edge loops the jaw opens by).
constexpr float kMinStationGap = 0.05f;
// The head's underside is sampled this many times from the occiput to the jaw's angle for the
// throat's depth.
constexpr int kThroatSamples = 8;
// A ring turned further than this from the skull (the cosine) is measured as if turned this far.
constexpr float kMostThroatLean = 0.5f;

float smooth(float a, float b, float x) {
  if (b <= a + 1e-6f) return x < a ? 0.0f : 1.0f;
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// The head's masses from the specimen: half sizes with the soft tissue, places as fractions of
// the skull's length from its rear.
struct Form {
  float length = 0, margin = 0, cranium = 0;
  float craniumW = 0, craniumH = 0, snoutW = 0, snoutH = 0, cheekW = 0, jawDepth = 0;
  float jawAt = 0, orbitAt = 0, muzzleAt = 0, mouthAt = 0;
  float drop = 0, hook = 0, stop = 0;
  float orbit = 0, orbitAngle = 0, brow = 0, nosePad = 0;
  bool beak = false;
  float sheath = 0;  // a beak's horn over its bone
  SkullShape bone;   // the skull bone's sizes (a beak's skin follows its bone)
};

Form formOf(const HeadSpec& h) {
  Form f;
  f.length = h.length;
  f.margin = h.margin;
  f.cranium = h.cranium;
  f.craniumW = h.craniumWidth / 2 + h.margin;
  f.craniumH = h.craniumHeight / 2 + h.margin;
  f.beak = h.hook > 0;
  f.sheath = kBeakSheath * h.margin;
  f.snoutW = h.snoutWidth / 2 + h.margin;
  f.snoutH = h.snoutHeight / 2 + h.margin;
  f.bone = skullShapeOf(h);
  f.cheekW = (h.zygomatic > 0 ? h.zygomatic : h.craniumWidth) / 2 + h.margin;
  f.jawDepth = (h.jawDepth > 0 ? h.jawDepth : kJawAngleDepth * h.craniumHeight / 2) + h.margin;
  f.jawAt = kJawJointOfCranium * h.cranium;
  f.orbitAt = h.orbitAt > 0 ? h.orbitAt : kOrbitAtOfCranium * h.cranium;
  f.muzzleAt = std::max(f.orbitAt + kMinStationGap, h.cranium + (1 - h.cranium) * kMuzzleStartOfFace);
  f.mouthAt = h.mouthCorner > 0 ? h.mouthCorner : h.cranium + (1 - h.cranium) * kMouthCornerOfMuzzle;
  f.drop = std::max(0.0f, h.craniumHeight - h.snoutHeight) * 0.3f;  // as the skull bone's snout
  f.hook = h.hook;
  f.stop = h.stop;
  f.orbit = h.orbit > 0 ? h.orbit : kOrbitOfCraniumHeight * h.craniumHeight;
  f.orbitAngle = (h.orbitAngle > 0 ? h.orbitAngle : kOrbitAngle) * kDeg;
  f.brow = h.brow;
  f.nosePad = h.nosePad;
  return f;
}

// The head's section at fraction u along the skull: the centre line's height above the skull
// axis, the extents above and below it, and the widths at the jaw's, cheeks' and brow's levels.
struct Profile {
  float centre = 0, top = 0, bottom = 0;
  float jawW = 0, cheekW = 0, browW = 0;
  float exponent = 2;
  float width() const { return std::max({jawW, cheekW, browW}); }
};

// A beak's bone at fraction v along the beak (0: the cranium's front, 1: the tip): half width,
// half height and centre height, as the skull bone's stations (bone_shapes.cpp skullStations).
struct BeakBone {
  float halfW, halfH, centre;
};
BeakBone beakBoneAt(const SkullShape& k, float v) {
  const float cw = k.craniumWidth / 2, ch = k.craniumHeight / 2, sw = k.snoutWidth / 2, sh = k.snoutHeight / 2;
  const float drop = std::max(0.0f, ch - sh) * 0.6f;
  const float at[4] = {0, kBeakBoneBase, kBeakBoneMid, 1};
  const BeakBone st[4] = {{0.82f * cw, 0.8f * ch, -0.1f * ch},
                          {std::max(sw, kBeakBaseOfCranium * cw), sh * 1.05f, -drop},  // as the bone's
                          {0.85f * sw, 0.85f * sh, -drop - 0.3f * k.hook},
                          {0.35f * sw, 0.4f * sh, -drop - k.hook}};
  int i = 0;
  while (i < 2 && v > at[i + 1]) ++i;
  const float t = std::clamp((v - at[i]) / (at[i + 1] - at[i]), 0.0f, 1.0f);
  return {lerp(st[i].halfW, st[i + 1].halfW, t), lerp(st[i].halfH, st[i + 1].halfH, t), lerp(st[i].centre, st[i + 1].centre, t)};
}

// The face's section `face` at fraction u turned into the beak's over kBeakStep either side of
// the cranium's front: the bone and its sheath (kBeakOverBone of the bone), the top at its base raised towards the forehead (the cere, kCereRise of
// the cranium's height, gone by kCereLength of the beak).
Profile withBeak(const Form& f, float u, const Profile& face) {
  const float c = f.cranium;
  const float v = std::clamp((u - c) / std::max(1 - c, 1e-4f), 0.0f, 1.0f);
  const BeakBone b = beakBoneAt(f.bone, v);
  Profile p;
  p.centre = b.centre;  // the hook bends down as the bone does, most steeply over its last third
  const float half = kBeakOverBone * b.halfH + f.sheath;
  p.top = half + kCereRise * f.craniumH * (1 - smooth(0, kCereLength, v));
  p.bottom = half;
  const float w = kBeakOverBone * b.halfW + f.sheath;
  p.browW = kCulmenOfBeak * w;
  p.cheekW = w;
  p.jawW = w;
  p.exponent = kCraniumExponent;
  const float t = smooth(c - kBeakStep, c + kBeakStep, u);
  Profile out;
  out.centre = lerp(face.centre, p.centre, t);
  out.top = lerp(face.top + face.centre, p.top + p.centre, t) - out.centre;
  out.bottom = lerp(face.bottom - face.centre, p.bottom - p.centre, t) + out.centre;
  out.browW = lerp(face.browW, p.browW, t);
  out.cheekW = lerp(face.cheekW, p.cheekW, t);
  out.jawW = lerp(face.jawW, p.jawW, t);
  out.exponent = lerp(face.exponent, p.exponent, t);
  return out;
}

Profile profileAt(const Form& f, float uIn) {
  const float u = std::clamp(uIn, 0.0f, 1.0f), c = f.cranium;
  const float toMuzzle = smooth(f.orbitAt - kForeheadSlope, f.muzzleAt, u);
  const float inCranium = std::clamp(u / std::max(c, 1e-4f), 0.0f, 1.0f);
  Profile p;
  p.centre = -f.drop * toMuzzle;
  // The roof: the cranium's dome, the forehead raised by the stop, the muzzle's bridge.
  const float dome = lerp(kOcciputTop, 1.0f, smooth(0, 0.5f, inCranium)) * lerp(1.0f, kForeheadTop, smooth(0.5f, 1, inCranium));
  p.top = lerp(f.craniumH * dome + 0.5f * f.stop * smooth(0.5f * c, f.orbitAt, u), f.snoutH, toMuzzle);
  // The underside: the throat, the jaw's angle, its straight lower edge to the chin.
  const float throat = lerp(kThroatDepth * f.craniumH, f.jawDepth, kThroatFill);
  p.bottom = u < f.jawAt ? lerp(throat, f.jawDepth, smooth(0, f.jawAt, u))
                         : lerp(f.jawDepth, kChinDepth * f.snoutH + f.drop, (u - f.jawAt) / std::max(1 - f.jawAt, 1e-4f)) + p.centre;
  p.bottom = std::max(p.bottom, 0.3f * f.snoutH);
  const float arch = lerp(kCheekAtOcciput * f.craniumW, f.cheekW, smooth(0, f.jawAt, u));
  p.browW = lerp(f.craniumW * lerp(kOcciputWidth, 1.0f, smooth(0, 0.6f, inCranium)), f.snoutW, toMuzzle);
  p.cheekW = lerp(arch, kUpperLipOfMuzzle * f.snoutW, toMuzzle);
  p.jawW = lerp(kMasseterOfCheek * arch, kLowerJawOfMuzzle * f.snoutW, toMuzzle) * lerp(1.0f, kChinWidth, smooth(f.muzzleAt, 1, u));
  p.exponent = lerp(kCraniumExponent, kMuzzleExponent, toMuzzle);
  return f.beak ? withBeak(f, u, p) : p;
}

// The tip's ring: the section under its soft tissue (or a beak's sheath) tapered, the tissue kept
// (tapered with it, the face's cap came out of quads a fifth of the muzzle's).
Profile tipProfile(const Form& f) {
  Profile p = profileAt(f, 1);
  const float skin = f.beak ? f.sheath : f.margin;
  for (float* x : {&p.top, &p.bottom, &p.jawW, &p.cheekW, &p.browW}) *x = std::max(skin, (*x - skin) * kTipTaper + skin);
  return p;
}

// The superellipse the profile's section is drawn from (its bounds; also what rings are spaced by).
CrossSection boundsOf(const Profile& p) {
  CrossSection c;
  c.halfWidth = p.width();
  c.halfHeight = 0.5f * (p.top + p.bottom);
  c.offset = 0.5f * (p.top - p.bottom);
  c.exponent = p.exponent;
  return c;
}

// The section's width at height eta (0: underside, 1: roof) as a share of its bounds' width.
float widthShare(const Profile& p, float eta) {
  const float w = std::max(p.width(), 1e-6f);
  if (eta <= kJawLevel) return p.jawW / w;
  if (eta <= kCheekLevel) return lerp(p.jawW, p.cheekW, smooth(kJawLevel, kCheekLevel, eta)) / w;
  if (eta <= kBrowLevel) return lerp(p.cheekW, p.browW, smooth(kCheekLevel, kBrowLevel, eta)) / w;
  return p.browW / w;
}

float alongSkull(const Layout& L, const HeadSpec& h, const glm::vec3& p) {
  return glm::dot(p - L.skullRear, L.skullAxis) / std::max(h.length, 1e-6f);
}

RingFrame carriedFrame(const glm::vec3& centre, const glm::vec3& tangent, const glm::vec3& prevUp) {
  return {centre, glm::normalize(tangent), perpendicularTowards(tangent, prevUp)};
}

// The vertices a feature moves, each with the centre it moves out from (its ring's).
struct Movable {
  std::uint32_t vertex;
  glm::vec3 centre;
};

std::vector<Movable> headMovables(const QuadMesh& m, const Tube& t, const Cap& face, const std::vector<Station>& st) {
  std::vector<Movable> out;
  for (std::size_t i = 1; i < t.rings.size(); ++i)
    for (std::uint32_t v : t.rings[i]) out.push_back({v, st[i].frame.centre});
  for (int j = 1; j < face.n; ++j)
    for (int i = 1; i < face.n; ++i) out.push_back({face.at(i, j), st.back().frame.centre});
  (void)m;
  return out;
}

// A round bump (height > 0) or dent (< 0) on the left side at `at`, and its mirror image.
struct Bump {
  glm::vec3 at;
  float radius, height;
};
// A bump's reach: beyond this many radii it moves nothing.
constexpr float kBumpReach = 2.5f;

void applyBumps(QuadMesh& m, const std::vector<Movable>& vs, const std::vector<Bump>& bumps) {
  std::vector<glm::vec3> moved;
  for (const Movable& mv : vs) {
    const glm::vec3 p = m.positions[mv.vertex];
    const glm::vec3 left(std::fabs(p.x), p.y, p.z);
    float d = 0;
    for (const Bump& b : bumps) {
      const float r = glm::length(left - b.at) / std::max(b.radius, 1e-6f);
      if (r < kBumpReach) d += b.height * std::exp(-r * r);
    }
    const glm::vec3 out = p - mv.centre;
    moved.push_back(glm::length(out) > 1e-7f ? p + glm::normalize(out) * d : p);
  }
  for (std::size_t i = 0; i < vs.size(); ++i) m.positions[vs[i].vertex] = moved[i];
}

// The left ring vertex (0 < k < K/2) whose direction from the ring's centre lies nearest
// `angle` radians round from the ring's up towards its side.
int vertexAtAngle(const QuadMesh& m, const VertexLoop& ring, const RingFrame& f, float angle) {
  const RingBasis b = ringBasis(f);
  int best = 1;
  float bestD = 1e30f;
  const int n = static_cast<int>(ring.size());
  for (int k = 1; k < n / 2; ++k) {
    const glm::vec3 q = m.positions[ring[static_cast<std::size_t>(k)]] - f.centre;
    const float d = std::fabs(std::atan2(glm::dot(q, b.side), glm::dot(q, b.up)) - angle);
    if (d < bestD) {
      bestD = d;
      best = k;
    }
  }
  return best;
}

}  // namespace

int headRingNear(const std::vector<Station>& st, const Layout& L, const HeadSpec& h, float u) {
  int best = 1;
  float bestD = 1e30f;
  for (std::size_t i = 1; i < st.size(); ++i) {
    const float d = std::fabs(alongSkull(L, h, st[i].frame.centre) - u);
    if (d < bestD) {
      bestD = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

float throatBelow(const HeadSpec& h, const Layout& L, const RingFrame& headRing) {
  const Form f = formOf(h);
  // Depths are measured along the skull's up (the ring's own up leans back from it, and points
  // ahead of the ring then measured deeper than they lie), then taken onto the ring's plane.
  const float lean = std::max(glm::dot(ringBasis(headRing).up, L.skullUp), kMostThroatLean);
  float deepest = 0;
  for (int i = 0; i <= kThroatSamples; ++i) {
    const float u = f.jawAt * static_cast<float>(i) / kThroatSamples;
    const Profile p = profileAt(f, u);
    const glm::vec3 under = L.skullRear + L.skullAxis * (u * h.length) + L.skullUp * (p.centre - p.bottom);
    deepest = std::max(deepest, -glm::dot(under - headRing.centre, L.skullUp));
  }
  return deepest / lean;
}

std::vector<Station> longHeadStations(const HeadSpec& h, const Layout& L, const RingFrame& headRing) {
  const Form f = formOf(h);
  // The given stations: mid-cranium, the jaw joint, the orbits, the muzzle's base, the mouth's
  // corner, mid-muzzle and the tip; the jaw joint's and mouth corner's always kept.
  struct At {
    float u;
    bool keep;
  };
  std::vector<At> at{{0.5f * f.cranium, false}, {f.jawAt, true},  {f.orbitAt, false}, {f.muzzleAt, false},
                     {f.mouthAt, true},          {0.5f * (f.mouthAt + 1), false}, {0.97f, true}};
  std::sort(at.begin(), at.end(), [](const At& a, const At& b) { return a.u < b.u; });
  std::vector<At> kept;
  for (const At& a : at) {
    if (!kept.empty() && a.u - kept.back().u < kMinStationGap) {
      if (!a.keep) continue;
      if (!kept.back().keep) kept.pop_back();
    }
    kept.push_back(a);
  }
  std::vector<Station> st;
  RingFrame prev = headRing;
  glm::vec3 prevC = headRing.centre;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const bool tip = i + 1 == kept.size();
    const Profile p = tip ? tipProfile(f) : profileAt(f, kept[i].u);
    glm::vec3 c = L.skullRear + L.skullAxis * (kept[i].u * h.length) + L.skullUp * p.centre;
    if (tip) c += L.skullAxis * (h.length * 0.03f + h.margin);
    prev = carriedFrame(c, glm::normalize(c - prevC) + L.skullAxis, prev.up);
    prevC = c;
    st.push_back({prev, boundsOf(p)});
  }
  return st;
}

// A point (x across, y up in the frame) of section `c` moved onto its maned section `maned`.
glm::vec2 onManed(const CrossSection& c, const CrossSection& maned, float x, float y) {
  return {x * maned.halfWidth / c.halfWidth, maned.offset + (y - c.offset) * maned.halfHeight / c.halfHeight};
}

void shapeLongHead(Builder& bld, const Tube& t, std::vector<Station>& st, const HeadSpec& h, const Layout& L,
                   int firstGiven, float maneShare) {
  QuadMesh& m = bld.mesh;
  const Form f = formOf(h);
  const int K = t.ringSize();
  const float maneFrom = alongSkull(L, h, st[static_cast<std::size_t>(std::max(firstGiven, 1))].frame.centre);
  for (std::size_t i = 1; i < t.rings.size(); ++i) {
    const RingFrame fr = st[i].frame;
    const float u = alongSkull(L, h, fr.centre);
    const Profile p = i + 1 == t.rings.size() ? tipProfile(f) : profileAt(f, u);
    const CrossSection c = boundsOf(p);
    const CrossSection maned = withMane(c, h.mane, maneShare * (1 - smooth(maneFrom, f.orbitAt, u)));
    const RingBasis b = ringBasis(fr);
    // A ring put in between two stations has its centre on the straight line between them; its
    // section keeps to the form's centre line (a muzzle's drop, a beak's hook) all the same.
    const float lift = p.centre - glm::dot(fr.centre - L.skullRear, L.skullUp);
    // Rings between the neck's border and the first station blend from the tube's own section.
    const float w = std::min(1.0f, static_cast<float>(i) / static_cast<float>(std::max(firstGiven, 1)));
    for (int k = 0; k < K; ++k) {
      const glm::vec3 q = ringPoint(fr, c, K, k) - fr.centre;
      const float y = glm::dot(q, b.up), x = glm::dot(q, b.side);
      const float eta = std::clamp((y + p.bottom) / std::max(p.top + p.bottom, 1e-6f), 0.0f, 1.0f);
      const glm::vec2 xy = onManed(c, maned, x * widthShare(p, eta), y);
      const glm::vec3 shaped = fr.centre + L.skullUp * lift + b.up * xy.y + b.side * xy.x;
      glm::vec3& v = m.positions[t.rings[i][static_cast<std::size_t>(k)]];
      v = v + (shaped - v) * w;
    }
    // The station (and the ring the fitting widens about) moves with its section.
    st[i].frame.centre += L.skullUp * (lift * w);
    if (bld.fit.size() == st.size()) bld.fit[i].frame.centre = st[i].frame.centre;
  }
}

namespace {

// ----- the face's features ---------------------------------------------------------------------

// An eye socket: a dent this share of the orbit's diameter deep over a radius of kOrbitRadius of it.
constexpr float kOrbitDepth = 0.3f;
constexpr float kOrbitRadius = 0.5f;
// The brow's ridge: centred this share of the orbit above the eye (towards the roof, less for an
// eye on top of the head, which its bump crowns) and kBrowAhead of it forwards, as wide as the eye.
constexpr float kBrowAbove = 0.6f;
constexpr float kBrowAhead = 0.1f;
constexpr float kBrowRadius = 0.5f;

std::vector<Bump> eyeBumps(const QuadMesh& m, const Tube& t, const std::vector<Station>& st, const HeadSpec& h,
                           const Layout& L) {
  const Form f = formOf(h);
  const int r = headRingNear(st, L, h, f.orbitAt);
  const RingFrame& fr = st[static_cast<std::size_t>(r)].frame;
  const VertexLoop& ring = t.rings[static_cast<std::size_t>(r)];
  const glm::vec3 eye = m.positions[ring[static_cast<std::size_t>(vertexAtAngle(m, ring, fr, f.orbitAngle))]];
  const glm::vec3 out = glm::normalize(eye - fr.centre);
  glm::vec3 above = L.skullUp - out * glm::dot(L.skullUp, out);
  above = glm::length(above) > 1e-6f ? glm::normalize(above) : L.skullUp;
  std::vector<Bump> bumps{{eye, kOrbitRadius * f.orbit, -kOrbitDepth * f.orbit}};
  if (f.brow > 0) {
    const glm::vec3 brow = eye + above * (kBrowAbove * f.orbit * std::sin(f.orbitAngle)) + L.skullAxis * (kBrowAhead * f.orbit);
    bumps.push_back({brow, kBrowRadius * f.orbit, f.brow});
  }
  return bumps;
}

// The nose pad: its centre on the face's midline this share of the tip's roof above the tip's
// centre, standing out by kPadBulge of its width; two nostrils kNostrilApart of the width either
// side of the midline, dents kNostrilDepth of it deep over kNostrilRadius of it.
constexpr float kPadLevel = 0.3f;
constexpr float kPadBulge = 0.12f, kPadRadius = 0.5f;
constexpr float kNostrilApart = 0.28f, kNostrilRadius = 0.18f, kNostrilDepth = 0.12f;
// Cap vertices this close to x = 0 lie on the midline.
constexpr float kMidline = 1e-6f;

std::vector<Bump> nosePadBumps(const QuadMesh& m, const Cap& face, const std::vector<Station>& st, const HeadSpec& h,
                               const Layout& L) {
  const Form f = formOf(h);
  if (f.nosePad <= 0) return {};
  const glm::vec3 c = st.back().frame.centre;
  const float level = kPadLevel * tipProfile(f).top;
  glm::vec3 pad = c;
  float best = 1e30f;
  for (std::uint32_t v : face.grid) {
    const glm::vec3& p = m.positions[v];
    if (std::fabs(p.x) > kMidline || glm::dot(p - c, L.skullAxis) <= 0) continue;
    const float d = std::fabs(glm::dot(p - c, L.skullUp) - level);
    if (d < best) {
      best = d;
      pad = p;
    }
  }
  const glm::vec3 nostril = pad + glm::vec3(kNostrilApart * f.nosePad, 0, 0);
  return {{pad, kPadRadius * f.nosePad, kPadBulge * f.nosePad}, {nostril, kNostrilRadius * f.nosePad, -kNostrilDepth * f.nosePad}};
}

// The mouth: the lips meet this high in the muzzle's section (0 underside, 1 roof); their line is
// a crease kMouthCrease of the soft tissue deep from the corner to the tip and across the face,
// the upper lip standing out over it by kUpperLip of the crease (a dog's flews).
constexpr float kMouthLevel = 0.3f;
constexpr float kMouthCrease = 0.5f;
constexpr float kUpperLip = 0.5f;

void moveOut(QuadMesh& m, std::uint32_t v, const glm::vec3& centre, float d) {
  const glm::vec3 out = m.positions[v] - centre;
  if (glm::length(out) > 1e-7f) m.positions[v] += glm::normalize(out) * d;
}

// The ring column the lips meet along (left side): the vertex of the mid-muzzle ring nearest the
// mouth's level.
int mouthColumn(const QuadMesh& m, const Tube& t, const std::vector<Station>& st, const HeadSpec& h, const Layout& L) {
  const Form f = formOf(h);
  const int r = headRingNear(st, L, h, 0.5f * (f.mouthAt + 1));
  const Profile p = profileAt(f, alongSkull(L, h, st[static_cast<std::size_t>(r)].frame.centre));
  const RingBasis b = ringBasis(st[static_cast<std::size_t>(r)].frame);
  const int K = t.ringSize();
  int best = K / 4 + 1;
  float bestD = 1e30f;
  for (int k = K / 4 + 1; k < K / 2; ++k) {
    const glm::vec3 q = m.positions[t.rings[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)]] - st[static_cast<std::size_t>(r)].frame.centre;
    const float eta = (glm::dot(q, b.up) + p.bottom) / std::max(p.top + p.bottom, 1e-6f);
    if (std::fabs(eta - kMouthLevel) < bestD) {
      bestD = std::fabs(eta - kMouthLevel);
      best = k;
    }
  }
  return best;
}

void mouthLine(QuadMesh& m, const Tube& t, const Cap& face, const std::vector<Station>& st, const HeadSpec& h,
               const Layout& L) {
  const Form f = formOf(h);
  const int K = t.ringSize(), k = mouthColumn(m, t, st, h, L);
  const float crease = kMouthCrease * (f.beak ? f.sheath : h.margin);
  for (std::size_t i = 1; i < t.rings.size(); ++i) {
    const float share = smooth(f.mouthAt - kMinStationGap, f.mouthAt + kMinStationGap, alongSkull(L, h, st[i].frame.centre));
    if (share <= 0) continue;
    const VertexLoop& ring = t.rings[i];
    const glm::vec3& c = st[i].frame.centre;
    for (int kk : {k, K - k}) moveOut(m, ring[static_cast<std::size_t>(kk)], c, -crease * share);
    for (int kk : {k - 1, K - k + 1}) moveOut(m, ring[static_cast<std::size_t>(kk)], c, kUpperLip * crease * share);
  }
  // Across the face: the cap's grid line from the lips' column on the tip's ring to its mirror.
  const std::uint32_t end = t.rings.back()[static_cast<std::size_t>(k)];
  for (int j = 0; j <= face.n; ++j)
    for (int i = 0; i <= face.n; ++i) {
      if (face.at(i, j) != end) continue;
      const bool row = i == 0 || i == face.n;
      for (int q = 1; q < face.n; ++q) moveOut(m, row ? face.at(q, j) : face.at(i, q), st.back().frame.centre, -crease);
    }
}

}  // namespace

void longHeadFeatures(QuadMesh& m, const Tube& t, const Cap& face, const std::vector<Station>& st, const HeadSpec& h,
                      const Layout& L) {
  std::vector<Bump> bumps = eyeBumps(m, t, st, h, L);
  for (const Bump& b : nosePadBumps(m, face, st, h, L)) bumps.push_back(b);
  applyBumps(m, headMovables(m, t, face, st), bumps);
  mouthLine(m, t, face, st, h, L);
}

// ----- a head carried upright (a human's) -----------------------------------------------------

namespace {

// Directions round from the face's front (the skull's axis) towards the left: the eyes (an
// interpupillary distance of 6.3 cm on a head 15.5 cm wide) and the cheekbones, these below the
// eyes by kCheekboneBelow of the orbit, standing out by kCheekbone of the soft tissue over
// kCheekboneRadius of the orbit; the chin's point by kChin of it over kChinRadius; the lips' line
// a dent kLips of it deep across the mouth's ring.
constexpr float kEyeYaw = 30.0f * kDeg;
constexpr float kCheekboneYaw = 55.0f * kDeg;
constexpr float kCheekboneBelow = 0.5f, kCheekbone = 0.35f, kCheekboneRadius = 0.7f;
constexpr float kChin = 0.4f, kChinRadius = 0.6f;
constexpr float kLips = 0.25f, kLipsRadius = 0.5f;

// The ring vertex whose direction from `centre` lies nearest `dir`.
int vertexToward(const QuadMesh& m, const VertexLoop& ring, const glm::vec3& centre, const glm::vec3& dir) {
  int best = 0;
  float bestDot = -2;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const glm::vec3 q = m.positions[ring[k]] - centre;
    const float d = glm::dot(glm::normalize(q), dir);
    if (d > bestDot) {
      bestDot = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

glm::vec3 aroundFace(const Layout& L, float yaw) { return L.skullAxis * std::cos(yaw) + glm::vec3(std::sin(yaw), 0, 0); }

}  // namespace

void uprightHeadFeatures(Builder& b, const Tube& t, const Cap& crown, const std::vector<Station>& st, const HeadSpec& h,
                         const Layout& L, const UprightFace& face) {
  QuadMesh& m = b.mesh;
  const Form f = formOf(h);
  auto on = [&](int ring, const glm::vec3& dir) {
    const glm::vec3& c = st[static_cast<std::size_t>(ring)].frame.centre;
    const VertexLoop& r = t.rings[static_cast<std::size_t>(ring)];
    return m.positions[r[static_cast<std::size_t>(vertexToward(m, r, c, dir))]];
  };
  const glm::vec3 eye = on(face.eyes, aroundFace(L, kEyeYaw));
  std::vector<Bump> bumps{{eye, kOrbitRadius * f.orbit, -kOrbitDepth * f.orbit}};
  if (f.brow > 0)
    bumps.push_back({eye + L.skullUp * (kBrowAbove * f.orbit) + L.skullAxis * (kBrowAhead * f.orbit), kBrowRadius * f.orbit, f.brow});
  const glm::vec3 cheek = on(face.eyes, aroundFace(L, kCheekboneYaw)) - L.skullUp * (kCheekboneBelow * f.orbit);
  bumps.push_back({cheek, kCheekboneRadius * f.orbit, kCheekbone * h.margin});
  bumps.push_back({on(face.chin, L.skullAxis), kChinRadius * f.orbit, kChin * h.margin});
  bumps.push_back({on(face.mouth, L.skullAxis), kLipsRadius * f.orbit, -kLips * h.margin});
  applyBumps(m, headMovables(m, t, crown, st), bumps);
}

namespace {

// A human ear stands out of the head's side this many degrees behind its widest point, its blade
// swept back kEarOut degrees off the head's side and reaching kEarBladeOfBreadth of the ear's
// breadth back from its root (the rest of the breadth is the root's own).
constexpr float kEarBehind = 20.0f * kDeg, kEarOut = 25.0f * kDeg;
constexpr float kEarBladeOfBreadth = 0.8f;

}  // namespace

void uprightEars(Builder& b, const Tube& t, const std::vector<Station>& st, const HeadSpec& h, const Layout& L,
                 const UprightFace& face) {
  const int n = t.ringSize();
  const VertexLoop& ring = t.rings[static_cast<std::size_t>(face.eyes)];
  const glm::vec3& c = st[static_cast<std::size_t>(face.eyes)].frame.centre;
  const int k = vertexToward(b.mesh, ring, c, aroundFace(L, kPi / 2 + kEarBehind));
  // The column from k towards the back of the head.
  const auto at = [&](int i) { return b.mesh.positions[ring[static_cast<std::size_t>((i + n) % n)]]; };
  const int col = glm::dot(at(k + 1), L.skullAxis) < glm::dot(at(k - 1), L.skullAxis) ? k : (k + n - 1) % n;
  const int last = std::min(face.eyes + 1, static_cast<int>(t.rings.size()) - 1);
  const int spans = std::max(1, last - face.mouth);
  const std::vector<std::uint32_t> left = tubeFaces(b.mesh, t, face.mouth, spans, col, 1);
  const std::vector<std::uint32_t> right = tubeFaces(b.mesh, t, face.mouth, spans, (2 * n - col - 1) % n, 1);
  EarBlade e;
  e.dir = -L.skullAxis * std::cos(kEarOut) + glm::vec3(std::sin(kEarOut), 0, 0);
  e.across = L.skullUp;
  e.front = glm::vec3(1, 0, 0);
  e.length = kEarBladeOfBreadth * h.earWidth;
  e.width = h.earLength;
  e.round = 1;
  cuppedEar(b, left, e);
  e.dir.x = -e.dir.x;
  e.front.x = -e.front.x;
  cuppedEar(b, right, e);
}

// ----- ears ------------------------------------------------------------------------------------

namespace {

// An ear is widest this far along (a pointed ear; a round one at kRoundWidestAt), its point
// kPointedTip of that width (a round one's top kRoundTip), the blade kBladeThickness of the
// width thick from kBladeFrom of the way on (the root is the conch's tube), its cup (the hollow
// facing forwards) kCupDepth of the width deep; the back follows the cup by kBackFollows of it, so
// the blade is a curved shell rather than a plank.
constexpr float kWidestAt = 0.3f, kRoundWidestAt = 0.5f;
constexpr float kPointedTip = 0.1f, kRoundTip = 0.45f;
constexpr float kBladeThickness = 0.14f, kBladeFrom = 0.45f;
constexpr float kCupDepth = 0.2f, kBackFollows = 0.6f;
// A pointed ear thins to this share less of its blade's thickness at its tip (a round one keeps it:
// its top is a rim, not a point).
constexpr float kTipThinning = 0.5f;
// Segments along an ear: about one per edge of its root, at least and at most these many.
constexpr int kMinEarSegments = 3, kMaxEarSegments = 8;

float earHalfWidth(const EarBlade& e, float rootHalf, float v) {
  const float widestAt = lerp(kWidestAt, kRoundWidestAt, e.round);
  const float half = 0.5f * e.width;
  if (v <= widestAt) return lerp(rootHalf, half, smooth(0, widestAt, v));
  const float t = (v - widestAt) / (1 - widestAt);
  const float pointed = lerp(half, kPointedTip * half, t);
  const float round = std::max(kRoundTip * half, half * std::sqrt(std::max(0.0f, 1 - t * t)));
  return lerp(pointed, round, e.round);
}

// The patch's rim lifted again (in place: the caller places it), the copies listed in the order
// of `index` (each current rim vertex's place in the root's rim).
std::vector<std::uint32_t> liftRim(QuadMesh& m, const std::vector<std::uint32_t>& faces,
                                   const std::unordered_map<std::uint32_t, int>& index, std::size_t count) {
  ExtrudeOptions o;
  o.distance = 0;
  o.direction = glm::vec3(0, 0, 1);
  const ExtrudeResult r = extrudePatch(m, faces, o);
  std::vector<std::uint32_t> rim(count, 0);
  for (std::uint32_t q : r.sideQuads) {
    const auto& quad = m.quads[q];  // {a, b, copy b, copy a}
    const auto it = index.find(quad[0]);
    if (it != index.end()) rim[static_cast<std::size_t>(it->second)] = quad[3];
  }
  return rim;
}

}  // namespace

void cuppedEar(Builder& b, const std::vector<std::uint32_t>& faces, const EarBlade& e) {
  QuadMesh& m = b.mesh;
  // The root's rim, by a first lift in place; its vertices' places across and through the blade.
  std::unordered_map<std::uint32_t, int> index;
  std::vector<std::uint32_t> rootRim;
  {
    ExtrudeOptions o;
    o.distance = 0;
    o.direction = e.dir;
    const ExtrudeResult r = extrudePatch(m, faces, o);
    for (std::uint32_t q : r.sideQuads) {
      index[m.quads[q][3]] = static_cast<int>(rootRim.size());
      rootRim.push_back(m.quads[q][0]);
    }
    for (std::uint32_t v : r.newVertices) b.shaped.push_back(v);
  }
  const std::size_t n = rootRim.size();
  glm::vec3 c0(0);
  for (std::uint32_t v : rootRim) c0 += m.positions[v];
  c0 /= static_cast<float>(n);
  const glm::vec3 dir = glm::normalize(e.dir);
  const glm::vec3 across = glm::normalize(e.across - dir * glm::dot(e.across, dir));
  glm::vec3 through = glm::normalize(glm::cross(dir, across));
  if (glm::dot(through, e.front) < 0) through = -through;
  std::vector<float> a(n), side(n);
  float rootHalfW = 1e-6f, rootHalfT = 1e-6f, edge = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::vec3 q = m.positions[rootRim[k]] - c0;
    a[k] = glm::dot(q, across);
    side[k] = glm::dot(q, through) >= 0 ? 1.0f : -1.0f;
    rootHalfW = std::max(rootHalfW, std::fabs(a[k]));
    rootHalfT = std::max(rootHalfT, std::fabs(glm::dot(q, through)));
    edge += glm::length(m.positions[rootRim[(k + 1) % n]] - m.positions[rootRim[k]]) / static_cast<float>(n);
  }
  for (float& x : a) x /= rootHalfW;
  const int segments = std::clamp(static_cast<int>(std::ceil(e.length / std::max(edge, 1e-6f))), kMinEarSegments, kMaxEarSegments);
  // The first lift's copies are the first segment's rim (index maps them); then one lift each.
  std::unordered_map<std::uint32_t, int> current = index;
  for (int j = 1; j <= segments; ++j) {
    std::vector<std::uint32_t> rim(n);
    if (j == 1) {
      for (const auto& [v, k] : current) rim[static_cast<std::size_t>(k)] = v;
    } else {
      rim = liftRim(m, faces, current, n);
      current.clear();
      for (std::size_t k = 0; k < n; ++k) current[rim[k]] = static_cast<int>(k);
      for (std::uint32_t v : rim) b.shaped.push_back(v);
    }
    const float v = static_cast<float>(j) / static_cast<float>(segments);
    const glm::vec3 centre = c0 + dir * (e.length * v) + e.sweep * (v * v);
    const float hw = earHalfWidth(e, rootHalfW, v);
    const float ht = lerp(rootHalfT, 0.5f * kBladeThickness * e.width, smooth(0, kBladeFrom, v)) * (1 - kTipThinning * (1 - e.round) * v * v);
    const float cup = kCupDepth * e.width * std::sqrt(std::sin(kPi * std::min(v, 1.0f)) + 1e-6f);
    for (std::size_t k = 0; k < n; ++k) {
      const float hollow = cup * (1 - a[k] * a[k]) * (side[k] > 0 ? 1.0f : kBackFollows);
      m.positions[rim[k]] = centre + across * (a[k] * hw) + through * (side[k] * ht - hollow);
    }
  }
}
}  // namespace bm::builder::skin_detail
