// Editor scripts (app/editor/editor_script.h).
#include "app/editor/editor_script.h"

#include <fstream>
#include <map>
#include <sstream>

#include "presets/preset.h"
#include "renderer/core/scene_fields.h"

namespace sky::app {
namespace {

// Command -> (min, max) number of arguments.
const std::map<std::string, std::pair<std::size_t, std::size_t>>& Commands() {
  static const std::map<std::string, std::pair<std::size_t, std::size_t>> commands = {
      {"open", {1, 1}},        {"new", {0, 0}},         {"set", {2, 2}},        {"drag", {2, 64}},
      {"undo", {0, 0}},        {"redo", {0, 0}},        {"save", {0, 1}},       {"expect", {2, 2}},
      {"expect-dirty", {1, 1}}, {"mark", {0, 0}},       {"expect-marked", {0, 0}}, {"frames", {1, 1}},
      {"screenshot", {1, 1}},  {"window-screenshot", {1, 1}}, {"measure-accuracy", {0, 0}},
      {"apply-cheapest", {1, 1}},  {"export", {3, 3}},      {"expect-fail", {1, 64}},
      {"export-pipeline", {2, 3}},
  };
  return commands;
}

std::string SceneJson(const ui::Document& document) {
  presets::Preset preset;
  preset.scene = document.scene();
  return presets::ToJson(preset);
}

std::string Join(const std::vector<std::string>& words, std::size_t from) {
  std::string text;
  for (std::size_t i = from; i < words.size(); ++i) text += (i > from ? " " : "") + words[i];
  return text;
}

}  // namespace

std::unique_ptr<EditorScript> LoadEditorScript(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot read the script";
    return nullptr;
  }
  std::vector<EditorScript::Line> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    std::istringstream stream(text);
    EditorScript::Line line{number, {}};
    for (std::string word; stream >> word;) line.words.push_back(word);
    if (line.words.empty()) continue;
    const auto command = Commands().find(line.words[0]);
    const std::size_t arguments = line.words.size() - 1;
    if (command == Commands().end()) {
      *error = path + ":" + std::to_string(number) + ": unknown command \"" + line.words[0] + "\"";
      return nullptr;
    }
    if (arguments < command->second.first || arguments > command->second.second) {
      *error = path + ":" + std::to_string(number) + ": wrong number of arguments for " + line.words[0];
      return nullptr;
    }
    lines.push_back(std::move(line));
  }
  return std::make_unique<EditorScript>(path, std::move(lines));
}

std::string EditorScript::Step(EditorActions& editor) {
  const Line& line = lines_[next_++];
  const std::string error = Run(line, editor);
  return error.empty() ? error : name_ + ":" + std::to_string(line.number) + ": " + error;
}

std::string EditorScript::Run(const Line& line, EditorActions& editor) {
  const std::vector<std::string>& w = line.words;
  const std::string& command = w[0];
  if (command == "open") return editor.Open(w[1]);
  if (command == "new") {
    editor.New();
    return {};
  }
  if (command == "set") {
    const std::string error = editor.Set(w[1], w[2], {});
    editor.EndEdit();
    return error;
  }
  if (command == "drag") {  // drag POINTER V1 V2 ...: one continuous edit, one undo step
    for (std::size_t i = 2; i < w.size(); ++i) {
      if (std::string error = editor.Set(w[1], w[i], w[1]); !error.empty()) return error;
    }
    editor.EndEdit();
    return {};
  }
  if (command == "undo") {
    editor.Undo();
    return {};
  }
  if (command == "redo") {
    editor.Redo();
    return {};
  }
  if (command == "save") return editor.Save(w.size() > 1 ? w[1] : std::string());
  if (command == "expect") {
    const core::FieldDescriptor* field = core::FindField(w[1]);
    if (field == nullptr) return w[1] + ": no such field";
    const std::string actual = core::FormatValue(*field, editor.document().scene());
    if (actual != w[2]) return "expected " + w[1] + " = " + w[2] + ", got " + actual;
    return {};
  }
  if (command == "expect-dirty") {
    const bool expected = w[1] == "true";
    if (editor.document().Dirty() != expected) return "expected dirty = " + w[1];
    return {};
  }
  if (command == "mark") {
    marked_ = SceneJson(editor.document());
    return {};
  }
  if (command == "expect-marked") {
    if (marked_.empty()) return "expect-marked without a mark";
    if (SceneJson(editor.document()) != marked_) return "the scene differs from the marked one";
    return {};
  }
  if (command == "frames") {
    int count = 0;
    try {
      count = std::stoi(w[1]);
    } catch (const std::exception&) {
      return "frames: not a number: " + w[1];
    }
    editor.RenderFrames(count);
    return {};
  }
  if (command == "screenshot") return editor.Screenshot(w[1]);
  if (command == "measure-accuracy") return editor.MeasureAccuracy();
  if (command == "apply-cheapest") {
    try {
      return editor.ApplyCheapest(std::stod(w[1]) / 100.0);
    } catch (const std::exception&) {
      return "apply-cheapest: not a percentage: " + w[1];
    }
  }
  if (command == "window-screenshot") {
    editor.WindowScreenshot(w[1]);
    editor.RenderFrames(1);
    return {};
  }
  if (command == "export") {
    try {
      return editor.ExportEnvironment(w[1], std::stoi(w[2]), std::stoi(w[3]));
    } catch (const std::exception&) {
      return "export: width and height must be numbers";
    }
  }
  if (command == "export-pipeline") {  // export-pipeline cube|sh|unreal PATH [FACE_SIZE]
    try {
      return editor.ExportPipeline(w[1], w[2], w.size() > 3 ? std::stoi(w[3]) : 512);
    } catch (const std::exception&) {
      return "export-pipeline: the face size must be a number";
    }
  }
  if (command == "expect-fail") {  // expect-fail COMMAND ARGS...: the command must fail, state unchanged
    const std::string before = SceneJson(editor.document());
    const bool dirty = editor.document().Dirty();
    const Line inner{line.number, std::vector<std::string>(w.begin() + 1, w.end())};
    const auto known = Commands().find(inner.words[0]);
    if (known == Commands().end() || inner.words[0] == "expect-fail") return "expect-fail: bad command " + inner.words[0];
    if (Run(inner, editor).empty()) return "expected \"" + Join(w, 1) + "\" to fail";
    if (SceneJson(editor.document()) != before || editor.document().Dirty() != dirty) {
      return "\"" + Join(w, 1) + "\" failed but changed the scene";
    }
    return {};
  }
  return "unknown command " + command;
}

}  // namespace sky::app
