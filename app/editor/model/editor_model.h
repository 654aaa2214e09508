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

// One thing the artist selected: a part on its own (a click) or the whole connected group of a
// part (a double-click). The part is the one clicked: it names the group and places the gizmo.
struct Selected {
  Slot part = Slot::Chest;
  bool group = false;
  bool operator==(const Selected& o) const { return part == o.part && group == o.group; }
};

struct EditorModel {
  const Library* library = nullptr;  // must outlive the model; replaced only with reset()
  EditorSnapshot current;
  History history;
  // What the artist selected, in order (thesis 4.2: the order decides which part connects to
  // which and which one deforms).
  std::vector<Selected> selection;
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
// The parts of each selected item, in selection order: a part alone, or its whole group less the
// parts an earlier item already holds (so no part is in two).
std::vector<std::vector<Slot>> selectionGroups(const EditorModel& m);
// The index of the selected item holding `s`, or -1.
int selectionIndexOf(const EditorModel& m, Slot s);

// A click on a part: `add` false selects that part alone; true (Shift/Ctrl-click) appends it, or
// removes the item holding it when it is already selected.
void selectPart(EditorModel& m, Slot s, bool add);
// A double-click on a part: its whole connected group. `add` false replaces the selection; true
// turns the item holding `s` into its whole group (the second click of a Shift-double-click),
// else appends the group.
void selectGroup(EditorModel& m, Slot s, bool add);
void clearSelection(EditorModel& m);
// Drops items whose part no longer exists and items whose part an earlier item already holds.
void tidySelection(EditorModel& m);
// The number of parts selected (over every item).
std::size_t selectedPartCount(const EditorModel& m);

}  // namespace bm::app
