#include "engine/rules/limb_length.h"

#include <glm/geometric.hpp>

#include "engine/rules/limb_stretch.h"

namespace bm {
namespace {

// A bone hangs on another bone of its part when its proximal joint lies within this fraction of
// its own length of that bone's distal joint: the builder leaves a joint space of a few percent,
// and a radius's head is never this close to the ulna's distal end.
constexpr float kChainJointFraction = 0.35f;

struct LongBone {
  size_t index = 0;
  glm::vec3 proximal{0}, distal{0};
  int parent = -1;  // index into the list of long bones
};

std::vector<LongBone> longBones(const PartState& part) {
  std::vector<LongBone> out;
  for (size_t i = 0; i < part.bones.size(); ++i) {
    const BoneState& b = part.bones[i];
    if (b.hasJoint("proximal") && b.hasJoint("distal")) out.push_back({i, b.joint("proximal"), b.joint("distal"), -1});
  }
  for (LongBone& b : out) {
    const float reach = kChainJointFraction * glm::length(b.distal - b.proximal);
    float best = reach;
    for (size_t j = 0; j < out.size(); ++j) {
      const float d = glm::length(out[j].distal - b.proximal);
      if (&out[j] != &b && d < best) best = d, b.parent = static_cast<int>(j);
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
