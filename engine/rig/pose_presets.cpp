// One-click poses (contract in pose_presets.h).
#include "engine/rig/pose_presets.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/component_wise.hpp>
#include <glm/gtx/quaternion.hpp>

#include "engine/mesh.h"
#include "engine/rig/pose.h"
#include "engine/rig/skinning.h"

namespace bm {

namespace {

// A joint's turn is left out of the pose when every angle is below this (degrees): nothing shows.
constexpr float kNegligibleDegrees = 1e-3f;
const glm::vec3 kAcross{1, 0, 0};  // the creature's left: the axis limbs swing about

// The pose being built: a turn per joint, and the joints' posed frames from it.
struct PoseBuilder {
  const Rig& rig;
  std::vector<JointPose> rest;
  std::vector<glm::quat> turn;
  explicit PoseBuilder(const Rig& r) : rig(r), rest(restPose(r)), turn(r.joints.size(), glm::quat(1, 0, 0, 0)) {}

  glm::quat posedRotation(int j) const {
    std::vector<JointPose> local = rest;
    for (std::size_t k = 0; k < local.size(); ++k) local[k].rotation = glm::normalize(local[k].rotation * turn[k]);
    return glm::normalize(glm::quat_cast(glm::mat3(globalTransforms(rig, local)[std::size_t(j)])));
  }
  // Turns joint j (and so its subtree) by `world`, a creature-space rotation about its head.
  void turnWorld(int j, const glm::quat& world) {
    if (j < 0) return;
    const glm::quat g = posedRotation(j);
    turn[std::size_t(j)] = glm::normalize(turn[std::size_t(j)] * (glm::inverse(g) * world * g));
  }
  // A limb segment forward by `degrees` (a bone pointing forward: its tip up), about the creature's left.
  void swing(int j, float degrees) { turnWorld(j, glm::angleAxis(glm::radians(-degrees), kAcross)); }
  // A limb segment's tip forward by `degrees`: a hanging or fore-and-aft segment about the
  // creature's left (as swing), one sprawled out sideways (a crocodile's upper arm) about the
  // vertical, so a sprawler strides by sweeping its limbs forward and back rather than rolling
  // them; the axis turns smoothly with how far the segment points out.
  void swingLimb(int j, float degrees) {
    if (j < 0) return;
    const float out = (posedRotation(j) * glm::vec3(0, 1, 0)).x;
    const glm::vec3 axis = glm::normalize(glm::vec3(-(1 - std::abs(out)), -out, 0));
    turnWorld(j, glm::angleAxis(glm::radians(degrees), axis));
  }
  // Joint j (and its subtree) turned about the vertical by `degrees` (positive: its front to the left).
  void twist(int j, float degrees) { turnWorld(j, glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0))); }
  // Joint j's bone aimed along `direction` with its +Z (for a wing spread flat at rest, the wing's
  // normal) turned towards `normal`: the turn from its posed frame to that one.
  void aim(int j, glm::vec3 direction, glm::vec3 normal) {
    if (j < 0) return;
    const glm::quat g = posedRotation(j);
    const glm::vec3 y = glm::normalize(direction);
    const glm::vec3 x = glm::normalize(glm::cross(y, normal));
    const glm::quat target = glm::quat_cast(glm::mat3(x, y, glm::cross(x, y)));
    turnWorld(j, glm::normalize(target * glm::inverse(g)));
  }
};

// The first joint of a slot (in rig order, parents first): its limb segment, hand or foot, or
// the rearmost vertebra of a neck or tail; -1 when the slot has none.
int firstJoint(const Rig& rig, Slot s) {
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (rig.joints[j].slot == s) return int(j);
  return -1;
}

// The longest extent of a part's skin (metres), 0 when absent.
float skinExtent(const CreatureState& state, Slot s) {
  const PartState* p = state.part(s);
  if (!p) return 0.0f;
  const Aabb b = bounds(p->skin.positions);
  return b.empty() ? 0.0f : glm::compMax(b.max - b.min);
}

bool isWingSlot(const BodyPlan& plan, Slot s) {
  return std::find(plan.wings.begin(), plan.wings.end(), s) != plan.wings.end();
}

