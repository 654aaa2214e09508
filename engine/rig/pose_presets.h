// One-click poses (issue 14 item 4): walk, run, rear up, wings spread, wings folded, defined by
// the roles of joints (a slot's limb segment, the spine, the tail, the neck) and applied to
// whatever creature has those chains.
//
// Body plan, from the rig and the creature's feet (engine/creature/stand.h creatureFeet):
//   quadruped  a manus is a foot: walk is a walk's diagonal footfall, the left fore lifted (its
//              wrist flexed, the foot hanging back a little above the ground), the other three
//              planted flat (the left hind forward, the right fore under the shoulder, the right
//              hind back), the head a little down; run is a gallop's stride, extended and gathered
//              (the leading foreleg reaching forward, the other folded under the chest, one hind leg
//              gathered under the belly, the other pushing off behind, tail up); rear up pitches
//              the body up 40 degrees about the hips, the hind feet planted under it, the tail
//              curled up clear of the ground, the forelegs folded, the neck bowed.
//   biped      thighs and no forefoot: walk is a step's contact, the body leaning a little
//              forward, the left heel down ahead and the right toes down behind, both feet on the
//              ground, the arms swung the other way, held out from the hips and bent at the
//              elbow; run leans further, the left knee driven up, the right foot pushing off
//              behind, the elbows bent.
//   wings      the extra forelimb pair (wings on the back), else forelimbs that are no feet and
//              whose hand is longer than their forearm (a bird's or a bat's): spread aims each
//              wing out to its side with a dihedral, the wrist leading and the hand swept back
//              (an M from above, a gull's bend from the front), flat side up; folded is a Z-fold
//              laid along the flank: the upper arm out and back, the forearm forward, the hand
//              back, what trails behind the bones hanging down and out from the flank, outside
//              the trunk (the upper arm raised out of the back while the wing's skin beyond its
//              socket would lie inside the chest or abdomen: a shoulder deep in a wide trunk),
//              and hung further out while it would reach below the feet's ground (a bat's
//              membrane on a crocodile's low body).
// Planted feet are placed, not swung: the thigh (upper arm) and the knee (elbow) are solved so the
// foot, kept flat (or tipped as the step has it), meets the ground where the step puts it; when a
// leg cannot reach that far down the ground comes up to it (a pose has no translation: pictures
// stand the creature on its lowest point, render/ground.h; the editor's grid stays at y = 0, so a
// biped's feet show a few centimetres above it in a stride).
// Necks and tails bend by sharing the angle among all their joints, so they curve.
// Turns are about the creature's own axes (+X left, +Y up, +Z forward) at rest, made into each
// joint's local turn through its posed frame, so they read the same on any animal's rest pose
// (a limb segment swings "forward" whichever way its bone points).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "engine/creature/creature_state.h"
#include "engine/document.h"
#include "engine/rig/joints.h"
#include "engine/rig/pose_clearance.h"

namespace bm {

enum class PosePreset { Walk, Run, RearUp, WingsSpread, WingsFolded };
inline constexpr PosePreset kAllPosePresets[] = {PosePreset::Walk, PosePreset::Run, PosePreset::RearUp,
                                                 PosePreset::WingsSpread, PosePreset::WingsFolded};

std::string_view posePresetName(PosePreset p);   // "walk", "run", "rear-up", "wings-spread", "wings-folded"
std::string_view posePresetLabel(PosePreset p);  // "Walk", "Run", "Rear up", "Wings spread", "Wings folded"
std::optional<PosePreset> posePresetFromName(std::string_view name);

// Some of a part's rest skin, creature space: where a pose puts it is estimated by moving each
// point rigidly with a joint (a foot's sole with the foot's, a wing's with its nearest).
struct PartSkin {
  Slot slot = Slot::LtPes;
  std::vector<glm::vec3> points;
};

// What the creature has that the poses move.
struct BodyPlan {
  bool legs = false;       // a left and a right thigh
  bool quadruped = false;  // and a manus among its feet
  std::vector<Slot> wings; // upper arm, forearm, manus of the left then the right wing (absent ones skipped)
  std::vector<PartSkin> soles;  // each foot's skin near its bottom (the feet bodyPlan was given, in their order)
  std::vector<glm::vec3> tail;  // the tail's rest skin (rear up lifts it clear of the ground), empty without one
  std::vector<PartSkin> wingSkins;  // each wing slot's rest skin (folded wings are kept off the ground)
  TrunkVolume trunk;  // with wings: the chest's and abdomen's rest skins (folded wings are kept out of them)
};
BodyPlan bodyPlan(const Rig& rig, const CreatureState& state, const std::vector<Slot>& feet);

// The presets that apply to `plan`, in kAllPosePresets order (no "wings spread" without wings).
std::vector<PosePreset> availablePosePresets(const BodyPlan& plan);

// `pose` with preset `p` applied: walk, run and rear up replace the turns of every joint outside
// the wings, the wing poses those of the wings' joints; the rest is kept. A preset that does not
// apply gives `pose` unchanged.
Pose applyPosePreset(PosePreset p, const Rig& rig, const BodyPlan& plan, const Pose& pose);

}  // namespace bm
