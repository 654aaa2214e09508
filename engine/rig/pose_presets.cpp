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
// A foot's sole: its skin's vertices this low in its height (of its rest box): the heel, the toes
// and the pads whichever way the step tips it, not the ankle's.
constexpr float kSoleBand = 0.35f;

// The pose being built: a turn per joint, and the joints' posed frames from it.
struct PoseBuilder {
  const Rig& rig;
  std::vector<JointPose> rest;
  std::vector<glm::quat> turn;
  explicit PoseBuilder(const Rig& r) : rig(r), rest(restPose(r)), turn(r.joints.size(), glm::quat(1, 0, 0, 0)) {}

  std::vector<glm::mat4> globals() const {
    std::vector<JointPose> local = rest;
    for (std::size_t k = 0; k < local.size(); ++k) local[k].rotation = glm::normalize(local[k].rotation * turn[k]);
    return globalTransforms(rig, local);
  }
  glm::quat posedRotation(int j) const { return glm::normalize(glm::quat_cast(glm::mat3(globals()[std::size_t(j)]))); }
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
// Where a step puts a foot, in the leg's length (its hip's or shoulder's rest height above the
// ground): `forward` ahead of where it stands at rest, `lift` above the ground (0: planted), the
// foot turned `toesUp` degrees from its rest (negative: the toes or the hoof down and back, a
// wrist or a hock flexed; a planted foot at 0 stays flat on the ground).
struct Step {
  float forward, lift, toesUp;
};
// A quadruped's walk (the moment the left fore swings: the legs' phases a quarter stride apart,
// hind, fore, hind, fore): the left fore lifted just clear, its wrist flexed so the foot hangs
// back; the left hind just set down ahead, the right fore under the shoulder, the right hind
// trailing back, all three flat on the ground.
constexpr Step kWalkForeLifted{0.08f, 0.1f, -65}, kWalkForePlanted{-0.04f, 0, 0};
constexpr Step kWalkHindForward{0.17f, 0, 0}, kWalkHindBack{-0.2f, 0, 0};
constexpr float kWalkNeck = -8;  // the head a little down, as a walking animal carries it
// A gallop's stride, extended and gathered: the leading foreleg reaching far forward, just above
// the ground; the other folded under the chest, its foot tucked back; the right hind gathered
// under the belly, its hock flexed; the left hind pushing off behind, its toe on the ground. The
// tail up (negative: a backward-pointing tail's tip rises), the neck stretched a little lower.
constexpr Step kRunForeLead{0.4f, 0.12f, 0}, kRunForeTuck{-0.08f, 0.32f, -115};
constexpr Step kRunHindGather{0.3f, 0.22f, -35}, kRunHindPush{-0.5f, 0, -40};
constexpr float kRunTail = -15, kRunNeck = -10;
// A biped's walk at the step's contact: the leading heel down ahead, the toes up; the trailing
// foot behind on its toes; the spine leaning forward, the neck a little forward; the arms swung
// against the legs, held out from the hips and bent at the elbow.
constexpr Step kBipedWalkLead{0.22f, 0, 15}, kBipedWalkTrail{-0.22f, 0, -18};
constexpr float kBipedWalkLean = 10, kBipedWalkNeck = -6;
// A biped's run (the drive): the leading knee up in front, the foot under it; the trailing leg
// pushing off behind on its toes; the spine leaning well forward, the elbows bent square.
constexpr Step kBipedRunLead{0.28f, 0.3f, -10}, kBipedRunTrail{-0.45f, 0, -35};
constexpr float kBipedRunLean = 18, kBipedRunNeck = -8;
constexpr float kBipedWalkArm = 20, kBipedWalkElbow = 25, kBipedRunArm = 38, kBipedRunElbow = 80;
// Degrees each arm is held out from the body (about the forward axis): so a swinging hand passes
// beside the hip, not through it (test_pose_presets.cpp).
constexpr float kBipedArmOut = 9, kBipedRunArmOut = 12;
// Rearing: the body pitches up about the hips by kRearPitch, the hind feet planted under it
// (kRearHindStep ahead of where they stood, as a rearing horse's come under its belly), the tail
// up off the ground, the forelegs folded at the wrist (left higher than right), the neck bowed.
constexpr float kRearPitch = 40, kRearTail = -25, kRearNeck = -25;
constexpr Step kRearHindStep{0.12f, 0, 0};
constexpr float kTailClearance = 0.04f, kTailLiftStep = 5, kTailLiftMost = 60;
constexpr LegTurns kRearForeLeft{10, 40, -100}, kRearForeRight{5, 25, -80};
constexpr LegTurns kRearHumanArmLeft{35, 75, 0}, kRearHumanArmRight{20, 60, 0};

// A centaur's human half (the second trunk: Chest#2, Neck#2 and the #3 arms) in the four-footed
// poses, so it moves with the horse rather than riding it. Walk and run: the arms swing in
// opposition to the forelegs (the right arm forward with the left foreleg), as the biped's do,
// the torso twisting the forward arm's shoulder forward, and leaning into the gait. Rear up: the
// torso is turned back against the horse's pitch so it stays upright over the rising body,
// leaning forward a little, the head level, the arms raised forward (the left higher).
constexpr float kTorsoWalkTwist = 8, kTorsoRunTwist = 12, kTorsoWalkLean = 8, kTorsoRunLean = 16;
constexpr float kRearTorsoLean = 10;

// Planting a foot: the solve's rounds (each one exact but for the skin's bend at the ankle), how
// straight a planted leg may go (of its two segments' length; more only if it stands straighter at
// rest), and below what bend a knee or elbow counts as straight (its bend direction then the
// usual one: a knee's foot goes back, a foreleg's elbow forward).
constexpr int kPlantRounds = 3;
constexpr float kStraightest = 0.985f, kStraightDegrees = 3;
// A leg's hip-to-ankle distance is kept below kFullest of its two segments' length (a knee locked
// dead straight has no bend direction left) and above its segments' difference plus kFoldedMost
// of the lower one (folded flat, the solve has no room); kFarBelow (of the leg's length) is
// a target no leg reaches, for the lowest a leg can step.
constexpr float kFullest = 0.999f, kFoldedMost = 0.1f, kFarBelow = 2;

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

// An arm of forelimb instance `instance` (1: the forelimbs, 3: a second trunk's) swung by `t`,
// held `out` degrees out from the body first.
void swingArm(PoseBuilder& b, const Rig& rig, Side side, int instance, const LegTurns& t, float out = 0) {
  const Region r[3] = {Region::UpperArm, Region::Forearm, Region::Manus};
  const float a[3] = {t.upper, t.middle, t.lower};
  const std::optional<Slot> upper = instanceSlot(slotOf(Region::UpperArm, side), instance);
  if (upper && out != 0)
    b.turnWorld(firstJoint(rig, *upper), glm::angleAxis(glm::radians(side == Side::Left ? out : -out), glm::vec3(0, 0, 1)));
  for (int k = 0; k < 3; ++k)
    if (const std::optional<Slot> s = instanceSlot(slotOf(r[k], side), instance)) b.swingLimb(firstJoint(rig, *s), a[k]);
}

bool hasSecondTrunk(const Rig& rig) { return firstJoint(rig, Slot::Chest2) >= 0; }

// A leg that steps: its upper segment, middle segment and foot joints, and the foot's sole.
struct Leg {
  int upper = -1, middle = -1, foot = -1;
  bool fore = false;
  const std::vector<glm::vec3>* sole = nullptr;
  float length = 0;  // the upper joint's rest height above the rest ground
  bool ok() const { return upper >= 0 && middle >= 0 && foot >= 0 && sole && !sole->empty(); }
};

glm::vec3 headOf(const std::vector<glm::mat4>& g, int j) { return glm::vec3(g[std::size_t(j)][3]); }

// The rest ground: the lowest point of every foot's sole (a stood creature's is y = 0).
float restGround(const BodyPlan& plan) {
  float lo = 1e30f;
  for (const PartSkin& f : plan.soles)
    for (const glm::vec3& p : f.points) lo = std::min(lo, p.y);
  return lo < 1e29f ? lo : 0.0f;
}

Leg legOf(const Rig& rig, const BodyPlan& plan, Side side, bool fore) {
  Leg leg;
  leg.fore = fore;
  leg.upper = firstJoint(rig, slotOf(fore ? Region::UpperArm : Region::Thigh, side));
  leg.middle = firstJoint(rig, slotOf(fore ? Region::Forearm : Region::LowerLeg, side));
  const Slot foot = slotOf(fore ? Region::Manus : Region::Pes, side);
  leg.foot = firstJoint(rig, foot);
  for (const PartSkin& f : plan.soles)
    if (f.slot == foot) leg.sole = &f.points;
  if (leg.ok()) leg.length = rig.joints[std::size_t(leg.upper)].head.y - restGround(plan);
  return leg;
}

// The lowest point of the foot's sole as the pose stands (the sole moved rigidly by its joint).
float soleBottom(const PoseBuilder& b, const Leg& leg) {
  const glm::mat4 m = b.globals()[std::size_t(leg.foot)] * glm::inverse(b.rig.joints[std::size_t(leg.foot)].rest);
  float lo = 1e30f;
  for (const glm::vec3& p : *leg.sole) lo = std::min(lo, (m * glm::vec4(p, 1)).y);
  return lo;
}

// The longest the leg's hip-to-ankle distance may be: kStraightest of its two segments, or its rest's.
float legReach(const Rig& rig, const Leg& leg) {
  const RigJoint &u = rig.joints[std::size_t(leg.upper)], &m = rig.joints[std::size_t(leg.middle)],
                 &f = rig.joints[std::size_t(leg.foot)];
  const float full = glm::length(m.head - u.head) + glm::length(f.head - m.head);
  return std::min(kFullest * full, std::max(glm::length(f.head - u.head), kStraightest * full));
}

// The knee (elbow) bent and the thigh (upper arm) turned so the foot joint's head reaches
// `wanted`; a point further than the leg reaches is raised until it is in reach (kept where it is
// fore and aft and sideways: the foot stays where the step puts it, the ground comes up), and
// the knee bends the way it bends at rest.
void reach(PoseBuilder& b, const Leg& leg, const glm::vec3& wanted) {
  std::vector<glm::mat4> g = b.globals();
  const glm::vec3 h = headOf(g, leg.upper), k = headOf(g, leg.middle), a = headOf(g, leg.foot);
  const float upper = glm::length(k - h), lower = glm::length(a - k), most = legReach(b.rig, leg);
  glm::vec3 target = wanted;
  const float across = glm::length(glm::vec2(target.x - h.x, target.z - h.z));
  if (glm::length(target - h) > most && across < most) target.y = std::max(target.y, h.y - std::sqrt(most * most - across * across));
  const float d = std::clamp(glm::length(target - h), std::abs(upper - lower) + kFoldedMost * lower, most);
  glm::vec3 axis = glm::cross(k - h, a - k);
  if (glm::length(axis) < std::sin(glm::radians(kStraightDegrees)) * upper * lower) axis = leg.fore ? -kAcross : kAcross;
  axis = glm::normalize(axis);
  const float now = std::acos(std::clamp(glm::dot(glm::normalize(h - k), glm::normalize(a - k)), -1.0f, 1.0f));
  const float want = std::acos(std::clamp((upper * upper + lower * lower - d * d) / (2 * upper * lower), -1.0f, 1.0f));
  b.turnWorld(leg.middle, glm::angleAxis(now - want, axis));
  g = b.globals();
  b.turnWorld(leg.upper, glm::rotation(glm::normalize(headOf(g, leg.foot) - h), glm::normalize(target - h)));
}

// The foot turned to its rest orientation, then `toesUp` degrees about the creature's left.
void orientFoot(PoseBuilder& b, const Leg& leg, float toesUp) {
  const glm::quat rest = glm::quat_cast(glm::mat3(b.rig.joints[std::size_t(leg.foot)].rest));
  const glm::quat want = glm::angleAxis(glm::radians(-toesUp), kAcross) * rest;
  b.turnWorld(leg.foot, glm::normalize(want * glm::inverse(b.posedRotation(leg.foot))));
}

// The leg set down by `s`, its sole's lowest point at `ground` + the step's lift.
void step(PoseBuilder& b, const Leg& leg, const Step& s, float ground) {
  glm::vec3 target = b.rig.joints[std::size_t(leg.foot)].head + glm::vec3(0, 0, s.forward * leg.length);
  for (int round = 0; round < kPlantRounds; ++round) {
    reach(b, leg, target);
    orientFoot(b, leg, s.toesUp);
    target.y += ground + s.lift * leg.length - soleBottom(b, leg);
  }
}

// The lowest the leg's sole can be set down by `s` (as far down as legReach lets it).
float lowestStep(const PoseBuilder& b, const Leg& leg, const Step& s) {
  PoseBuilder trial = b;
  const glm::vec3 target = b.rig.joints[std::size_t(leg.foot)].head + glm::vec3(0, -kFarBelow * leg.length, s.forward * leg.length);
  reach(trial, leg, target);
  orientFoot(trial, leg, s.toesUp);
  return soleBottom(trial, leg);
}

struct LegStep {
  Side side;
  bool fore;
  Step step;
};

// Each leg of `steps` set down as it says, on one ground (returned): the rest ground, or higher
// where a planted leg cannot reach down to it. Legs the creature lacks (or whose foot has no sole)
// are skipped.
float stepLegs(PoseBuilder& b, const Rig& rig, const BodyPlan& plan, const std::vector<LegStep>& steps) {
  float ground = restGround(plan);
  for (const LegStep& s : steps)
    if (const Leg leg = legOf(rig, plan, s.side, s.fore); leg.ok() && s.step.lift == 0)
      ground = std::max(ground, lowestStep(b, leg, s.step));
  for (const LegStep& s : steps)
    if (const Leg leg = legOf(rig, plan, s.side, s.fore); leg.ok()) step(b, leg, s.step, ground);
  return ground;
}

float segmentDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - a - t * ab);
}