// The wing slots of one side: the extra pair's when there is one, else the forelimbs when they
// are wings (no foot, the hand longer than the forearm).
std::vector<Slot> wingSlots(const Rig& rig, const CreatureState& state, const std::vector<Slot>& feet, Side side) {
  std::vector<Slot> chain;
  const Slot extra[] = {slotOf(Region::UpperArm, side), slotOf(Region::Forearm, side), slotOf(Region::Manus, side)};
  for (Slot base : extra)
    if (auto s = instanceSlot(base, 2); s && firstJoint(rig, *s) >= 0) chain.push_back(*s);
  if (!chain.empty()) return chain;
  const Slot manus = extra[2], forearm = extra[1];
  const bool foot = std::find(feet.begin(), feet.end(), manus) != feet.end();
  if (foot || firstJoint(rig, manus) < 0 || skinExtent(state, manus) <= skinExtent(state, forearm)) return chain;
  for (Slot s : extra)
    if (firstJoint(rig, s) >= 0) chain.push_back(s);
  return chain;
}


// The angles of the gaits, degrees forward (a hanging segment's tip forward, a forward-pointing
// one's tip up), each a stride's extreme an artist would draw, not measured kinematics.
struct LegTurns {
  float upper, middle, lower;  // upper arm or thigh, forearm or lower leg, manus or pes
};
// A quadruped's walk: the lifted legs reach forward with the wrist and the hock folded, the
// planted ones trail back straight.
constexpr LegTurns kWalkForeLifted{8, -45, -35}, kWalkHindLifted{15, -35, 30};
constexpr LegTurns kWalkForePlanted{-12, 0, 0}, kWalkHindPlanted{-12, 0, 0};
// A gallop's extended suspension, so that it reads at a glance against the walk's one lifted pair:
// both forelegs far forward, their lower segments reaching on, both hind legs far back with the
// feet trailing (a stride half again the walk's: test_pose_presets.cpp), the tail up (negative: a
// backward-pointing tail's tip rises), the neck stretched a little lower.
constexpr LegTurns kRunForeLead{55, 15, 10}, kRunForeTrail{42, 10, 0}, kRunHindLead{-48, -10, -25}, kRunHindTrail{-36, -5, -15};
constexpr float kRunTail = -15, kRunNeck = -10;
// A biped's walk and run: the leading leg forward with its toes up, the trailing one back with the
// heel up, the arms the other way, the elbows bent.
constexpr LegTurns kBipedWalkLead{22, -15, 10}, kBipedWalkTrail{-15, -10, -10};
constexpr LegTurns kBipedRunLead{42, -45, 10}, kBipedRunTrail{-25, -60, -15};
constexpr float kBipedWalkArm = 18, kBipedWalkElbow = 15, kBipedRunArm = 35, kBipedRunElbow = 70;
// Rearing: the body pitches up about the hips by kRearPitch; the thighs turn back under it less
// kRearCrouch (so the hind legs lean a little forward, as a rearing horse's do), the tail comes up
// off the ground, the forelegs fold at the wrist (left higher than right), the neck bows.
constexpr float kRearPitch = 40, kRearCrouch = 10, kRearTail = -25, kRearNeck = -25;
constexpr LegTurns kRearForeLeft{10, 40, -100}, kRearForeRight{5, 25, -80};
constexpr LegTurns kRearHumanArmLeft{35, 75, 0}, kRearHumanArmRight{20, 60, 0};

// A centaur's human half (the second trunk: Chest#2, Neck#2 and the #3 arms) in the four-footed
// poses, so it is not a statue on a moving horse. Walk and run: the arms swing in opposition to the
// forelegs (the right arm forward with the left foreleg), as the biped's do, the torso twisting the
// forward arm's shoulder forward, and leaning into a run. Rear up: the torso is turned back against
// the horse's pitch so it stays upright over the rising body, leaning forward a little, the head
// level, the arms raised forward (the left higher), as a rider keeps his seat.
constexpr float kTorsoWalkTwist = 8, kTorsoRunTwist = 12, kTorsoRunLean = 12;
constexpr float kRearTorsoLean = 10;

// The joints of a part's own (parents first), helpers left out.
std::vector<int> jointsOf(const Rig& rig, Slot s) {
  std::vector<int> joints;
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (rig.joints[j].slot == s && !rig.joints[j].helper()) joints.push_back(int(j));
  return joints;
}

