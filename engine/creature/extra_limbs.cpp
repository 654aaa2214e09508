#include "engine/creature/extra_limbs.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/placement.h"
#include "engine/skin/limb_socket.h"
#include "engine/skin/trunk_socket.h"

namespace bm {
namespace {

// Quads of a back socket must face the back at least this much (cosine with the chest's dorsal
// direction): the patch stays on the back, off the flanks where the primary shoulder sits.
constexpr float kBackSocketMinFacing = 0.3f;

std::string scapulaName(Side s) { return std::string(sideName(s)) + "Scapula"; }

// The chest's point over the shoulder blade of `side`: its scapula's dorsal joint, or else the
// top of the shoulder border of that side.
std::optional<glm::vec3> overShoulderBlade(const PartState& chest, Side side) {
  if (const BoneState* b = chest.findBone(scapulaName(side)); b && b->hasJoint("dorsal")) return b->joint("dorsal");
  const Border* shoulder = chest.findBorder(slotOf(Region::UpperArm, side));
  if (!shoulder || shoulder->loop.empty()) return std::nullopt;
  glm::vec3 top = chest.skin.positions[shoulder->loop.front()];
  for (std::uint32_t v : shoulder->loop) top.y = std::max(top.y, chest.skin.positions[v].y);
  return top;
}

// The chest's dorsal direction from its frame locators (cranial x lateral: +Y for a quadruped,
// the back for an upright human), in its current space; +Y without them.
glm::vec3 dorsalOf(const PartState& chest) {
  const Locator* pivot = chest.findLocator("frame/pivot");
  const Locator* lateral = chest.findLocator("frame/lateral");
  const Locator* cranial = chest.findLocator("frame/cranial");
  if (pivot && lateral && cranial) {
    const glm::vec3 d = glm::cross(cranial->position - pivot->position, lateral->position - pivot->position);
    if (glm::length(d) > 1e-9f) return glm::normalize(d);
  }
  return glm::vec3(0, 1, 0);
}

// The second chest's waist, drawn out of its abdomen ring over the lumbars it brings, tapers to
// this fraction of the ring: a man's waist is about this much narrower than his lowest ribs.
constexpr float kSecondChestWaist = 0.85f;
// The band closing the waist stands this many ring radii out of its last ring: a short tube, not
// a ledge, for the seam to blend into the first chest's neck border.
constexpr float kSecondChestWaistDrop = 0.15f;
// The hole in that band sits this many ring radii towards the back: the spine runs along the
// waist's back wall, and centred, the band's back cells lay over the lumbars where they leave
// the waist, so the first chest's withers covered them a second time (a centaur's man).
constexpr float kSecondChestHoleDorsal = 0.2f;

// The lumbar vertebrae of `abdomen` (its own animal's, where they sit below its chest), as bones
// of the second chest; how far they reach beyond its abdomen ring `f` (0: none).
float bringLumbars(PartState& chest, const PartAsset* abdomen, const BorderFrame& f) {
  float reach = 0;
  if (!abdomen || !f.valid) return reach;
  // Ids stay unique in the part: the chest's may have gaps, so the next is past the largest.
  std::uint32_t nextId = 0;
  for (const BoneState& b : chest.bones) nextId = std::max(nextId, b.id + 1);
  for (const Bone& b : abdomen->bones) {
    auto n = parseBoneName(b.name);
    if (!n || n->base != BoneBase::Lumbar || chest.findBone(b.name)) continue;
    chest.bones.push_back({nextId++, b.name, &b, b.mesh, false});
    for (const glm::vec3& v : b.mesh.positions) reach = std::max(reach, glm::dot(v - f.centre, f.normal));
  }
  return reach;
}

// A second trunk's part meets its own trunk's parts; its chest brings its animal's lumbars, and
// its abdomen ring is drawn out over them into a waist closed around a border of the first
// chest's neck border's count, where it stands on it.
void adoptSecondTrunk(PartState& part, const PartAsset* ownAbdomen, const std::optional<glm::vec3>& socketFacing) {
  for (Border& b : part.borders)
    if (auto n = secondTrunkSlot(b.neighbour)) b.neighbour = *n;
  if (part.slot != Slot::Chest2) return;
  const Border* ring = part.findBorder(Slot::Abdomen);
  const BorderFrame f = ring ? borderFrame(part.skin, ring->loop) : BorderFrame{};
  RingCapOptions o;
  o.up = dorsalOf(part);
  o.waist = kSecondChestWaist;
  o.drop = kSecondChestWaistDrop;
  o.dorsalShift = kSecondChestHoleDorsal;
  o.length = bringLumbars(part, ownAbdomen, f);
  if (socketFacing) o.facing = -*socketFacing;  // the hole faces the socket it will meet
  o.hole = borderVertexCount(BorderKind::NeckChest);
  capRingWithSocket(part.skin, part.borders, Slot::Abdomen, Slot::Chest, o);
}

}  // namespace

void adoptExtraSlot(PartState& part, Slot slot, const PartAsset* ownChest, const PartAsset* ownAbdomen,
                    const std::optional<glm::vec3>& socketFacing) {
  part.slot = slot;
  if (slotTrunk(slot) == 2) return adoptSecondTrunk(part, ownAbdomen, socketFacing);
  const int instance = slotInstance(slot);
  for (Border& b : part.borders)
    if (slotSide(b.neighbour) == Side::Center) continue;  // its chest is the first (Chest2 is a second trunk's)
    else if (auto n = instanceSlot(b.neighbour, instance)) b.neighbour = *n;
  if (!isExtraSlot(slot) || slotRegion(slot) != Region::UpperArm || !ownChest) return;
  const std::string name = scapulaName(slotSide(slot));
  const Bone* scapula = ownChest->findBone(name);
  if (!scapula) return;
  part.bones.push_back({static_cast<std::uint32_t>(part.bones.size()), scapula->name, scapula, scapula->mesh, false});
  for (const Locator& l : ownChest->locators)
    if (l.name.compare(0, name.size() + 1, name + "/") == 0) part.locators.push_back(l);
}

std::optional<glm::vec3> secondTrunkSocketFacing(const Library& lib, const Document& doc) {
  const PartPlacement* chest = doc.find(Slot::Chest);
  const PartAsset* asset = chest ? lib.part(chest->animal, Slot::Chest) : nullptr;
  const Border* neck = asset ? asset->findBorder(Slot::Neck) : nullptr;
  if (!neck) return std::nullopt;
  const BorderFrame f = borderFrame(asset->skin, neck->loop);
  return f.valid ? std::optional<glm::vec3>(f.normal) : std::nullopt;
}

const BoneState* extraScapula(const PartState& arm) {
  if (!isExtraSlot(arm.slot) || slotRegion(arm.slot) != Region::UpperArm) return nullptr;
  return arm.findBone(scapulaName(slotSide(arm.slot)));
}

BoneState* extraScapula(PartState& arm) {
  return const_cast<BoneState*>(extraScapula(static_cast<const PartState&>(arm)));
}

std::vector<std::string> cutExtraSockets(PartState& chest, const Document& doc) {
  std::vector<std::string> problems;
  for (const PartPlacement& p : doc.parts) {
    if (!p.attach || p.attach->to != chest.slot || !isExtraSlot(p.slot)) continue;
    if (p.attach->site == AttachSite::Front) {  // the neck border is the second chest's socket
      bool found = false;
      for (Border& b : chest.borders)
        if (b.neighbour == Slot::Neck) b.neighbour = p.slot, found = true;
      if (!found) problems.push_back(std::string(slotName(p.slot)) + ": the chest has no neck border to stand on");
      continue;
    }
    const Side side = slotSide(p.slot);
    const std::optional<glm::vec3> target = overShoulderBlade(chest, side);
    if (!target) {
      problems.push_back(std::string(slotName(p.slot)) + ": the chest has no shoulder to place a socket over");
      continue;
    }
    SocketCutOptions o;
    o.target = *target;
    o.side = side == Side::Left ? 1.0f : -1.0f;
    o.up = glm::vec3(-o.side, 0, 0);  // the socket's dorsal side towards the spine
    o.facing = dorsalOf(chest);
    o.minFacing = kBackSocketMinFacing;
    o.patch = borderVertexCount(BorderKind::Shoulder) / 4;
    const SocketCut cut = cutLimbSocket(chest.skin, chest.borders, p.slot, o);
    if (!cut.ok) problems.push_back(std::string(slotName(p.slot)) + ": " + cut.error);
  }
  ++chest.version;
  return problems;
}

}  // namespace bm
