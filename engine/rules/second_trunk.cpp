#include "engine/rules/second_trunk.h"

#include "engine/bone_names.h"

namespace bm {

bool isSecondTrunk(const PartConnection& c) { return c.out == Slot::Chest2 && c.in == Slot::Chest; }

BonePlan secondTrunkPlan(const PartState& chest2, const PartState& chest) {
  BonePlan plan;
  const ConnectionList* list = chest2.asset ? chest2.asset->findConnections(Slot::Abdomen) : nullptr;
  const std::vector<std::string> hostSpine = expandSeries("Thoracic", chest.boneNames());
  if (!list || hostSpine.empty()) {
    plan.notes.push_back(std::string(slotName(chest2.slot)) + " (" + chest2.animal +
                         ") lists no spine connection to its abdomen, or the Chest (" + chest.animal +
                         ") has no thoracic vertebrae");
    return plan;
  }
  for (const BoneConnection& e : list->entries) {
    const std::optional<std::string_view> prefix = seriesPrefix(e.out);
    const std::vector<std::string> out =
        prefix ? expandSeries(*prefix, chest2.boneNames()) : std::vector<std::string>{};
    const BoneState* first = out.empty() ? nullptr : chest2.findBone(out.front());
    const BoneTarget* t = first && first->asset ? first->asset->findTarget(e.in) : nullptr;
    if (!t || t->type != ConnectionType::VertebraToVertebraOrHead) continue;
    BonePlanEntry p;
    p.type = t->type;
    p.out = out;
    // The lumbars the second chest brought (engine/creature/extra_limbs.h) end its chain, and are
    // what a longer curve inserts more of: a waist has no ribs.
    const std::vector<std::string> lumbars = expandSeries("Lumbar", chest2.boneNames());
    p.out.insert(p.out.end(), lumbars.begin(), lumbars.end());
    p.in = hostSpine;
    p.target = *t;
    if (!lumbars.empty()) p.target.templateBone = lumbars.back();
    plan.entries.push_back(std::move(p));
  }
  if (plan.entries.empty())
    plan.notes.push_back(std::string(slotName(chest2.slot)) + " (" + chest2.animal +
                         "): no vertebra series meets its abdomen");
  return plan;
}

}  // namespace bm
