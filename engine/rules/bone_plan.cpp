#include <algorithm>

#include "engine/bone_names.h"
#include "engine/rules/connect_bones.h"

namespace bm {
namespace {

std::vector<std::string> resolve(const std::string& entry, const PartState& part) {
  if (auto prefix = seriesPrefix(entry)) return expandSeries(*prefix, part.boneNames());
  if (part.findBone(entry)) return {entry};
  return {};
}

// The in part's bone that carries a connect locator for `outBone` ("<Owner>/<outBone>/connect").
std::string ownerOfLocatorFor(const PartState& in, const std::string& outBone) {
  const std::string suffix = "/" + outBone + "/connect";
  for (const Locator& l : in.locators) {
    if (l.name.size() > suffix.size() &&
        l.name.compare(l.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      std::string owner = l.name.substr(0, l.name.size() - suffix.size());
      if (in.findBone(owner)) return owner;
    }
  }
  return {};
}

}  // namespace

BonePlan planBones(const PartState& out, const PartState& in) {
  BonePlan plan;
  const ConnectionList* list = out.asset ? out.asset->findConnections(baseSlot(in.slot)) : nullptr;
  if (!list) {
    plan.notes.push_back(std::string(slotName(out.slot)) + " (" + out.animal +
                         ") lists no bone connections to " + std::string(slotName(in.slot)));
    return plan;
  }
  for (const BoneConnection& e : list->entries) {
    BonePlanEntry p;
    p.out = resolve(e.out, out);
    if (p.out.empty()) {
      plan.notes.push_back("entry " + e.out + " -> " + e.in + ": no such bone in the out part");
      continue;
    }
    const BoneState* first = out.findBone(p.out.front());
    const BoneTarget* t = first && first->asset ? first->asset->findTarget(e.in) : nullptr;
    if (!t) {
      plan.notes.push_back("entry " + e.out + " -> " + e.in + ": " + p.out.front() +
                           " has no target entry for " + e.in);
      continue;
    }
    p.target = *t;
    p.type = t->type;
    p.in = resolve(e.in, in);
    if (p.in.empty() && !seriesPrefix(e.in)) {
      // Another animal's part: find the bone that carries this out bone's locators.
      std::string owner = ownerOfLocatorFor(in, p.out.front());
      if (!owner.empty()) p.in = {owner};
    }
    if (p.in.empty()) {
      plan.notes.push_back("entry " + e.out + " -> " + e.in + ": the " + std::string(slotName(in.slot)) +
                           " part (" + in.animal + ") has no matching bone");
      continue;
    }
    plan.entries.push_back(std::move(p));
  }
  return plan;
}

}  // namespace bm
