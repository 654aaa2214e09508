#include "engine/rules/manus_pes.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/frames.h"
#include "engine/rules/limb_stretch.h"

namespace bm {
namespace {

// Shorter than this (metres), the start-to-end span gives no direction to map the hand by.
constexpr float kMinSpan = 1e-6f;
// The wrist coming nearer the knuckles than this fraction of their rest distance moves the hand
// rigidly instead (see the header).
constexpr float kCrushedFraction = 0.5f;

glm::vec3 endJointFor(const BoneState& b, ChainDirection chain) {
  auto n = b.asset ? limbJointNames(*b.asset, chain) : std::nullopt;
  return n ? b.joint(n->end) : bounds(b.mesh.positions).centre();
}

glm::vec3 baseJointFor(const BoneState& b, ChainDirection chain) {
  auto n = b.asset ? limbJointNames(*b.asset, chain) : std::nullopt;
  return n ? b.joint(n->base) : bounds(b.mesh.positions).centre();
}

// A bone of the plan, which meets the in part, with where its end must go.
struct Root {
  std::string bone;
  ChainDirection chain;
  glm::vec3 connect{0};
  std::optional<glm::vec3> align1, align2;
};

std::vector<Root> findRoots(const PartState& out, const PartState& in, const BonePlan& plan,
                            std::vector<std::string>& notes) {
  std::vector<Root> roots;
  for (const BonePlanEntry& e : plan.entries) {
    for (const std::string& name : e.out) {
      if (!out.findBone(name)) continue;
      Root root{name, e.target.chain, {}, {}, {}};
      const std::string base = e.in.front() + "/" + name + "/";
      if (const Locator* l = in.findLocator(base + "connect")) {
        root.connect = l->position;
        if (const Locator* a = in.findLocator(base + "align1")) root.align1 = a->position;
        if (const Locator* a = in.findLocator(base + "align2")) root.align2 = a->position;
      } else if (const BoneState* ib = in.findBone(e.in.front()); ib && ib->hasJoint("distal")) {
        root.connect = ib->joint("distal");
      } else {
        notes.push_back(name + ": nothing on " + e.in.front() + " to connect to");
        continue;
      }
      roots.push_back(root);
    }
  }
  return roots;
}

// A bone inside the part that connects to the bone proximal to it (a digit chain), with the
// joint space between them as the part stands before this connection: the vector from the
// neighbour's meeting joint to this bone's end joint.
struct DigitLink {
  std::string bone, neighbour, neighbourJoint;
  ChainDirection chain;
  glm::vec3 jointSpace{0};
};

std::vector<DigitLink> findDigitLinks(const PartState& out, const std::vector<Root>& roots) {
  std::vector<DigitLink> links;
  for (const BoneState& bone : out.bones) {
    if (!bone.asset) continue;
    if (std::any_of(roots.begin(), roots.end(), [&](const Root& r) { return r.bone == bone.name; })) continue;
    for (const BoneTarget& t : bone.asset->targets) {
      if (t.type != ConnectionType::LimbBone) continue;
      const BoneState* prev = out.findBone(t.bone);
      if (!prev || !prev->hasJoint("distal")) continue;
      DigitLink l{bone.name, t.bone, t.chain == ChainDirection::DistalToProximal ? "distal" : "proximal", t.chain};
      l.jointSpace = endJointFor(bone, t.chain) - prev->joint(l.neighbourJoint);
      links.push_back(l);
      break;
    }
  }
  return links;
}

// The start point: the mean root joint of the non-thumb first phalanges (or of all bones' far
// joints when the part has no phalanges).
std::optional<glm::vec3> startPoint(const PartState& out) {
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
  if (ns == 0) return std::nullopt;
  return start / float(ns);
}

// How the hand as a whole was mapped: rotation and uniform scale (identity and 1 for a rigid move).
struct HandMap {
  glm::quat rotation{1, 0, 0, 0};
  float scale = 1;
};

// Relative repositioning: each bone's base joint to its mapped place, rigidly.
HandMap repositionBones(PartState& out, const glm::vec3& start, const glm::vec3& preEnd,
                        const glm::vec3& postEnd, std::vector<std::string>& notes) {
  HandMap map;
  const glm::vec3 a = preEnd - start, b = postEnd - start;
  const float la = glm::length(a), lb = glm::length(b);
  if (!(la > kMinSpan && lb > kMinSpan)) return map;
  if (lb < kCrushedFraction * la) {
    // The wrist came down to (or past) the knuckles, as when the forearm above grew: keeping the
    // start point would crush or turn over the hand, so it moves with the wrist, shape kept.
    const glm::vec3 d = postEnd - preEnd;
    for (BoneState& bone : out.bones) {
      for (glm::vec3& p : bone.mesh.positions) p += d;
      ++bone.mesh.version;
    }
    notes.push_back("the wrist came within half the hand's length of the knuckles: the hand moved with it");
    return map;
  }
  map.rotation = rotationBetween(a / la, b / lb, glm::vec3(0, 1, 0));
  map.scale = lb / la;
  for (BoneState& bone : out.bones) {
    const BoneTarget* t = bone.asset && !bone.asset->targets.empty() ? &bone.asset->targets.front() : nullptr;
    ChainDirection chain = t ? t->chain : ChainDirection::DistalToProximal;
    glm::vec3 base = baseJointFor(bone, chain);
    glm::vec3 mapped = start + map.rotation * ((base - start) * map.scale);
    glm::vec3 d = mapped - base;
    for (glm::vec3& p : bone.mesh.positions) p += d;
    ++bone.mesh.version;
  }
  return map;
}

// Type A on each digit bone, its end to its neighbour's joint plus the joint space it had there
// (mapped with the hand), so joints neither close nor open. Neighbours first, so that a bone
// meets its neighbour as it ends up.
void connectDigitChains(PartState& out, const std::vector<DigitLink>& links, const HandMap& map,
                        const AllometryOptions& allometry, ManusPesResult& r) {
  std::vector<bool> done(links.size(), false);
  auto isPending = [&](const std::string& name) {
    for (size_t i = 0; i < links.size(); ++i)
      if (!done[i] && links[i].bone == name) return true;
    return false;
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t i = 0; i < links.size(); ++i) {
      const DigitLink& l = links[i];
      if (done[i] || isPending(l.neighbour)) continue;
      done[i] = progress = true;
      LimbStretchInput li;
      li.chain = l.chain;
      li.connect = out.findBone(l.neighbour)->joint(l.neighbourJoint) + map.rotation * (l.jointSpace * map.scale);
      li.allometry = allometry;
      LimbStretchResult lr = stretchLimbBone(*out.findBone(l.bone), li);
      if (!lr.ok) continue;
      r.changes.push_back(lr.change);
      r.moved.push_back(l.bone);
    }
  }
}

}  // namespace

