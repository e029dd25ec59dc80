// The open document: the scene being edited, its undo history, the file it came from and the state
// last saved, so the editor knows the window title and whether closing would lose changes. Pure
// state: reading and writing files is the app's job, which reports the outcome here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "renderer/core/scene.h"
#include "ui/undo_stack.h"

namespace sky::ui {

// What the history holds and Dirty() compares: the scene with the preset's name and description.
struct DocumentState {
  core::Scene scene;
  std::string name;
  std::string description;
  bool operator==(const DocumentState&) const = default;
};

class Document {
 public:
  // An untitled document of `scene` (New): unsaved, so closing it asks only once it was edited.
  explicit Document(const core::Scene& scene = {}, std::string name = "Untitled");

  const core::Scene& scene() const { return undo_.Current().scene; }
  const std::string& name() const { return undo_.Current().name; }
  const std::string& description() const { return undo_.Current().description; }
  const std::string& path() const { return path_; }  // empty when the document has no file yet
  // The state differs from the one last saved or opened (undoing back to it makes it clean again).
  bool Dirty() const { return undo_.Current() != saved_; }

  // One edit; edits with the same non-empty merge key in a row are one undo step (a slider drag).
  // The step is labelled `label`, or else by what changed (DescribeDocumentEdit, ui/undo_label.h).
  bool Edit(const core::Scene& scene, const std::string& merge_key = {}, const std::string& label = {});
  void EndEdit() { undo_.EndMerge(); }
  bool CanUndo() const { return undo_.CanUndo(); }
  bool CanRedo() const { return undo_.CanRedo(); }
  void Undo() { undo_.Undo(); }
  void Redo() { undo_.Redo(); }
  // The scene an edit with `merge_key` is labelled against (the step before a drag that continues).
  const core::Scene& EditBase(const std::string& merge_key) const { return undo_.Base(merge_key).scene; }

  // The labelled history (Edit > History): step 0 is the document as opened ("Opened"), step i the
  // edit that led to it; `HistoryIndex()` is the current step, and GoTo jumps to one (later steps
  // stay for redo, until the next edit).
  std::string UndoLabel() const { return undo_.UndoLabel(); }
  std::string RedoLabel() const { return undo_.RedoLabel(); }
  std::vector<std::string> History() const;
  std::size_t HistoryIndex() const { return undo_.index(); }
  void GoTo(std::size_t step) { undo_.GoTo(step); }

  // Name and description edits: one undo step each (merged like Edit), and they make the document dirty.
  bool Rename(std::string name, const std::string& merge_key = {});
  bool Describe(std::string description, const std::string& merge_key = {});

  // A preset was opened: new history, clean. `path` empty for a built-in (Save then asks for a file).
  void Opened(const core::Scene& scene, std::string name, std::string path, std::string description = {});
  // The scene was written to `path`: clean from here, and Save writes there again.
  void Saved(std::string path);

  // "Earth, sunset* — /home/me/sunset.json", the window title.
  std::string Title() const;

 private:
  BasicUndoStack<DocumentState> undo_;
  DocumentState saved_;
  std::string path_;
};

// What the editor does once the user has confirmed (or did not need to confirm) losing unsaved
// changes: New, Open, a built-in, or closing the window.
enum class GuardedAction { kNone, kNew, kOpen, kOpenBuiltin, kQuit };

// Asks before an action would drop unsaved changes: Request() either lets it through at once (the
// document is clean) or holds it until the user answers the dialog.
class UnsavedChangesGuard {
 public:
  // Returns the action to run now: `action` when `dirty` is false, kNone when it now waits.
  GuardedAction Request(GuardedAction action, std::string argument, bool dirty);
  bool Waiting() const { return pending_ != GuardedAction::kNone; }
  GuardedAction pending() const { return pending_; }
  const std::string& argument() const { return argument_; }
  // The user's answer: Discard runs the pending action (returned), Cancel drops it.
  GuardedAction Discard();
  void Cancel();

 private:
  GuardedAction pending_ = GuardedAction::kNone;
  std::string argument_;
};

}  // namespace sky::ui
