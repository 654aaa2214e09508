#include "app/editor/model/display_names.h"

namespace bm::app {
namespace {
// A group of more parts than this is named by its count, so a whole body stays one short line.
constexpr std::size_t kNamedGroupParts = 4;
}  // namespace

std::string slotDisplayName(Slot s) {
  static const char* const regions[] = {"Head",   "Neck",         "Chest", "Abdomen",   "Tail",      "upper arm",
                                        "forearm", "manus (hand)", "thigh", "lower leg", "pes (foot)"};
  const char* r = regions[static_cast<int>(slotRegion(s))];
  // The extra pair, on the back (wings); the second trunk (a centaur's torso), on the front.
  const std::string pair = slotTrunk(s) == 2 ? "second " : isExtraSlot(s) ? "back " : "";
  switch (slotSide(s)) {
    case Side::Left: return "Left " + pair + r;
    case Side::Right: return "Right " + pair + r;
    default: return slotTrunk(s) == 2 ? "Second " + std::string(1, char(r[0] - 'A' + 'a')) + (r + 1) : r;
  }
}

std::string animalDisplayName(const Library* lib, const std::string& animal) {
  const Animal* a = lib ? lib->find(animal) : nullptr;
  return a && !a->info.name.empty() ? a->info.name : animal;
}

std::string partDisplayName(const Library* lib, const Document& doc, Slot s) {
  const PartPlacement* p = doc.find(s);
  return p ? slotDisplayName(s) + ": " + animalDisplayName(lib, p->animal) : slotDisplayName(s);
}

std::string joinSlotNames(const std::vector<Slot>& slots, const char* lastSeparator) {
  std::string out;
  for (std::size_t i = 0; i < slots.size(); ++i)
    out += (i == 0 ? "" : i + 1 == slots.size() ? lastSeparator : ", ") + slotDisplayName(slots[i]);
  return out;
}

std::string selectedItemName(const EditorModel& m, const Selected& item, const std::vector<Slot>& parts) {
  const std::string part = partDisplayName(m.library, m.current.doc, item.part);
  if (!item.group) return part;
  if (parts.size() <= 1) return part + " (connected to nothing)";
  if (parts.size() > kNamedGroupParts) return "the group of " + part + " (" + std::to_string(parts.size()) + " parts)";
  return "the group of " + part + " (" + joinSlotNames(parts) + ")";
}

std::string selectionSentence(const EditorModel& m) {
  const auto groups = selectionGroups(m);
  if (groups.empty()) return "selection cleared";
  std::string out = "selected ";
  for (std::size_t i = 0; i < groups.size(); ++i)
    out += (i == 0 ? "" : ", then ") + selectedItemName(m, m.selection[i], groups[i]);
  return out;
}

}  // namespace bm::app
