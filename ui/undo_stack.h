// Undo and redo of edits as snapshots, each step with a label ("Mie g 0.76 → 0.8") for the Edit
// menu and the history list. A continuous edit (a slider drag) that reports the same key on
// consecutive commits merges into one step; any other commit starts a new step.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::ui {

// The history of one value type (the scene, or a document's scene with its name and description).
template <typename State>
class BasicUndoStack {
 public:
  // Labels a step from the state before it and the state after it (when a commit brings no label).
  using Labeller = std::function<std::string(const State& before, const State& after)>;

  explicit BasicUndoStack(const State& initial, std::size_t capacity = 512, Labeller labeller = {})
      : steps_{{initial, {}}},
        capacity_(std::max<std::size_t>(capacity, 2)),
        labeller_(std::move(labeller)) {}

  // Records `state` as the state after an edit. `merge_key` names a continuous edit (e.g. the field
  // being dragged); a commit with the same non-empty key as the previous one replaces that step.
  // A commit equal to the current state records nothing. Returns whether a step was recorded.
  // The step's label is `label`, or else the labeller's, from the state before the step (Base()).
  bool Commit(const State& state, const std::string& merge_key = {}, const std::string& label = {}) {
    if (state == steps_[index_].state) return false;
    steps_.resize(index_ + 1);  // a new edit drops the redo branch
    const bool merge = Merges(merge_key);
    merge_key_ = merge_key;
    const State& before = merge ? steps_[index_ - 1].state : steps_[index_].state;
    std::string text = !label.empty() ? label : labeller_ ? labeller_(before, state) : std::string();
    if (merge) {
      steps_[index_] = {state, std::move(text)};
      return true;
    }
    steps_.push_back({state, std::move(text)});
    ++index_;
    if (steps_.size() > capacity_) {
      steps_.erase(steps_.begin());
      steps_.front().label.clear();  // now the start of the history
      --index_;
    }
    return true;
  }
  // Ends a continuous edit, so the next commit with the same key starts a new step.
  void EndMerge() { merge_key_.clear(); }
  // The state a commit with `merge_key` would be labelled against: the step before the one it
  // replaces when it merges, else the current state.
  const State& Base(const std::string& merge_key) const {
    return Merges(merge_key) ? steps_[index_ - 1].state : steps_[index_].state;
  }

  bool CanUndo() const { return index_ > 0; }
  bool CanRedo() const { return index_ + 1 < steps_.size(); }
  // Move one step back or forward and return the state there (the current one when impossible).
  const State& Undo() {
    merge_key_.clear();
    if (CanUndo()) --index_;
    return steps_[index_].state;
  }
  const State& Redo() {
    merge_key_.clear();
    if (CanRedo()) ++index_;
    return steps_[index_].state;
  }
  // Jumps to step `index` of the history (0: the start; a click in the history list); later steps
  // stay for redo. An index past the end goes to the last step.
  const State& GoTo(std::size_t index) {
    merge_key_.clear();
    index_ = std::min(index, steps_.size() - 1);
    return steps_[index_].state;
  }
  const State& Current() const { return steps_[index_].state; }
  // The label of what Undo would undo / Redo would redo; empty when there is none.
  std::string UndoLabel() const { return CanUndo() ? steps_[index_].label : std::string(); }
  std::string RedoLabel() const { return CanRedo() ? steps_[index_ + 1].label : std::string(); }
  // The history: step 0 is the start (no label), step i the edit that led from step i - 1 to it.
  std::size_t size() const { return steps_.size(); }
  std::size_t index() const { return index_; }
  const std::string& label(std::size_t step) const { return steps_.at(step).label; }
  // Forget the history and start again from `state` (a newly opened preset).
  void Reset(const State& state) {
    steps_.assign(1, {state, {}});
    index_ = 0;
    merge_key_.clear();
  }

 private:
  struct Step {
    State state;
    std::string label;
  };
  bool Merges(const std::string& merge_key) const {
    return !merge_key.empty() && merge_key == merge_key_ && index_ > 0 && index_ + 1 == steps_.size();
  }

  std::vector<Step> steps_;
  std::size_t index_ = 0;
  std::size_t capacity_;
  Labeller labeller_;
  std::string merge_key_;
};

using UndoStack = BasicUndoStack<core::Scene>;

}  // namespace sky::ui