// A bend shared evenly by every joint of a neck, tail or trunk (parents first), so it curves
// rather than kinks at its base.
void swingAlong(PoseBuilder& b, const Rig& rig, Slot s, float degrees) {
  const std::vector<int> joints = jointsOf(rig, s);
  for (int j : joints) b.swing(j, degrees / float(joints.size()));
}

// A second trunk's waist: its own animal's lumbars, where it stands on the host (all its joints
// when it has none), so a pitch there leaves the chest above it straight.
void swingWaist(PoseBuilder& b, const Rig& rig, float degrees) {
  std::vector<int> waist;
  for (int j : jointsOf(rig, Slot::Chest2))
    if (rig.joints[std::size_t(j)].bone.rfind("Lumbar", 0) == 0) waist.push_back(j);
  if (waist.empty()) waist = jointsOf(rig, Slot::Chest2);
  for (int j : waist) b.swing(j, degrees / float(waist.size()));
}

void twistAlong(PoseBuilder& b, const Rig& rig, Slot s, float degrees) {
  const std::vector<int> joints = jointsOf(rig, s);
  for (int j : joints) b.twist(j, degrees / float(joints.size()));
}

void swingLeg(PoseBuilder& b, const Rig& rig, Side side, bool fore, const LegTurns& t) {
  const Region r[3] = {fore ? Region::UpperArm : Region::Thigh, fore ? Region::Forearm : Region::LowerLeg,
                       fore ? Region::Manus : Region::Pes};
  const float a[3] = {t.upper, t.middle, t.lower};
  for (int k = 0; k < 3; ++k) b.swingLimb(firstJoint(rig, slotOf(r[k], side)), a[k]);
}

// An arm of forelimb instance `instance` (1: the forelimbs, 3: a second trunk's) swung by `t`.
void swingArm(PoseBuilder& b, const Rig& rig, Side side, int instance, const LegTurns& t) {
  const Region r[3] = {Region::UpperArm, Region::Forearm, Region::Manus};
  const float a[3] = {t.upper, t.middle, t.lower};
  for (int k = 0; k < 3; ++k)
    if (const std::optional<Slot> s = instanceSlot(slotOf(r[k], side), instance)) b.swingLimb(firstJoint(rig, *s), a[k]);
}

bool hasSecondTrunk(const Rig& rig) { return firstJoint(rig, Slot::Chest2) >= 0; }

void humanHalfGait(PoseBuilder& b, const Rig& rig, bool run) {
  swingWaist(b, rig, run ? -kTorsoRunLean : 0);
  twistAlong(b, rig, Slot::Chest2, run ? kTorsoRunTwist : kTorsoWalkTwist);
  const float arm = run ? kBipedRunArm : kBipedWalkArm, elbow = run ? kBipedRunElbow : kBipedWalkElbow;
  swingArm(b, rig, Side::Right, 3, {arm, elbow, 0});
  swingArm(b, rig, Side::Left, 3, {-arm, elbow, 0});
}

void gait(PosePreset p, PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  const bool run = p == PosePreset::Run;
  const bool armsAreWings = isWingSlot(plan, Slot::LtUpperArm) || isWingSlot(plan, Slot::RtUpperArm);
  if (plan.quadruped) {
    swingLeg(b, rig, Side::Left, true, run ? kRunForeLead : kWalkForeLifted);
    swingLeg(b, rig, Side::Right, true, run ? kRunForeTrail : kWalkForePlanted);
    swingLeg(b, rig, Side::Left, false, run ? kRunHindTrail : kWalkHindPlanted);
    swingLeg(b, rig, Side::Right, false, run ? kRunHindLead : kWalkHindLifted);
    if (run) swingAlong(b, rig, Slot::Tail, kRunTail);
    if (run) swingAlong(b, rig, Slot::Neck, kRunNeck);
    if (hasSecondTrunk(rig)) humanHalfGait(b, rig, run);
    return;
  }
  swingLeg(b, rig, Side::Left, false, run ? kBipedRunLead : kBipedWalkLead);
  swingLeg(b, rig, Side::Right, false, run ? kBipedRunTrail : kBipedWalkTrail);
  if (armsAreWings) return;
  const float arm = run ? kBipedRunArm : kBipedWalkArm, elbow = run ? kBipedRunElbow : kBipedWalkElbow;
  swingLeg(b, rig, Side::Right, true, {arm, elbow, 0});
  swingLeg(b, rig, Side::Left, true, {-arm, elbow, 0});
}

