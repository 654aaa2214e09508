#include "engine/import/import_bones.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "engine/bone_names.h"
#include "engine/import/quadrangulate.h"
#include "engine/builder/bone_shapes.h"
#include "engine/mesh_checks.h"
#include "engine/query/mesh_query.h"

namespace bm::import {
namespace {

// Bone diameters as a share of the skin's radius around them: a limb's bones fill about half
// its skin, a vertebra's body a third of the neck's or trunk's.
constexpr float kLongBoneOfSkin = 0.45f;
constexpr float kVertebraOfSkin = 0.3f;
// Each bone stops this share of its length short of a joint, so neighbours do not touch.
constexpr float kJointGap = 0.06f;
// A bone with a vertex outside the skin is scaled about its centre by this, at most this often.
constexpr float kShrinkStep = 0.85f;
constexpr int kMaxShrinks = 12;
// Where along a manus or pes (from its proximal border to its tip) the digits' bones run.
constexpr float kAutopodStart = 0.08f, kCarpalEnd = 0.2f, kMetapodialEnd = 0.55f, kDigitEnd = 0.93f;
// How far across the autopod's width the outer digits sit from its centre line.
constexpr float kDigitSpread = 0.3f;

std::string twoDigits(const std::string& base, int i) {
  const std::string n = std::to_string(i);
  return base + (n.size() < 2 ? "0" + n : n);
}

// A polyline by arc length.
struct Curve {
  std::vector<glm::vec3> p;
  std::vector<float> s;  // arc length at each point
  explicit Curve(std::vector<glm::vec3> pts) : p(std::move(pts)) {
    s.assign(p.size(), 0);
    for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + glm::length(p[i] - p[i - 1]);
  }
  float length() const { return s.empty() ? 0 : s.back(); }
  glm::vec3 at(float t) const {
    t = std::clamp(t, 0.0f, length());
    for (std::size_t i = 1; i < p.size(); ++i)
      if (t <= s[i] || i + 1 == p.size()) {
        const float seg = s[i] - s[i - 1];
        return seg > 0 ? p[i - 1] + (p[i] - p[i - 1]) * ((t - s[i - 1]) / seg) : p[i];
      }
    return p.empty() ? glm::vec3(0) : p[0];
  }
  glm::vec3 tangent(float t) const {
    const float h = std::max(1e-4f, 0.01f * length());
    const glm::vec3 d = at(t + h) - at(t - h);
    return glm::length(d) > 0 ? glm::normalize(d) : glm::vec3(0, 0, 1);
  }
  float project(const glm::vec3& q) const {
    float best = 1e30f, tb = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const glm::vec3 d = p[i] - p[i - 1];
      const float len2 = glm::dot(d, d);
      const float u = len2 > 0 ? std::clamp(glm::dot(q - p[i - 1], d) / len2, 0.0f, 1.0f) : 0.0f;
      const float dist = glm::length(p[i - 1] + d * u - q);
      if (dist < best) best = dist, tb = s[i - 1] + u * (s[i] - s[i - 1]);
    }
    return tb;
  }
};

glm::vec3 borderCentre(const CutPart& p, Slot neighbour) {
  glm::vec3 c(0);
  for (const Border& b : p.borders)
    if (b.neighbour == neighbour) {
      for (std::uint32_t v : b.loop) c += p.skin.positions[v];
      return c / static_cast<float>(b.loop.size());
    }
  return meanPoint(p.skin.positions);
}

float skinRadius(const CutPart& p, const glm::vec3& at) {
  float best = 1e30f;
  for (const glm::vec3& v : p.skin.positions) best = std::min(best, glm::length(v - at));
  return best;
}

glm::vec3 dorsalOf(const glm::vec3& cranial) {
  const glm::vec3 d = glm::cross(cranial, glm::vec3(1, 0, 0));
  return glm::length(d) > 1e-4f ? glm::normalize(d) : glm::vec3(0, 1, 0);
}

struct Context {
  const SkinnedModel& m;
  const JointMapping& map;
  const CutResult& cut;
  const PlanCounts& counts;
  builder::SlotBones& out;
  const CutPart& part(Slot s) const { return *cut.parts[static_cast<int>(s)]; }
  std::vector<Bone>& bones(Slot s) { return out[static_cast<int>(s)]; }
  // The first joint of a slot: mapped to it, its parent not.
  int firstJoint(Slot s) const {
    for (std::size_t j = 0; j < m.joints.size(); ++j)
      if (map.slotOf[j] == s && (m.joints[j].parent < 0 || map.slotOf[m.joints[j].parent] != s)) return static_cast<int>(j);
    return -1;
  }
};

// Which way a curve runs: towards the head (the spine's) or away from it (the tail's).
enum class CurveRuns { Cranially, Caudally };

// Vertebrae evenly along the curve between t0 and t1 (t1 > t0: numbered from t1's end), each with
// its front towards the head and its neural spine dorsal, whichever way the curve runs.
void vertebrae(Context& c, Slot s, const Curve& curve, float t0, float t1, const std::string& base, int count,
               bool numberFromEnd, CurveRuns runs) {
  if (count <= 0 || t1 <= t0) return;
  const float len = (t1 - t0) / static_cast<float>(count);
  for (int i = 1; i <= count; ++i) {
    const float t = numberFromEnd ? t1 - len * (i - 0.5f) : t0 + len * (i - 0.5f);
    const glm::vec3 centre = curve.at(t), cranial = curve.tangent(t) * (runs == CurveRuns::Cranially ? 1.0f : -1.0f);
    const float d = std::min(kVertebraOfSkin * 2 * skinRadius(c.part(s), centre), len * 0.9f);
    c.bones(s).push_back(builder::vertebra(twoDigits(base, i), centre, cranial, dorsalOf(cranial), len * (1 - kJointGap),
                                           d, d * 0.5f, d * 0.45f, 0.1f));
  }
}

// The spine from the root joint to the head's first joint, through the joints' heads.
Curve spineCurve(const Context& c) {
  const int head = c.firstJoint(Slot::Head);
  std::vector<glm::vec3> pts;
  for (int j = head; j >= 0; j = c.m.joints[j].parent) pts.push_back(c.m.joints[j].head);
  std::reverse(pts.begin(), pts.end());
  // A root that is no vertebra (this project's rig roots at the pelvis, whose head lies below and
  // ahead of the sacrum; other rigs root on the ground) lies off the spine: the curve would run
  // from it back up to the sacrum and then forward again, and the hips, the sacrum and the tail's
  // cut would project onto that detour. Root-end points where the chain turns by more than this
  // are left out.
  constexpr float kMaxSpineTurnDegrees = 60.0f;
  const float minCos = std::cos(glm::radians(kMaxSpineTurnDegrees));
  while (pts.size() >= 3) {
    const glm::vec3 a = pts[1] - pts[0], b = pts[2] - pts[1];
    const float la = glm::length(a), lb = glm::length(b);
    if (la > 0 && lb > 0 && glm::dot(a, b) >= minCos * la * lb) break;
    pts.erase(pts.begin());
  }
  if (pts.size() < 2) pts.push_back(c.m.joints[head].tail);
  // On past the root as far as the abdomen reaches, so a cut or the hips behind the root joint
  // still project onto the spine rather than onto its end.
  const Aabb abdomen = bounds(c.part(Slot::Abdomen).skin.positions);
  const glm::vec3 back = pts.front() - pts.back();
  if (glm::length(back) > 0) pts.insert(pts.begin(), pts[0] + glm::normalize(back) * glm::length(abdomen.size()));
  return Curve(pts);
}

// A chain of joints of one slot from its first joint, each to the child that stays in the slot.
Curve slotChain(const Context& c, Slot s) {
  std::vector<glm::vec3> pts;
  int j = c.firstJoint(s);
  int last = j;
  for (int guard = 0; j >= 0 && guard < static_cast<int>(c.m.joints.size()); ++guard) {
    pts.push_back(c.m.joints[j].head);
    last = j;
    int next = -1;
    for (std::size_t k = 0; k < c.m.joints.size(); ++k)
      if (c.m.joints[k].parent == j && c.map.slotOf[k] == s) { next = static_cast<int>(k); break; }
    j = next;
  }
  if (last >= 0) pts.push_back(c.m.joints[last].tail);
  return Curve(pts);
}

struct SpineMarks {
  float hips = 0, sacrumEnd = 0, chestAbdomen = 0, neckChest = 0, headNeck = 0;
};

void spineBones(Context& c, const Curve& sp, SpineMarks& k) {
  const glm::vec3 hipL = borderCentre(c.part(Slot::LtThigh), Slot::Abdomen);
  const glm::vec3 hipR = borderCentre(c.part(Slot::RtThigh), Slot::Abdomen);
  k.hips = sp.project(0.5f * (hipL + hipR));
  k.chestAbdomen = sp.project(borderCentre(c.part(Slot::Chest), Slot::Abdomen));
  k.neckChest = sp.project(borderCentre(c.part(Slot::Chest), Slot::Neck));
  k.headNeck = sp.project(borderCentre(c.part(Slot::Neck), Slot::Head));
  // The sacrum takes this share of the span from the hips to the chest's cut.
  constexpr float kSacrumShare = 0.22f;
  const float gap = kJointGap * 0.5f * (k.neckChest - k.chestAbdomen) / std::max(c.counts.thoracic, 1);
  // A bird's synsacrum (lumbars, sacrals and the first caudals fused) runs from the hips to the
  // chest.
  const bool bird = c.counts.plan == builder::BodyPlan::Bird;
  k.sacrumEnd = bird ? k.chestAbdomen - gap : k.hips + kSacrumShare * (k.chestAbdomen - k.hips);
  vertebrae(c, Slot::Abdomen, sp, k.sacrumEnd, k.chestAbdomen - gap, "Lumbar", c.counts.lumbar, true, CurveRuns::Cranially);
  vertebrae(c, Slot::Chest, sp, k.chestAbdomen + gap, k.neckChest - gap, "Thoracic", c.counts.thoracic, true, CurveRuns::Cranially);
  vertebrae(c, Slot::Neck, sp, k.neckChest + gap, k.headNeck - gap, "Cervical", c.counts.cervical, true, CurveRuns::Cranially);
  const float t = 0.5f * (k.hips + k.sacrumEnd), len = (k.sacrumEnd - k.hips) * (1 - kJointGap);
  const glm::vec3 cr = sp.tangent(t);
  const float d = std::min(kVertebraOfSkin * 2 * skinRadius(c.part(Slot::Abdomen), sp.at(t)), len);
  c.bones(Slot::Abdomen).push_back(
      builder::vertebra(bird ? "Synsacrum" : "Sacrum", sp.at(t), cr, dorsalOf(cr), len, d, d * 0.5f, d * 0.6f));
}

// A left rib for each thoracic, from its vertebra round the chest's cross-section there (an
// ellipse inside the skin's section), the front ones to a sternum on the midline; the right
// ribs are their mirrors (makeParts).
void ribBones(Context& c, const Curve& sp, const SpineMarks& k) {
  // The ribs' ellipse fills this share of the skin's section; this share of the ribs (from the
  // front) reach the sternum, as a dog's 9 of 13; the arc runs between these angles (degrees,
  // from the side towards dorsal), as the builder's.
  constexpr float kRibOfSection = 0.8f, kSternalShare = 0.7f;
  constexpr float kArcStart = 70.0f, kArcEnd = -90.0f;
  constexpr int kArcSamples = 8;
  const int n = c.counts.thoracic;
  const float gap = kJointGap * 0.5f * (k.neckChest - k.chestAbdomen) / std::max(n, 1);
  const float t0 = k.chestAbdomen + gap, t1 = k.neckChest - gap, len = (t1 - t0) / static_cast<float>(std::max(n, 1));
  const CutPart& chest = c.part(Slot::Chest);
  std::vector<glm::vec3> sternalTips;
  for (int i = 1; i <= n; ++i) {
    const float t = t1 - len * (i - 0.5f);
    const glm::vec3 centre = sp.at(t), cr = sp.tangent(t), up = dorsalOf(cr);
    float halfWidth = 0, lo = 0, hi = 0;
    for (const glm::vec3& v : chest.skin.positions) {
      if (std::abs(glm::dot(v - centre, cr)) > len) continue;
      halfWidth = std::max(halfWidth, std::abs(v.x));
      lo = std::min(lo, glm::dot(v - centre, up)), hi = std::max(hi, glm::dot(v - centre, up));
    }
    if (halfWidth <= 0 || hi - lo <= 0) continue;
    const float a = kRibOfSection * halfWidth, b = kRibOfSection * 0.5f * (hi - lo);
    const glm::vec3 mid = centre + up * (0.5f * (lo + hi));
    const float d = std::min(kVertebraOfSkin * 2 * skinRadius(chest, centre), len * 0.9f);
    const bool sternal = i <= static_cast<int>(kSternalShare * static_cast<float>(n) + 0.5f);
    std::vector<glm::vec3> path{centre + glm::vec3(d * 0.55f, 0, 0) + up * (d * 0.2f)};
    for (int q = 0; q < kArcSamples; ++q) {
      const float phi = glm::radians(kArcStart + (kArcEnd - kArcStart) * static_cast<float>(q) / (kArcSamples - 1));
      const float end = sternal ? 1.0f : 0.6f;  // floating ribs stop short of the sternum
      if (static_cast<float>(q) / (kArcSamples - 1) > end) break;
      path.push_back(mid + glm::vec3(a * std::cos(phi), 0, 0) + up * (b * std::sin(phi)));
    }
    if (sternal) path.back().x = d * 0.35f, sternalTips.push_back(path.back());
    c.bones(Slot::Chest).push_back(builder::rib(twoDigits("LtRib", i), path, d * 0.45f, cr));
  }
  if (sternalTips.size() < 2) return;
  glm::vec3 front = sternalTips.front(), back = sternalTips.back();
  front.x = back.x = 0;
  const float d = 0.5f * glm::length(front - back) / static_cast<float>(sternalTips.size());
  c.bones(Slot::Chest).push_back(builder::sternum("Sternum", front, back, d, -dorsalOf(sp.tangent(t0)), 0.0f));
}

void pelvisBone(Context& c, const Curve& sp, const SpineMarks& k) {
  // The acetabulum sits this share of the way from the hip's border in towards the midline.
  constexpr float kAcetabulumInset = 0.2f;
  glm::vec3 acet = borderCentre(c.part(Slot::LtThigh), Slot::Abdomen);
  acet.x *= 1 - kAcetabulumInset;
  const glm::vec3 spineAt = sp.at(k.hips), cr = sp.tangent(k.hips), up = dorsalOf(cr);
  const float blade = 0.5f * glm::length(acet - spineAt);
  glm::vec3 crest = sp.at(k.sacrumEnd) + up * (0.2f * blade);
  crest.x = acet.x * 0.75f;
  glm::vec3 isch = acet - cr * blade;
  isch.x = acet.x * 0.6f;
  glm::vec3 pub = acet - up * (0.5f * blade);
  pub.x = 0;
  const float cup = kLongBoneOfSkin * skinRadius(c.part(Slot::LtThigh), borderCentre(c.part(Slot::LtThigh), Slot::Abdomen));
  c.bones(Slot::Abdomen).push_back(builder::pelvis("Pelvis", acet, crest, isch, pub, blade, cup));
}

void tailBones(Context& c) {
  if (!c.cut.parts[static_cast<int>(Slot::Tail)] || c.firstJoint(Slot::Tail) < 0) return;
  const Curve tail = slotChain(c, Slot::Tail);
  const float t0 = tail.project(borderCentre(c.part(Slot::Tail), Slot::Abdomen)), t1 = tail.length() * 0.97f;
  if (c.counts.plan != builder::BodyPlan::Bird) {
    vertebrae(c, Slot::Tail, tail, t0, t1, "Caudal", c.counts.caudal, false, CurveRuns::Caudally);
    return;
  }
  // A bird's last caudals are fused into the pygostyle, which carries the tail feathers: this
  // share of the tail's chain (an eagle's is about as long as two free caudals).
  constexpr float kPygostyleShare = 0.25f;
  const float tp = t1 - kPygostyleShare * (t1 - t0);
  vertebrae(c, Slot::Tail, tail, t0, tp, "Caudal", c.counts.caudal, false, CurveRuns::Caudally);
  const float t = 0.5f * (tp + t1), len = (t1 - tp) * (1 - kJointGap);
  const glm::vec3 cr = -tail.tangent(t);
  const float d = std::min(kVertebraOfSkin * 2 * skinRadius(c.part(Slot::Tail), tail.at(t)), len);
  c.bones(Slot::Tail).push_back(builder::vertebra("Pygostyle", tail.at(t), cr, dorsalOf(cr), len, d, d * 0.8f, d * 0.5f));
}

void skullBone(Context& c) {
  const CutPart& head = c.part(Slot::Head);
  const glm::vec3 base = borderCentre(head, Slot::Neck);
  glm::vec3 tip = base;
  for (const glm::vec3& v : head.skin.positions)
    if (v.z > tip.z) tip = v;
  const Aabb box = bounds(head.skin.positions);
  glm::vec3 axis = tip - base;
  axis = glm::length(axis) > 0 ? glm::normalize(axis) : glm::vec3(0, 0, 1);
  builder::SkullShape shape;
  // The skull fills this share of the head's skin each way.
  constexpr float kSkullOfHead = 0.55f;
  shape.length = 0.85f * glm::length(tip - base);
  shape.craniumWidth = kSkullOfHead * box.size().x;
  shape.craniumHeight = kSkullOfHead * box.size().y;
  shape.snoutWidth = 0.6f * shape.craniumWidth;
  shape.snoutHeight = 0.6f * shape.craniumHeight;
  const glm::vec3 up = builder::perpendicularTowards(axis, glm::vec3(0, 1, 0));
  c.bones(Slot::Head).push_back(builder::skull("Skull", base + axis * (0.05f * shape.length), axis, up, shape, base, axis));
}

// A long bone between a part's proximal and distal borders, sized to the skin at its ends.
void limbBone(Context& c, Slot s, const std::string& name) {
  const CutPart& p = c.part(s);
  const glm::vec3 a0 = borderCentre(p, *proximalSlot(s));
  Slot distal = s;
  for (Slot n : neighbours(s))
    if (n != *proximalSlot(s)) distal = n;
  const glm::vec3 b0 = borderCentre(p, distal);
  const glm::vec3 a = a0 + (b0 - a0) * kJointGap, b = b0 - (b0 - a0) * kJointGap;
  const float dp = 2 * kLongBoneOfSkin * skinRadius(p, a0), dd = 2 * kLongBoneOfSkin * skinRadius(p, b0);
  const float ds = 0.6f * std::min(dp, dd);
  const glm::vec3 lateral = builder::perpendicularTowards(glm::normalize(b - a), glm::vec3(1, 0, 0));
  c.bones(s).push_back(builder::longBone(std::string(sideName(slotSide(s))) + name, a, b, dp, ds, dd, lateral));
}

void scapulaBone(Context& c, const Curve& sp) {
  const glm::vec3 shoulder = borderCentre(c.part(Slot::Chest), Slot::LtUpperArm);
  const glm::vec3 spineNear = sp.at(sp.project(shoulder));
  const glm::vec3 cr = sp.tangent(sp.project(shoulder)), up = dorsalOf(cr);
  // The glenoid sits this share of the way from the shoulder's border towards the spine; the
  // blade reaches this share of the way up to it.
  constexpr float kGlenoidInset = 0.2f, kBladeReach = 0.75f;
  const glm::vec3 glenoid = shoulder + (spineNear - shoulder) * kGlenoidInset;
  const float reach = glm::length(spineNear - shoulder);
  glm::vec3 dorsal = glenoid + up * (kBladeReach * reach);
  dorsal.x = std::max(dorsal.x, 0.5f * glenoid.x);
  const float width = 0.4f * glm::length(dorsal - glenoid);
  c.bones(Slot::Chest).push_back(builder::scapula("LtScapula", glenoid, dorsal, cr, glm::vec3(1, 0, 0), width, 0.12f * width));
}

struct Autopod {
  glm::vec3 base{0}, axis{0, -1, 0}, lateral{1, 0, 0};
  float length = 0, width = 0;
  std::vector<glm::vec3> centre;  // the skin's centre line at fractions 0, 0.1, ..., 1
  glm::vec3 at(float f) const {
    const float x = std::clamp(f, 0.0f, 1.0f) * static_cast<float>(centre.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(x), centre.size() - 2);
    return centre[i] + (centre[i + 1] - centre[i]) * (x - static_cast<float>(i));
  }
};

Autopod autopodOf(const CutPart& p, Slot proximal) {
  // The centre line is sampled at this many intervals, each from a slice this wide.
  constexpr int kSamples = 10;
  constexpr float kSlice = 0.08f;
  Autopod a;
  a.base = borderCentre(p, proximal);
  glm::vec3 tip = a.base;
  for (const glm::vec3& v : p.skin.positions)
    if (glm::length(v - a.base) > glm::length(tip - a.base)) tip = v;
  a.length = glm::length(tip - a.base);
  a.axis = a.length > 0 ? (tip - a.base) / a.length : glm::vec3(0, -1, 0);
  a.lateral = builder::perpendicularTowards(a.axis, glm::vec3(1, 0, 0));
  for (int k = 0; k <= kSamples; ++k) {
    const float f = static_cast<float>(k) / kSamples;
    glm::vec3 sum(0);
    int n = 0;
    float lo = 1e30f, hi = -1e30f;
    for (const glm::vec3& v : p.skin.positions) {
      const float g = glm::dot(v - a.base, a.axis) / std::max(a.length, 1e-6f);
      if (std::abs(g - f) > kSlice) continue;
      sum += v, ++n;
      lo = std::min(lo, glm::dot(v, a.lateral)), hi = std::max(hi, glm::dot(v, a.lateral));
    }
    // The slice's mean across the axis, at the sample's own place along it: slices overlap, and
    // a foot whose rings lie in the overlap would otherwise give two samples one point (a digit
    // bone of no length).
    const glm::vec3 onAxis = a.base + a.axis * (f * a.length);
    const glm::vec3 mean = n ? sum / static_cast<float>(n) : onAxis;
    a.centre.push_back(onAxis + (mean - a.base) - a.axis * glm::dot(mean - a.base, a.axis));
    if (k == kSamples / 2 && n) a.width = hi - lo;
  }
  return a;
}

// A bird's autopod: the carpometacarpus (wing) or tarsometatarsus (foot) along its centre line,
// then the digits, each with a bird's phalanges (wing: the alula's 1, 2 and 1; foot: 2, 3, 4
// and 5 from the hallux), spread across its width (the hallux laid medially with the toes; a
// model's own bone meshes would turn it back).
void birdDigitBones(Context& c, Slot s, bool manus, const Autopod& a) {
  const std::string sd(sideName(slotSide(s)));
  const std::vector<int> phalanges = manus ? std::vector<int>{1, 2, 1} : std::vector<int>{2, 3, 4, 5};
  const int digits = static_cast<int>(phalanges.size());
  const float d = std::max(1e-4f, 0.5f * a.width / static_cast<float>(digits));
  const glm::vec3 lat = a.lateral;
  c.bones(s).push_back(builder::longBone(sd + (manus ? "Carpometacarpus" : "Tarsometatarsus"), a.at(kAutopodStart),
                                         a.at(kMetapodialEnd), 2 * d, 1.2f * d, 2 * d, lat));
  for (int k = 0; k < digits; ++k) {
    const float across = digits > 1 ? (static_cast<float>(k) / (digits - 1) - 0.5f) * 2 * kDigitSpread * a.width : 0.0f;
    auto point = [&](float f) { return a.at(f) + a.lateral * across; };
    const std::string n = std::to_string(k + 1);
    const float step = (kDigitEnd - kMetapodialEnd - 0.02f) / static_cast<float>(phalanges[k]);
    for (int q = 1; q <= phalanges[k]; ++q) {
      const float f0 = kMetapodialEnd + 0.02f + step * static_cast<float>(q - 1);
      c.bones(s).push_back(builder::longBone(sd + "Phalanx" + n + "_" + std::to_string(q), point(f0 + 0.01f),
                                             point(f0 + step - 0.01f), d * 0.9f, d * 0.55f, d * 0.8f, lat));
    }
  }
}

void digitBones(Context& c, Slot s, bool manus, int digits) {
  const Autopod a = autopodOf(c.part(s), *proximalSlot(s));
  if (c.counts.plan == builder::BodyPlan::Bird) {
    birdDigitBones(c, s, manus, a);
    return;
  }
  const std::string sd(sideName(slotSide(s)));
  const int first = digits >= 5 ? 1 : 2;
  const float d = std::max(1e-4f, 0.5f * a.width / static_cast<float>(digits));
  for (int k = 0; k < digits; ++k) {
    const int digit = first + k;
    const float across = digits > 1 ? (static_cast<float>(k) / (digits - 1) - 0.5f) * 2 * kDigitSpread * a.width : 0.0f;
    auto point = [&](float f) { return a.at(f) + a.lateral * across; };
    const glm::vec3 lat = a.lateral;
    const std::string n = std::to_string(digit);
    c.bones(s).push_back(builder::longBone(sd + (manus ? "Carpal" : "Tarsal") + n, point(kAutopodStart),
                                           point(kCarpalEnd), d, d * 0.8f, d, lat));
    c.bones(s).push_back(builder::longBone(sd + (manus ? "Metacarpal" : "Metatarsal") + n, point(kCarpalEnd + 0.02f),
                                           point(kMetapodialEnd), d, d * 0.6f, d, lat));
    const int phalanges = digit == 1 ? 2 : 3;
    const float step = (kDigitEnd - kMetapodialEnd - 0.02f) / static_cast<float>(phalanges);
    for (int q = 1; q <= phalanges; ++q) {
      const float f0 = kMetapodialEnd + 0.02f + step * static_cast<float>(q - 1);
      c.bones(s).push_back(builder::longBone(sd + "Phalanx" + n + "_" + std::to_string(q), point(f0 + 0.01f),
                                             point(f0 + step - 0.01f), d * 0.9f, d * 0.55f, d * 0.8f, lat));
    }
  }
}

TriMesh closedSurface(const SkinnedModel& model) {
  const SkinnedModel q = quadrangulated(model);
  TriMesh t;
  t.positions = q.positions;
  for (const auto& f : q.faces)
    for (std::size_t i = 1; i + 1 < f.size(); ++i) t.triangles.push_back({f[0], f[i], f[i + 1]});
  return t;
}

// Each bone with a vertex outside the skin shrinks about its centre until it is inside (one
// inside test of every bone vertex per round).
int shrinkInside(builder::SlotBones& bones, const TriMesh& surface) {
  const std::unique_ptr<MeshQuery> query = MeshQuery::build(surface);
  if (!query) return 0;
  std::vector<Bone*> all;
  for (auto& list : bones)
    for (Bone& b : list) all.push_back(&b);
  std::vector<bool> shrunk(all.size(), false);
  for (int round = 0; round < kMaxShrinks; ++round) {
    std::vector<bool> outside(all.size(), false);
    bool any = false;
    for (std::size_t i = 0; i < all.size(); ++i)
      for (const glm::vec3& v : all[i]->mesh.positions)
        if (!query->inside(v)) {
          outside[i] = any = true;
          break;
        }
    if (!any) break;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!outside[i]) continue;
      Bone& b = *all[i];
      const glm::vec3 c = meanPoint(b.mesh.positions);
      for (glm::vec3& v : b.mesh.positions) v = c + (v - c) * kShrinkStep;
      for (JointDiameter& j : b.jointDiameters) j.diameter *= kShrinkStep;
      shrunk[i] = true;
    }
  }
  return static_cast<int>(std::count(shrunk.begin(), shrunk.end(), true));
}

