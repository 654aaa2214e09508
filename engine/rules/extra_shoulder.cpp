#include "engine/rules/extra_shoulder.h"

#include <glm/geometric.hpp>

#include "engine/bone_names.h"
#include "engine/creature/extra_limbs.h"

namespace bm {
namespace {

// The rib cage of one side: the chest's ribs of that side, or every rib when none is sided.
std::vector<const BoneState*> ribsOf(const PartState& chest, Side side) {
  std::vector<const BoneState*> out;
  for (const BoneState& b : chest.bones)
    if (auto n = parseBoneName(b.name); n && n->base == BoneBase::Rib && n->side == side) out.push_back(&b);
  return out;
}

glm::vec3 centreOf(const BoneState& b) {
  if (b.hasJoint("shaft")) return b.joint("shaft");
  return meanPoint(b.mesh.positions);
}

// Where the scapula goes onto the ribs: under the shoulder, the humerus's proximal end as the arm
// was placed on its socket (else the scapula's own centre).
glm::vec3 shoulderPoint(const PartState& arm, const BoneState& scapula) {
  const BoneState* humerus = arm.findBone(std::string(sideName(slotSide(arm.slot))) + "Humerus");
  if (humerus && humerus->hasJoint("proximal")) return humerus->joint("proximal");
  return centreOf(scapula);
}

// The rib vertex nearest `p`, and its bone.
std::optional<std::pair<const BoneState*, glm::vec3>> nearestRibPoint(const std::vector<const BoneState*>& ribs,
                                                                      const glm::vec3& p) {
  std::optional<std::pair<const BoneState*, glm::vec3>> best;
  float bestD = 1e30f;
  for (const BoneState* r : ribs)
    for (const glm::vec3& v : r->mesh.positions)
      if (float d = glm::length(v - p); d < bestD) bestD = d, best = std::pair{r, v};
  return best;
}

}  // namespace

bool isExtraShoulder(const PartConnection& c) {
  return isExtraSlot(c.out) && slotRegion(c.out) == Region::UpperArm && c.in == Slot::Chest;
}

BonePlan extraShoulderPlan(const PartState& arm) {
  BonePlan plan;
  const BoneState* scapula = extraScapula(arm);
  const ConnectionList* list = arm.asset ? arm.asset->findConnections(Slot::Chest) : nullptr;
  if (!scapula || !list) {
    plan.notes.push_back(std::string(slotName(arm.slot)) + " (" + arm.animal +
                         ") brought no scapula or lists no connection to the chest");
    return plan;
  }
  for (const BoneConnection& e : list->entries) {
    const BoneState* b = arm.findBone(e.out);
    const BoneTarget* t = b && b->asset ? b->asset->findTarget(e.in) : nullptr;
    if (!t || e.in != scapula->name) continue;
    BonePlanEntry p;
    p.type = t->type;
    p.out = {e.out};
    p.in = {scapula->name};
    p.target = *t;
    plan.entries.push_back(std::move(p));
  }
  return plan;
}

std::optional<RibContact> ribUnderScapula(const PartState& arm, const PartState& chest) {
  const BoneState* scapula = extraScapula(arm);
  if (!scapula) return std::nullopt;
  const auto hit = nearestRibPoint(ribsOf(chest, slotSide(arm.slot)), centreOf(*scapula));
  if (!hit || !hit->first->asset) return std::nullopt;  // after the bone stage: the rib it lies on
  RibContact c{hit->first, {}};
  float bestD = 1e30f;
  for (const Joint& j : hit->first->asset->joints)
    if (float d = glm::length(hit->first->joint(j.name) - hit->second); d < bestD) bestD = d, c.joint = j.name;
  if (c.joint.empty()) return std::nullopt;
  return c;
}

void connectExtraShoulder(PartState& arm, const PartState& chest, const ConnectOptions& o, ConnectionStats& st,
                          std::vector<std::string>& moved) {
  BoneState* scapula = extraScapula(arm);
  if (!scapula) {
    st.notes.push_back(std::string(slotName(arm.slot)) + " (" + arm.animal + ") brought no scapula: not connected");
    return;
  }
  const auto hit = nearestRibPoint(ribsOf(chest, slotSide(arm.slot)), shoulderPoint(arm, *scapula));
  glm::vec3 shift(0);
  if (hit) {
    glm::vec3 nearest = scapula->mesh.positions.front();
    for (const glm::vec3& v : scapula->mesh.positions)
      if (glm::length(v - hit->second) < glm::length(nearest - hit->second)) nearest = v;
    shift = hit->second - nearest;
    for (glm::vec3& v : scapula->mesh.positions) v += shift;
    ++scapula->mesh.version;
    moved.push_back(scapula->name);
    st.rules.push_back(std::to_string(int(ConnectionType::RibsToScapula)) + " " +
                       std::string(connectionTypeName(ConnectionType::RibsToScapula)));
    st.bones.push_back({scapula->name, "6 (scapula onto the ribs)", 1.0f, 1.0f});
  } else {
    st.notes.push_back("the Chest (" + chest.animal + ") has no ribs on the " +
                       std::string(slotSide(arm.slot) == Side::Left ? "left" : "right") +
                       ": the extra scapula stays where it was placed");
  }
  // The scapula's locators for the humerus move with it before the humerus is aimed at them; they
  // are put back afterwards, since the bone stage moves every locator with its bone at its end.
  const std::string owner = scapula->name + "/";
  auto moveLocators = [&](const glm::vec3& d) {
    for (Locator& l : arm.locators)
      if (l.name.compare(0, owner.size(), owner) == 0) l.position += d;
  };
  moveLocators(shift);
  BonePlan plan = extraShoulderPlan(arm);
  for (const std::string& n : plan.notes) st.notes.push_back(n);
  for (const BonePlanEntry& e : plan.entries) {
    st.rules.push_back(std::to_string(int(e.type)) + " " + std::string(connectionTypeName(e.type)));
    runLimbEntry(arm, arm, e, o, st, moved);
  }
  moveLocators(-shift);
}

}  // namespace bm
