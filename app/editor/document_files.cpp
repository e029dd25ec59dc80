// The editor's document and its files (app/editor/document_files.h).
#include "app/editor/document_files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <span>
#include <utility>

#include "app/editor/section_clipboard.h"
#include "presets/builtin_presets.h"
#include "presets/overrides.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"
#include "ui/field_edit.h"
#include "ui/file_names.h"
#include "ui/inspector.h"
#include "ui/undo_label.h"

namespace sky::app {

DocumentFiles::DocumentFiles(StatusSink status) : status_(std::move(status)) {}

void DocumentFiles::UseRecentFiles(const std::filesystem::path& file) {
  recent_ = std::make_unique<RecentFiles>(file);
}

bool DocumentFiles::Handles(ui::IntentType type) {
  switch (type) {
    case ui::IntentType::kNew:
    case ui::IntentType::kOpen:
    case ui::IntentType::kOpenBuiltin:
    case ui::IntentType::kSave:
    case ui::IntentType::kSaveAs:
    case ui::IntentType::kOverwriteReplace:
    case ui::IntentType::kOverwriteCancel:
    case ui::IntentType::kUndo:
    case ui::IntentType::kRedo:
    case ui::IntentType::kResetCamera:
    case ui::IntentType::kGoToHistory:
    case ui::IntentType::kQuit:
    case ui::IntentType::kUnsavedSave:
    case ui::IntentType::kUnsavedDiscard:
    case ui::IntentType::kUnsavedCancel:
      return true;
    case ui::IntentType::kScreenshot:
    case ui::IntentType::kExportEnvironment:
    case ui::IntentType::kExportCubeMap:
    case ui::IntentType::kExportSh:
    case ui::IntentType::kExportUnreal:
    case ui::IntentType::kShowBrowser:
      return false;
  }
  return false;
}

core::Result DocumentFiles::Handle(const ui::Intent& intent) {
  const bool dirty = document_.Dirty();
  switch (intent.type) {
    case ui::IntentType::kNew:
      return RunGuarded(guard_.Request(ui::GuardedAction::kNew, {}, dirty), guard_.argument());
    case ui::IntentType::kOpen:
      if (intent.path.empty()) {
        dialog_.Open(ui::FileDialogMode::kOpen, DefaultSaveDirectory(), {});
        return {};
      }
      return RunGuarded(guard_.Request(ui::GuardedAction::kOpen, intent.path, dirty), guard_.argument());
    case ui::IntentType::kOpenBuiltin:
      return RunGuarded(guard_.Request(ui::GuardedAction::kOpenBuiltin,
                                       std::string(presets::kBuiltinPrefix) + intent.path, dirty),
                        guard_.argument());
    case ui::IntentType::kSave:
      return Save(intent.path);
    case ui::IntentType::kSaveAs:
      return intent.path.empty() ? OpenDialog("save-as") : SaveAs(intent.path);
    case ui::IntentType::kOverwriteReplace:
      return AnswerOverwrite(true);
    case ui::IntentType::kOverwriteCancel:
      return AnswerOverwrite(false);
    case ui::IntentType::kUndo:
      Undo();
      return {};
    case ui::IntentType::kRedo:
      Redo();
      return {};
    case ui::IntentType::kResetCamera: {
      core::Scene scene = document_.scene();
      scene.camera = preset_camera_;
      Commit(scene, {}, "Preset camera");
      Status("camera of the preset restored");
      return {};
    }
    case ui::IntentType::kGoToHistory:
      return GoToHistory(intent.width);
    case ui::IntentType::kQuit:
      return RunGuarded(guard_.Request(ui::GuardedAction::kQuit, {}, dirty), guard_.argument());
    case ui::IntentType::kUnsavedSave:
      if (!guard_.Waiting()) return core::Result::Error("no unsaved-changes question waits");
      if (document_.path().empty()) {
        save_then_continue_ = true;  // Save As first; the pending action runs after it succeeds
        return OpenDialog("save-as");
      }
      if (core::Result saved = Save({}); !saved) return saved;
      return RunGuarded(guard_.Discard(), guard_.argument());
    case ui::IntentType::kUnsavedDiscard:
      if (!guard_.Waiting()) return core::Result::Error("no unsaved-changes question waits");
      return RunGuarded(guard_.Discard(), guard_.argument());
    case ui::IntentType::kUnsavedCancel:
      if (!guard_.Waiting()) return core::Result::Error("no unsaved-changes question waits");
      guard_.Cancel();
      save_then_continue_ = false;
      Status("cancelled");
      return {};
    default:
      return core::Result::Error("not a document action");
  }
}

// The action the question let through (or that needed no question); kNone while it waits, when the
// status line asks.
core::Result DocumentFiles::RunGuarded(ui::GuardedAction action, const std::string& argument) {
  switch (action) {
    case ui::GuardedAction::kNew:
      New();
      return {};
    case ui::GuardedAction::kOpen:
    case ui::GuardedAction::kOpenBuiltin:
      return Open(argument);
    case ui::GuardedAction::kQuit:
      quit_ = true;
      return {};
    case ui::GuardedAction::kNone:
      if (guard_.Waiting()) {
        Status((argument.empty() ? document_.name() : argument) +
               ": the document has unsaved changes: save, discard or cancel?");
      }
      return {};
  }
  return {};
}

core::Result DocumentFiles::Open(const std::string& preset) {
  const presets::LoadResult loaded = presets::LoadPreset(preset);
  if (!loaded.Ok()) {
    load_errors_.clear();
    for (const presets::Diagnostic& diagnostic : loaded.diagnostics) {
      load_errors_.push_back(std::string(presets::SeverityName(diagnostic.severity)) + ": " +
                             diagnostic.ToString());
    }
    load_errors_title_ = preset;
    return Fail(preset + ": not loaded, the current scene is kept: " +
                presets::JoinDiagnostics(loaded.diagnostics));
  }
  const bool builtin = preset.starts_with(presets::kBuiltinPrefix);
  meta_ = *loaded.preset;
  document_.Opened(meta_.scene, meta_.name, builtin ? std::string() : preset, meta_.description);
  preset_camera_ = meta_.scene.camera;
  opened_scene_ = meta_.scene;
  std::string message = "opened " + preset;
  const std::string warnings = presets::JoinDiagnostics(loaded.diagnostics, presets::Severity::kWarning);
  if (!warnings.empty()) message += " (warnings: " + warnings + ")";
  if (!builtin && recent_) {
    const std::string error = recent_->Add(preset);
    if (!error.empty()) message += " (recent files not saved: " + error + ")";
  }
  Status(message);
  return {};
}

core::Result DocumentFiles::Save(const std::string& path) {
  const std::string target = path.empty() ? document_.path() : path;
  if (target.empty()) {
    OpenDialog("save-as");
    return core::Result::Error("no file to save to yet");
  }
  const presets::WriteResult written = presets::SavePresetFile(target, CurrentPreset());
  if (!written.Ok()) return Fail("not saved, the changes are kept: " + written.error);
  document_.Saved(target);
  if (recent_) recent_->Add(target);
  Status("saved " + target);
  return {};
}

// Save As: a file that exists is replaced only after "Replace?" (AnswerOverwrite), the menu's and a
// script's alike.
core::Result DocumentFiles::SaveAs(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    overwrite_path_ = path;
    Status(path + " exists: replace it?");
    return {};
  }
  return SaveAndContinue(path);
}

