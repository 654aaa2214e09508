// Undo and redo as whole snapshots (product.md: "undo that is just a document snapshot"): a
// document is a few hundred bytes, so keeping every step costs nothing and cannot go wrong the
// way inverse commands do.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "app/editor/model/snapshot.h"

namespace bm::app {

class History {
 public:
  static constexpr std::size_t kLimit = 500;  // oldest steps are dropped past this

  // Records that `before` was replaced by a step named `label`; clears the redo list.
  void record(const std::string& label, EditorSnapshot before);
  // Swap `current` with the previous (next) snapshot; false when there is none.
  bool undo(EditorSnapshot& current);
  bool redo(EditorSnapshot& current);
  void clear();

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const;  // empty when none
  const std::string& redoLabel() const;
  std::size_t undoCount() const { return undo_.size(); }

 private:
  struct Entry {
    std::string label;
    EditorSnapshot snapshot;
  };
  std::vector<Entry> undo_, redo_;
};

}  // namespace bm::app
