// The open document and the unsaved-changes guard (ui/document.h).
#include "ui/document.h"

#include <utility>

#include "ui/undo_label.h"

namespace sky::ui {

Document::Document(const core::Scene& scene, std::string name)
    : undo_(DocumentState{scene, name, {}}, 512, DescribeDocumentEdit), saved_(undo_.Current()) {}

bool Document::Edit(const core::Scene& scene, const std::string& merge_key, const std::string& label) {
  DocumentState state = undo_.Current();
  state.scene = scene;
  return undo_.Commit(state, merge_key, label);
}

std::vector<std::string> Document::History() const {
  std::vector<std::string> steps;
  for (std::size_t i = 0; i < undo_.size(); ++i)
    steps.push_back(i == 0 ? std::string("Opened") : undo_.label(i));
  return steps;
}

bool Document::Rename(std::string name, const std::string& merge_key) {
  DocumentState state = undo_.Current();
  state.name = std::move(name);
  return undo_.Commit(state, merge_key);
}

bool Document::Describe(std::string description, const std::string& merge_key) {
  DocumentState state = undo_.Current();
  state.description = std::move(description);
  return undo_.Commit(state, merge_key);
}

void Document::Opened(const core::Scene& scene, std::string name, std::string path, std::string description) {
  undo_.Reset(DocumentState{scene, std::move(name), std::move(description)});
  saved_ = undo_.Current();
  path_ = std::move(path);
}

void Document::Saved(std::string path) {
  saved_ = undo_.Current();
  path_ = std::move(path);
  undo_.EndMerge();
}

std::string Document::Title() const {
  std::string title = name().empty() ? "Untitled" : name();
  if (Dirty()) title += "*";
  if (!path_.empty()) title += " \xE2\x80\x94 " + path_;
  return title + " \xE2\x80\x94 skyeditor";
}

GuardedAction UnsavedChangesGuard::Request(GuardedAction action, std::string argument, bool dirty) {
  if (!dirty) {
    argument_ = std::move(argument);
    pending_ = GuardedAction::kNone;
    return action;
  }
  pending_ = action;
  argument_ = std::move(argument);
  return GuardedAction::kNone;
}

GuardedAction UnsavedChangesGuard::Discard() {
  const GuardedAction action = pending_;
  pending_ = GuardedAction::kNone;
  return action;
}

void UnsavedChangesGuard::Cancel() {
  pending_ = GuardedAction::kNone;
  argument_.clear();
}

}  // namespace sky::ui