// The lowest point of the tail's skin as the pose stands, each vertex carried by the tail joint
// it is nearest at rest.
float tailBottom(const PoseBuilder& b, const BodyPlan& plan, const std::vector<int>& joints) {
  const std::vector<glm::mat4> g = b.globals();
  float lo = 1e30f;
  for (const glm::vec3& p : plan.tail) {
    int best = joints.front();
    float nearest = 1e30f;
    for (int j : joints) {
      const RigJoint& r = b.rig.joints[std::size_t(j)];
      if (const float d = segmentDistance(p, r.head, r.tail); d < nearest) nearest = d, best = j;
    }
    lo = std::min(lo, (g[std::size_t(best)] * glm::inverse(b.rig.joints[std::size_t(best)].rest) * glm::vec4(p, 1)).y);
  }
  return lo;
}

// The tail curled up in kTailLiftStep steps (up to kTailLiftMost degrees along it) until its skin
// is kTailClearance of the legs' length above `ground`: a rearing body swings its tail down
// about the hips, and a tail on the ground would be what the picture stands on.
void liftTailClear(PoseBuilder& b, const Rig& rig, const BodyPlan& plan, float ground, float legLength) {
  const std::vector<int> joints = jointsOf(rig, Slot::Tail);
  if (joints.empty() || plan.tail.empty()) return;
  for (float lifted = 0; lifted < kTailLiftMost && tailBottom(b, plan, joints) < ground + kTailClearance * legLength;
       lifted += kTailLiftStep)
    swingAlong(b, rig, Slot::Tail, -kTailLiftStep);
}