// Saves to `path`, then runs the action an unsaved-changes question was holding, if it was waiting on
// this save.
core::Result DocumentFiles::SaveAndContinue(const std::string& path) {
  if (core::Result saved = Save(path); !saved) return saved;
  if (save_then_continue_) {
    save_then_continue_ = false;
    return RunGuarded(guard_.Discard(), guard_.argument());
  }
  return {};
}

core::Result DocumentFiles::AnswerOverwrite(bool replace) {
  if (overwrite_path_.empty()) return core::Result::Error("no file is waiting to be replaced");
  const std::string path = std::exchange(overwrite_path_, std::string());
  if (!replace) {
    save_then_continue_ = false;  // an unsaved-changes question asks again
    Status("not saved: " + path + " kept");
    return {};
  }
  return SaveAndContinue(path);
}

void DocumentFiles::New() {
  meta_ = presets::Preset{};
  meta_.name = "Untitled";
  document_.Opened(core::Scene{}, "Untitled", {});
  preset_camera_ = core::Scene{}.camera;
  opened_scene_ = core::Scene{};
  Status("new preset (the defaults: Earth, clear sky)");
}

void DocumentFiles::Undo() {
  if (!document_.CanUndo()) return Status("nothing to undo");
  const std::string label = document_.UndoLabel();
  document_.Undo();
  Status("undone: " + label);
}

void DocumentFiles::Redo() {
  if (!document_.CanRedo()) return Status("nothing to redo");
  document_.Redo();
  Status("redone: " + document_.UndoLabel());
}

// Edit > History: a click on a step goes there; the steps after it stay for redo until the next edit.
core::Result DocumentFiles::GoToHistory(int step) {
  const std::vector<std::string> history = document_.History();
  if (step < 0 || static_cast<std::size_t>(step) >= history.size()) {
    return core::Result::Error("history: no step " + std::to_string(step) + " (the history has steps 0 to " +
                               std::to_string(history.size() - 1) + ")");
  }
  document_.GoTo(static_cast<std::size_t>(step));
  Status("history: step " + std::to_string(step) + ", " + history[static_cast<std::size_t>(step)]);
  return {};
}

