// The rig's joint hierarchy (issue 14 item 1; docs/formats.md, "Rigged glTF"): one joint per bone
// of the evaluated skeleton that moves on its own, parented the way a rigger expects.
//
// Joints: every vertebra (sacrum, synsacrum and pygostyle included), the pelvis, the skull and the
// mandible, the scapulae, one long bone per limb segment (humerus; radius, else ulna; femur; tibia
// or tibiotarsus, else fibula), and in a manus or pes its hand or foot (the carpometacarpus or
// tarsometatarsus, or where the digits start from several bones a joint of the part's own, named
// after the slot) and every bone of every digit chain (carpal or tarsal, metapodial, phalanges);
// the extra forelimb pair (wings on a quadruped's back) as the forelimbs, its upper arms hanging
// from the nearest thoracic.
// Every other bone (ribs, sternum, clavicle, coracoid, furcula, ulna beside a radius, fibula,
// patella) moves with a joint: a rib with the thoracic of its number, the others with the
// nearest joint of their own part (RigBone).
//
// Helper joints (the bend's half): at every elbow, knee, wrist and ankle (the first joint of each
// forearm, lower leg, manus and pes that has a parent) a second joint with the same parent, head
// and rest frame, named `<joint>_Half`, appended after all the others (so every other joint's
// index is what it would be without them). The weights (skin_weights.h) move the skin that
// blends across the joint onto it, and a pose turns it by half its joint's turn, so a folded
// wing's elbow or a knee bent double keeps its volume under the linear blend skinning every glTF
// importer does (docs/architecture.md, "Helper joints").
//
// Parents: the pelvis is the root; the spine runs forward from it (sacrum, lumbars, thoracics,
// cervicals, skull; mandible under the skull), the tail backwards from the sacrum; a scapula hangs
// from the nearest thoracic, an upper arm from its scapula, a thigh from the pelvis, each limb
// segment from the one above it, the hand or foot from the forearm or lower leg, each digit chain
// from the hand or foot. A missing part is skipped (a thigh on a creature without an abdomen
// hangs from the nearest spine joint); a creature without a pelvis has its rearmost spine joint
// as the root, and any joint left without a parent hangs from the root, so there is one root.
//
// Each joint runs from its head (the end towards its parent: a vertebra's back joint on the
// forward spine, its front joint on the tail; a long bone's proximal end) to its tail; its rest
// frame has its origin at the head, +Y along the bone (Blender's bone convention), +Z towards the
// creature's up (+Y), or forward (+Z) for a bone that runs nearly vertical. Deterministic: the
// same state gives the same rig, bit for bit. O(bones x joints of a part).
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/creature/creature_state.h"

namespace bm {

// How joints are named (docs/formats.md, "Joint names").
//   Default: `<Slot>_<Bone>`, the bone's side prefix dropped when the slot has the same side
//            (LtThigh_Femur, Chest_Thoracic05, Chest_LtScapula, LtPes_Phalanx2_1); a part's own
//            hand or foot joint is the slot's name (LtPes). Letters, digits and underscore only.
//   Rigify:  the main chains as Blender's Rigify metarigs name them (spine, spine.001, ... from
//            the pelvis to the skull; tail, tail.001, ...; jaw; shoulder.L, upper_arm.L,
//            forearm.L, hand.L; thigh.L, shin.L, foot.L, toe.L, toe.L.001, ... along the phalanges
//            of the foot's longest toe); every other joint keeps its default name.
enum class RigNaming { Default, Rigify };

struct RigJoint {
  std::string name;
  Slot slot = Slot::Chest;
  std::string bone;  // the bone it stands for; empty: a hand or foot joint of the part's own
  int parent = -1;   // index into Rig::joints, always lower than the joint's own; -1: the root
  glm::vec3 head{0}, tail{0};  // creature space
  float length = 0;            // |tail - head|
  glm::mat4 rest{1.0f};        // joint space -> creature space at rest: rotation, then head
  // A helper joint (the bend's half, below): the joint whose turn it takes kHelperTurnShare of;
  // -1 for every joint of its own. A helper has that joint's parent, head, tail and rest, no bone
  // moves with it, and a pose never names it: posedLocals gives it its share of the turn.
  int halfOf = -1;
  bool helper() const { return halfOf >= 0; }
};

// The share of its joint's turn a helper joint takes: half, so a bend of A degrees is skinned as
// two blends of A/2 each (linear blend skinning shrinks a 50/50 blend of a turn by A to cos(A/2)
// of its radius: a 160-degree elbow to 0.17 without the helper, 0.64 with it).
inline constexpr float kHelperTurnShare = 0.5f;

// A bone of the state and the joint it moves with (its own, or its carrier's).
struct RigBone {
  Slot slot = Slot::Chest;
  std::string bone;
  int joint = 0;
};

struct Rig {
  std::vector<RigJoint> joints;  // parents before children; joints[0] is the root
  std::vector<RigBone> bones;    // every bone of every placed part, in slot and part order
  std::string error;             // non-empty: no rig (the creature has no bones, or a bone is not finite)
  bool ok() const { return error.empty(); }
  int find(std::string_view name) const;  // joint index, -1 when absent
};

Rig buildRig(const CreatureState& state, RigNaming naming = RigNaming::Default);

// A slot as it appears in joint names: its name, the extra pair's without the "#"
// ("LtUpperArm2" for "LtUpperArm#2").
std::string rigSlotName(Slot s);

// Whether a joint name is one every tool accepts: letters, digits and underscore (and, for the
// Rigify names, the dot Rigify uses for its sides and numbers), not empty, not starting with a digit.
bool validJointName(std::string_view name, RigNaming naming = RigNaming::Default);

}  // namespace bm