// Whether a joint is a bird's: named so by this project's rig, or a Rigify bird metarig's.
bool birdJoint(const ModelJoint& j) {
  if (const auto n = parseBoneName(j.boneHint))
    for (BoneBase b : {BoneBase::Carpometacarpus, BoneBase::Tarsometatarsus, BoneBase::Synsacrum, BoneBase::Pygostyle})
      if (n->base == b) return true;
  return j.name.rfind("beak", 0) == 0 || j.name.rfind("feather", 0) == 0;
}

// The index of the point of `pts` nearest `q` (brute force: a bone has a few hundred vertices).
std::size_t nearestOf(const std::vector<glm::vec3>& pts, const glm::vec3& q) {
  std::size_t best = 0;
  float bestD = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (const float d = glm::distance(pts[i], q); d < bestD) bestD = d, best = i;
  return best;
}

// `generated` with the model's mesh: each model vertex takes the binding of the generated vertex
// nearest it, and each joint the model vertices whose nearest generated vertex is the joint's,
// plus the model vertex nearest each of the joint's own (so no joint is left empty). Nearness is
// measured where both lie: the generated bone is laid along the model's own joint chain, so its
// ends are where the model's bone ends are, and a joint keeps its place (a bone turned to its
// own principal axes instead moved the dog's caudal joints by 2 cm).
Bone withModelMesh(const Bone& generated, const TriMesh& model) {
  const std::vector<glm::vec3>& gl = generated.mesh.positions;
  const std::vector<glm::vec3>& ml = model.positions;
  std::vector<std::size_t> nearest(ml.size());
  for (std::size_t v = 0; v < ml.size(); ++v) nearest[v] = nearestOf(gl, ml[v]);
  Bone b = generated;
  b.mesh = model;
  b.binding.assign(model.positions.size(), 0);
  for (std::size_t v = 0; v < ml.size(); ++v) b.binding[v] = generated.binding[nearest[v]];
  for (std::size_t j = 0; j < b.joints.size(); ++j) {
    const std::set<std::uint32_t> own(generated.joints[j].vertices.begin(), generated.joints[j].vertices.end());
    std::set<std::uint32_t> vs;
    for (std::size_t v = 0; v < ml.size(); ++v)
      if (own.count(static_cast<std::uint32_t>(nearest[v]))) vs.insert(static_cast<std::uint32_t>(v));
    for (std::uint32_t u : own) vs.insert(static_cast<std::uint32_t>(nearestOf(ml, gl[u])));
    b.joints[j].vertices.assign(vs.begin(), vs.end());
  }
  b.mesh.version = generated.mesh.version + 1;
  return b;
}

