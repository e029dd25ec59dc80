// The editor's panels besides the inspector: the main menu, the file dialog (a path field and a
// directory listing the app supplies), the unsaved-changes dialog, the environment-map export
// dialog, the overlay and the status line. They draw and return intents; the app carries them out in one
// handler, which a script's menu commands reach too (app/editor/editor_script.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "renderer/core/scene.h"
#include "ui/document.h"

namespace sky::ui {

enum class IntentType {
  kNew,
  kOpen,         // path
  kOpenBuiltin,  // path holds the built-in's name
  kSave,    // path: empty for the document's own file (a script's `save PATH` names one)
  kSaveAs,  // path
  kUndo,
  kRedo,
  kScreenshot,  // path: empty for F12's name by the time in the preset's folder, with its sidecar
  kExportEnvironment,  // path, width, height
  kExportCubeMap,      // path, width: the face size
  kExportSh,           // path
  kExportUnreal,       // path
  kResetCamera,
  kQuit,
  kUnsavedSave,  // the unsaved-changes dialog's answers
  kUnsavedDiscard,
  kUnsavedCancel,
  kOverwriteReplace,  // the Save As target exists: the question's answers (path: the target)
  kOverwriteCancel,
  kGoToHistory,  // width: the step of the undo history to go to (Edit > History)
  kShowBrowser,  // File > Preset browser: open it (the app lists the presets again)
};

struct Intent {
  IntentType type;
  std::string path;
  int width = 0;
  int height = 0;
};

struct MenuState {
  bool can_undo = false;
  bool can_redo = false;
  std::string undo_label;  // what Undo / Redo would undo / redo ("Mie g 0.76 → 0.8"), empty for none
  std::string redo_label;
  bool* show_history = nullptr;  // Edit > History
  bool* show_snapshots = nullptr;  // View > Snapshots (A/B)
  bool* show_browser = nullptr;    // File > Preset browser
  bool has_path = false;  // Save writes without asking
  std::vector<std::string> builtins;  // built-in preset names
  std::vector<std::string> recent;    // recently used files, newest first
  bool* show_overlay = nullptr;
  bool* show_inspector = nullptr;
  bool* show_accuracy = nullptr;
  bool* show_sequence = nullptr;  // File > Render sequence
  bool* show_help = nullptr;      // Help > Controls and shortcuts
  bool* show_exposure = nullptr;  // View > Exposure (histogram)
  bool* false_colour = nullptr;   // View > False colour
  std::string directory;          // where the file dialogs start (the preset's folder)
  std::string name;               // the preset's name, for suggested file names (ui/file_names.h)
  float* render_scale = nullptr;  // the viewport's resolution factor while interacting
};

// The kinds of file the dialog picks.
enum class FileDialogMode { kClosed, kOpen, kSaveAs, kExportEnvironment, kExportCubeMap, kExportSh, kExportUnreal };

struct DirectoryEntry {
  std::string name;
  bool is_directory = false;
};

struct FileDialogState {
  FileDialogMode mode = FileDialogMode::kClosed;
  std::string directory;  // shown directory (absolute)
  std::string path;       // the path field, typed or picked
  std::vector<DirectoryEntry> entries;  // the app fills these when `needs_listing` is set
  std::string listing_error;
  bool needs_listing = false;
  int export_width = 2048;  // kExportEnvironment: equirect size
  int export_height = 1024;
  int cube_face_size = 512;  // kExportCubeMap

  void Open(FileDialogMode new_mode, std::string start_directory, std::string start_path);
};

// The main menu bar with File (New, Open, Save, Save As, built-ins, recent, screenshot, export, quit),
// Edit (undo, redo) and View. Shortcuts are shown here and handled by the app.
std::vector<Intent> DrawMainMenu(const MenuState& state, FileDialogState& dialog);

// Edit > History while `*open`: the undo steps (`steps[0]` the start), the current one selected;
// a click on a step returns an intent to go there (kGoToHistory).
std::vector<Intent> DrawHistoryWindow(bool* open, const std::vector<std::string>& steps, std::size_t current);

// The modal file dialog when open: a path field (typed paths work), the directory's entries (folders
// first; .json or image files for the mode), Up, and OK / Cancel.
std::vector<Intent> DrawFileDialog(FileDialogState& dialog);

// The modal "PATH already exists. Replace it?" while `path` is not empty: Replace or Cancel.
std::vector<Intent> DrawOverwriteDialog(const std::string& path);

// One row of Help > Controls and shortcuts (and docs/editor.md's viewport table).
struct ControlHelp {
  const char* input;
  const char* effect;
};
std::span<const ControlHelp> ViewportControls();
// The Help window while `*open`; its close box clears it.
void DrawHelpWindow(bool* open);
// The hint at the bottom of the viewport on the first start; true when "Got it" was pressed.
bool DrawFirstStartHint();

// The modal "unsaved changes" question while `open`: Save, Discard, Cancel.
std::vector<Intent> DrawUnsavedDialog(bool open, const std::string& document_name);

struct OverlayInfo {
  double frame_ms = 0.0;      // the last measured frame (GPU timestamp bracket), 0 when not measured yet
  double cpu_frame_ms = 0.0;  // wall time of the editor's work in the last frame, UI included
  double presented_fps = 0.0;  // frames put on screen in the last second of wall-clock time
  std::vector<std::pair<std::string, double>> passes;  // pass -> ms (GL_TIME_ELAPSED)
  int width = 0;   // the scene's render size
  int height = 0;
  core::Method method = core::Method::kLut;
  std::string renderer;  // GL_RENDERER
  bool rendering_idle = false;  // nothing changed: the last image is shown again
};
void DrawOverlay(const OverlayInfo& info);

// The status line along the bottom: the last message, red when it is an error.
void DrawStatusLine(const std::string& message, bool error, float height);

}  // namespace sky::ui
