// Editor scripts (app/editor/editor_script.h).
#include "app/editor/editor_script.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/io/sweep.h"
#include "presets/file_reader.h"
#include "presets/preset.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"
#include "renderer/image_limits.h"
#include "ui/inspector.h"

namespace sky::app {
namespace {

// How a command's arguments are checked, beyond their number.
enum class Form {
  kAny,
  kBoolean,
  kFrames,
  kPercent,
  kExport,
  kPipelineExport,
  kHours,
  kSpeed,
  kSequence,
  kNear,
  kOverwrite,
  kDialog,
  kExposure,
  kHistory,
  kStep,
  kCompare,
  kUnsaved,
  kSection,
  kRect
};

struct CommandSpec {
  std::size_t min_arguments;
  std::size_t max_arguments;
  Form form;
};

const std::map<std::string, CommandSpec, std::less<>>& Commands() {
  static const std::map<std::string, CommandSpec, std::less<>> commands = {
      {"open", {1, 1, Form::kAny}},
      {"new", {0, 0, Form::kAny}},
      {"set", {2, 2, Form::kAny}},
      {"drag", {2, 64, Form::kAny}},
      {"undo", {0, 0, Form::kAny}},
      {"redo", {0, 0, Form::kAny}},
      {"save", {0, 1, Form::kAny}},
      {"expect", {2, 2, Form::kAny}},
      {"expect-dirty", {1, 1, Form::kBoolean}},
      {"mark", {0, 0, Form::kAny}},
      {"expect-marked", {0, 0, Form::kAny}},
      {"frames", {1, 1, Form::kFrames}},
      {"screenshot", {0, 1, Form::kAny}},
      {"window-screenshot", {1, 1, Form::kAny}},
      {"measure-accuracy", {0, 0, Form::kAny}},
      {"apply-cheapest", {1, 1, Form::kPercent}},
      {"export", {3, 3, Form::kExport}},
      {"expect-fail", {1, 64, Form::kAny}},
      {"export-pipeline", {2, 3, Form::kPipelineExport}},
      {"time-of-day", {1, 1, Form::kHours}},
      {"expect-time-of-day", {1, 1, Form::kHours}},
      {"play", {1, 1, Form::kSpeed}},
      {"pause", {0, 0, Form::kAny}},
      {"render-sequence", {4, 4, Form::kSequence}},
      {"expect-near", {3, 3, Form::kNear}},
      {"save-as", {1, 1, Form::kAny}},
      {"answer-overwrite", {1, 1, Form::kOverwrite}},
      {"reset", {1, 1, Form::kAny}},
      {"reset-default", {1, 1, Form::kAny}},
      {"open-dialog", {1, 1, Form::kDialog}},
      {"expect-dialog-file", {1, 1, Form::kAny}},
      {"help", {1, 1, Form::kBoolean}},
      {"expect-hint", {1, 1, Form::kBoolean}},
      {"false-colour", {1, 1, Form::kBoolean}},
      {"overlay", {1, 1, Form::kBoolean}},
      {"exposure-panel", {1, 1, Form::kBoolean}},
      {"expect-exposure", {2, 2, Form::kExposure}},
      {"history", {1, 1, Form::kBoolean}},
      {"history-go", {1, 1, Form::kStep}},
      {"expect-history", {2, 2, Form::kHistory}},
      {"expect-undo-label", {0, 64, Form::kAny}},
      {"copy-section", {1, 1, Form::kAny}},
      {"snapshot", {1, 1, Form::kAny}},
      {"browser", {1, 1, Form::kBoolean}},
      {"section", {2, 2, Form::kSection}},
      {"expect-section-open", {2, 2, Form::kSection}},
      {"move-inspector", {4, 4, Form::kRect}},
      {"expect-inspector", {4, 4, Form::kRect}},
      {"browser-wait", {0, 0, Form::kAny}},
      {"browser-open", {1, 1, Form::kStep}},
      {"expect-browser", {1, 1, Form::kStep}},
      {"answer-unsaved", {1, 1, Form::kUnsaved}},
      {"expect-unsaved", {1, 1, Form::kBoolean}},
      {"snapshot-delete", {1, 1, Form::kAny}},
      {"snapshot-restore", {1, 1, Form::kAny}},
      {"compare", {1, 2, Form::kCompare}},
      {"snapshots", {1, 1, Form::kBoolean}},
      {"expect-snapshots", {1, 1, Form::kStep}},
      {"paste-section", {1, 1, Form::kAny}},
      {"set-clipboard", {1, 256, Form::kAny}},
      {"expect-clipboard", {2, 64, Form::kAny}},
      {"expect-redo-label", {0, 64, Form::kAny}},
  };
  return commands;
}

// A decimal integer in [min, max]: digits only (no sign, no hex, no blanks), as the CLI reads sizes.
std::optional<int> DecimalInRange(std::string_view text, int min, int max) {
  if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < min || value > max) return std::nullopt;
  return static_cast<int>(value);
}

// A percentage in (0, 100].
std::optional<double> Percent(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value <= 0.0 ||
      value > 100.0) {
    return std::nullopt;
  }
  return value;
}