core::Result DocumentFiles::ResetField(const std::string& pointer, bool to_default) {
  const core::FieldDescriptor* field = core::FindField(pointer);
  if (field == nullptr) return core::Result::Error(pointer + ": no such preset field");
  core::Scene scene = document_.scene();
  ui::ResetField(*field, scene, to_default ? core::Scene{} : opened_scene_);
  const std::string change = ui::DescribeSceneEdit(document_.scene(), scene);
  if (!change.empty()) Commit(scene, {}, (to_default ? "Reset to the default: " : "Reset: ") + change);
  Status(pointer + " = " + core::FormatValue(*field, document_.scene()) +
         (to_default ? " (the default)" : " (as opened)"));
  return {};
}

core::Result DocumentFiles::SetField(const std::string& pointer, const std::string& value,
                                     const std::string& merge_key) {
  if (pointer == "/name" || pointer == "/description") return SetFromJson(pointer, value, merge_key);
  // "/sun/irradiance/0": one channel of a vector field.
  const core::FieldDescriptor* field = core::FindField(pointer);
  int channel = -1;
  if (field == nullptr) {
    const std::size_t slash = pointer.rfind('/');
    const std::string last = slash == std::string::npos ? std::string() : pointer.substr(slash + 1);
    if (last.size() == 1 && last[0] >= '0' && last[0] <= '2') {
      field = core::FindField(pointer.substr(0, slash));
      if (field != nullptr && field->vector == nullptr) field = nullptr;
      channel = last[0] - '0';
    }
  }
  if (field == nullptr) return Fail("not set: " + pointer + ": no such preset field");
  // No field takes more than one level of brackets: deeper text is not parsed (a hostile script's
  // nesting never reaches the parser) and reads as a string, which every field refuses.
  const auto brackets = std::count_if(value.begin(), value.end(), [](char c) { return c == '[' || c == '{'; });
  nlohmann::json json = brackets <= 1 ? nlohmann::json::parse(value, nullptr, false) : nlohmann::json(value);
  if (json.is_discarded()) json = value;  // a bare word is a string, as --set takes it
  const auto wrong = [&](const std::string& expected) {
    // The value as a JSON string (escaped, valid UTF-8), at most 60 bytes of it.
    const std::string shown = nlohmann::json(value.substr(0, 60) + (value.size() > 60 ? "..." : ""))
                                  .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return Fail("not set: " + pointer + ": expected " + expected + ", got " + shown);
  };
  core::Scene scene = document_.scene();
  ui::FieldValue typed;
  switch (channel >= 0 ? core::FieldType::kNumber : field->type) {
    case core::FieldType::kNumber:
    case core::FieldType::kInteger:
      if (!json.is_number()) return wrong("a number");
      typed.number = json.get<double>();
      break;
    case core::FieldType::kBoolean:
      if (!json.is_boolean()) return wrong("true or false");
      typed.boolean = json.get<bool>();
      break;
    case core::FieldType::kEnum: {
      std::string choices;
      for (const std::string_view choice : field->choices)
        choices += (choices.empty() ? "" : ", ") + std::string(choice);
      const auto found =
          json.is_string() ? std::find(field->choices.begin(), field->choices.end(), json.get<std::string>())
                           : field->choices.end();
      if (found == field->choices.end()) return wrong("one of " + choices);
      typed.choice = found - field->choices.begin();
      break;
    }
    case core::FieldType::kRgb:
    case core::FieldType::kVector3:
      if (!json.is_array() || json.size() != 3 || !json[0].is_number() || !json[1].is_number() ||
          !json[2].is_number()) {
        return wrong("three numbers [x, y, z]");
      }
      typed.vector = {json[0].get<double>(), json[1].get<double>(), json[2].get<double>()};
      break;
  }
  if (channel >= 0) {  // the other channels keep their values
    const double number = typed.number;
    typed.vector = *field->vector(scene);
    typed.vector[channel] = number;
  }
  const ui::FieldEdit edit = ui::SetField(*field, scene, typed);
  if (!edit.messages.empty()) Status(edit.messages.back());
  if (edit.changed) Commit(scene, merge_key);
  return {};
}

core::Result DocumentFiles::SetFromJson(const std::string& pointer, const std::string& value,
                                        const std::string& merge_key) {
  const presets::Override override_value{pointer, value};
  const presets::LoadResult result = presets::ApplyOverrides(CurrentPreset(), std::span(&override_value, 1));
  if (!result.Ok()) return Fail("not set: " + presets::JoinDiagnostics(result.diagnostics));
  // One override changes one of them; each is an undo step that makes the document dirty.
  if (result.preset->name != document_.name()) document_.Rename(result.preset->name, merge_key);
  if (result.preset->description != document_.description())
    document_.Describe(result.preset->description, merge_key);
  Commit(result.preset->scene, merge_key);
  return {};
}

