// Anatomy tables: the 17 slots of thesis Table A-1, the borders between them, and the nine
// connection types of Table A-2 with the deformation kind each uses (thesis 3.2.3, 4.4.1).
// Everything here is constant data; the functions are O(1) lookups.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace bm {

// Order and names are those of thesis Table A-1; the names appear in files and on the command line.
enum class Slot : std::uint8_t {
  Head, Neck, Chest, Abdomen, Tail,
  RtUpperArm, LtUpperArm, RtForearm, LtForearm, RtManus, LtManus,
  RtThigh, LtThigh, RtLowerLeg, LtLowerLeg, RtPes, LtPes,
  // The extra forelimb pair (issue 13 item 4: wings on a quadruped's back), instance 2 of the
  // forelimb slots: a part of any animal's forelimb, its upper arm hanging from the chest's back
  // (docs/formats.md, "Extra limb pairs"). Never an animal's own part: an animal has 17 slots.
  RtUpperArm2, LtUpperArm2, RtForearm2, LtForearm2, RtManus2, LtManus2,
  // The second trunk (issue 13 item 4: a centaur's human torso on a horse's chest): instance 2 of
  // the chest, neck and head, the chest standing on the front of the first chest where its neck
  // would be, and a third instance of the forelimb slots, the arms of that second chest
  // (docs/formats.md, "A second trunk"). Never an animal's own parts either.
  Chest2, Neck2, Head2,
  RtUpperArm3, LtUpperArm3, RtForearm3, LtForearm3, RtManus3, LtManus3,
};
inline constexpr int kSlotCount = 17;      // the thesis's slots: what an animal has
inline constexpr int kPartSlotCount = 32;  // what a creature may hold: the 17, the extra pair, the second trunk

// Left is +X (the creature faces +Z, Y is up).
enum class Side : std::uint8_t { Center, Left, Right };

// A slot without its side.
enum class Region : std::uint8_t {
  Head, Neck, Chest, Abdomen, Tail, UpperArm, Forearm, Manus, Thigh, LowerLeg, Pes,
};

const std::array<Slot, kSlotCount>& allSlots();          // the 17 primary slots
const std::array<Slot, kPartSlotCount>& allPartSlots();  // the 17, then the extra pair
std::string_view slotName(Slot s);  // an extra slot: its base's name and "#2" ("LtUpperArm#2")
std::optional<Slot> slotFromName(std::string_view name);      // the 17 only; exact, case-sensitive
std::optional<Slot> partSlotFromName(std::string_view name);  // also "LtUpperArm#2"
// Instances: 1 for the 17 slots, 2 for the extra pair and the second trunk's chest, neck and head,
// 3 for the second trunk's arms. The base slot is the slot of the animal's part an extra slot
// holds (LtUpperArm2 holds an animal's LtUpperArm, Chest2 a Chest).
int slotInstance(Slot s);
Slot baseSlot(Slot s);
std::optional<Slot> instanceSlot(Slot base, int instance);  // nullopt: no such instance
inline constexpr int kMaxSlotInstance = 3;
bool isExtraSlot(Slot s);
// The trunk a slot belongs to: 1 for the 17 slots and the extra pair, 2 for the second trunk.
int slotTrunk(Slot s);
// The slot of `base`'s region and side in trunk 2 (Chest -> Chest2, LtManus -> LtManus3);
// nullopt for the parts a second trunk has none of (abdomen, tail, hind limbs).
std::optional<Slot> secondTrunkSlot(Slot base);
// A part that hangs from the first chest on a cut socket and says so with `attach`: the extra
// pair's upper arms (on its back) and the second trunk's chest (on its front).
bool isAttachedRoot(Slot s);
Side slotSide(Slot s);
Region slotRegion(Slot s);
std::string_view regionName(Region r);
std::string_view sideName(Side s);  // "", "Lt", "Rt": the prefix used in slot and bone names
Slot mirrorSlot(Slot s);            // LtPes <-> RtPes; centre slots map to themselves
Slot slotOf(Region r, Side s);      // instance 1; precondition: side matches the region's sidedness

// The slot a part hangs from (towards the chest); the chest is the root and has none. The extra
// upper arms hang from the chest too (on its back), the rest of the pair from its own instance;
// the second chest hangs from the first (on its front), its neck and arms from it.
std::optional<Slot> proximalSlot(Slot s);
// Slots that share a border with s, proximal first. The chest's list is its asset's borders (the
// 17-slot table); the extra upper arms, which meet it only on a cut socket, are not in it.
const std::vector<Slot>& neighbours(Slot s);
// Symmetric; includes the chest and the attached roots (their border is the cut socket).
bool areNeighbours(Slot a, Slot b);

// Every border between two neighbouring slots is of one kind, with one vertex count for every
// animal (thesis 3.1.3.1: skin connections pair vertices one to one).
enum class BorderKind : std::uint8_t {
  HeadNeck, NeckChest, ChestAbdomen, AbdomenTail, Shoulder, Elbow, Wrist, Hip, Knee, Ankle,
};
inline constexpr int kBorderKindCount = 10;
const std::array<BorderKind, kBorderKindCount>& allBorderKinds();
std::optional<BorderKind> borderKind(Slot a, Slot b);  // symmetric; nullopt if not neighbours
int borderVertexCount(BorderKind k);
std::string_view borderKindName(BorderKind k);

// Thesis Table A-2. The numeric values are the thesis's type numbers and appear in sidecars.
enum class ConnectionType : std::uint8_t {
  LimbBone = 1,                  // e.g. radius -> humerus
  ScapulaToHumerus = 2,
  VertebraToVertebraOrHead = 3,
  HeadToNeckVertebra = 4,
  RibsToChestVertebra = 5,
  RibsToScapula = 6,
  VertebraToScapulaOrPelvis = 7,
  PelvisToThigh = 8,
  PelvisOrSternumToAbdomenVertebra = 9,
};
std::optional<ConnectionType> connectionTypeFromNumber(int n);
std::string_view connectionTypeName(ConnectionType t);

// The four deformation processes of thesis 4.4.1 (A..D). Ribs following their vertebra (type 5)
// ride along with the type B spine deformation; the pelvis (type 8) widens like ribs do (C).
enum class DeformKind : std::uint8_t {
  LimbStretch,         // A: types 1, 2
  VertebraCurve,       // B: types 3, 4, 5
  TransverseStretch,   // C: types 6, 8
  SagittalShift,       // D: types 7, 9
};
DeformKind deformKindOf(ConnectionType t);
std::string_view deformKindName(DeformKind k);

// Manus and pes use the special case of thesis 4.4.2 before their type A chains.
bool usesManusPesSpecialCase(Slot out);

// A part-to-part connection is allowed between any two neighbouring slots, in either direction.
// (Head -> Neck is type 4: the skull still does not deform, thesis 3.2.3.4.)
bool connectionAllowed(Slot out, Slot in);

}  // namespace bm
