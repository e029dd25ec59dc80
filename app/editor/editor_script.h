// Editor scripts (--script FILE): one command per line, run one per frame through the same actions
// as the menu and the inspector, so a test can drive a whole session — open, edit, undo, redo, save,
// reopen, compare — and the editor exits by itself. Commands: docs/cli.md.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/core/result.h"
#include "ui/document.h"
#include "ui/editor_panels.h"

namespace sky::app {

// What a script reaches in the editor. The menu's actions go through Dispatch: the intents the menu, the
// shortcuts and the panels send (ui/editor_panels.h) to the editor's one handler, so a script's `open`
// meets the unsaved-changes question as a click does. `set` goes through ui::SetField as the inspector's
// controls do. Each fallible action returns a core::Result naming the field or path.
class EditorActions {
 public:
  virtual ~EditorActions() = default;
  // One intent, carried out as the menu's is: new, open, save, Save As, undo, redo, the answers to the
  // unsaved-changes and overwrite questions, a history step, screenshot, the exports.
  virtual core::Result Dispatch(const ui::Intent& intent) = 0;
  // Whether the unsaved-changes question waits for an answer (kUnsavedSave, kUnsavedDiscard, kUnsavedCancel).
  virtual bool UnsavedQuestion() const = 0;
  // Sets one field (JSON pointer, value as JSON; a bare word is a string) as an inspector edit: a number
  // out of range is clamped with a message, a value of the wrong type is an error naming the field;
  // consecutive edits with the same non-empty merge key are one undo step. /name and /description are
  // validated like a preset file.
  virtual core::Result Set(const std::string& pointer, const std::string& value,
                           const std::string& merge_key) = 0;
  virtual void EndEdit() = 0;
  virtual const ui::Document& document() const = 0;
  virtual void RenderFrames(int count) = 0;  // let `count` frames pass before the next command
  // The next frame with its UI, as PNG: an error now for a path that is not .png; a failed write
  // is reported after that frame (the script fails there).
  virtual core::Result WindowScreenshot(const std::string& path) = 0;
  // The Accuracy panel's Measure (the script waits until it is done) and Apply of the cheapest measured
  // setting under `budget` (a fraction).
  virtual core::Result MeasureAccuracy() = 0;
  virtual bool MeasuringAccuracy() const = 0;
  virtual core::Result ApplyCheapest(double budget) = 0;
  // Time of day (renderer/core/sun_arc.h): the inspector's slider, Play (at hours of the day per
  // second) and Pause.
  virtual core::Result SetTimeOfDay(double hours) = 0;
  virtual void PlayTimeOfDay(double hours_per_second) = 0;
  virtual void PauseTimeOfDay() = 0;
  // File > Render sequence (app/io/sweep_render.h): `sweep` as `render --sweep` takes it, frames named by
  // `pattern`, one frame per editor frame; the script waits until it is done. Returns a validation error.
  virtual core::Result RenderSequence(const std::string& sweep, const std::string& pattern, int width,
                                      int height) = 0;
  virtual bool RenderingSequence() const = 0;
  // The inspector's R (the value as opened) and its "Reset to the default".
  virtual core::Result ResetField(const std::string& pointer, bool to_default) = 0;
  // Opens a file dialog as the menu does: "open", "save-as", "export-environment", "export-cube",
  // "export-sh", "export-unreal".
  virtual core::Result OpenDialog(const std::string& kind) = 0;
  virtual const ui::FileDialogState& dialog() const = 0;
  // Help > Controls and shortcuts, and the first-start hint.
  virtual void ShowHelp(bool show) = 0;
  virtual bool HintShown() const = 0;
  // View > False colour and View > Exposure (the histogram), as the menu toggles them.
  virtual void SetFalseColour(bool on) = 0;
  virtual void ShowOverlay(bool show) = 0;  // View > Overlay (F1)
  virtual void ShowExposure(bool show) = 0;
  // The EV the viewport's last frame used (auto exposure as measured there); nullopt before one.
  virtual std::optional<double> ViewportExposureEv() const = 0;
  // Edit > History: show the list (a click on a step is the kGoToHistory intent).
  virtual void ShowHistory(bool show) = 0;
  // A section's Copy and Paste in the inspector (app/editor/section_clipboard.h): the clipboard is the
  // system's (ImGui's, through GLFW); scripts can set and read it.
  virtual core::Result CopySection(const std::string& section) = 0;
  virtual core::Result PasteSection(const std::string& section) = 0;
  virtual void SetClipboard(const std::string& text) = 0;
  virtual std::string Clipboard() const = 0;
  // View > Snapshots (ui/snapshots.h): take, delete, restore (one undo step) a named snapshot, and what
  // the viewport shows: "a" (the current scene), "b" (the snapshot NAME, or the selected one) or "split".
  virtual core::Result TakeSnapshot(const std::string& name) = 0;
  virtual core::Result RemoveSnapshot(const std::string& name) = 0;
  virtual core::Result RestoreSnapshot(const std::string& name) = 0;
  virtual core::Result Compare(const std::string& mode, const std::string& name) = 0;
  virtual void ShowSnapshots(bool show) = 0;
  virtual std::size_t SnapshotCount() const = 0;
  // File > Preset browser (app/editor/thumbnail_cache.h): show it (listing the built-ins and recent
  // files again); wait until every thumbnail is rendered or read from the cache; open card N (0: the
  // first built-in) through the unsaved-changes question, as a click.
  virtual void ShowBrowser(bool show) = 0;
  virtual void WaitForBrowser() = 0;
  virtual core::Result OpenBrowserCard(int index) = 0;
  virtual std::size_t BrowserCardCount() const = 0;
  // The inspector: open or close a section as a click on its header; whether one is open; move and
  // size its window (in points) as a drag of its title bar and corner would; its rectangle last frame.
  virtual core::Result SetSectionOpen(const std::string& section, bool open) = 0;
  virtual bool SectionOpen(const std::string& section) const = 0;
  virtual void MoveInspector(int x, int y, int width, int height) = 0;
  virtual std::array<int, 4> InspectorRect() const = 0;
};

class EditorScript {
 public:
  struct Line {
    int number;
    std::vector<std::string> words;
  };
  explicit EditorScript(std::string name, std::vector<Line> lines) : name_(std::move(name)), lines_(std::move(lines)) {}