// A finite decimal number in [min, max].
std::optional<double> NumberInRange(std::string_view text, double min, double max) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      value < min || value > max) {
    return std::nullopt;
  }
  return value;
}

std::string SceneJson(const ui::Document& document) {
  presets::Preset preset;
  preset.scene = document.scene();
  return presets::ToJson(preset);
}

// What expect-fail compares: the scene, the name and the description.
std::string DocumentJson(const ui::Document& document) {
  presets::Preset preset;
  preset.scene = document.scene();
  preset.name = document.name();
  preset.description = document.description();
  return presets::ToJson(preset);
}

std::string Join(const std::vector<std::string>& words, std::size_t from) {
  std::string text;
  for (std::size_t i = from; i < words.size(); ++i) text += (i > from ? " " : "") + words[i];
  return text;
}

std::string Quoted(const std::string& word) { return "\"" + word + "\""; }

// A menu action as the menu sends it (EditorActions::Dispatch); its error, empty on success.
std::string Dispatch(EditorActions& editor, ui::IntentType type, std::string path = {}, int width = 0,
                     int height = 0) {
  return editor.Dispatch({type, std::move(path), width, height}).error();
}

std::string CheckForm(const std::string& command, Form form, const std::vector<std::string>& w) {
  switch (form) {
    case Form::kAny:
      return {};
    case Form::kBoolean:
      if (w[1] != "true" && w[1] != "false") return command + ": expected true or false, got " + Quoted(w[1]);
      return {};
    case Form::kStep:
      if (!DecimalInRange(w[1], 0, kMaxScriptFrames))
        return command + ": expected a step number, got " + Quoted(w[1]);
      return {};
    case Form::kSection:  // section NAME true|false
      if (w[2] != "true" && w[2] != "false") return command + ": expected true or false, got " + Quoted(w[2]);
      return {};
    case Form::kRect:  // X Y WIDTH HEIGHT in points
      for (std::size_t i = 1; i <= 4; ++i) {
        if (!DecimalInRange(w[i], 0, render::kMaxImageDimension)) {
          return command + ": expected X Y WIDTH HEIGHT as whole numbers from 0 to " +
                 std::to_string(render::kMaxImageDimension) + ", got " + Quoted(w[i]);
        }
      }
      return {};
    case Form::kUnsaved:
      if (w[1] != "save" && w[1] != "discard" && w[1] != "cancel")
        return command + ": expected save, discard or cancel, got " + Quoted(w[1]);
      return {};
    case Form::kCompare:  // compare a|b|split [NAME]
      if (w[1] != "a" && w[1] != "b" && w[1] != "split")
        return command + ": expected a, b or split, got " + Quoted(w[1]);
      return {};
    case Form::kHistory:  // expect-history COUNT CURRENT
      if (!DecimalInRange(w[1], 1, kMaxScriptFrames) || !DecimalInRange(w[2], 0, kMaxScriptFrames)) {
        return command + ": expected the number of steps and the current step, got " + Quoted(w[1]) + " " +
               Quoted(w[2]);
      }
      return {};
    case Form::kFrames:
      if (!DecimalInRange(w[1], 1, kMaxScriptFrames)) {
        return command + ": expected a whole number of frames from 1 to " + std::to_string(kMaxScriptFrames) +
               ", got " + Quoted(w[1]);
      }
      return {};
    case Form::kPercent:
      if (!Percent(w[1])) return command + ": expected a percentage in (0, 100], got " + Quoted(w[1]);
      return {};
    case Form::kExport:
      for (const std::size_t i : {std::size_t{2}, std::size_t{3}}) {
        if (!DecimalInRange(w[i], 1, render::kMaxImageDimension)) {
          return command + ": the " + (i == 2 ? "width" : "height") + " must be a whole number from 1 to " +
                 std::to_string(render::kMaxImageDimension) + ", got " + Quoted(w[i]);
        }
      }
      return {};
    case Form::kHours:
      if (!NumberInRange(w[1], 0.0, 24.0))
        return command + ": expected hours from 0 to 24, got " + Quoted(w[1]);
      return {};
    case Form::kSpeed:
      if (!NumberInRange(w[1], ui::kMinHoursPerSecond, ui::kMaxHoursPerSecond)) {
        return command + ": expected a speed from " + core::FormatNumber(ui::kMinHoursPerSecond) + " to " +
               core::FormatNumber(ui::kMaxHoursPerSecond) + " hours per second, got " + Quoted(w[1]);
      }
      return {};
    case Form::kOverwrite:
      if (w[1] != "replace" && w[1] != "cancel")
        return command + ": expected replace or cancel, got " + Quoted(w[1]);
      return {};
    case Form::kDialog:
      for (const char* kind :
           {"open", "save-as", "export-environment", "export-cube", "export-sh", "export-unreal"}) {
        if (w[1] == kind) return {};
      }
      return command +
             ": expected open, save-as, export-environment, export-cube, export-sh or export-unreal, got " +
             Quoted(w[1]);
    case Form::kNear:  // expect-near POINTER VALUE TOLERANCE
      if (!NumberInRange(w[2], -1e300, 1e300)) return command + ": expected a number, got " + Quoted(w[2]);
      if (!NumberInRange(w[3], 0.0, 1e300))
        return command + ": expected a tolerance >= 0, got " + Quoted(w[3]);
      return {};
    case Form::kExposure:  // expect-exposure EV TOLERANCE
      if (!NumberInRange(w[1], -100.0, 100.0)) return command + ": expected an EV, got " + Quoted(w[1]);
      if (!NumberInRange(w[2], 0.0, 100.0))
        return command + ": expected a tolerance >= 0, got " + Quoted(w[2]);
      return {};
    case Form::kSequence:  // render-sequence POINTER=FROM:TO:COUNT PATTERN WIDTH HEIGHT
      if (const SweepParse sweep = ParseSweep(w[1]); !sweep.sweep) return command + ": " + sweep.error;
      if (std::string error = CheckFramePattern(w[2]); !error.empty()) return command + ": " + error;
      for (const std::size_t i : {std::size_t{3}, std::size_t{4}}) {
        if (!DecimalInRange(w[i], 1, render::kMaxImageDimension)) {
          return command + ": the " + (i == 3 ? "width" : "height") + " must be a whole number from 1 to " +
                 std::to_string(render::kMaxImageDimension) + ", got " + Quoted(w[i]);
        }
      }
      return {};
    case Form::kPipelineExport:  // export-pipeline cube|sh|unreal PATH [FACE_SIZE]
      if (w[1] != "cube" && w[1] != "sh" && w[1] != "unreal") {
        return command + ": expected cube, sh or unreal, got " + Quoted(w[1]);
      }
      if (w.size() > 3 && !DecimalInRange(w[3], 1, render::kMaxImageDimension)) {
        return command + ": the face size must be a whole number from 1 to " +
               std::to_string(render::kMaxImageDimension) + ", got " + Quoted(w[3]);
      }
      return {};
  }
  return {};
}

}  // namespace

