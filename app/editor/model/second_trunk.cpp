#include "app/editor/model/second_trunk.h"

#include <algorithm>

#include "app/editor/model/display_names.h"
#include "app/editor/model/stand_command.h"
#include "engine/creature/size_match.h"

namespace bm::app {
namespace {

// The second trunk's slots, chest outwards: each part's proximal slot comes before it.
const Slot kTrunk[] = {Slot::Chest2,      Slot::Neck2,      Slot::Head2,     Slot::LtUpperArm3, Slot::LtForearm3,
                       Slot::LtManus3,    Slot::RtUpperArm3, Slot::RtForearm3, Slot::RtManus3};

// The torso's arms are turned out from its sides by this much as they arrive: hanging straight, a
// man's hands on a horse come down beside its shoulders, into their skin; turned out, they clear
// them, as an artist posing a centaur would turn them.
constexpr float kArmSpreadDegrees = 12.0f;

void removeSlots(Document& d, const std::vector<Slot>& slots) {
  auto gone = [&](Slot s) { return std::find(slots.begin(), slots.end(), s) != slots.end(); };
  d.parts.erase(std::remove_if(d.parts.begin(), d.parts.end(), [&](const PartPlacement& p) { return gone(p.slot); }),
                d.parts.end());
  d.connections.erase(std::remove_if(d.connections.begin(), d.connections.end(),
                                     [&](const PartConnection& c) { return gone(c.out) || gone(c.in); }),
                      d.connections.end());
}

std::vector<Slot> trunkSlots() { return std::vector<Slot>(std::begin(kTrunk), std::end(kTrunk)); }

bool connected(const Document& d, Slot a, Slot b) {
  return std::any_of(d.connections.begin(), d.connections.end(),
                     [&](const PartConnection& c) { return c.joins({a, b}) || c.joins({b, a}); });
}

// The connection that joins `s` to the part it hangs from, as a whole animal's does (the neck
// meets the skull).
PartConnection towardsTrunk(Slot s) {
  if (s == Slot::Head2) return {Slot::Neck2, Slot::Head2};
  return {s, *proximalSlot(s)};
}

}  // namespace

std::string secondTrunkAnimal(const EditorModel& m) {
  const PartPlacement* p = m.current.doc.find(Slot::Chest2);
  return p ? p->animal : "";
}

CommandResult setSecondTrunk(EditorModel& m, const std::string& animal) {
  if (!m.library) return {false, "no animal library is loaded"};
  EditorSnapshot next = m.current;
  if (animal.empty()) {
    removeSlots(next.doc, trunkSlots());
    if (!commit(m, std::move(next), "Front trunk: None")) return {true, ""};
    return {true, "Front trunk: None"};
  }
  if (!next.doc.find(Slot::Chest)) return {false, "the front trunk stands on the chest: choose a Chest first"};
  const Animal* a = m.library->find(animal);
  if (!a) return {false, "no animal '" + animal + "' in the library"};
  if (!a->part(Slot::Chest)) return {false, "the " + a->info.name + " has no chest to make a front trunk of"};
  // The socket is made from the chest's neck border: its neck, and what hangs from it, go.
  std::vector<Slot> neck{Slot::Neck};
  for (Slot s : partsHangingFrom(next.doc, Slot::Neck)) neck.push_back(s);
  const bool hadNeck = next.doc.find(Slot::Neck) != nullptr;
  removeSlots(next.doc, neck);
  const Document before = next.doc;
  for (Slot s : kTrunk) {
    if (!a->part(s)) continue;  // an animal without arms gives a trunk without them
    if (PartPlacement* p = next.doc.find(s)) {
      p->animal = animal;
      continue;
    }
    PartPlacement p;
    p.slot = s;
    p.animal = animal;
    p.snap = true;  // onto its socket once connected, which this does below
    p.align = m.keepPosture ? SnapAlign::Posture : SnapAlign::Socket;
    if (s == Slot::Chest2) p.attach = LimbAttachment{Slot::Chest, AttachSite::Front};
    if (slotRegion(s) == Region::UpperArm)  // about Z: the left arm out to +X, the right to -X
      p.rotateDegrees.z = slotSide(s) == Side::Left ? kArmSpreadDegrees : -kArmSpreadDegrees;
    next.doc.parts.push_back(p);
  }
  for (Slot s : kTrunk) {
    const PartConnection c = towardsTrunk(s);
    if (next.doc.find(c.out) && next.doc.find(c.in) && !connected(next.doc, c.out, c.in)) next.doc.connections.push_back(c);
  }
  if (m.matchSizes) matchSizes(*m.library, before, next.doc, Slot::Chest2);
  if (m.autoStand) keepStanding(*m.library, m.current.doc, next);
  const std::string label = "Front trunk: " + animalDisplayName(m.library, animal);
  if (!commit(m, std::move(next), label)) return {true, ""};
  return {true, label + " on the chest's front" + (hadNeck ? " in place of its neck and head" : "") + ", connected"};
}

}  // namespace bm::app
