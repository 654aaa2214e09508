// Connect and the three disconnect modes (thesis 4.3, 4.6), on the model's selection.
//
//   connect             the first selected group connects to the second (findPairing); only the
//                       out part deforms. Mirror: the mirrored pair too, when it is valid.
//   unlink              mode 1, keep the shape: the first selected part's connections stay (so
//                       the shape does not change) but are marked unlinked, so it selects and
//                       moves on its own again.
//   resetDeformation    mode 2: removes the connections the first selected part is the out part
//                       of (its deformation goes), keeping where the artist put it.
//   resetEntirely       mode 3: also resets its placement (translate 0, rotate 0, scale 1,
//                       length and thickness 1).
// Each is one undo step; with nothing to do it changes nothing and says why.
#pragma once

#include "app/editor/model/editor_model.h"

namespace bm::app {

CommandResult connectSelection(EditorModel& m);
CommandResult unlinkSelected(EditorModel& m);
CommandResult resetDeformation(EditorModel& m);
CommandResult resetEntirely(EditorModel& m);

// Live re-connection: whether moving `slots` changes a connection's input, i.e. some connection
// joins a moved part to an unmoved one (then the drag re-evaluates connections).
bool dragTouchesConnections(const EditorSnapshot& s, const std::vector<Slot>& slots);

}  // namespace bm::app