void humanHalfGait(PoseBuilder& b, const Rig& rig, bool run) {
  swingWaist(b, rig, run ? -kTorsoRunLean : -kTorsoWalkLean);
  twistAlong(b, rig, Slot::Chest2, run ? kTorsoRunTwist : kTorsoWalkTwist);
  const float arm = run ? kBipedRunArm : kBipedWalkArm, elbow = run ? kBipedRunElbow : kBipedWalkElbow;
  const float out = run ? kBipedRunArmOut : kBipedArmOut;
  swingArm(b, rig, Side::Right, 3, {arm, elbow, 0}, out);
  swingArm(b, rig, Side::Left, 3, {-arm, elbow, 0}, out);
}

void quadrupedGait(PoseBuilder& b, const Rig& rig, const BodyPlan& plan, bool run) {
  if (run)
    stepLegs(b, rig, plan, {{Side::Left, true, kRunForeLead}, {Side::Right, true, kRunForeTuck},
                            {Side::Right, false, kRunHindGather}, {Side::Left, false, kRunHindPush}});
  else
    stepLegs(b, rig, plan, {{Side::Left, true, kWalkForeLifted}, {Side::Right, true, kWalkForePlanted},
                            {Side::Left, false, kWalkHindForward}, {Side::Right, false, kWalkHindBack}});
  if (run) swingAlong(b, rig, Slot::Tail, kRunTail);
  swingAlong(b, rig, Slot::Neck, run ? kRunNeck : kWalkNeck);
  if (hasSecondTrunk(rig)) humanHalfGait(b, rig, run);
}