// The generated bone a model bone mesh stands for: by its node's name, its joint's extras, or
// the one bone generated in its joint's slot; null when none (or a right-side one). Bone names
// repeat across slots (a manus and a pes both have LtPhalanx2_1), so a name is looked up in its
// slot only: the one the node's name starts with, else the joint's.
Bone* boneForMesh(const SkinnedModel& model, const JointMapping& map, const ModelBoneMesh& mesh, builder::SlotBones& bones) {
  // Slots by index, -1 for none (an optional<Slot> here tripped GCC's maybe-uninitialized).
  auto named = [&](int slot, const std::string& name) -> Bone* {
    if (slot < 0) return nullptr;
    for (Bone& b : bones[slot])
      if (b.name == name) return &b;
    return nullptr;
  };
  const bool jointKnown = mesh.joint >= 0 && static_cast<std::size_t>(mesh.joint) < model.joints.size();
  const int jointSlot = jointKnown && map.slotOf[mesh.joint] ? static_cast<int>(*map.slotOf[mesh.joint]) : -1;
  // A mesh that names its bone (this project's rig: `LtPes_LtPhalanx2_1`) stands for that bone
  // or for none: an ulna's mesh must not take the radius's place.
  if (const auto under = mesh.name.find('_'); under != std::string::npos && parseBoneName(mesh.name.substr(under + 1))) {
    const std::optional<Slot> slot = slotFromName(mesh.name.substr(0, under));
    return named(slot ? static_cast<int>(*slot) : jointSlot, mesh.name.substr(under + 1));
  }
  if (!jointKnown) return nullptr;
  if (parseBoneName(model.joints[mesh.joint].boneHint)) return named(jointSlot, model.joints[mesh.joint].boneHint);
  if (jointSlot < 0 || slotSide(static_cast<Slot>(jointSlot)) == Side::Right) return nullptr;
  auto& inSlot = bones[jointSlot];
  return inSlot.size() == 1 ? &inSlot.front() : nullptr;
}