std::string CheckScriptCommand(const std::vector<std::string>& words) {
  if (words.empty()) return "empty command";
  const std::string& command = words[0];
  const auto found = Commands().find(command);
  if (found == Commands().end()) return "unknown command " + Quoted(command);
  const CommandSpec& spec = found->second;
  const std::size_t arguments = words.size() - 1;
  if (arguments < spec.min_arguments || arguments > spec.max_arguments) {
    const std::string expected =
        spec.min_arguments == spec.max_arguments
            ? std::to_string(spec.min_arguments)
            : std::to_string(spec.min_arguments) + " to " + std::to_string(spec.max_arguments);
    return "wrong number of arguments for " + command + ": expected " + expected + ", got " +
           std::to_string(arguments);
  }
  if (command == "expect-fail") {
    const std::vector<std::string> inner(words.begin() + 1, words.end());
    if (inner[0] == "expect-fail") return "expect-fail: the inner command cannot be expect-fail";
    if (std::string error = CheckScriptCommand(inner); !error.empty()) return "expect-fail: " + error;
    return {};
  }
  return CheckForm(command, spec.form, words);
}

std::unique_ptr<EditorScript> ParseEditorScript(const std::string& name, std::string_view text, std::string* error) {
  std::vector<EditorScript::Line> lines;
  int number = 1;
  for (std::size_t start = 0; start < text.size(); ++number) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line_text = text.substr(start, end - start);
    start = end + 1;
    if (const std::size_t hash = line_text.find('#'); hash != std::string_view::npos) {
      line_text = line_text.substr(0, hash);
    }
    EditorScript::Line line{number, {}};
    std::istringstream stream{std::string(line_text)};
    for (std::string word; stream >> word;) line.words.push_back(word);
    if (line.words.empty()) continue;
    if (const std::string problem = CheckScriptCommand(line.words); !problem.empty()) {
      *error = name + ":" + std::to_string(number) + ": " + problem;
      return nullptr;
    }
    lines.push_back(std::move(line));
  }
  return std::make_unique<EditorScript>(name, std::move(lines));
}

