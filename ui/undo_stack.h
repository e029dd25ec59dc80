// Undo and redo of edits as snapshots. A continuous edit (a slider drag) that reports the
// same key on consecutive commits merges into one step; any other commit starts a new step.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::ui {

// The history of one value type (the scene, or a document's scene with its name and description).
template <typename State>
class BasicUndoStack {
 public:
  explicit BasicUndoStack(const State& initial, std::size_t capacity = 512)
      : states_{initial}, capacity_(std::max<std::size_t>(capacity, 2)) {}

  // Records `state` as the state after an edit. `merge_key` names a continuous edit (e.g. the field
  // being dragged); a commit with the same non-empty key as the previous one replaces that step.
  // A commit equal to the current state records nothing. Returns whether a step was recorded.
  bool Commit(const State& state, const std::string& merge_key = {}) {
    if (state == states_[index_]) return false;
    states_.resize(index_ + 1);  // a new edit drops the redo branch
    const bool merge = !merge_key.empty() && merge_key == merge_key_ && index_ > 0;
    merge_key_ = merge_key;
    if (merge) {
      states_[index_] = state;
      return true;
    }
    states_.push_back(state);
    ++index_;
    if (states_.size() > capacity_) {
      states_.erase(states_.begin());
      --index_;
    }
    return true;
  }
  // Ends a continuous edit, so the next commit with the same key starts a new step.
  void EndMerge() { merge_key_.clear(); }

  bool CanUndo() const { return index_ > 0; }
  bool CanRedo() const { return index_ + 1 < states_.size(); }
  // Move one step back or forward and return the state there (the current one when impossible).
  const State& Undo() {
    merge_key_.clear();
    if (CanUndo()) --index_;
    return states_[index_];
  }
  const State& Redo() {
    merge_key_.clear();
    if (CanRedo()) ++index_;
    return states_[index_];
  }
  const State& Current() const { return states_[index_]; }
  // Forget the history and start again from `state` (a newly opened preset).
  void Reset(const State& state) {
    states_.assign(1, state);
    index_ = 0;
    merge_key_.clear();
  }

 private:
  std::vector<State> states_;
  std::size_t index_ = 0;
  std::size_t capacity_;
  std::string merge_key_;
};

using UndoStack = BasicUndoStack<core::Scene>;

}  // namespace sky::ui
