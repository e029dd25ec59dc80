// Snapshot undo stack with merging of continuous edits; see undo_stack.h.
#include "ui/undo_stack.h"

#include <algorithm>

namespace sky::ui {

UndoStack::UndoStack(const core::Scene& initial, std::size_t capacity)
    : states_{initial}, capacity_(std::max<std::size_t>(capacity, 2)) {}

bool UndoStack::Commit(const core::Scene& scene, const std::string& merge_key) {
  if (scene == states_[index_]) return false;
  states_.resize(index_ + 1);  // a new edit drops the redo branch
  const bool merge = !merge_key.empty() && merge_key == merge_key_ && index_ > 0;
  merge_key_ = merge_key;
  if (merge) {
    states_[index_] = scene;
    return true;
  }
  states_.push_back(scene);
  ++index_;
  if (states_.size() > capacity_) {
    states_.erase(states_.begin());
    --index_;
  }
  return true;
}

const core::Scene& UndoStack::Undo() {
  merge_key_.clear();
  if (CanUndo()) --index_;
  return states_[index_];
}

const core::Scene& UndoStack::Redo() {
  merge_key_.clear();
  if (CanRedo()) ++index_;
  return states_[index_];
}

void UndoStack::Reset(const core::Scene& scene) {
  states_.assign(1, scene);
  index_ = 0;
  merge_key_.clear();
}

}  // namespace sky::ui