std::unique_ptr<EditorScript> LoadEditorScript(const std::string& path, std::string* error) {
  const presets::ReadResult read = presets::ReadRegularFile(path, kMaxScriptBytes, "an editor script");
  if (!read.Ok()) {
    *error = read.error;
    return nullptr;
  }
  return ParseEditorScript(path, read.text, error);
}

std::string EditorScript::Where() const {
  const std::size_t index = next_ == 0 ? 0 : next_ - 1;
  return name_ + ":" + (index < lines_.size() ? std::to_string(lines_[index].number) : std::string("?"));
}

std::string EditorScript::Step(EditorActions& editor) {
  const Line& line = lines_[next_++];
  std::string error;
  try {
    error = Run(line, editor);
  } catch (const std::exception& exception) {  // a bug or bad_alloc: fail the script, keep the editor
    error = std::string("failed: ") + exception.what();
  }
  return error.empty() ? error : name_ + ":" + std::to_string(line.number) + ": " + error;
}

// The menu's, the inspector's and the panels' actions: the menu's go as its intents (EditorActions::Dispatch).
std::optional<std::string> EditorScript::RunAction(const std::vector<std::string>& w, EditorActions& editor) {
  const std::string& command = w[0];
  if (command == "open") return Dispatch(editor, ui::IntentType::kOpen, w[1]);
  if (command == "new") return Dispatch(editor, ui::IntentType::kNew);
  if (command == "set") {
    const core::Result result = editor.Set(w[1], w[2], {});
    editor.EndEdit();
    return result.error();
  }
  if (command == "drag") {  // drag POINTER V1 V2 ...: one continuous edit, one undo step
    for (std::size_t i = 2; i < w.size(); ++i) {
      if (const core::Result result = editor.Set(w[1], w[i], w[1]); !result) return result.error();
    }
    editor.EndEdit();
    return std::string();
  }
  if (command == "undo") return Dispatch(editor, ui::IntentType::kUndo);
  if (command == "redo") return Dispatch(editor, ui::IntentType::kRedo);
  if (command == "save") return Dispatch(editor, ui::IntentType::kSave, w.size() > 1 ? w[1] : std::string());
  if (command == "save-as") return Dispatch(editor, ui::IntentType::kSaveAs, w[1]);
  if (command == "answer-overwrite") {
    return Dispatch(editor, w[1] == "replace" ? ui::IntentType::kOverwriteReplace : ui::IntentType::kOverwriteCancel);
  }
  if (command == "reset" || command == "reset-default")
    return editor.ResetField(w[1], command == "reset-default").error();
  if (command == "open-dialog") return editor.OpenDialog(w[1]).error();
  if (command == "browser-open")
    return editor.OpenBrowserCard(*DecimalInRange(w[1], 0, kMaxScriptFrames)).error();
  if (command == "answer-unsaved") {
    return Dispatch(editor, w[1] == "save"      ? ui::IntentType::kUnsavedSave
                    : w[1] == "discard" ? ui::IntentType::kUnsavedDiscard
                                        : ui::IntentType::kUnsavedCancel);
  }
  if (command == "snapshot") return editor.TakeSnapshot(w[1]).error();
  if (command == "snapshot-delete") return editor.RemoveSnapshot(w[1]).error();
  if (command == "snapshot-restore") return editor.RestoreSnapshot(w[1]).error();
  if (command == "compare") return editor.Compare(w[1], w.size() > 2 ? w[2] : std::string()).error();
  if (command == "copy-section") return editor.CopySection(w[1]).error();
  if (command == "paste-section") return editor.PasteSection(w[1]).error();
  if (command == "set-clipboard") {  // the words joined by single blanks
    editor.SetClipboard(Join(w, 1));
    return std::string();
  }
  if (command == "history-go") {
    return Dispatch(editor, ui::IntentType::kGoToHistory, {}, *DecimalInRange(w[1], 0, kMaxScriptFrames));
  }
  if (command == "time-of-day") return editor.SetTimeOfDay(*NumberInRange(w[1], 0.0, 24.0)).error();
  if (command == "play") {
    editor.PlayTimeOfDay(*NumberInRange(w[1], ui::kMinHoursPerSecond, ui::kMaxHoursPerSecond));
    return std::string();
  }
  if (command == "pause") {
    editor.PauseTimeOfDay();
    return std::string();
  }
  return std::nullopt;
}

