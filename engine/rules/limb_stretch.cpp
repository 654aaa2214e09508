#include "engine/rules/limb_stretch.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/rules/frames.h"

namespace bm {
namespace {

// A shaft whose vertices span less than this fraction of the bone's length along its axis is one
// ring: float noise in its heights, not a length to stretch.
constexpr float kFlatShaftFraction = 1e-3f;
// A shortened shaft keeps at least a tenth of its length, so that it never folds through itself.
constexpr float kMinShaftScale = 0.1f;

glm::vec3 jointOf(const BoneState& b, const std::string& name) { return b.joint(name); }

int jointIndex(const Bone& b, const std::string& name) {
  for (size_t i = 0; i < b.joints.size(); ++i)
    if (b.joints[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::optional<LimbJointNames> limbJointNames(const Bone& bone, ChainDirection chain) {
  LimbJointNames n;
  if (bone.findJoint("glenoid") && bone.findJoint("dorsal")) {
    // The scapula's chain always runs from its dorsal border to the shoulder joint.
    n = {"dorsal", "shaft", "glenoid", "glenoidAlign1", "glenoidAlign2"};
  } else if (bone.findJoint("proximal") && bone.findJoint("distal")) {
    bool forward = chain == ChainDirection::ProximalToDistal;
    n.base = forward ? "proximal" : "distal";
    n.end = forward ? "distal" : "proximal";
    n.shaft = "shaft";
    n.endAlign1 = n.end + "Align1";
    n.endAlign2 = n.end + "Align2";
  } else {
    return std::nullopt;
  }
  return n;
}

namespace {

// An end is scaled to its in bone's joint by at most this factor either way: a locator further
// off than that is a bad target, not a size to take.
constexpr float kMinEndScale = 0.2f, kMaxEndScale = 5.0f;

// Which of a bone's vertices its rigid binding gives to its end joint and to its shaft.
struct LimbParts {
  const Bone& asset;
  int endJoint, shaftJoint;
  bool isEnd(size_t v) const { return v < asset.binding.size() && asset.binding[v] == endJoint; }
  bool isShaft(size_t v) const {
    return shaftJoint >= 0 && v < asset.binding.size() && asset.binding[v] == shaftJoint;
  }
};

// Step 2: the shaft stretched along the (aimed) axis from L0 to L1, its base end staying; the
// shaft's vertices are returned for the allometry.
std::vector<bool> stretchShaft(std::vector<glm::vec3>& pos, const LimbParts& parts, const glm::vec3& base,
                               const glm::vec3& axis1, float L0, float L1) {
  float sMin = 1e30f, sMax = -1e30f;
  for (size_t v = 0; v < pos.size(); ++v)
    if (parts.isShaft(v)) {
      float t = glm::dot(pos[v] - base, axis1);
      sMin = std::min(sMin, t);
      sMax = std::max(sMax, t);
    }
  // A shaft of one ring (heights equal but for float noise) has no length to stretch: dividing
  // by its noise scattered the ring along the bone. It keeps its fraction of the bone's length.
  const float dL = L1 - L0;
  const bool flatShaft = !(sMax - sMin > kFlatShaftFraction * L0);
  float k = 1;
  if (!flatShaft) k = std::max(kMinShaftScale, (sMax - sMin + dL) / (sMax - sMin));
  std::vector<bool> shaftSel(pos.size(), false);
  for (size_t v = 0; v < pos.size(); ++v) {
    if (parts.isShaft(v)) {
      float t = glm::dot(pos[v] - base, axis1);
      pos[v] += axis1 * (flatShaft ? t * (L1 / L0 - 1) : (t - sMin) * (k - 1));
      shaftSel[v] = true;
    }
  }
  return shaftSel;
}

// Step 4: the end scaled to the in bone's joint (its first alignment joint's distance from the
// connection), aimed at the first alignment locator and rolled to face the second.
void fitEnd(BoneState& bone, const LimbJointNames& names, const LimbParts& parts, const LimbStretchInput& in,
            const glm::vec3& axis1, float endSpan0) {
  std::vector<glm::vec3>& pos = bone.mesh.positions;
  auto aboutEnd = [&](const glm::vec3& e, auto&& f) {
    for (size_t v = 0; v < pos.size(); ++v)
      if (parts.isEnd(v)) pos[v] = e + f(pos[v] - e);
  };
  glm::vec3 e = jointOf(bone, names.end);
  float targetSpan = glm::length(*in.align1 - in.connect);
  float s = endSpan0 > 1e-7f ? targetSpan / endSpan0 : 1.0f;
  s = std::clamp(s, kMinEndScale, kMaxEndScale);
  aboutEnd(e, [&](const glm::vec3& d) { return d * s; });
  // Aim the first alignment joint at its locator.
  glm::vec3 a1 = jointOf(bone, names.endAlign1) - e;
  glm::vec3 t1 = *in.align1 - in.connect;
  if (!(glm::length(a1) > 1e-7f && glm::length(t1) > 1e-7f)) return;
  glm::quat qa = rotationBetween(glm::normalize(a1), glm::normalize(t1), axis1);
  aboutEnd(e, [&](const glm::vec3& d) { return qa * d; });
  // Roll about that axis so the second alignment joint faces its locator.
  if (!in.align2) return;
  glm::vec3 a2 = jointOf(bone, names.endAlign2) - e;
  glm::vec3 t2 = *in.align2 - in.connect;
  float ang = signedAngle(a2, t2, t1);
  glm::quat qr = glm::angleAxis(ang, glm::normalize(t1));
  aboutEnd(e, [&](const glm::vec3& d) { return qr * d; });
}

}  // namespace

LimbStretchResult stretchLimbBone(BoneState& bone, const LimbStretchInput& in) {
  LimbStretchResult r;
  r.change.bone = bone.name;
  r.change.rule = "A (limb stretch)";
  if (!bone.asset) {
    r.error = bone.name + ": no bone attributes";
    return r;
  }
  auto names = limbJointNames(*bone.asset, in.chain);
  if (!names) {
    r.error = bone.name + ": no proximal/distal joints to stretch between";
    return r;
  }
  const Bone& a = *bone.asset;
  const LimbParts parts{a, jointIndex(a, names->end), jointIndex(a, names->shaft)};
  const bool hasAlign = a.findJoint(names->endAlign1) && a.findJoint(names->endAlign2);
  std::vector<glm::vec3>& pos = bone.mesh.positions;

  // Type 2: rigid move so the end already sits on the connection point.
  if (in.rigidMoveFirst) {
    glm::vec3 d = in.connect - jointOf(bone, names->end);
    for (glm::vec3& p : pos) p += d;
  }

  glm::vec3 base = jointOf(bone, names->base);
  glm::vec3 end = jointOf(bone, names->end);
  const float L0 = glm::length(end - base);
  const float L1 = glm::length(in.connect - base);
  if (!(L0 > 1e-7f) || !(L1 > 1e-7f)) {
    r.error = bone.name + ": base and end joints coincide";
    return r;
  }
  const glm::vec3 axis0 = (end - base) / L0;
  const glm::vec3 axis1 = (in.connect - base) / L1;
  // Remembered before anything moves: the end's own size, for scaling it to the in bone's joint.
  float endSpan0 = hasAlign ? glm::length(jointOf(bone, names->endAlign1) - end) : 0;

  // 1. Aim the whole bone about its base: the smallest rotation, so the limb never twists.
  glm::quat q = rotationBetween(axis0, axis1, glm::vec3(0, 1, 0));
  for (glm::vec3& p : pos) p = base + q * (p - base);

  // 2. Stretch the shaft along the axis; the end rides along; the base end stays.
  const std::vector<bool> shaftSel = stretchShaft(pos, parts, base, axis1, L0, L1);
  glm::vec3 endShift = in.connect - jointOf(bone, names->end);
  for (size_t v = 0; v < pos.size(); ++v)
    if (parts.isEnd(v)) pos[v] += endShift;

  // 3. Allometry on the shaft (the joint ends keep the size the in bone dictates).
  const float ratio = L1 / L0;
  AllometryStats al = applyAllometry(bone.mesh, base, axis1, shaftSel, ratio, in.allometry);

  // 4. Scale and orient the end to the in bone's joint.
  if (hasAlign && in.align1) fitEnd(bone, *names, parts, in, axis1, endSpan0);
  ++bone.mesh.version;
  r.ok = true;
  r.change.lengthRatio = ratio;
  r.change.diameterRatio = al.diameterRatio;
  r.gap = glm::length(jointOf(bone, names->end) - in.connect);
  return r;
}

}  // namespace bm