void gait(PosePreset p, PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  const bool run = p == PosePreset::Run;
  if (plan.quadruped) return quadrupedGait(b, rig, plan, run);
  // The spine leans first (the legs hang from the pelvis, so they do not follow), then the feet.
  const float lean = run ? kBipedRunLean : kBipedWalkLean;
  swingAlong(b, rig, Slot::Abdomen, -lean / 2);
  swingAlong(b, rig, Slot::Chest, -lean / 2);
  swingAlong(b, rig, Slot::Neck, run ? kBipedRunNeck : kBipedWalkNeck);
  stepLegs(b, rig, plan, {{Side::Left, false, run ? kBipedRunLead : kBipedWalkLead},
                          {Side::Right, false, run ? kBipedRunTrail : kBipedWalkTrail}});
  const bool armsAreWings = isWingSlot(plan, Slot::LtUpperArm) || isWingSlot(plan, Slot::RtUpperArm);
  if (armsAreWings) return;
  const float arm = run ? kBipedRunArm : kBipedWalkArm, elbow = run ? kBipedRunElbow : kBipedWalkElbow;
  const float out = run ? kBipedRunArmOut : kBipedArmOut;
  swingArm(b, rig, Side::Right, 1, {arm, elbow, 0}, out);
  swingArm(b, rig, Side::Left, 1, {-arm, elbow, 0}, out);
}