// Frames, captures, exports, the Accuracy measurement and sequences.
std::optional<std::string> EditorScript::RunCapture(const std::vector<std::string>& w, EditorActions& editor) {
  const std::string& command = w[0];
  if (command == "frames") {
    editor.RenderFrames(*DecimalInRange(w[1], 1, kMaxScriptFrames));
    return std::string();
  }
  // No path: as F12, named by the time in the preset's folder, with its .shot.json sidecar.
  if (command == "screenshot")
    return Dispatch(editor, ui::IntentType::kScreenshot, w.size() > 1 ? w[1] : std::string());
  if (command == "measure-accuracy") return editor.MeasureAccuracy().error();
  if (command == "apply-cheapest") return editor.ApplyCheapest(*Percent(w[1]) / 100.0).error();
  if (command == "window-screenshot") {
    if (const core::Result result = editor.WindowScreenshot(w[1]); !result) return result.error();
    editor.RenderFrames(1);
    return std::string();
  }
  if (command == "export") {
    return Dispatch(editor, ui::IntentType::kExportEnvironment, w[1],
                    *DecimalInRange(w[2], 1, render::kMaxImageDimension),
                    *DecimalInRange(w[3], 1, render::kMaxImageDimension));
  }
  if (command == "export-pipeline") {  // export-pipeline cube|sh|unreal PATH [FACE_SIZE], checked above
    const ui::IntentType type = w[1] == "cube" ? ui::IntentType::kExportCubeMap
                                : w[1] == "sh" ? ui::IntentType::kExportSh
                                               : ui::IntentType::kExportUnreal;
    return Dispatch(editor, type, w[2], w.size() > 3 ? std::stoi(w[3]) : 512);
  }
  if (command == "render-sequence") {
    return editor
        .RenderSequence(w[1], w[2], *DecimalInRange(w[3], 1, render::kMaxImageDimension),
                        *DecimalInRange(w[4], 1, render::kMaxImageDimension))
        .error();
  }
  return std::nullopt;
}

