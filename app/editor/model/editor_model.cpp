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

std::vector<std::vector<Slot>> selectionGroups(const EditorModel& m) {
  std::vector<std::vector<Slot>> out;
  for (Slot s : m.selection) out.push_back(groupOf(m.current, s));
  return out;
}

int selectionIndexOf(const EditorModel& m, Slot s) {
  auto groups = selectionGroups(m);
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (std::find(groups[i].begin(), groups[i].end(), s) != groups[i].end()) return static_cast<int>(i);
  return -1;
}

void selectPart(EditorModel& m, Slot s, bool add) {
  if (!m.current.doc.find(s)) return;
  if (!add) {
    m.selection = {s};
    return;
  }
  int i = selectionIndexOf(m, s);
  if (i >= 0) m.selection.erase(m.selection.begin() + i);
  else m.selection.push_back(s);
}

void clearSelection(EditorModel& m) { m.selection.clear(); }

void tidySelection(EditorModel& m) {
  std::vector<Slot> kept;
  std::vector<Slot> covered;
  for (Slot s : m.selection) {
    if (!m.current.doc.find(s)) continue;
    if (std::find(covered.begin(), covered.end(), s) != covered.end()) continue;
    kept.push_back(s);
    for (Slot g : groupOf(m.current, s)) covered.push_back(g);
  }
  m.selection = std::move(kept);
}

}  // namespace bm::app
