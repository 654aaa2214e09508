#include "engine/rules/manus_pes.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"
#include "engine/rules/limb_stretch.h"

namespace bm {
namespace {

glm::vec3 endJointFor(const BoneState& b, ChainDirection chain) {
  auto n = b.asset ? limbJointNames(*b.asset, chain) : std::nullopt;
  return n ? b.joint(n->end) : bounds(b.mesh.positions).centre();
}

glm::vec3 baseJointFor(const BoneState& b, ChainDirection chain) {
  auto n = b.asset ? limbJointNames(*b.asset, chain) : std::nullopt;
  return n ? b.joint(n->base) : bounds(b.mesh.positions).centre();
}

}  // namespace

ManusPesResult connectManusPes(PartState& out, const PartState& in, const BonePlan& plan,
                               const AllometryOptions& allometry) {
  ManusPesResult r;
  // Roots: the bones of the plan, which meet the in part, with where they must go.
  struct Root {
    std::string bone, inBone;
    ChainDirection chain;
    glm::vec3 connect;
    std::optional<glm::vec3> align1, align2;
  };
  std::vector<Root> roots;
  for (const BonePlanEntry& e : plan.entries) {
    for (const std::string& name : e.out) {
      const BoneState* b = out.findBone(name);
      if (!b) continue;
      Root root{name, e.in.front(), e.target.chain, {}, {}, {}};
      const std::string base = e.in.front() + "/" + name + "/";
      if (const Locator* l = in.findLocator(base + "connect")) {
        root.connect = l->position;
        if (const Locator* a = in.findLocator(base + "align1")) root.align1 = a->position;
        if (const Locator* a = in.findLocator(base + "align2")) root.align2 = a->position;
      } else if (const BoneState* ib = in.findBone(e.in.front()); ib && ib->hasJoint("distal")) {
        root.connect = ib->joint("distal");
      } else {
        r.notes.push_back(name + ": nothing on " + e.in.front() + " to connect to");
        continue;
      }
      roots.push_back(root);
    }
  }
  if (roots.empty()) return r;

  // Start point: the mean root joint of the non-thumb first phalanges (or of all bones' far
  // joints when the part has no phalanges).
  glm::vec3 start(0);
  int ns = 0;
  for (const BoneState& b : out.bones) {
    auto n = parseBoneName(b.name);
    if (n && n->base == BoneBase::Phalanx && n->sub == 1 && n->index != 1 && b.hasJoint("proximal")) {
      start += b.joint("proximal");
      ++ns;
    }
  }
  if (ns == 0)
    for (const BoneState& b : out.bones)
      if (b.hasJoint("distal")) start += b.joint("distal"), ++ns;
  if (ns == 0) return r;
  start /= float(ns);
  glm::vec3 preEnd(0), postEnd(0);
  for (const Root& root : roots) {
    preEnd += endJointFor(*out.findBone(root.bone), root.chain);
    postEnd += root.connect;
  }
  preEnd /= float(roots.size());
  postEnd /= float(roots.size());

  // Relative repositioning: each bone's base joint to its mapped place, rigidly.
  glm::vec3 a = preEnd - start, b = postEnd - start;
  float la = glm::length(a), lb = glm::length(b);
  if (la > 1e-6f && lb > 1e-6f && lb < 0.5f * la) {
    // The wrist came down to (or past) the knuckles, as when the forearm above grew: keeping the
    // start point would crush or turn over the hand, so it moves with the wrist, shape kept.
    const glm::vec3 d = postEnd - preEnd;
    for (BoneState& bone : out.bones) {
      for (glm::vec3& p : bone.mesh.positions) p += d;
      ++bone.mesh.version;
    }
    r.notes.push_back("the wrist came within half the hand's length of the knuckles: the hand moved with it");
  } else if (la > 1e-6f && lb > 1e-6f) {
    glm::quat q = rotationBetween(a / la, b / lb, glm::vec3(0, 1, 0));
    float s = lb / la;
    for (BoneState& bone : out.bones) {
      const BoneTarget* t = bone.asset && !bone.asset->targets.empty() ? &bone.asset->targets.front() : nullptr;
      ChainDirection chain = t ? t->chain : ChainDirection::DistalToProximal;
      glm::vec3 base = baseJointFor(bone, chain);
      glm::vec3 mapped = start + q * ((base - start) * s);
      glm::vec3 d = mapped - base;
      for (glm::vec3& p : bone.mesh.positions) p += d;
      ++bone.mesh.version;
    }
  }

  // Type A: roots to the in part, then every other bone to the bone its target names.
  for (const Root& root : roots) {
    BoneState* bone = out.findBone(root.bone);
    LimbStretchInput li;
    li.chain = root.chain;
    li.connect = root.connect;
    li.align1 = root.align1;
    li.align2 = root.align2;
    li.allometry = allometry;
    LimbStretchResult lr = stretchLimbBone(*bone, li);
    if (!lr.ok) {
      r.notes.push_back(lr.error);
      continue;
    }
    r.changes.push_back(lr.change);
    r.moved.push_back(root.bone);
    r.gap = std::max(r.gap, lr.gap);
  }
  for (BoneState& bone : out.bones) {
    if (std::find(r.moved.begin(), r.moved.end(), bone.name) != r.moved.end() || !bone.asset) continue;
    for (const BoneTarget& t : bone.asset->targets) {
      if (t.type != ConnectionType::LimbBone) continue;
      const BoneState* prev = out.findBone(t.bone);
      if (!prev || !prev->hasJoint("distal")) continue;
      LimbStretchInput li;
      li.chain = t.chain;
      li.connect = prev->joint(t.chain == ChainDirection::DistalToProximal ? "distal" : "proximal");
      li.allometry = allometry;
      LimbStretchResult lr = stretchLimbBone(bone, li);
      if (lr.ok) {
        r.changes.push_back(lr.change);
        r.moved.push_back(bone.name);
      }
      break;
    }
  }
  return r;
}

}  // namespace bm
