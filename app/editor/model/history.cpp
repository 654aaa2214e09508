#include "app/editor/model/history.h"

#include <utility>

namespace bm::app {
namespace {
const std::string kNone;
}

void History::record(const std::string& label, EditorSnapshot before) {
  undo_.push_back({label, std::move(before)});
  if (undo_.size() > kLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

bool History::undo(EditorSnapshot& current) {
  if (undo_.empty()) return false;
  Entry e = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({e.label, std::move(current)});
  current = std::move(e.snapshot);
  return true;
}

bool History::redo(EditorSnapshot& current) {
  if (redo_.empty()) return false;
  Entry e = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({e.label, std::move(current)});
  current = std::move(e.snapshot);
  return true;
}

void History::clear() {
  undo_.clear();
  redo_.clear();
}

const std::string& History::undoLabel() const { return undo_.empty() ? kNone : undo_.back().label; }
const std::string& History::redoLabel() const { return redo_.empty() ? kNone : redo_.back().label; }

}  // namespace bm::app