// Right-side meshes of this project's rig (`RtThigh_RtFemur`): the right parts are the left's
// mirror, so they are not used.
bool rightSideMesh(const SkinnedModel& model, const JointMapping& map, const ModelBoneMesh& mesh) {
  const auto under = mesh.name.find('_');
  if (mesh.name.rfind("Rt", 0) == 0 || (under != std::string::npos && mesh.name.compare(under + 1, 2, "Rt") == 0)) return true;
  return mesh.joint >= 0 && static_cast<std::size_t>(mesh.joint) < model.joints.size() && map.slotOf[mesh.joint] &&
         slotSide(*map.slotOf[mesh.joint]) == Side::Right;
}

void useModelBoneMeshes(const SkinnedModel& model, const JointMapping& map, BoneResult& r) {
  for (const ModelBoneMesh& mesh : model.boneMeshes) {
    if (mesh.mesh.positions.empty() || mesh.mesh.triangles.empty() || rightSideMesh(model, map, mesh)) continue;
    if (Bone* b = boneForMesh(model, map, mesh, r.bones)) {
      *b = withModelMesh(*b, mesh.mesh);
      ++r.fromModel;
    } else {
      r.unusedMeshes.push_back(mesh.name);
    }
  }
}

}  // namespace

PlanCounts nearestPlan(const SkinnedModel& m, const JointMapping& map, const CutResult& cut) {
  PlanCounts p;
  const glm::vec3 trunk = meanPoint(cut.parts[static_cast<int>(Slot::Chest)]->skin.positions) -
                          meanPoint(cut.parts[static_cast<int>(Slot::Abdomen)]->skin.positions);
  if (std::any_of(m.joints.begin(), m.joints.end(), birdJoint)) {
    // A golden eagle's (assets/animals/eagle/specimen.json): the synsacrum instead of lumbars.
    p.plan = builder::BodyPlan::Bird;
    p.cervical = 14, p.thoracic = 7, p.lumbar = 0, p.caudal = 5, p.manusDigits = 3, p.pesDigits = 4;
  } else if (std::abs(trunk.y) > std::abs(trunk.z)) {
    p.plan = builder::BodyPlan::Biped;
    p.thoracic = 12, p.lumbar = 5, p.caudal = 4, p.pesDigits = 5;
  }
  // A rig this project wrote names every vertebra: its own counts.
  int cervical = 0, thoracic = 0, lumbar = 0, caudal = 0;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const auto n = parseBoneName(m.joints[j].boneHint);
    if (!n || !map.slotOf[j]) continue;
    cervical += n->base == BoneBase::Cervical;
    thoracic += n->base == BoneBase::Thoracic;
    lumbar += n->base == BoneBase::Lumbar;
    caudal += n->base == BoneBase::Caudal && *map.slotOf[j] == Slot::Tail;
  }
  if (cervical) p.cervical = cervical;
  if (thoracic) p.thoracic = thoracic;
  if (lumbar || p.plan == builder::BodyPlan::Bird) p.lumbar = lumbar;
  if (caudal) p.caudal = caudal;
  return p;
}