void rearUp(PoseBuilder& b, const Rig& rig) {
  b.swing(0, kRearPitch);  // the root: the pelvis, or the rearmost spine joint
  for (Side side : {Side::Left, Side::Right}) b.swing(firstJoint(rig, slotOf(Region::Thigh, side)), -kRearPitch + kRearCrouch);
  swingAlong(b, rig, Slot::Tail, kRearTail);
  swingAlong(b, rig, Slot::Neck, kRearNeck);
  swingLeg(b, rig, Side::Left, true, kRearForeLeft);
  swingLeg(b, rig, Side::Right, true, kRearForeRight);
  if (!hasSecondTrunk(rig)) return;
  swingWaist(b, rig, -kRearPitch - kRearTorsoLean);
  swingAlong(b, rig, Slot::Neck2, kRearTorsoLean);
  swingArm(b, rig, Side::Left, 3, kRearHumanArmLeft);
  swingArm(b, rig, Side::Right, 3, kRearHumanArmRight);
}

// Where each wing segment points (left wing; x mirrored for the right), creature space, and where
// its flat side faces. Spread: straight out and a little up, the hand swept back a touch, flat
// side up.
constexpr glm::vec3 kSpread[3] = {{1, 0.25f, -0.1f}, {1, 0.15f, 0}, {1, 0.05f, -0.15f}};
constexpr glm::vec3 kSpreadFace[3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
// Folded: a Z-fold, the wing closed along its chord like a fan of paper: the upper arm back along
// the body, over the flank and a little down; the forearm forward, folded back along it (the
// elbow bent about 160 degrees); the hand back along the forearm (the wrist bent as far), its
// digits closed together. Each segment's leading edge (forward, at rest) is turned up, so what
// trails behind the bones (membrane, feathers) hangs down the flank, each layer folded over the
// one before; the upper arm's only half way (up and out), since its skin is welded to the back and
// a full roll there would twist the socket. The helper joints (joints.h) keep the elbow and the
// wrist round.
constexpr glm::vec3 kFolded[3] = {{0.35f, 0.6f, -1}, {0.12f, -0.05f, 1}, {0.12f, 0.02f, -1}};
constexpr glm::vec3 kFoldedLeading[3] = {{0, 1, 0.3f}, {-0.35f, 1, 0}, {-0.35f, 1, 0}};
// The closed digits fan towards the trailing edge by this much each, from the first (degrees): a
// closed fan, not a rod, so the membrane between them keeps a little of its width.
constexpr float kFoldedDigitFan = 4;

// The joints a hand's digit chains start from: the hand joint's children in its own part.
std::vector<int> digitRoots(const Rig& rig, int hand) {
  std::vector<int> out;
  for (std::size_t j = std::size_t(hand) + 1; hand >= 0 && j < rig.joints.size(); ++j)
    if (rig.joints[j].parent == hand && !rig.joints[j].helper() && rig.joints[j].slot == rig.joints[std::size_t(hand)].slot)
      out.push_back(int(j));
  return out;
}

// One folded wing segment (k: upper arm, forearm, hand) aimed, and a hand's digits closed.
void foldSegment(PoseBuilder& b, const Rig& rig, Slot s, int k) {
  const glm::vec3 side(slotSide(s) == Side::Left ? 1.0f : -1.0f, 1, 1);
  const glm::vec3 dir = glm::normalize(kFolded[k]);
  // aim's flat side is the frame's +Z: the leading edge (+X) crossed with the bone (+Y).
  const int j = firstJoint(rig, s);
  b.aim(j, dir * side, glm::cross(kFoldedLeading[k], dir) * side);
  if (k != 2) return;
  const glm::vec3 lead = glm::normalize(kFoldedLeading[k] - glm::dot(kFoldedLeading[k], dir) * dir);
  const std::vector<int> digits = digitRoots(rig, j);
  for (std::size_t d = 0; d < digits.size(); ++d) {
    const float a = glm::radians(kFoldedDigitFan * float(d));
    const glm::vec3 digit = std::cos(a) * dir - std::sin(a) * lead;
    b.aim(digits[d], digit * side, glm::cross(lead, digit) * side);
  }
}

void wings(PosePreset p, PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  for (Slot s : plan.wings) {
    const int k = slotRegion(s) == Region::UpperArm ? 0 : slotRegion(s) == Region::Forearm ? 1 : 2;
    const glm::vec3 side(slotSide(s) == Side::Left ? 1.0f : -1.0f, 1, 1);
    if (p == PosePreset::WingsFolded) foldSegment(b, rig, s, k);
    else b.aim(firstJoint(rig, s), kSpread[k] * side, kSpreadFace[k] * side);
  }
}

}  // namespace