// What shows: panels, view modes, the inspector's sections and place, snapshots.
std::optional<std::string> EditorScript::RunView(const std::vector<std::string>& w, EditorActions& editor) {
  const std::string& command = w[0];
  if (command == "help") {
    editor.ShowHelp(w[1] == "true");
    return std::string();
  }
  if (command == "false-colour") {
    editor.SetFalseColour(w[1] == "true");
    return std::string();
  }
  if (command == "overlay") {
    editor.ShowOverlay(w[1] == "true");
    return std::string();
  }
  if (command == "exposure-panel") {
    editor.ShowExposure(w[1] == "true");
    return std::string();
  }
  if (command == "browser") {
    editor.ShowBrowser(w[1] == "true");
    return std::string();
  }
  if (command == "browser-wait") {
    editor.WaitForBrowser();
    return std::string();
  }
  if (command == "section") return editor.SetSectionOpen(w[1], w[2] == "true").error();
  if (command == "move-inspector" || command == "expect-inspector") {
    std::array<int, 4> rect{};
    for (std::size_t i = 0; i < 4; ++i) rect[i] = *DecimalInRange(w[i + 1], 0, render::kMaxImageDimension);
    if (command == "move-inspector") {
      editor.MoveInspector(rect[0], rect[1], rect[2], rect[3]);
      return std::string();
    }
    const std::array<int, 4> actual = editor.InspectorRect();
    if (actual != rect) {
      return "expected the inspector at " + Join(w, 1) + ", got " + std::to_string(actual[0]) + " " +
             std::to_string(actual[1]) + " " + std::to_string(actual[2]) + " " + std::to_string(actual[3]);
    }
    return std::string();
  }
  if (command == "snapshots") {
    editor.ShowSnapshots(w[1] == "true");
    return std::string();
  }
  if (command == "history") {
    editor.ShowHistory(w[1] == "true");
    return std::string();
  }
  return std::nullopt;
}

