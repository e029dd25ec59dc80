// Undo and redo of scene edits as snapshots. A continuous edit (a slider drag) that reports the
// same key on consecutive commits merges into one step; any other commit starts a new step.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::ui {

class UndoStack {
 public:
  explicit UndoStack(const core::Scene& initial, std::size_t capacity = 512);

  // Records `scene` as the state after an edit. `merge_key` names a continuous edit (e.g. the field
  // being dragged); a commit with the same non-empty key as the previous one replaces that step.
  // A commit equal to the current state records nothing. Returns whether a step was recorded.
  bool Commit(const core::Scene& scene, const std::string& merge_key = {});
  // Ends a continuous edit, so the next commit with the same key starts a new step.
  void EndMerge() { merge_key_.clear(); }

  bool CanUndo() const { return index_ > 0; }
  bool CanRedo() const { return index_ + 1 < states_.size(); }
  // Move one step back or forward and return the state there (the current one when impossible).
  const core::Scene& Undo();
  const core::Scene& Redo();
  const core::Scene& Current() const { return states_[index_]; }
  // Forget the history and start again from `scene` (a newly opened preset).
  void Reset(const core::Scene& scene);

 private:
  std::vector<core::Scene> states_;
  std::size_t index_ = 0;
  std::size_t capacity_;
  std::string merge_key_;
};

}  // namespace sky::ui