void rearUp(PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  b.swing(0, kRearPitch);  // the root: the pelvis, or the rearmost spine joint
  for (Side side : {Side::Left, Side::Right}) b.swing(firstJoint(rig, slotOf(Region::Thigh, side)), -kRearPitch);
  const float ground = stepLegs(b, rig, plan, {{Side::Left, false, kRearHindStep}, {Side::Right, false, kRearHindStep}});
  swingAlong(b, rig, Slot::Tail, kRearTail);
  liftTailClear(b, rig, plan, ground, legOf(rig, plan, Side::Left, false).length);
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
// its flat side faces. Spread: a gliding bird's or bat's, not a flat board: the upper arm out and
// up (a dihedral of about 19 degrees) and a little back, the forearm out and forward so the wrist
// leads, the hand swept back and its tip a little down (the wing's M seen from above, its gull
// bend from the front); each segment's flat side up, the leading edge raised a little more at the
// root than at the tip (a wing's washout), so the three facets catch the light differently.
constexpr glm::vec3 kSpread[3] = {{1, 0.35f, -0.15f}, {1, 0.12f, 0.3f}, {1, -0.12f, -0.45f}};
constexpr glm::vec3 kSpreadFace[3] = {{0, 1, -0.15f}, {0, 1, -0.08f}, {0, 1, 0}};
// Folded: a Z-fold, the wing closed along its chord like a fan of paper and laid along the flank,
// outside the body (test_pose_presets.cpp counts its skin inside the trunk's): the upper arm out
// from the shoulder and back, level, so the elbow stands off the flank; the forearm forward,
// folded back along it (the elbow bent about 150 degrees) and a little in towards the body; the
// hand back along the forearm (the wrist bent about 170), its digits closed together. Each
// segment's leading edge (forward, at rest) is turned up and in, so what trails behind the bones
// (membrane, feathers) hangs down the flank and out from it, each layer outside the one before:
// the forearm's and the hand's 11 degrees out from the vertical, as a sheet hung from the upper
// flank clears the barrel below it; the upper arm's 56 degrees, since it leaves the back near the
// midline, where a steeper sheet would cut into the shoulder (less outward, 0.6 for the upper
// arm's x, puts its skin into the trunk: the test fails). The helper joints (joints.h) keep the
// elbow and the wrist round.
constexpr glm::vec3 kFolded[3] = {{0.8f, 0, -1}, {-0.2f, -0.1f, 1}, {0.1f, 0, -1}};
constexpr glm::vec3 kFoldedLeading[3] = {{-1.5f, 1, 0.3f}, {-0.2f, 1, 0}, {-0.2f, 1, 0}};
// The closed digits fan towards the trailing edge by this much each, from the first (degrees): a
// closed fan, not a rod, so the membrane between them keeps a little of its width.
constexpr float kFoldedDigitFan = 4;
// A folded wing hung further out, a step at a time, while it would reach the ground (foldWingsAbove):
// the forearm's and the hand's up to about 72 degrees out from the vertical (at 66 the dragon's bat
// wings on the crocodile as rebuilt in session 14 reached 2 cm below its feet); kept this much of
// the shoulders' height clear.
constexpr float kFoldedOutwardStep = 0.1f, kFoldedOutwardMost = 3.0f, kWingClearance = 0.08f;
// A shoulder sunk deep in a wide trunk (the dragon's bat wing on a crocodile's chest: its humeral
// head 0.42 of the humerus in from the flank, at the chest's widest, where a griffin's or a
// pegasus's is 0.2) lays a level upper arm and the membrane behind it along the inside of the
// flank whatever its angle out. Such a wing's upper arm is raised, kFoldedRiseStep at a time
// towards kFoldedRaised (out, up about 30 degrees and back, where the flank narrows towards the
// back), its leading edge turned in and back (kFoldedRaisedLeading) so the membrane behind it
// hangs out over the flank, while any of the wing's skin lies inside the trunk; a wing already
// clear (a bird's) keeps the level fold. The skin within kFoldedSocket of the upper arm's length
// from its head at rest is the socket, blended into the trunk's skin by the weights, and not
// counted.
constexpr glm::vec3 kFoldedRaised = {1.2f, 0.8f, -1};
constexpr glm::vec3 kFoldedRaisedLeading = {-1.5f, 1, -0.5f};
constexpr float kFoldedRiseStep = 0.25f, kFoldedSocket = 0.55f;

// The joints a hand's digit chains start from: the hand joint's children in its own part.
std::vector<int> digitRoots(const Rig& rig, int hand) {
  std::vector<int> out;
  for (std::size_t j = std::size_t(hand) + 1; hand >= 0 && j < rig.joints.size(); ++j)
    if (rig.joints[j].parent == hand && !rig.joints[j].helper() && rig.joints[j].slot == rig.joints[std::size_t(hand)].slot)
      out.push_back(int(j));
  return out;
}

// One folded wing segment (k: upper arm, forearm, hand) aimed, and a hand's digits closed.
// `outward`: how much further out from the vertical than kFoldedLeading has them the sheets hang
// (added to the inward x of each segment's leading edge); `rise`: how far (0..1) the upper arm is
// turned from kFolded's towards kFoldedRaised.
void foldSegment(PoseBuilder& b, const Rig& rig, Slot s, int k, float outward, float rise) {
  const glm::vec3 side(slotSide(s) == Side::Left ? 1.0f : -1.0f, 1, 1);
  const glm::vec3 dir = glm::normalize(k == 0 ? glm::mix(kFolded[0], kFoldedRaised, rise) : kFolded[k]);
  const glm::vec3 leading = (k == 0 ? glm::mix(kFoldedLeading[0], kFoldedRaisedLeading, rise) : kFoldedLeading[k]) - glm::vec3(outward, 0, 0);
  // aim's flat side is the frame's +Z: the leading edge (+X) crossed with the bone (+Y).
  const int j = firstJoint(rig, s);
  b.aim(j, dir * side, glm::cross(leading, dir) * side);
  if (k != 2) return;
  const glm::vec3 lead = glm::normalize(leading - glm::dot(leading, dir) * dir);
  const std::vector<int> digits = digitRoots(rig, j);
  for (std::size_t d = 0; d < digits.size(); ++d) {
    const float a = glm::radians(kFoldedDigitFan * float(d));
    const glm::vec3 digit = std::cos(a) * dir - std::sin(a) * lead;
    b.aim(digits[d], digit * side, glm::cross(lead, digit) * side);
  }
}

int wingSegment(Slot s) { return slotRegion(s) == Region::UpperArm ? 0 : slotRegion(s) == Region::Forearm ? 1 : 2; }

// The lowest point of the wings' skin as the pose stands, each vertex carried by the wing joint
// it is nearest at rest (`nearest`, one per vertex of plan.wingSkins in order).
float wingBottom(const PoseBuilder& b, const BodyPlan& plan, const std::vector<int>& nearest) {
  const std::vector<glm::mat4> g = b.globals();
  float lo = 1e30f;
  std::size_t n = 0;
  for (const PartSkin& w : plan.wingSkins)
    for (const glm::vec3& p : w.points) {
      const int j = nearest[n++];
      lo = std::min(lo, (g[std::size_t(j)] * glm::inverse(b.rig.joints[std::size_t(j)].rest) * glm::vec4(p, 1)).y);
    }
  return lo;
}

std::vector<int> nearestWingJoints(const Rig& rig, const BodyPlan& plan) {
  std::vector<int> joints, out;
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (!rig.joints[j].helper() && isWingSlot(plan, rig.joints[j].slot)) joints.push_back(int(j));
  for (const PartSkin& w : plan.wingSkins)
    for (const glm::vec3& p : w.points) {
      int best = joints.empty() ? 0 : joints.front();
      float d = 1e30f;
      for (int j : joints)
        if (const float e = segmentDistance(p, rig.joints[std::size_t(j)].head, rig.joints[std::size_t(j)].tail); e < d) d = e, best = j;
      out.push_back(best);
    }
  return out;
}

// The wings' skin points (plan.wingSkins, in order) that count for the trunk: those beyond the
// socket, each with the joint that carries it and the joint its upper arm hangs from.
struct WingProbe {
  glm::vec3 point;
  int joint = 0, root = -1;
};
std::vector<WingProbe> wingProbes(const Rig& rig, const BodyPlan& plan, const std::vector<int>& nearest) {
  std::vector<WingProbe> out;
  std::size_t n = 0;
  for (const PartSkin& w : plan.wingSkins) {
    const std::optional<Slot> upper = instanceSlot(slotOf(Region::UpperArm, slotSide(w.slot)), slotInstance(w.slot));
    const int shoulder = upper ? firstJoint(rig, *upper) : -1;
    for (const glm::vec3& p : w.points) {
      const int j = nearest[n++];
      if (shoulder < 0) continue;
      const RigJoint& sj = rig.joints[std::size_t(shoulder)];
      if (glm::length(p - sj.head) > kFoldedSocket * sj.length) out.push_back({p, j, sj.parent});
    }
  }
  return out;
}

// Whether any probe lies inside the trunk as the pose stands: each carried rigidly by its joint,
// then back into the rest trunk's space by the joint its upper arm hangs from (a gait kept under
// the wings may have moved the chest).
bool wingsInTrunk(const PoseBuilder& b, const BodyPlan& plan, const std::vector<WingProbe>& probes) {
  if (plan.trunk.empty()) return false;
  const std::vector<glm::mat4> g = b.globals();
  for (const WingProbe& w : probes) {
    glm::vec4 p = g[std::size_t(w.joint)] * glm::inverse(b.rig.joints[std::size_t(w.joint)].rest) * glm::vec4(w.point, 1);
    if (w.root >= 0) p = b.rig.joints[std::size_t(w.root)].rest * glm::inverse(g[std::size_t(w.root)]) * p;
    if (plan.trunk.inside(glm::vec3(p))) return true;
  }
  return false;
}

// The wings folded with the upper arm's `rise`, their sheets hung further out from the flank
// (kFoldedOutwardStep at a time, up to kFoldedOutwardMost) while they would reach below `ground`
// plus kWingClearance of the shoulders' height: a bat's long membrane on a crocodile's low body is
// laid out over the ground rather than through it.
void foldWingsAbove(PoseBuilder& b, const Rig& rig, const BodyPlan& plan, const std::vector<int>& nearest, float ground,
                    float rise) {
  const float shoulder = plan.wings.empty() ? 0.0f : rig.joints[std::size_t(firstJoint(rig, plan.wings.front()))].head.y - ground;
  for (float outward = 0;; outward += kFoldedOutwardStep) {
    for (Slot s : plan.wings) foldSegment(b, rig, s, wingSegment(s), outward, rise);
    if (outward >= kFoldedOutwardMost || wingBottom(b, plan, nearest) >= ground + kWingClearance * shoulder) return;
  }
}

// Folded wings (kFolded), the upper arms raised as far as it takes for the wings' skin to clear
// the trunk (kFoldedRaised), each rise hung clear of the ground (foldWingsAbove).
void foldWings(PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  const std::vector<int> nearest = nearestWingJoints(rig, plan);
  const std::vector<WingProbe> probes = wingProbes(rig, plan, nearest);
  float ground = restGround(plan);
  for (const PartSkin& sole : plan.soles)
    if (const int foot = firstJoint(rig, sole.slot); foot >= 0) {
      Leg leg;
      leg.foot = foot, leg.sole = &sole.points;
      ground = std::min(ground, soleBottom(b, leg));
    }
  for (float rise = 0;; rise = std::min(1.0f, rise + kFoldedRiseStep)) {
    foldWingsAbove(b, rig, plan, nearest, ground, rise);
    if (rise >= 1 || !wingsInTrunk(b, plan, probes)) return;
  }
}

void wings(PosePreset p, PoseBuilder& b, const Rig& rig, const BodyPlan& plan) {
  if (p == PosePreset::WingsFolded) return foldWings(b, rig, plan);
  for (Slot s : plan.wings) {
    const int k = wingSegment(s);
    const glm::vec3 side(slotSide(s) == Side::Left ? 1.0f : -1.0f, 1, 1);
    b.aim(firstJoint(rig, s), kSpread[k] * side, kSpreadFace[k] * side);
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
  for (Slot s : feet) {
    const PartState* part = state.part(s);
    if (!part) continue;
    const Aabb box = bounds(part->skin.positions);
    if (box.empty()) continue;
    PartSkin sole{s, {}};
    for (const glm::vec3& p : part->skin.positions)
      if (p.y <= box.min.y + kSoleBand * (box.max.y - box.min.y)) sole.points.push_back(p);
    plan.soles.push_back(std::move(sole));
  }
  if (const PartState* tail = state.part(Slot::Tail)) plan.tail = tail->skin.positions;
  if (!plan.wings.empty()) plan.trunk = TrunkVolume(state, {Slot::Chest, Slot::Abdomen});
  for (Slot s : plan.wings)
    if (const PartState* wing = state.part(s)) plan.wingSkins.push_back({s, wing->skin.positions});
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
  else if (p == PosePreset::RearUp) rearUp(b, rig, plan);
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
