#include "app/editor/model/whole_animal.h"

#include <algorithm>

#include "app/editor/model/stand_command.h"
#include "engine/creature/stand.h"

namespace bm::app {

std::vector<PartConnection> wholeAnimalConnections(const std::vector<Slot>& present) {
  auto has = [&](Slot s) { return std::find(present.begin(), present.end(), s) != present.end(); };
  // Proximal first (chest outwards), so that each part's first connection is the one to the part
  // it hangs from: that is the one its snap follows.
  auto depth = [](Slot s) {
    int d = 0;
    for (std::optional<Slot> p = proximalSlot(s); p; p = proximalSlot(*p)) ++d;
    return d;
  };
  std::vector<Slot> order(allSlots().begin(), allSlots().end());
  std::stable_sort(order.begin(), order.end(), [&](Slot a, Slot b) { return depth(a) < depth(b); });
  std::vector<PartConnection> out;
  for (Slot s : order) {
    std::optional<Slot> p = proximalSlot(s);
    if (!p || !has(s) || !has(*p)) continue;
    if (s == Slot::Head) out.push_back({Slot::Neck, Slot::Head});  // the neck meets the skull
    else out.push_back({s, *p});
  }
  return out;
}

CommandResult placeWholeAnimal(EditorModel& m, const std::string& animal) {
  if (!m.library) return {false, "no animal library is loaded"};
  const Animal* a = m.library->find(animal);
  if (!a) return {false, "no animal '" + animal + "' in the library"};
  EditorSnapshot next;
  std::vector<Slot> present;
  for (Slot s : allSlots()) {
    if (!a->part(s)) continue;
    PartPlacement p;
    p.slot = s;
    p.animal = animal;
    p.snap = s != Slot::Chest;  // a part switched to another animal later lands on its socket
    if (m.keepPosture) p.align = SnapAlign::Posture;  // the same at rest; kept by later swaps
    next.doc.parts.push_back(p);
    present.push_back(s);
  }
  next.doc.connections = wholeAnimalConnections(present);
  if (m.autoStand)
    if (const StandResult s = standMotion(*m.library, next.doc); s.motion) next = movedWhole(*m.library, next, *s.motion);
  std::string label = "whole " + a->info.name;
  m.selection.clear();
  if (!commit(m, std::move(next), label)) return {true, "the creature is already the whole " + a->info.name};
  return {true, label + ": " + std::to_string(present.size()) + " parts, " +
                    std::to_string(m.current.doc.connections.size()) + " connections"};
}

}  // namespace bm::app