// The checks of the document (expect, expect-dirty, mark, the history, the time of day): a failure says
// what was expected and what was found.
std::optional<std::string> EditorScript::RunDocumentExpectation(const std::vector<std::string>& w,
                                                                 EditorActions& editor) {
  const std::string& command = w[0];
  if (command == "expect-unsaved") {  // whether the unsaved-changes question waits for answer-unsaved
    if (editor.UnsavedQuestion() != (w[1] == "true")) {
      return std::string("expected the unsaved-changes question ") + (w[1] == "true" ? "asked" : "not asked");
    }
    return std::string();
  }
  if (command == "expect") {
    const core::FieldDescriptor* field = core::FindField(w[1]);
    if (field == nullptr) return w[1] + ": no such field";
    const std::string actual = core::FormatValue(*field, editor.document().scene());
    if (actual != w[2]) return "expected " + w[1] + " = " + w[2] + ", got " + actual;
    return std::string();
  }
  if (command == "expect-dirty") {
    const bool expected = w[1] == "true";  // CheckScriptCommand allows only true and false
    if (editor.document().Dirty() != expected) return "expected dirty = " + w[1];
    return std::string();
  }
  if (command == "mark") {
    marked_ = SceneJson(editor.document());
    return std::string();
  }
  if (command == "expect-marked") {
    if (marked_.empty()) return "expect-marked without a mark";
    if (SceneJson(editor.document()) != marked_) return "the scene differs from the marked one";
    return std::string();
  }
  if (command == "expect-near") {
    const core::FieldDescriptor* field = core::FindField(w[1]);
    if (field == nullptr || field->type != core::FieldType::kNumber) return w[1] + ": no such number field";
    core::Scene scene = editor.document().scene();
    const double actual = *field->number(scene);
    if (!(std::abs(actual - *NumberInRange(w[2], -1e300, 1e300)) <= *NumberInRange(w[3], 0.0, 1e300))) {
      return "expected " + w[1] + " = " + w[2] + " +- " + w[3] + ", got " + core::FormatNumber(actual);
    }
    return std::string();
  }
  if (command == "expect-history") {  // the number of steps (the start included) and the current one
    const std::size_t count = editor.document().History().size();
    const std::size_t current = editor.document().HistoryIndex();
    if (count != static_cast<std::size_t>(*DecimalInRange(w[1], 1, kMaxScriptFrames)) ||
        current != static_cast<std::size_t>(*DecimalInRange(w[2], 0, kMaxScriptFrames))) {
      return "expected " + w[1] + " history steps at step " + w[2] + ", got " + std::to_string(count) +
             " at step " + std::to_string(current);
    }
    return std::string();
  }
  if (command == "expect-undo-label" || command == "expect-redo-label") {  // no text: nothing to undo/redo
    const bool undo = command == "expect-undo-label";
    const ui::Document& document = editor.document();
    const std::string actual = undo ? (document.CanUndo() ? document.UndoLabel() : std::string())
                                    : (document.CanRedo() ? document.RedoLabel() : std::string());
    const std::string expected = Join(w, 1);
    if (actual != expected) {
      const bool any = undo ? document.CanUndo() : document.CanRedo();
      return std::string("expected the ") + (undo ? "undo" : "redo") + " label " + Quoted(expected) +
             ", got " + (any ? Quoted(actual) : std::string("nothing"));
    }
    return std::string();
  }
  if (command == "expect-time-of-day") {  // within half a minute
    const double expected = *NumberInRange(w[1], 0.0, 24.0);
    const double actual = core::TimeOfDay(editor.document().scene().sun);
    const double difference = std::abs(std::remainder(actual - expected, 24.0));
    if (difference > 0.5 / 60.0) {
      return "expected time of day " + w[1] + " h, got " +
             core::FormatNumber(std::round(actual * 1e4) / 1e4) + " h";
    }
    return std::string();
  }
  return std::nullopt;
}

