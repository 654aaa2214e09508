#include "engine/rules/limb_length.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/rules/limb_stretch.h"

namespace bm {
namespace {

// A bone hangs on another bone of its part when its proximal joint lies within this fraction of
// the longer bone's length of that bone's distal joint: the joint spaces of the built digits reach
// 0.35 of the parent's length (a horse's middle phalanx on its first, 0.7 of its own), while side
// by side bones (carpals in a row, the radius beside the ulna) lie a whole length apart.
constexpr float kChainJointFraction = 0.5f;

struct LongBone {
  size_t index = 0;
  glm::vec3 proximal{0}, distal{0};
  int parent = -1;  // index into the list of long bones
};

// The carpals and tarsals are the wrist's and ankle's short bones, a row of blocks, not a length:
// a longer hand or foot is longer metapodials and digits. (Stretched, a horse's carpal doubled in
// length and girth poked through its wrist.)
bool isShortBone(const BoneState& b) {
  auto n = parseBoneName(b.name);
  return n && (n->base == BoneBase::Carpal || n->base == BoneBase::Tarsal);
}

std::vector<LongBone> longBones(const PartState& part) {
  std::vector<LongBone> out;
  for (size_t i = 0; i < part.bones.size(); ++i) {
    const BoneState& b = part.bones[i];
    if (stretchesInLength(b)) out.push_back({i, b.joint("proximal"), b.joint("distal"), -1});
  }
  for (LongBone& b : out) {
    float best = 1e30f;
    for (size_t j = 0; j < out.size(); ++j) {
      const float d = glm::length(out[j].distal - b.proximal);
      const float reach = kChainJointFraction * std::max(glm::length(b.distal - b.proximal),
                                                         glm::length(out[j].distal - out[j].proximal));
      if (&out[j] != &b && d < reach && d < best) best = d, b.parent = static_cast<int>(j);
    }
  }
  return out;
}

// Parents before their children; a bone in a cycle (no such animal) counts as a root.
std::vector<size_t> chainOrder(const std::vector<LongBone>& bones) {
  std::vector<size_t> order;
  std::vector<bool> done(bones.size(), false);
  for (size_t round = 0; round <= bones.size() && order.size() < bones.size(); ++round)
    for (size_t i = 0; i < bones.size(); ++i) {
      const int p = bones[i].parent;
      if (!done[i] && (p < 0 || done[size_t(p)] || round == bones.size())) {
        done[i] = true;
        order.push_back(i);
      }
    }
  return order;
}

}  // namespace

bool stretchesInLength(const BoneState& b) { return b.hasJoint("proximal") && b.hasJoint("distal") && !isShortBone(b); }

LimbLengthResult lengthenLimbBones(PartState& part, float factor, const AllometryOptions& allometry) {
  LimbLengthResult r;
  const std::vector<LongBone> bones = longBones(part);
  std::vector<glm::vec3> endMove(bones.size(), glm::vec3(0));  // each bone's distal joint: new - old
  for (size_t i : chainOrder(bones)) {
    BoneState& b = part.bones[bones[i].index];
    const glm::vec3 shift = bones[i].parent >= 0 ? endMove[size_t(bones[i].parent)] : glm::vec3(0);
    for (glm::vec3& p : b.mesh.positions) p += shift;
    LimbStretchInput in;
    in.chain = ChainDirection::ProximalToDistal;
    in.connect = bones[i].proximal + shift + factor * (bones[i].distal - bones[i].proximal);
    in.allometry = allometry;
    LimbStretchResult s = stretchLimbBone(b, in);
    if (!s.ok) {
      r.notes.push_back(s.error);
      endMove[i] = shift;
      continue;
    }
    s.change.rule = "A (limb stretch, length)";
    r.changes.push_back(s.change);
    r.moved.push_back(b.name);
    endMove[i] = b.joint("distal") - bones[i].distal;
  }
  return r;
}

}  // namespace bm