std::string_view posePresetName(PosePreset p) {
  switch (p) {
    case PosePreset::Walk: return "walk";
    case PosePreset::Run: return "run";
    case PosePreset::RearUp: return "rear-up";
    case PosePreset::WingsSpread: return "wings-spread";
    case PosePreset::WingsFolded: return "wings-folded";
  }
  return "walk";
}

std::string_view posePresetLabel(PosePreset p) {
  switch (p) {
    case PosePreset::Walk: return "Walk";
    case PosePreset::Run: return "Run";
    case PosePreset::RearUp: return "Rear up";
    case PosePreset::WingsSpread: return "Wings spread";
    case PosePreset::WingsFolded: return "Wings folded";
  }
  return "Walk";
}

std::optional<PosePreset> posePresetFromName(std::string_view name) {
  for (PosePreset p : kAllPosePresets)
    if (posePresetName(p) == name) return p;
  return std::nullopt;
}

BodyPlan bodyPlan(const Rig& rig, const CreatureState& state, const std::vector<Slot>& feet) {
  BodyPlan plan;
  plan.legs = firstJoint(rig, Slot::LtThigh) >= 0 && firstJoint(rig, Slot::RtThigh) >= 0;
  plan.quadruped = plan.legs && std::any_of(feet.begin(), feet.end(), [](Slot s) {
                     return s == Slot::LtManus || s == Slot::RtManus;
                   });
  for (Side side : {Side::Left, Side::Right})
    for (Slot s : wingSlots(rig, state, feet, side)) plan.wings.push_back(s);
  return plan;
}

std::vector<PosePreset> availablePosePresets(const BodyPlan& plan) {
  std::vector<PosePreset> out;
  if (plan.legs) out.insert(out.end(), {PosePreset::Walk, PosePreset::Run});
  if (plan.quadruped) out.push_back(PosePreset::RearUp);
  if (!plan.wings.empty()) out.insert(out.end(), {PosePreset::WingsSpread, PosePreset::WingsFolded});
  return out;
}

}  // namespace bm

namespace bm {

Pose applyPosePreset(PosePreset p, const Rig& rig, const BodyPlan& plan, const Pose& pose) {
  const std::vector<PosePreset> offered = availablePosePresets(plan);
  if (std::find(offered.begin(), offered.end(), p) == offered.end() || !rig.ok()) return pose;
  const bool wingPose = p == PosePreset::WingsSpread || p == PosePreset::WingsFolded;
  Pose out;
  PoseBuilder b(rig);
  // The kept turns (the other domain's) go in first, so the preset's aims start from them.
  for (const auto& [name, turn] : pose) {
    const int j = rig.find(name);
    if (j >= 0 && isWingSlot(plan, rig.joints[std::size_t(j)].slot) != wingPose) {
      out[name] = turn;
      b.turn[std::size_t(j)] = poseRotation(turn);
    }
  }
  if (wingPose) wings(p, b, rig, plan);
  else if (p == PosePreset::RearUp) rearUp(b, rig);
  else gait(p, b, rig, plan);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const bool mine = isWingSlot(plan, rig.joints[j].slot) == wingPose;
    if (!mine) continue;
    const glm::vec3 e = poseEulerDegrees(b.turn[j]);
    if (glm::any(glm::greaterThan(glm::abs(e), glm::vec3(kNegligibleDegrees)))) out[rig.joints[j].name] = e;
  }
  return out;
}

}  // namespace bm
