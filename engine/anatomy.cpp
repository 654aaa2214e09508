#include "engine/anatomy.h"

#include <cassert>

namespace bm {
namespace {

struct SlotRow {
  Slot slot;
  std::string_view name;
  Region region;
  Side side;
};

constexpr std::array<SlotRow, kSlotCount> kSlots{{
    {Slot::Head, "Head", Region::Head, Side::Center},
    {Slot::Neck, "Neck", Region::Neck, Side::Center},
    {Slot::Chest, "Chest", Region::Chest, Side::Center},
    {Slot::Abdomen, "Abdomen", Region::Abdomen, Side::Center},
    {Slot::Tail, "Tail", Region::Tail, Side::Center},
    {Slot::RtUpperArm, "RtUpperArm", Region::UpperArm, Side::Right},
    {Slot::LtUpperArm, "LtUpperArm", Region::UpperArm, Side::Left},
    {Slot::RtForearm, "RtForearm", Region::Forearm, Side::Right},
    {Slot::LtForearm, "LtForearm", Region::Forearm, Side::Left},
    {Slot::RtManus, "RtManus", Region::Manus, Side::Right},
    {Slot::LtManus, "LtManus", Region::Manus, Side::Left},
    {Slot::RtThigh, "RtThigh", Region::Thigh, Side::Right},
    {Slot::LtThigh, "LtThigh", Region::Thigh, Side::Left},
    {Slot::RtLowerLeg, "RtLowerLeg", Region::LowerLeg, Side::Right},
    {Slot::LtLowerLeg, "LtLowerLeg", Region::LowerLeg, Side::Left},
    {Slot::RtPes, "RtPes", Region::Pes, Side::Right},
    {Slot::LtPes, "LtPes", Region::Pes, Side::Left},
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

std::array<std::vector<Slot>, kSlotCount> buildNeighbours() {
  std::array<std::vector<Slot>, kSlotCount> out;
  for (const SlotRow& r : kSlots) {
    if (auto p = proximalRegion(r.region)) {
      // A sided part hangs from a same-side part, or from a centre part (chest, abdomen).
      Side side = regionIsSided(*p) ? r.side : Side::Center;
      Slot parent = slotOf(*p, side);
      out[static_cast<int>(r.slot)].push_back(parent);
    }
  }
  // Distal neighbours, in table order.
  for (const SlotRow& r : kSlots) {
    if (auto p = proximalSlot(r.slot)) out[static_cast<int>(*p)].push_back(r.slot);
  }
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

std::string_view slotName(Slot s) { return row(s).name; }

std::optional<Slot> slotFromName(std::string_view name) {
  for (const SlotRow& r : kSlots)
    if (r.name == name) return r.slot;
  return std::nullopt;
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
  for (const SlotRow& row : kSlots)
    if (row.region == r && row.side == s) return row.slot;
  assert(false && "slotOf: side does not match the region's sidedness");
  return Slot::Chest;
}

Slot mirrorSlot(Slot s) {
  const SlotRow& r = row(s);
  if (r.side == Side::Center) return s;
  return slotOf(r.region, r.side == Side::Left ? Side::Right : Side::Left);
}

std::optional<Slot> proximalSlot(Slot s) {
  const SlotRow& r = row(s);
  auto p = proximalRegion(r.region);
  if (!p) return std::nullopt;
  return slotOf(*p, regionIsSided(*p) ? r.side : Side::Center);
}

const std::vector<Slot>& neighbours(Slot s) {
  static const std::array<std::vector<Slot>, kSlotCount> table = buildNeighbours();
  return table[static_cast<int>(s)];
}

bool areNeighbours(Slot a, Slot b) {
  for (Slot n : neighbours(a))
    if (n == b) return true;
  return false;
}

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
// a ring of 4n vertices closes with an n x n grid, and an a x b hole in a grid has 2(a+b).
int borderVertexCount(BorderKind k) {
  switch (k) {
    case BorderKind::HeadNeck: return 16;
    case BorderKind::NeckChest: return 16;
    case BorderKind::ChestAbdomen: return 24;
    case BorderKind::AbdomenTail: return 8;
    case BorderKind::Shoulder: return 12;
    case BorderKind::Elbow: return 12;
    case BorderKind::Wrist: return 12;
    case BorderKind::Hip: return 12;
    case BorderKind::Knee: return 12;
    case BorderKind::Ankle: return 12;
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