BoneResult generateBones(const SkinnedModel& model, const JointMapping& mapping, const CutResult& cut,
                         const PlanCounts& counts) {
  BoneResult r;
  Context c{model, mapping, cut, counts, r.bones};
  if (c.firstJoint(Slot::Head) < 0) {
    r.problems.push_back("no head joint to run the spine to");
    return r;
  }
  const Curve sp = spineCurve(c);
  SpineMarks marks;
  spineBones(c, sp, marks);
  if (!(marks.hips < marks.chestAbdomen && marks.chestAbdomen < marks.neckChest && marks.neckChest < marks.headNeck))
    r.problems.push_back("the spine's joints do not run from the hips through the chest and neck to the head in order");
  pelvisBone(c, sp, marks);
  ribBones(c, sp, marks);
  tailBones(c);
  skullBone(c);
  scapulaBone(c, sp);
  limbBone(c, Slot::LtUpperArm, "Humerus");
  limbBone(c, Slot::LtForearm, "Radius");
  limbBone(c, Slot::LtThigh, "Femur");
  limbBone(c, Slot::LtLowerLeg, counts.plan == builder::BodyPlan::Bird ? "Tibiotarsus" : "Tibia");
  digitBones(c, Slot::LtManus, true, counts.manusDigits);
  digitBones(c, Slot::LtPes, false, counts.pesDigits);
  useModelBoneMeshes(model, mapping, r);
  r.shrunk = shrinkInside(r.bones, closedSurface(model));
  return r;
}

}  // namespace bm::import