void DocumentFiles::Commit(const core::Scene& scene, const std::string& merge_key, const std::string& label) {
  core::Scene kept = scene;
  core::KeepSunOnArc(document_.scene().sun, kept.sun);
  document_.Edit(kept, merge_key, label);
}

std::string DocumentFiles::CopySection(const std::string& section) const {
  return SectionJson(CurrentPreset(), section);
}

// Validated as a preset file is; one undo step, or an error and no change.
core::Result DocumentFiles::PasteSection(const std::string& section, const std::string& clipboard) {
  const SectionPaste paste = app::PasteSection(CurrentPreset(), section, clipboard);
  if (!paste.scene) return Fail("not pasted into " + section + ": " + paste.error);
  if (*paste.scene == document_.scene()) {
    Status("pasted into " + ui::SectionTitle(section) + ": nothing changed");
    return {};
  }
  const std::string change = ui::DescribeSceneEdit(document_.scene(), *paste.scene);
  Commit(*paste.scene, {}, "Paste " + ui::SectionTitle(section) + ": " + change);
  Status("pasted into " + ui::SectionTitle(section) + ": " + change);
  return {};
}

core::Result DocumentFiles::OpenDialog(const std::string& kind) {
  const std::map<std::string, ui::FileDialogMode> kinds = {
      {"open", ui::FileDialogMode::kOpen},
      {"save-as", ui::FileDialogMode::kSaveAs},
      {"export-environment", ui::FileDialogMode::kExportEnvironment},
      {"export-cube", ui::FileDialogMode::kExportCubeMap},
      {"export-sh", ui::FileDialogMode::kExportSh},
      {"export-unreal", ui::FileDialogMode::kExportUnreal}};
  const auto found = kinds.find(kind);
  if (found == kinds.end()) return core::Result::Error("unknown dialog " + kind);
  const std::string directory = DefaultSaveDirectory();
  std::string path = ui::SuggestedPath(found->second, directory, document_.name());
  if (found->second == ui::FileDialogMode::kSaveAs && !document_.path().empty()) path = document_.path();
  dialog_.Open(found->second, directory, path);
  return {};
}

void DocumentFiles::ListDialogDirectory() {
  if (!dialog_.needs_listing) return;
  dialog_.needs_listing = false;
  dialog_.entries.clear();
  dialog_.listing_error.clear();
  std::error_code error;
  for (std::filesystem::directory_iterator it(dialog_.directory, error), end; !error && it != end;
       it.increment(error)) {
    std::error_code type_error;
    dialog_.entries.push_back({it->path().filename().string(), it->is_directory(type_error)});
  }
  if (error) dialog_.listing_error = dialog_.directory + ": " + error.message();
  std::sort(dialog_.entries.begin(), dialog_.entries.end(), [](const auto& a, const auto& b) {
    return a.is_directory != b.is_directory ? a.is_directory : a.name < b.name;
  });
}

// An unknown key to the preset format ("capture"), kept by load and save.
core::Result DocumentFiles::WriteCaptureSidecar(const std::string& path, const CaptureInfo& capture) const {
  presets::Preset sidecar = CurrentPreset();
  nlohmann::json extra = sidecar.unknown_json.empty()
                             ? nlohmann::json::object()
                             : nlohmann::json::parse(sidecar.unknown_json, nullptr, false);
  if (!extra.is_object()) extra = nlohmann::json::object();
  extra["capture"] = {{"exposure_ev", capture.exposure_ev},
                      {"exposure_mode", capture.auto_exposure ? "auto" : "manual"},
                      {"view", capture.false_colour ? "false-colour" : "image"},
                      {"width", capture.width},
                      {"height", capture.height}};
  sidecar.unknown_json = extra.dump();
  const presets::WriteResult written = presets::SavePresetFile(path, sidecar);
  if (!written.Ok()) return core::Result::Error(written.error);
  return {};
}

presets::Preset DocumentFiles::CurrentPreset() const {
  presets::Preset preset = meta_;
  preset.scene = document_.scene();
  preset.name = document_.name();
  preset.description = document_.description();
  return preset;
}

std::string DocumentFiles::DefaultSaveDirectory() const {
  std::error_code error;
  if (!document_.path().empty()) {
    return std::filesystem::absolute(document_.path(), error).parent_path().string();
  }
  return std::filesystem::current_path(error).string();
}

}  // namespace sky::app