ManusPesResult connectManusPes(PartState& out, const PartState& in, const BonePlan& plan,
                               const AllometryOptions& allometry) {
  ManusPesResult r;
  const std::vector<Root> roots = findRoots(out, in, plan, r.notes);
  if (roots.empty()) return r;
  const std::optional<glm::vec3> start = startPoint(out);
  if (!start) return r;
  // Measured before anything moves: the rest joint spaces inside the part.
  const std::vector<DigitLink> links = findDigitLinks(out, roots);
  glm::vec3 preEnd(0), postEnd(0);
  for (const Root& root : roots) {
    preEnd += endJointFor(*out.findBone(root.bone), root.chain);
    postEnd += root.connect;
  }
  preEnd /= float(roots.size());
  postEnd /= float(roots.size());
  const HandMap map = repositionBones(out, *start, preEnd, postEnd, r.notes);

  // Type A: roots to the in part, then every other bone to the bone its target names.
  for (const Root& root : roots) {
    LimbStretchInput li;
    li.chain = root.chain;
    li.connect = root.connect;
    li.align1 = root.align1;
    li.align2 = root.align2;
    li.allometry = allometry;
    LimbStretchResult lr = stretchLimbBone(*out.findBone(root.bone), li);
    if (!lr.ok) {
      r.notes.push_back(lr.error);
      continue;
    }
    r.changes.push_back(lr.change);
    r.moved.push_back(root.bone);
    r.gap = std::max(r.gap, lr.gap);
  }
  connectDigitChains(out, links, map, allometry, r);
  return r;
}

}  // namespace bm