// The checks of what shows: the dialog, the hint, the exposure, the browser, the inspector, snapshots, the
// clipboard.
std::optional<std::string> EditorScript::RunViewExpectation(const std::vector<std::string>& w,
                                                             EditorActions& editor) {
  const std::string& command = w[0];
  if (command == "expect-dialog-file") {  // the open dialog's file name (no folder), and no listing error
    const ui::FileDialogState& dialog = editor.dialog();
    if (dialog.mode == ui::FileDialogMode::kClosed) return "no file dialog is open";
    if (!dialog.listing_error.empty()) return "the dialog shows an error: " + dialog.listing_error;
    const std::size_t slash = dialog.path.rfind('/');
    const std::string file = slash == std::string::npos ? dialog.path : dialog.path.substr(slash + 1);
    if (file != w[1]) return "expected the dialog's file " + Quoted(w[1]) + ", got " + Quoted(file);
    return std::string();
  }
  if (command == "expect-hint") {
    if (editor.HintShown() != (w[1] == "true")) {
      return std::string("expected the first-start hint ") + (w[1] == "true" ? "shown" : "hidden");
    }
    return std::string();
  }
  if (command == "expect-exposure") {  // the EV the viewport's last frame used
    const std::optional<double> ev = editor.ViewportExposureEv();
    if (!ev) return "expect-exposure: the viewport has not rendered yet";
    if (!(std::abs(*ev - *NumberInRange(w[1], -100.0, 100.0)) <= *NumberInRange(w[2], 0.0, 100.0))) {
      return "expected the viewport's exposure " + w[1] + " +- " + w[2] + " EV, got " +
             core::FormatNumber(std::round(*ev * 1000.0) / 1000.0) + " EV";
    }
    return std::string();
  }
  if (command == "expect-browser") {
    const auto expected = static_cast<std::size_t>(*DecimalInRange(w[1], 0, kMaxScriptFrames));
    if (editor.BrowserCardCount() != expected) {
      return "expected " + w[1] + " presets in the browser, got " + std::to_string(editor.BrowserCardCount());
    }
    return std::string();
  }
  if (command == "expect-section-open") {
    if (editor.SectionOpen(w[1]) != (w[2] == "true")) {
      return "expected the " + w[1] + " section " + (w[2] == "true" ? "open" : "closed");
    }
    return std::string();
  }
  if (command == "expect-snapshots") {
    const auto expected = static_cast<std::size_t>(*DecimalInRange(w[1], 0, kMaxScriptFrames));
    if (editor.SnapshotCount() != expected) {
      return "expected " + w[1] + " snapshots, got " + std::to_string(editor.SnapshotCount());
    }
    return std::string();
  }
  if (command == "expect-clipboard") {  // expect-clipboard POINTER JSON: the clipboard's JSON there
    const nlohmann::json clipboard = nlohmann::json::parse(editor.Clipboard(), nullptr, false);
    if (clipboard.is_discarded()) return "the clipboard holds no JSON";
    const nlohmann::json expected = nlohmann::json::parse(Join(w, 2), nullptr, false);
    if (expected.is_discarded()) return "expect-clipboard: " + Quoted(Join(w, 2)) + " is not JSON";
    nlohmann::json actual;
    try {
      actual = clipboard.at(nlohmann::json::json_pointer(w[1]));
    } catch (const nlohmann::json::exception&) {
      return "the clipboard's JSON has nothing at " + w[1];
    }
    if (actual != expected)
      return "expected the clipboard's " + w[1] + " = " + expected.dump() + ", got " + actual.dump();
    return std::string();
  }
  return std::nullopt;
}

std::string EditorScript::Run(const Line& line, EditorActions& editor) {
  // Checked when the script was read; checked again so that Run never reads past the words.
  if (std::string error = CheckScriptCommand(line.words); !error.empty()) return error;
  const std::vector<std::string>& w = line.words;
  for (const auto run : {&EditorScript::RunAction, &EditorScript::RunCapture, &EditorScript::RunView,
                         &EditorScript::RunDocumentExpectation, &EditorScript::RunViewExpectation}) {
    if (std::optional<std::string> result = (this->*run)(w, editor)) return *result;
  }
  if (w[0] == "expect-fail") {  // expect-fail COMMAND ARGS...: the command must fail, state unchanged
    const std::string before = DocumentJson(editor.document());
    const bool dirty = editor.document().Dirty();
    const Line inner{line.number, std::vector<std::string>(w.begin() + 1, w.end())};
    const std::string quoted = Quoted(Join(w, 1));
    if (Run(inner, editor).empty()) return "expected " + quoted + " to fail";
    if (DocumentJson(editor.document()) != before || editor.document().Dirty() != dirty) {
      return quoted + " failed but changed the scene";
    }
    return {};
  }
  return "unknown command " + w[0];
}

}  // namespace sky::app
