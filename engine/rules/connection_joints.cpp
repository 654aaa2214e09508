#include "engine/rules/connection_joints.h"

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/extra_limbs.h"
#include "engine/rules/connect_bones.h"
#include "engine/rules/extra_shoulder.h"
#include "engine/rules/limb_stretch.h"
#include "engine/rules/manus_pes.h"
#include "engine/rules/second_trunk.h"
#include "engine/rules/vertebra_curve.h"

namespace bm {
namespace {

const BoneState* byId(const PartState& part, std::uint32_t id) {
  for (const BoneState& b : part.bones)
    if (b.id == id) return &b;
  return nullptr;
}

JointEnd boneEnd(const PartState& part, const BoneState& b, std::string joint) {
  return {part.slot, b.id, std::move(joint), {}};
}

// The end joint of a limb bone for its chain direction; empty when the bone has none.
std::string limbEnd(const BoneState& b, ChainDirection chain) {
  auto names = b.asset ? limbJointNames(*b.asset, chain) : std::nullopt;
  return names ? names->end : std::string();
}

// The joint of `in` nearest `p` (alignment joints excluded): where a bone of one part met it.
std::string nearestJoint(const BoneState& in, const glm::vec3& p) {
  std::string best;
  float bestD = 1e30f;
  if (in.asset)
    for (const Joint& j : in.asset->joints) {
      if (j.name.find("Align") != std::string::npos) continue;
      const float d = glm::length(in.joint(j.name) - p);
      if (d < bestD) bestD = d, best = j.name;
    }
  return best;
}

// Out bone `outName` meeting in bone `inName`: its connect locator, else the nearest joint.
std::optional<JointProbe> limbProbe(const PartState& out, const PartState& in, const std::string& outName,
                                    const std::string& inName, ChainDirection chain) {
  const BoneState* b = out.findBone(outName);
  if (!b) return std::nullopt;
  const std::string end = limbEnd(*b, chain);
  if (end.empty()) return std::nullopt;
  JointProbe p{outName + " -> " + inName, boneEnd(out, *b, end), {}, 0};
  const std::string locator = inName + "/" + outName + "/connect";
  if (in.findLocator(locator)) {
    p.b = {in.slot, 0, {}, locator};
  } else if (const BoneState* ib = in.findBone(inName)) {
    const std::string j = nearestJoint(*ib, b->joint(end));
    if (j.empty()) return std::nullopt;
    p.b = boneEnd(in, *ib, j);
  } else {
    return std::nullopt;
  }
  return p;
}

void addLimb(const PartState& out, const PartState& in, const BonePlanEntry& e, std::vector<JointProbe>& v) {
  if (e.in.empty()) return;
  for (const std::string& name : e.out) {
    const BoneState* b = out.findBone(name);
    const BoneTarget* t = b && b->asset ? b->asset->findTarget(e.target.bone) : nullptr;
    if (auto p = limbProbe(out, in, name, e.in.front(), t ? t->chain : e.target.chain)) v.push_back(*p);
  }
}

// Every digit bone of a manus or pes and the neighbour its target names (thesis 4.4.2).
void addDigits(const PartState& out, std::vector<JointProbe>& v) {
  for (const BoneState& b : out.bones) {
    if (!b.asset) continue;
    for (const BoneTarget& t : b.asset->targets) {
      if (t.type != ConnectionType::LimbBone || !out.findBone(t.bone)) continue;
      const BoneState& prev = *out.findBone(t.bone);
      const std::string end = limbEnd(b, t.chain);
      const std::string at = t.chain == ChainDirection::DistalToProximal ? "distal" : "proximal";
      if (!end.empty() && prev.hasJoint(at))
        v.push_back({b.name + " -> " + prev.name, boneEnd(out, b, end), boneEnd(out, prev, at), 0});
      break;
    }
  }
}

// The junction of a spine connection: `moving`'s vertebra meeting `fixed`, and fixed's first point.
void addSpine(const PartState& moving, const PartState& fixed, const std::vector<std::string>& movingNames,
              const std::vector<std::string>& fixedNames, std::vector<JointProbe>& v) {
  const std::vector<std::string> chain = orderedChain(movingNames, moving.slot, fixed.slot);
  if (chain.empty() || fixedNames.empty()) return;
  const BoneState* last = moving.findBone(chain.back());
  if (!last || !last->hasJoint("mid")) return;
  JointProbe p{last->name + " -> ", boneEnd(moving, *last, "mid"), {}, 0};
  const BoneState* skull = fixedNames.size() == 1 ? fixed.findBone(fixedNames[0]) : nullptr;
  if (skull && skull->hasJoint("base") && skull->hasJoint("tip")) {
    p.b = boneEnd(fixed, *skull, "base");
  } else {
    // The fixed part's vertebra meeting the moving part: first of its chain towards it.
    const std::vector<std::string> f = orderedChain(fixedNames, fixed.slot, moving.slot);
    const BoneState* first = fixed.findBone(f.back());
    if (!first || !first->hasJoint("mid")) return;
    p.b = boneEnd(fixed, *first, "mid");
  }
  for (const BoneState& b : fixed.bones)
    if (b.id == p.b.bone) p.name += b.name;
  v.push_back(p);
}

// Type 8: the pelvis's acetabulum on this side and the femur's hip (as moveAndWidenPelvis).
void addPelvis(const PartState& out, const PartState& in, const BonePlanEntry& e, std::vector<JointProbe>& v) {
  const BoneState* pelvis = e.out.empty() ? nullptr : out.findBone(e.out.front());
  if (!pelvis || e.in.empty()) return;
  const std::string joint =
      e.target.joint.empty() ? std::string(sideName(slotSide(in.slot))) + "Acetabulum" : e.target.joint;
  if (!pelvis->hasJoint(joint)) return;
  JointProbe p{pelvis->name + " -> " + e.in.front(), boneEnd(out, *pelvis, joint), {}, 0};
  const std::string locator = e.in.front() + "/" + pelvis->name + "/connect";
  if (in.findLocator(locator)) {
    p.b = {in.slot, 0, {}, locator};
  } else if (const BoneState* femur = in.findBone(e.in.front()); femur && femur->hasJoint("proximal")) {
    p.b = boneEnd(in, *femur, "proximal");
  } else {
    return;
  }
  v.push_back(p);
}

}  // namespace

std::vector<JointProbe> connectionJoints(const CreatureState& state, const PartConnection& c) {
  std::vector<JointProbe> v;
  const PartState* out = state.part(c.out);
  const PartState* in = state.part(c.in);
  if (!out || !in) return v;
  if (isExtraShoulder(c)) {
    for (const BonePlanEntry& e : extraShoulderPlan(*out).entries) addLimb(*out, *out, e, v);
    const BoneState* scapula = extraScapula(*out);
    if (auto rib = ribUnderScapula(*out, *in); rib && scapula && scapula->hasJoint("shaft"))
      v.push_back({scapula->name + " -> " + rib->rib->name, boneEnd(*out, *scapula, "shaft"),
                   boneEnd(*in, *rib->rib, rib->joint), 0});
    for (JointProbe& p : v)
      if (auto d = jointDistance(state, p)) p.madeDistance = *d;
    return v;
  }
  const BonePlan plan = isSecondTrunk(c) ? secondTrunkPlan(*out, *in) : planBones(*out, *in);
  const bool autopod = usesManusPesSpecialCase(c.out);
  for (const BonePlanEntry& e : plan.entries) {
    if (autopod) {
      addLimb(*out, *in, e, v);
      continue;
    }
    switch (e.type) {
      case ConnectionType::LimbBone:
      case ConnectionType::ScapulaToHumerus: addLimb(*out, *in, e, v); break;
      case ConnectionType::VertebraToVertebraOrHead: addSpine(*out, *in, e.out, e.in, v); break;
      case ConnectionType::HeadToNeckVertebra: addSpine(*in, *out, e.in, e.out, v); break;
      case ConnectionType::PelvisToThigh: addPelvis(*out, *in, e, v); break;
      default: break;
    }
  }
  if (autopod) addDigits(*out, v);
  for (JointProbe& p : v)
    if (auto d = jointDistance(state, p)) p.madeDistance = *d;
  return v;
}

std::optional<glm::vec3> jointEndPosition(const CreatureState& state, const JointEnd& e) {
  const PartState* part = state.part(e.slot);
  if (!part) return std::nullopt;
  if (!e.locator.empty()) {
    const Locator* l = part->findLocator(e.locator);
    return l ? std::optional<glm::vec3>(l->position) : std::nullopt;
  }
  const BoneState* b = byId(*part, e.bone);
  if (!b || !b->hasJoint(e.joint)) return std::nullopt;
  return b->joint(e.joint);
}

std::optional<float> jointDistance(const CreatureState& state, const JointProbe& p) {
  const auto a = jointEndPosition(state, p.a), b = jointEndPosition(state, p.b);
  if (!a || !b) return std::nullopt;
  return glm::length(*a - *b);
}

}  // namespace bm