  bool Done() const { return next_ >= lines_.size(); }
  // Runs the next command; returns "FILE:LINE: message" when it fails (the script stops there).
  // An exception escaping an action is such a failure too: the editor keeps running.
  std::string Step(EditorActions& editor);
  // "FILE:LINE" of the command run last, for a failure reported a frame later (window-screenshot).
  std::string Where() const;

 private:
  std::string Run(const Line& line, EditorActions& editor);
  // Run's parts by kind of command; nullopt for a command of another kind, else its error (empty: done).
  std::optional<std::string> RunAction(const std::vector<std::string>& w, EditorActions& editor);
  std::optional<std::string> RunCapture(const std::vector<std::string>& w, EditorActions& editor);
  std::optional<std::string> RunView(const std::vector<std::string>& w, EditorActions& editor);
  std::optional<std::string> RunDocumentExpectation(const std::vector<std::string>& w, EditorActions& editor);
  std::optional<std::string> RunViewExpectation(const std::vector<std::string>& w, EditorActions& editor);

  std::string name_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
  std::string marked_;  // the scene as preset JSON at the last `mark`
};

// Scripts larger than this are refused unread (a script is a few hundred lines).
inline constexpr std::size_t kMaxScriptBytes = 1u << 20;
// The most frames one `frames N` may ask for, as --frames.
inline constexpr int kMaxScriptFrames = 1000000;

// Checks one command and its arguments ({"export", "e.exr", "64", "32"}): a known command, the
// number of arguments, and each argument's form (integers in range, true|false, a percentage); for
// expect-fail the inner command is checked the same way. Returns the error, empty when it is fine.
// Every command goes through this one check when the script is read, outer or inside expect-fail.
std::string CheckScriptCommand(const std::vector<std::string>& words);

// Tokenizes script text (words split at blanks; '#' starts a comment) and checks every command.
// nullptr and `*error` ("NAME:LINE: message") when a command is bad.
std::unique_ptr<EditorScript> ParseEditorScript(const std::string& name, std::string_view text, std::string* error);
// Reads a script with the guarded reader (regular files of at most kMaxScriptBytes; presets/file_reader.h)
// and parses it. nullptr and `*error` set when the file cannot be read or a command is bad.
std::unique_ptr<EditorScript> LoadEditorScript(const std::string& path, std::string* error);

}  // namespace sky::app
