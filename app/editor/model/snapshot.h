// What one undo step restores: the creature document plus the editor's "unlinked" connections
// (disconnect mode 1, thesis 4.6: the connection keeps its effect on the shape, but its two parts
// no longer select and move as one group). See docs/architecture.md, "Editor".
#pragma once

#include <vector>

#include "engine/document.h"

namespace bm::app {

struct EditorSnapshot {
  Document doc;
  std::vector<PartConnection> unlinked;  // a subset of doc.connections
  bool operator==(const EditorSnapshot& o) const { return doc == o.doc && unlinked == o.unlinked; }
  bool operator!=(const EditorSnapshot& o) const { return !(*this == o); }
};

}  // namespace bm::app
