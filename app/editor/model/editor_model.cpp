#include "app/editor/model/editor_model.h"

#include <algorithm>
#include <utility>

#include "engine/creature/pairing.h"

namespace bm::app {

bool commit(EditorModel& m, EditorSnapshot next, const std::string& label) {
  if (next == m.current) return false;
  m.history.record(label, std::move(m.current));
  m.current = std::move(next);
  ++m.revision;
  tidySelection(m);
  return true;
}

void reset(EditorModel& m, const Library* lib, EditorSnapshot snapshot) {
  m.library = lib;
  m.current = std::move(snapshot);
  m.history.clear();
  m.selection.clear();
  ++m.revision;
}

CommandResult undo(EditorModel& m) {
  std::string label = m.history.undoLabel();
  if (!m.history.undo(m.current)) return {false, "nothing to undo"};
  ++m.revision;
  tidySelection(m);
  return {true, "undid " + label};
}

CommandResult redo(EditorModel& m) {
  std::string label = m.history.redoLabel();
  if (!m.history.redo(m.current)) return {false, "nothing to redo"};
  ++m.revision;
  tidySelection(m);
  return {true, "redid " + label};
}

std::vector<Slot> groupOf(const EditorSnapshot& snap, Slot s) {
  return connectedGroup(snap.doc, s);
}

namespace {

bool holds(const std::vector<Slot>& v, Slot s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// The parts of `item`, less those in `taken`.
std::vector<Slot> itemParts(const EditorSnapshot& snap, const Selected& item, const std::vector<Slot>& taken) {
  std::vector<Slot> out;
  for (Slot s : item.group ? groupOf(snap, item.part) : std::vector<Slot>{item.part})
    if (!holds(taken, s)) out.push_back(s);
  return out;
}

}  // namespace

std::vector<std::vector<Slot>> selectionGroups(const EditorModel& m) {
  std::vector<std::vector<Slot>> out;
  std::vector<Slot> taken;
  for (const Selected& item : m.selection) {
    out.push_back(itemParts(m.current, item, taken));
    taken.insert(taken.end(), out.back().begin(), out.back().end());
  }
  return out;
}

int selectionIndexOf(const EditorModel& m, Slot s) {
  auto groups = selectionGroups(m);
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (holds(groups[i], s)) return static_cast<int>(i);
  return -1;
}

std::size_t selectedPartCount(const EditorModel& m) {
  std::size_t n = 0;
  for (const auto& g : selectionGroups(m)) n += g.size();
  return n;
}

void selectPart(EditorModel& m, Slot s, bool add) {
  if (!m.current.doc.find(s)) return;
  if (!add) {
    m.selection = {{s, false}};
    return;
  }
  int i = selectionIndexOf(m, s);
  if (i >= 0) m.selection.erase(m.selection.begin() + i);
  else m.selection.push_back({s, false});
}

void selectGroup(EditorModel& m, Slot s, bool add) {
  if (!m.current.doc.find(s)) return;
  if (!add) {
    m.selection = {{s, true}};
    return;
  }
  int i = selectionIndexOf(m, s);
  if (i >= 0) m.selection[std::size_t(i)].group = true;
  else m.selection.push_back({s, true});
  tidySelection(m);  // the grown item may now hold later ones
}

void clearSelection(EditorModel& m) { m.selection.clear(); }

void tidySelection(EditorModel& m) {
  std::vector<Selected> kept;
  std::vector<Slot> taken;
  for (const Selected& item : m.selection) {
    if (!m.current.doc.find(item.part) || holds(taken, item.part)) continue;
    kept.push_back(item);
    for (Slot g : itemParts(m.current, item, taken)) taken.push_back(g);
  }
  m.selection = std::move(kept);
}

}  // namespace bm::app
