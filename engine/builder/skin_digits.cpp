// The skin builder's digits (contract in skin_detail.h): separate toes lifted out of an autopod's
// pad along their bones, and claws as lumps on a paw.
#include "engine/builder/skin_detail.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/builder/bone_shapes.h"

namespace bm::builder::skin_detail {
namespace {

const Bone* findBone(const std::vector<Bone>& bones, const std::string& name) {
  for (const Bone& bn : bones)
    if (bn.name == name) return &bn;
  return nullptr;
}

// The bone's vertex furthest from `from` along `dir` (a claw's point).
glm::vec3 furthestAlong(const Bone& bone, const glm::vec3& from, const glm::vec3& dir) {
  glm::vec3 best = from;
  for (const glm::vec3& p : bone.mesh.positions)
    if (glm::dot(p - from, dir) > glm::dot(best - from, dir)) best = p;
  return best;
}

// A patch of quads: the centre of its vertices, its unit normal (the sum of its quads'), and the
// nearest vertex's distance from the centre across the normal (how wide a toe it can hold).
struct PatchInfo {
  glm::vec3 centre{0}, normal{0};
  float reach = 0;
};
PatchInfo patchInfo(const QuadMesh& m, const std::vector<std::uint32_t>& faces) {
  PatchInfo pi;
  std::vector<std::uint32_t> vs;
  for (std::uint32_t q : faces) {
    const auto& f = m.quads[q];
    vs.insert(vs.end(), f.begin(), f.end());
    pi.normal += glm::cross(m.positions[f[2]] - m.positions[f[0]], m.positions[f[3]] - m.positions[f[1]]);
  }
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  for (std::uint32_t v : vs) pi.centre += m.positions[v];
  pi.centre /= static_cast<float>(vs.size());
  pi.normal = glm::normalize(pi.normal);
  pi.reach = 1e30f;
  for (std::uint32_t v : vs) {
    const glm::vec3 d = m.positions[v] - pi.centre;
    pi.reach = std::min(pi.reach, glm::length(d - pi.normal * glm::dot(d, pi.normal)));
  }
  return pi;
}

}  // namespace

namespace {

// The patches a toe may be lifted from: every one- and two-quad patch of the foot's cap, and the
// quads of its last two tube segments (the pad's sides and, above it, the back of the foot for
// a hallux).
std::vector<std::vector<std::uint32_t>> toePatches(const QuadMesh& m, const Tube& t, const Cap& cap) {
  std::vector<std::vector<std::uint32_t>> patches;
  for (int j = 0; j < cap.n; ++j)
    for (int i = 0; i < cap.n; ++i) {
      patches.push_back(capFaces(m, cap, i, j, 1, 1));
      if (i + 1 < cap.n) patches.push_back(capFaces(m, cap, i, j, 2, 1));
      if (j + 1 < cap.n) patches.push_back(capFaces(m, cap, i, j, 1, 2));
    }
  const int last = static_cast<int>(t.rings.size()) - 2;
  for (int c = 0; c < t.ringSize(); ++c) {
    patches.push_back(tubeFaces(m, t, last, 1, c, 1));
    patches.push_back(tubeFaces(m, t, last - 1, 1, c, 1));
    patches.push_back(tubeFaces(m, t, last - 1, 2, c, 1));
  }
  return patches;
}

struct ToeStep {
  glm::vec3 at;
  float radius;
};

// A toe over a digit's phalanges: the root's bone reach, the direction from its base to the
// claw's point, and the steps its skin is lifted through (one per joint, then the talon).
struct ToePlan {
  glm::vec3 start{0}, tip{0};
  float rootReach = 0;
  std::vector<ToeStep> steps;
};

std::optional<ToePlan> planToe(const DigitSpec& dg, const std::vector<Bone>& autopodBones) {
  std::vector<const Bone*> ph;
  for (int k = 1; k <= static_cast<int>(dg.phalanges.size()); ++k)
    if (const Bone* bn = findBone(autopodBones, formatBoneName({Side::Left, BoneBase::Phalanx, dg.digit, k}))) ph.push_back(bn);
  if (ph.empty()) return std::nullopt;
  ToePlan toe;
  toe.start = ph.front()->jointPosition(*ph.front()->findJoint("proximal"));
  // The claw's point: the last phalanx's vertex furthest along the toe.
  const glm::vec3 roughDir = glm::normalize(ph.back()->jointPosition(*ph.back()->findJoint("distal")) - toe.start);
  toe.tip = furthestAlong(*ph.back(), toe.start, roughDir);
  for (std::size_t k = 0; k < ph.size(); ++k) {
    const glm::vec3 a = ph[k]->jointPosition(*ph[k]->findJoint("proximal"));
    const glm::vec3 e = k + 1 < ph.size() ? ph[k]->jointPosition(*ph[k]->findJoint("distal")) : toe.tip;
    const glm::vec3 ax = glm::normalize(e - a);
    float rb = 0;  // the bone's reach from its own axis
    for (const glm::vec3& p : ph[k]->mesh.positions) {
      const glm::vec3 q = p - a;
      rb = std::max(rb, glm::length(q - ax * glm::dot(q, ax)));
    }
    if (k == 0) toe.rootReach = rb;
    const float r = rb * 1.3f + 0.002f;
    if (k + 1 < ph.size()) toe.steps.push_back({e, r});
    else {
      toe.steps.push_back({a + (e - a) * 0.5f, r});
      toe.steps.push_back({e + ax * 0.002f, r * 0.25f});  // the talon over the claw
    }
  }
  return toe;
}

// The nearest free patch facing the toe's way (a toe lifted from one facing elsewhere would run
// through the pad) and wide enough for its root: squarely if there is one, else roughly.
// patches.size() when none is free.
std::size_t choosePatch(const std::vector<std::vector<std::uint32_t>>& patches, const std::vector<PatchInfo>& info,
                        const std::vector<std::uint32_t>& taken, const ToePlan& toe) {
  const glm::vec3 dir = glm::normalize(toe.tip - toe.start);
  const glm::vec3 target = toe.start + dir * (0.1f * glm::length(toe.tip - toe.start));
  for (float facing : {0.7f, 0.3f})
    for (float wide : {0.8f, 0.0f}) {
      std::size_t best = patches.size();
      float bestD = 1e30f;
      for (std::size_t k = 0; k < patches.size(); ++k) {
        bool free = true;
        for (std::uint32_t q : patches[k]) free = free && std::find(taken.begin(), taken.end(), q) == taken.end();
        if (!free || glm::dot(info[k].normal, dir) < facing || info[k].reach < wide * toe.rootReach) continue;
        const float dist = glm::length(info[k].centre - target);
        if (dist < bestD) bestD = dist, best = k;
      }
      if (best != patches.size()) return best;
    }
  return patches.size();
}

// Lifts a toe's patch to `to` and sets its top rim round (radius r across the step), the rim
// keeping its order around the toe, so the wall does not twist.
void liftPatch(Builder& b, const std::vector<std::uint32_t>& faces, const glm::vec3& to, float r) {
  QuadMesh& m = b.mesh;
  glm::vec3 from(0);
  int n = 0;
  for (std::uint32_t q : faces)
    for (std::uint32_t v : m.quads[q]) from += m.positions[v], ++n;
  from /= static_cast<float>(n);
  const glm::vec3 dir = glm::normalize(to - from);
  ExtrudeOptions e;
  e.direction = dir;
  e.distance = glm::length(to - from);
  const ExtrudeResult res = extrudePatch(m, faces, e);
  const auto& rim = res.newVertices;
  if (rim.size() < 3) return;
  const glm::vec3 side = perpendicularTowards(dir, glm::vec3(1, 0, 0.01f));
  const glm::vec3 up = glm::cross(dir, side);
  auto angleOf = [&](std::uint32_t v) {
    const glm::vec3 p = m.positions[v] - to;
    return std::atan2(glm::dot(p, up), glm::dot(p, side));
  };
  const float a0 = angleOf(rim[0]);
  float turn = angleOf(rim[1]) - a0;
  while (turn > 3.14159265f) turn -= 2 * 3.14159265f;
  while (turn < -3.14159265f) turn += 2 * 3.14159265f;
  const float step = (turn >= 0 ? 1.0f : -1.0f) * 2 * 3.14159265f / static_cast<float>(rim.size());
  for (std::size_t k = 0; k < rim.size(); ++k) {
    const float a = a0 + step * static_cast<float>(k);
    m.positions[rim[k]] = to + (side * std::cos(a) + up * std::sin(a)) * r;
    b.shaped.push_back(rim[k]);
  }
}

}  // namespace

void liftToes(Builder& b, const Tube& t, const Cap& cap, const LimbSpec& l, const std::vector<Bone>& autopodBones) {
  const std::vector<std::vector<std::uint32_t>> patches = toePatches(b.mesh, t, cap);
  std::vector<PatchInfo> info;
  for (const auto& p : patches) info.push_back(patchInfo(b.mesh, p));
  std::vector<std::pair<std::vector<std::uint32_t>, ToePlan>> toes;  // each toe's faces and plan
  std::vector<std::uint32_t> taken;  // quads already given to a toe
  for (const DigitSpec& dg : l.digits) {
    const std::optional<ToePlan> toe = planToe(dg, autopodBones);
    if (!toe) continue;
    const std::size_t best = choosePatch(patches, info, taken, *toe);
    if (best == patches.size()) continue;
    taken.insert(taken.end(), patches[best].begin(), patches[best].end());
    toes.push_back({patches[best], *toe});
  }
  for (const auto& [faces, toe] : toes)
    for (const ToeStep& st : toe.steps) liftPatch(b, faces, st.at, st.radius);
}

// A claw's first segment narrows its quad to this share: more inset than this folded the wall of
// a claw whose quad is small beside the claw's length (16 ring vertices round a paw).
constexpr float kClawBaseInset = 0.7f;

// A claw's quad faces at least this much its way (the cosine between its normal and the bone).
constexpr float kClawQuadFacing = 0.5f;

// Each claw takes the free quad facing its way that its bone runs into (a quad of the paw's cap
// or of its last two tube segments), so the lump leaves the paw outwards over its own claw bone;
// lifted forward and down in two tapering steps, inset first so neighbours stand apart.
void clawLumps(Builder& b, const Tube& t, const Cap& cap, const LimbSpec& l, const std::vector<Bone>& autopodBones) {
  QuadMesh& m = b.mesh;
  std::vector<std::uint32_t> candidates = capFaces(m, cap, 0, 0, cap.n, cap.n);
  const int last = static_cast<int>(t.rings.size()) - 2;
  for (std::uint32_t q : tubeFaces(m, t, last - 1, 2, 0, t.ringSize())) candidates.push_back(q);
  struct Claw {
    std::uint32_t face;
    glm::vec3 dir;
    float length;
  };
  std::vector<Claw> claws;
  std::vector<bool> used(candidates.size(), false);
  float widest = 0;  // the stoutest digit has the full claw, the others in proportion
  for (const DigitSpec& dg : l.digits) widest = std::max(widest, dg.diameter);
  for (const DigitSpec& dg : l.digits) {
    const Bone* bone = dg.phalanges.empty() ? nullptr
        : findBone(autopodBones, formatBoneName({Side::Left, BoneBase::Phalanx, dg.digit, static_cast<int>(dg.phalanges.size())}));
    // A raised digit (a dewclaw) ends inside the paw's side, away from the paw's end.
    if (!bone || dg.raise > 0) continue;
    const glm::vec3 a = bone->jointPosition(*bone->findJoint("proximal"));
    const glm::vec3 dir = glm::normalize(bone->jointPosition(*bone->findJoint("distal")) - a);
    std::size_t best = candidates.size();
    float bestD = 1e30f;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      // Only a quad facing roughly the claw's way, so the lump leaves the paw outwards, and the
      // one the claw would run into, carried on along its bone: nearest the bone's line ahead
      // of its base (a shorter digit's claw leaves the paw's side, not its end).
      const PatchInfo pi = patchInfo(m, {candidates[k]});
      if (used[k] || glm::dot(pi.normal, dir) < kClawQuadFacing) continue;
      const glm::vec3 q = pi.centre - a;
      const float ahead = glm::dot(q, dir);
      if (ahead < 0) continue;
      const float d = glm::length(q - dir * ahead);
      if (d < bestD) bestD = d, best = k;
    }
    if (best == candidates.size()) continue;
    used[best] = true;
    claws.push_back({candidates[best], dir, l.claw * dg.diameter / widest});
  }
  const glm::vec3 down(0, -1, 0);
  for (const Claw& c : claws) {
    for (std::uint32_t v : m.quads[c.face]) b.shaped.push_back(v);  // the claw's base
    ExtrudeOptions e;  // out of the paw along the quad's own normal first
    e.distance = c.length * 0.4f;
    e.scale = kClawBaseInset;
    for (std::uint32_t v : extrudePatch(m, {c.face}, e).newVertices) b.shaped.push_back(v);
    e.direction = glm::normalize(c.dir + down * 0.9f);
    e.distance = c.length * 0.6f;
    e.scale = 0.2f;  // to a point
    for (std::uint32_t v : extrudePatch(m, {c.face}, e).newVertices) b.shaped.push_back(v);
  }
}

}  // namespace bm::builder::skin_detail
