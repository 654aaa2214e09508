#include "engine/creature/extra_limbs.h"

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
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

// The second chest's socket ring as a fraction of its abdomen ring: as wide, a waist that the seam
// then flares out to the first chest's (wider) neck border.
constexpr float kSecondChestWaist = 1.0f;
// And stood this many ring radii out of the ring: the band of quads is a short tube, not a ledge.
constexpr float kSecondChestWaistDrop = 0.15f;

// A second trunk's part meets its own trunk's parts; its chest's abdomen ring is closed around a
// border of the first chest's neck border's count, where it stands on it.
void adoptSecondTrunk(PartState& part) {
  for (Border& b : part.borders)
    if (auto n = secondTrunkSlot(b.neighbour)) b.neighbour = *n;
  if (part.slot != Slot::Chest2) return;
  RingCapOptions o;
  o.up = dorsalOf(part);
  o.waist = kSecondChestWaist;
  o.drop = kSecondChestWaistDrop;
  capRingWithSocket(part.skin, part.borders, Slot::Abdomen, Slot::Chest, o);
}

}  // namespace

void adoptExtraSlot(PartState& part, Slot slot, const PartAsset* ownChest) {
  part.slot = slot;
  if (slotTrunk(slot) == 2) return adoptSecondTrunk(part);
  const int instance = slotInstance(slot);
  for (Border& b : part.borders)
    if (auto n = instanceSlot(b.neighbour, instance)) b.neighbour = *n;  // the chest has one instance
  if (!isExtraSlot(slot) || slotRegion(slot) != Region::UpperArm || !ownChest) return;
  const std::string name = scapulaName(slotSide(slot));
  const Bone* scapula = ownChest->findBone(name);
  if (!scapula) return;
  part.bones.push_back({static_cast<std::uint32_t>(part.bones.size()), scapula->name, scapula, scapula->mesh, false});
  for (const Locator& l : ownChest->locators)
    if (l.name.compare(0, name.size() + 1, name + "/") == 0) part.locators.push_back(l);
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
