#include "engine/anatomy.h"

#include <cassert>

namespace bm {
namespace {

struct SlotRow {
  Slot slot;
  std::string_view name;
  Region region;
  Side side;
  int instance = 1;
  Slot base;
  int trunk = 1;
};

constexpr std::array<SlotRow, kPartSlotCount> kSlots{{
    {Slot::Head, "Head", Region::Head, Side::Center, 1, Slot::Head},
    {Slot::Neck, "Neck", Region::Neck, Side::Center, 1, Slot::Neck},
    {Slot::Chest, "Chest", Region::Chest, Side::Center, 1, Slot::Chest},
    {Slot::Abdomen, "Abdomen", Region::Abdomen, Side::Center, 1, Slot::Abdomen},
    {Slot::Tail, "Tail", Region::Tail, Side::Center, 1, Slot::Tail},
    {Slot::RtUpperArm, "RtUpperArm", Region::UpperArm, Side::Right, 1, Slot::RtUpperArm},
    {Slot::LtUpperArm, "LtUpperArm", Region::UpperArm, Side::Left, 1, Slot::LtUpperArm},
    {Slot::RtForearm, "RtForearm", Region::Forearm, Side::Right, 1, Slot::RtForearm},
    {Slot::LtForearm, "LtForearm", Region::Forearm, Side::Left, 1, Slot::LtForearm},
    {Slot::RtManus, "RtManus", Region::Manus, Side::Right, 1, Slot::RtManus},
    {Slot::LtManus, "LtManus", Region::Manus, Side::Left, 1, Slot::LtManus},
    {Slot::RtThigh, "RtThigh", Region::Thigh, Side::Right, 1, Slot::RtThigh},
    {Slot::LtThigh, "LtThigh", Region::Thigh, Side::Left, 1, Slot::LtThigh},
    {Slot::RtLowerLeg, "RtLowerLeg", Region::LowerLeg, Side::Right, 1, Slot::RtLowerLeg},
    {Slot::LtLowerLeg, "LtLowerLeg", Region::LowerLeg, Side::Left, 1, Slot::LtLowerLeg},
    {Slot::RtPes, "RtPes", Region::Pes, Side::Right, 1, Slot::RtPes},
    {Slot::LtPes, "LtPes", Region::Pes, Side::Left, 1, Slot::LtPes},
    {Slot::RtUpperArm2, "RtUpperArm#2", Region::UpperArm, Side::Right, 2, Slot::RtUpperArm},
    {Slot::LtUpperArm2, "LtUpperArm#2", Region::UpperArm, Side::Left, 2, Slot::LtUpperArm},
    {Slot::RtForearm2, "RtForearm#2", Region::Forearm, Side::Right, 2, Slot::RtForearm},
    {Slot::LtForearm2, "LtForearm#2", Region::Forearm, Side::Left, 2, Slot::LtForearm},
    {Slot::RtManus2, "RtManus#2", Region::Manus, Side::Right, 2, Slot::RtManus},
    {Slot::LtManus2, "LtManus#2", Region::Manus, Side::Left, 2, Slot::LtManus},
    {Slot::Chest2, "Chest#2", Region::Chest, Side::Center, 2, Slot::Chest, 2},
    {Slot::Neck2, "Neck#2", Region::Neck, Side::Center, 2, Slot::Neck, 2},
    {Slot::Head2, "Head#2", Region::Head, Side::Center, 2, Slot::Head, 2},
    {Slot::RtUpperArm3, "RtUpperArm#3", Region::UpperArm, Side::Right, 3, Slot::RtUpperArm, 2},
    {Slot::LtUpperArm3, "LtUpperArm#3", Region::UpperArm, Side::Left, 3, Slot::LtUpperArm, 2},
    {Slot::RtForearm3, "RtForearm#3", Region::Forearm, Side::Right, 3, Slot::RtForearm, 2},
    {Slot::LtForearm3, "LtForearm#3", Region::Forearm, Side::Left, 3, Slot::LtForearm, 2},
    {Slot::RtManus3, "RtManus#3", Region::Manus, Side::Right, 3, Slot::RtManus, 2},
    {Slot::LtManus3, "LtManus#3", Region::Manus, Side::Left, 3, Slot::LtManus, 2},
}};

const SlotRow& row(Slot s) { return kSlots[static_cast<int>(s)]; }

// Proximal region of each region (towards the chest, which is the root).
std::optional<Region> proximalRegion(Region r) {
  switch (r) {
    case Region::Head: return Region::Neck;
    case Region::Neck: return Region::Chest;
    case Region::Chest: return std::nullopt;
    case Region::Abdomen: return Region::Chest;
    case Region::Tail: return Region::Abdomen;
    case Region::UpperArm: return Region::Chest;
    case Region::Forearm: return Region::UpperArm;
    case Region::Manus: return Region::Forearm;
    case Region::Thigh: return Region::Abdomen;
    case Region::LowerLeg: return Region::Thigh;
    case Region::Pes: return Region::LowerLeg;
  }
  return std::nullopt;
}

bool regionIsSided(Region r) {
  return r == Region::UpperArm || r == Region::Forearm || r == Region::Manus ||
         r == Region::Thigh || r == Region::LowerLeg || r == Region::Pes;
}

// The slot of region r on side s at `instance`, if there is one.
std::optional<Slot> findSlot(Region r, Side s, int instance) {
  for (const SlotRow& row : kSlots)
    if (row.region == r && row.side == s && row.instance == instance) return row.slot;
  return std::nullopt;
}

// The unsided slot of region r (chest, neck, head) in `trunk`.
std::optional<Slot> findTrunkSlot(Region r, int trunk) {
  for (const SlotRow& row : kSlots)
    if (row.region == r && row.side == Side::Center && row.trunk == trunk) return row.slot;
  return std::nullopt;
}

std::array<std::vector<Slot>, kPartSlotCount> buildNeighbours() {
  std::array<std::vector<Slot>, kPartSlotCount> out;
  for (const SlotRow& r : kSlots)
    if (auto p = proximalSlot(r.slot)) out[static_cast<int>(r.slot)].push_back(*p);
  // Distal neighbours, in table order; the chest keeps its 17-slot list (see anatomy.h).
  for (const SlotRow& r : kSlots)
    if (auto p = proximalSlot(r.slot); p && !isAttachedRoot(r.slot)) out[static_cast<int>(*p)].push_back(r.slot);
  return out;
}

}  // namespace

const std::array<Slot, kSlotCount>& allSlots() {
  static const std::array<Slot, kSlotCount> a = [] {
    std::array<Slot, kSlotCount> x{};
    for (int i = 0; i < kSlotCount; ++i) x[i] = kSlots[i].slot;
    return x;
  }();
  return a;
}

const std::array<Slot, kPartSlotCount>& allPartSlots() {
  static const std::array<Slot, kPartSlotCount> a = [] {
    std::array<Slot, kPartSlotCount> x{};
    for (int i = 0; i < kPartSlotCount; ++i) x[i] = kSlots[i].slot;
    return x;
  }();
  return a;
}

std::string_view slotName(Slot s) { return row(s).name; }

std::optional<Slot> slotFromName(std::string_view name) {
  for (int i = 0; i < kSlotCount; ++i)
    if (kSlots[i].name == name) return kSlots[i].slot;
  return std::nullopt;
}

std::optional<Slot> partSlotFromName(std::string_view name) {
  for (const SlotRow& r : kSlots)
    if (r.name == name) return r.slot;
  return std::nullopt;
}

int slotInstance(Slot s) { return row(s).instance; }
Slot baseSlot(Slot s) { return row(s).base; }
bool isExtraSlot(Slot s) { return row(s).instance != 1; }
int slotTrunk(Slot s) { return row(s).trunk; }

std::optional<Slot> secondTrunkSlot(Slot base) {
  const SlotRow& b = row(base);
  for (const SlotRow& r : kSlots)
    if (r.trunk == 2 && r.region == b.region && r.side == b.side) return r.slot;
  return std::nullopt;
}

bool isAttachedRoot(Slot s) { return isExtraSlot(s) && proximalSlot(s) == Slot::Chest; }

std::optional<Slot> instanceSlot(Slot base, int instance) {
  return findSlot(slotRegion(base), slotSide(base), instance);
}

Side slotSide(Slot s) { return row(s).side; }
Region slotRegion(Slot s) { return row(s).region; }

std::string_view regionName(Region r) {
  switch (r) {
    case Region::Head: return "Head";
    case Region::Neck: return "Neck";
    case Region::Chest: return "Chest";
    case Region::Abdomen: return "Abdomen";
    case Region::Tail: return "Tail";
    case Region::UpperArm: return "UpperArm";
    case Region::Forearm: return "Forearm";
    case Region::Manus: return "Manus";
    case Region::Thigh: return "Thigh";
    case Region::LowerLeg: return "LowerLeg";
    case Region::Pes: return "Pes";
  }
  return "";
}

std::string_view sideName(Side s) {
  switch (s) {
    case Side::Center: return "";
    case Side::Left: return "Lt";
    case Side::Right: return "Rt";
  }
  return "";
}

Slot slotOf(Region r, Side s) {
  if (auto slot = findSlot(r, s, 1)) return *slot;
  assert(false && "slotOf: side does not match the region's sidedness");
  return Slot::Chest;
}

Slot mirrorSlot(Slot s) {
  const SlotRow& r = row(s);
  if (r.side == Side::Center) return s;
  return *findSlot(r.region, r.side == Side::Left ? Side::Right : Side::Left, r.instance);
}

std::optional<Slot> proximalSlot(Slot s) {
  const SlotRow& r = row(s);
  if (s == Slot::Chest2) return Slot::Chest;  // the second trunk stands on the first
  auto p = proximalRegion(r.region);
  if (!p) return std::nullopt;
  // A sided part hangs from a same-side part of its own instance, or from the chest, neck or
  // abdomen of its own trunk.
  if (regionIsSided(*p)) return findSlot(*p, r.side, r.instance);
  return findTrunkSlot(*p, r.trunk);
}

const std::vector<Slot>& neighbours(Slot s) {
  static const std::array<std::vector<Slot>, kPartSlotCount> table = buildNeighbours();
  return table[static_cast<int>(s)];
}

bool areNeighbours(Slot a, Slot b) { return proximalSlot(a) == b || proximalSlot(b) == a; }

const std::array<BorderKind, kBorderKindCount>& allBorderKinds() {
  static const std::array<BorderKind, kBorderKindCount> a{
      BorderKind::HeadNeck, BorderKind::NeckChest, BorderKind::ChestAbdomen,
      BorderKind::AbdomenTail, BorderKind::Shoulder, BorderKind::Elbow, BorderKind::Wrist,
      BorderKind::Hip, BorderKind::Knee, BorderKind::Ankle};
  return a;
}

std::optional<BorderKind> borderKind(Slot a, Slot b) {
  if (!areNeighbours(a, b)) return std::nullopt;
  // Name the border by its distal slot.
  Slot distal = (proximalSlot(a) && *proximalSlot(a) == b) ? a : b;
  if (distal == Slot::Chest2) return BorderKind::NeckChest;  // the second chest stands on the neck border
  switch (slotRegion(distal)) {
    case Region::Head: return BorderKind::HeadNeck;
    case Region::Neck: return BorderKind::NeckChest;
    case Region::Abdomen: return BorderKind::ChestAbdomen;
    case Region::Tail: return BorderKind::AbdomenTail;
    case Region::UpperArm: return BorderKind::Shoulder;
    case Region::Forearm: return BorderKind::Elbow;
    case Region::Manus: return BorderKind::Wrist;
    case Region::Thigh: return BorderKind::Hip;
    case Region::LowerLeg: return BorderKind::Knee;
    case Region::Pes: return BorderKind::Ankle;
    case Region::Chest: break;
  }
  return std::nullopt;
}

// Counts chosen so that every part closes with quads only (docs/formats.md, "Border kinds"):
// a ring of 4n vertices closes with an n x n grid, and an a x b hole in a grid has 2(a+b). A
// centre part's cap is mirror-symmetric only for even n, so the trunk, neck and tail rings are
// multiples of 8. Part format 2 (issue 12) raised them from 16, 16, 24, 8 and 12 so that a whole
// animal has 4,000-12,000 quads of about one size; the trunk keeps about 2.5 times a limb's count,
// as its girth is about that of a limb's root.
int borderVertexCount(BorderKind k) {
  switch (k) {
    case BorderKind::HeadNeck: return 24;
    case BorderKind::NeckChest: return 24;
    case BorderKind::ChestAbdomen: return 40;
    case BorderKind::AbdomenTail: return 16;
    case BorderKind::Shoulder: return 16;
    case BorderKind::Elbow: return 16;
    case BorderKind::Wrist: return 16;
    case BorderKind::Hip: return 16;
    case BorderKind::Knee: return 16;
    case BorderKind::Ankle: return 16;
  }
  return 0;
}

std::string_view borderKindName(BorderKind k) {
  switch (k) {
    case BorderKind::HeadNeck: return "HeadNeck";
    case BorderKind::NeckChest: return "NeckChest";
    case BorderKind::ChestAbdomen: return "ChestAbdomen";
    case BorderKind::AbdomenTail: return "AbdomenTail";
    case BorderKind::Shoulder: return "Shoulder";
    case BorderKind::Elbow: return "Elbow";
    case BorderKind::Wrist: return "Wrist";
    case BorderKind::Hip: return "Hip";
    case BorderKind::Knee: return "Knee";
    case BorderKind::Ankle: return "Ankle";
  }
  return "";
}

std::optional<ConnectionType> connectionTypeFromNumber(int n) {
  if (n < 1 || n > 9) return std::nullopt;
  return static_cast<ConnectionType>(n);
}

std::string_view connectionTypeName(ConnectionType t) {
  switch (t) {
    case ConnectionType::LimbBone: return "limb bone";
    case ConnectionType::ScapulaToHumerus: return "scapula to humerus";
    case ConnectionType::VertebraToVertebraOrHead: return "vertebra to vertebra/head";
    case ConnectionType::HeadToNeckVertebra: return "head to neck vertebra";
    case ConnectionType::RibsToChestVertebra: return "ribs to chest vertebra";
    case ConnectionType::RibsToScapula: return "ribs to scapula";
    case ConnectionType::VertebraToScapulaOrPelvis: return "vertebra to scapula/pelvis";
    case ConnectionType::PelvisToThigh: return "pelvis to thigh";
    case ConnectionType::PelvisOrSternumToAbdomenVertebra:
      return "pelvis/sternum to abdomen vertebra";
  }
  return "";
}

DeformKind deformKindOf(ConnectionType t) {
  switch (t) {
    case ConnectionType::LimbBone:
    case ConnectionType::ScapulaToHumerus: return DeformKind::LimbStretch;
    case ConnectionType::VertebraToVertebraOrHead:
    case ConnectionType::HeadToNeckVertebra:
    case ConnectionType::RibsToChestVertebra: return DeformKind::VertebraCurve;
    case ConnectionType::RibsToScapula:
    case ConnectionType::PelvisToThigh: return DeformKind::TransverseStretch;
    case ConnectionType::VertebraToScapulaOrPelvis:
    case ConnectionType::PelvisOrSternumToAbdomenVertebra: return DeformKind::SagittalShift;
  }
  return DeformKind::LimbStretch;
}

std::string_view deformKindName(DeformKind k) {
  switch (k) {
    case DeformKind::LimbStretch: return "A (limb stretch)";
    case DeformKind::VertebraCurve: return "B (vertebra curve)";
    case DeformKind::TransverseStretch: return "C (transverse stretch)";
    case DeformKind::SagittalShift: return "D (sagittal shift)";
  }
  return "";
}

bool usesManusPesSpecialCase(Slot out) {
  Region r = slotRegion(out);
  return r == Region::Manus || r == Region::Pes;
}

bool connectionAllowed(Slot out, Slot in) { return out != in && areNeighbours(out, in); }

}  // namespace bm
