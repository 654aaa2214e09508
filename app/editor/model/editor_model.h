// The editor's headless state: the library it edits against, the current snapshot, the undo
// history and the selection. Every button of the window is a function on this (the *_commands.h
// headers), so each is tested without a window. No GLFW, no ImGui, no GL here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/editor/model/history.h"
#include "app/editor/model/snapshot.h"
#include "engine/part.h"

namespace bm::app {

// What a command did: ok false means nothing changed and `message` says why.
struct CommandResult {
  bool ok = true;
  std::string message;
};

struct EditorModel {
  const Library* library = nullptr;  // must outlive the model; replaced only with reset()
  EditorSnapshot current;
  History history;
  // The parts the artist clicked, in order, one per selected group (thesis 4.2: the order
  // decides which part connects to which). The group of each is connectedGroup().
  std::vector<Slot> selection;
  bool snapToSocket = true;  // new parts land on the socket of the part they hang from
  bool matchSizes = true;    // a part that arrives is scaled to its socket (engine/creature/size_match.h)
  bool keepPosture = true;   // a part that arrives snaps keeping its own animal's posture (SnapAlign)
  bool autoStand = true;     // New from animal and arriving parts keep the creature standing (stand_command.h)
  bool mirror = false;       // every action is repeated on the other side
  std::uint64_t revision = 0;  // bumped by every change of `current`
};

// Replaces `current` by `next` as one undoable step; a no-op (false) when nothing differs.
bool commit(EditorModel& m, EditorSnapshot next, const std::string& label);
// Replaces everything (new or opened document): history cleared, selection emptied.
void reset(EditorModel& m, const Library* lib, EditorSnapshot snapshot);
CommandResult undo(EditorModel& m);
CommandResult redo(EditorModel& m);

// The whole group that moves and selects with `s`: parts joined by connections that are not
// unlinked.
std::vector<Slot> groupOf(const EditorSnapshot& snap, Slot s);
// One group per selected part, in selection order.
std::vector<std::vector<Slot>> selectionGroups(const EditorModel& m);
// The index of the selection group holding `s`, or -1.
int selectionIndexOf(const EditorModel& m, Slot s);

// Click on a part: `add` false replaces the selection by its group; true appends its group, or
// removes it when already selected (Shift/Ctrl-click).
void selectPart(EditorModel& m, Slot s, bool add);
void clearSelection(EditorModel& m);
// Drops selected parts that no longer exist and parts whose group an earlier one already holds.
void tidySelection(EditorModel& m);

}  // namespace bm::app
