// What one undo step restores: the creature document (its unlinked connections included:
// disconnect mode 1, thesis 4.6). See docs/architecture.md, "Editor".
#pragma once

#include <vector>

#include "engine/document.h"

namespace bm::app {

struct EditorSnapshot {
  Document doc;
  bool operator==(const EditorSnapshot& o) const { return doc == o.doc; }
  bool operator!=(const EditorSnapshot& o) const { return !(*this == o); }
};

}  // namespace bm::app
