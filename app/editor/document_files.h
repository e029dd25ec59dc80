// The editor's document and its files: open, save, Save As and its "Replace?", new, the unsaved-changes
// question in front of every action that drops changes, recent files, the file dialog's start and
// listing, edits that keep the sun on its arc, paste, and the screenshot's sidecar preset. No window and
// no GL: tests/app drives it with files in a temporary folder. The editor routes the document's intents
// (ui/editor_panels.h) here, the menu's and a script's alike (docs/editor.md, "Structure").
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/editor/config_store.h"
#include "presets/preset.h"
#include "renderer/core/result.h"
#include "renderer/core/scene.h"
#include "ui/document.h"
#include "ui/editor_panels.h"

namespace sky::app {

// Where a message for the status line goes, and whether it is an error.
using StatusSink = std::function<void(const std::string& message, bool error)>;

// What a capture used, stated in its sidecar preset under "capture".
struct CaptureInfo {
  double exposure_ev = 0.0;
  bool auto_exposure = false;
  bool false_colour = false;
  int width = 0;
  int height = 0;
};

class DocumentFiles {
 public:
  explicit DocumentFiles(StatusSink status);

  // The recent-files list's file (empty: none is kept); set once at start.
  void UseRecentFiles(const std::filesystem::path& file);
  RecentFiles* recent() { return recent_.get(); }

  // True for the intents Handle carries out: new, open, open built-in, save, Save As, the overwrite and
  // unsaved-changes answers, undo, redo, the preset camera, a history step, quit.
  static bool Handles(ui::IntentType type);
  // Carries out one of them. New, open and quit ask the unsaved-changes question when the document is
  // dirty (the action then waits for an answer intent); the result is the action's, or success while
  // it waits. An answer intent when no question waits is an error.
  core::Result Handle(const ui::Intent& intent);

  // The actions themselves, unguarded: Open is start-up's and the guard's continuation.
  core::Result Open(const std::string& preset);
  core::Result Save(const std::string& path);    // empty: the document's own file, else the Save As dialog
  core::Result SaveAs(const std::string& path);  // an existing file waits for AnswerOverwrite
  core::Result AnswerOverwrite(bool replace);
  void New();
  void Undo();
  void Redo();
  core::Result GoToHistory(int step);
  core::Result ResetField(const std::string& pointer, bool to_default);
  // A script's `set`: one field of the field table (or one channel of a vector field, "/sun/irradiance/0")
  // to `value` (JSON; a bare word is a string) through ui::SetField, as the inspector's controls: a number
  // outside the range is clamped with a message; a value of the wrong type or a choice the field does not
  // have is an error naming the field, and nothing changes. /name and /description go to SetFromJson.
  core::Result SetField(const std::string& pointer, const std::string& value, const std::string& merge_key);
  // One field (a JSON pointer) as a preset file gives it (`value` JSON), validated like one.
  core::Result SetFromJson(const std::string& pointer, const std::string& value,
                           const std::string& merge_key);
  // An edit of the scene: the sun stays on its time-of-day arc (renderer/core/sun_arc.h); the step is
  // labelled `label`, or by what changed (ui/undo_label.h).
  void Commit(const core::Scene& scene, const std::string& merge_key, const std::string& label = {});
  // A section's Copy (its JSON, for the clipboard; empty for no section) and Paste (one undo step).
  std::string CopySection(const std::string& section) const;
  core::Result PasteSection(const std::string& section, const std::string& clipboard);

  // Opens a file dialog ("open", "save-as", "export-environment", "export-cube", "export-sh",
  // "export-unreal") in the preset's folder with a file named after the preset (ui/file_names.h).
  core::Result OpenDialog(const std::string& kind);
  // Lists the dialog's folder when it asks for it (folders first, then by name).
  void ListDialogDirectory();
  ui::FileDialogState& dialog() { return dialog_; }
  const ui::FileDialogState& dialog() const { return dialog_; }

  // The sidecar of an F12 capture: the document as it is, and under "capture" what the image used.
  core::Result WriteCaptureSidecar(const std::string& path, const CaptureInfo& capture) const;

  presets::Preset CurrentPreset() const;     // the document with the open preset's unknown keys
  std::string DefaultSaveDirectory() const;  // the preset's folder, else the working directory
  const ui::Document& document() const { return document_; }
  ui::Document& document() { return document_; }
  const core::Scene& opened_scene() const { return opened_scene_; }
  const ui::UnsavedChangesGuard& guard() const { return guard_; }
  const std::string& overwrite_path() const { return overwrite_path_; }  // Save As waiting for "Replace?"
  bool quit_requested() const { return quit_; }
  // The diagnostics of the last preset that did not load, for its window; cleared when it closes.
  const std::vector<std::string>& load_errors() const { return load_errors_; }
  const std::string& load_errors_title() const { return load_errors_title_; }
  void ClearLoadErrors() { load_errors_.clear(); }

 private:
  core::Result RunGuarded(ui::GuardedAction action, const std::string& argument);
  core::Result SaveAndContinue(const std::string& path);
  void Status(const std::string& message, bool error = false) const { status_(message, error); }
  core::Result Fail(const std::string& message) const {
    Status(message, true);
    return core::Result::Error(message);
  }

  StatusSink status_;
  ui::Document document_;
  presets::Preset meta_;  // name, description and unknown keys of the open preset; its scene is unused
  core::Camera preset_camera_;
  core::Scene opened_scene_;  // the document as opened: the inspector's R goes back to it
  std::string overwrite_path_;
  ui::UnsavedChangesGuard guard_;
  bool save_then_continue_ = false;  // the question's Save went through Save As: continue after it
  bool quit_ = false;
  std::unique_ptr<RecentFiles> recent_;
  ui::FileDialogState dialog_;
  std::vector<std::string> load_errors_;
  std::string load_errors_title_;
};

}  // namespace sky::app
