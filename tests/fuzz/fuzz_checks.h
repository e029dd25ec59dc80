// The properties the fuzz targets check (tests/fuzz/project, built with clang's libFuzzer) and the
// regression replay checks under g++ (tests/fuzz/fuzz_replay_test.cpp): each returns an empty string
// when the property holds, else what broke. Crashes, leaks and undefined behaviour are the
// sanitizers' to catch.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/editor/editor_script.h"
#include "presets/overrides.h"
#include "presets/preset.h"

namespace sky::fuzz {

// Every error has a message of printable ASCII (docs/presets.md: bytes outside it become \xNN).
inline std::string CheckDiagnostics(const std::vector<presets::Diagnostic>& diagnostics) {
  for (const presets::Diagnostic& diagnostic : diagnostics) {
    const std::string text = diagnostic.ToString();
    if (diagnostic.message.empty()) return "a diagnostic without a message";
    for (const char c : text) {
      if (c < 0x20 || c >= 0x7f) return "an unprintable byte in: " + text.substr(0, 200);
    }
  }
  return {};
}

// A loaded preset saves to text that loads back equal, within the loader's limits, and is stable.
inline std::string CheckRoundTrip(const presets::Preset& preset) {
  const std::string text = presets::ToJson(preset);
  const presets::LoadResult again = presets::ParsePreset(text);
  if (!again.Ok()) {
    return "the saved form does not load: " +
           (again.diagnostics.empty() ? std::string("no diagnostic") : again.diagnostics[0].ToString());
  }
  if (!(*again.preset == preset)) return "the saved form loads as a different preset";
  if (presets::ToJson(*again.preset) != text) return "saving twice gives different bytes";
  return {};
}

inline std::string CheckLoaded(const presets::LoadResult& result) {
  if (std::string problem = CheckDiagnostics(result.diagnostics); !problem.empty()) return problem;
  if (!result.Ok()) {
    return presets::HasErrors(result.diagnostics) ? std::string() : "refused without an error";
  }
  if (presets::HasErrors(result.diagnostics)) return "loaded despite an error";
  return CheckRoundTrip(*result.preset);
}

// The preset reader: any bytes.
inline std::string CheckPresetText(std::string_view data) { return CheckLoaded(presets::ParsePreset(data)); }

// The override parser: each line is one --set argument, applied to the default preset and, when that
// loads, to a preset with unknown keys.
inline std::string CheckOverrideText(std::string_view data) {
  std::vector<presets::Override> overrides;
  for (std::size_t start = 0; start <= data.size();) {
    std::size_t end = data.find('\n', start);
    if (end == std::string_view::npos) end = data.size();
    if (const auto parsed = presets::ParseOverride(data.substr(start, end - start)))
      overrides.push_back(*parsed);
    start = end + 1;
  }
  if (std::string problem = CheckLoaded(presets::ApplyOverrides(presets::Preset{}, overrides));
      !problem.empty()) {
    return problem;
  }
  const presets::LoadResult base = presets::ParsePreset(
      R"({"format": "skyeditor-preset", "version": 1, "sun": {"x": 1e5}, "extra": {"a": [1, {"b": null}]}})");
  if (!base.Ok()) return "the base preset does not load";
  return CheckLoaded(presets::ApplyOverrides(*base.preset, overrides));
}

// An editor whose actions all succeed and do nothing but check their arguments' range.
class NullEditor : public app::EditorActions {
 public:
  core::Result Dispatch(const ui::Intent& intent) override {
    switch (intent.type) {
      case ui::IntentType::kOpen:
        return core::Result::Error("not opened");
      case ui::IntentType::kExportEnvironment:
        if (intent.width < 1 || intent.height < 1 || intent.width > 16384 || intent.height > 16384)
          problem = "export size out of range";
        return {};
      case ui::IntentType::kExportCubeMap:
        if (intent.width < 1 || intent.width > 16384) problem = "export-pipeline size out of range";
        return {};
      case ui::IntentType::kGoToHistory:
        if (intent.width < 0) problem = "history-go step out of range";
        return {};
      default:
        return {};
    }
  }
  bool UnsavedQuestion() const override { return false; }
  core::Result Set(const std::string&, const std::string&, const std::string&) override { return {}; }
  void EndEdit() override {}
  const ui::Document& document() const override { return document_; }
  void RenderFrames(int count) override {
    if (count < 1 || count > app::kMaxScriptFrames) problem = "frames out of range";
  }
  core::Result WindowScreenshot(const std::string&) override { return {}; }
  core::Result MeasureAccuracy() override { return {}; }
  bool MeasuringAccuracy() const override { return false; }
  core::Result ApplyCheapest(double budget) override {
    if (!(budget > 0.0 && budget <= 1.0)) problem = "apply-cheapest budget out of range";
    return {};
  }
  core::Result SetTimeOfDay(double hours) override {
    if (!(hours >= 0.0 && hours <= 24.0)) problem = "time-of-day hours out of range";
    return {};
  }
  void PlayTimeOfDay(double hours_per_second) override {
    if (!(hours_per_second >= 0.01 && hours_per_second <= 24.0)) problem = "play speed out of range";
  }
  void PauseTimeOfDay() override {}
  core::Result RenderSequence(const std::string&, const std::string&, int width, int height) override {
    if (width < 1 || width > 16384 || height < 1 || height > 16384)
      problem = "render-sequence size out of range";
    return {};
  }
  bool RenderingSequence() const override { return false; }
  core::Result ResetField(const std::string&, bool) override { return {}; }
  core::Result OpenDialog(const std::string& kind) override {
    if (kind != "open" && kind != "save-as" && !kind.starts_with("export-"))
      problem = "open-dialog kind not checked";
    return {};
  }
  const ui::FileDialogState& dialog() const override { return dialog_; }
  void ShowHelp(bool) override {}
  bool HintShown() const override { return false; }
  void SetFalseColour(bool) override {}
  void ShowOverlay(bool) override {}
  void ShowExposure(bool) override {}
  std::optional<double> ViewportExposureEv() const override { return 1.0; }
  void ShowHistory(bool) override {}
  core::Result CopySection(const std::string&) override { return {}; }
  core::Result PasteSection(const std::string&) override { return {}; }
  void SetClipboard(const std::string& text) override { clipboard_ = text; }
  std::string Clipboard() const override { return clipboard_; }
  std::string clipboard_;
  core::Result TakeSnapshot(const std::string&) override { return {}; }
  core::Result RemoveSnapshot(const std::string&) override { return {}; }
  core::Result RestoreSnapshot(const std::string&) override { return {}; }
  core::Result Compare(const std::string& mode, const std::string&) override {
    if (mode != "a" && mode != "b" && mode != "split") problem = "compare mode not checked";
    return {};
  }
  void ShowSnapshots(bool) override {}
  void ShowBrowser(bool) override {}
  void WaitForBrowser() override {}
  core::Result OpenBrowserCard(int index) override {
    if (index < 0) problem = "browser-open index out of range";
    return {};
  }
  std::size_t BrowserCardCount() const override { return 0; }
  core::Result SetSectionOpen(const std::string&, bool) override { return {}; }
  bool SectionOpen(const std::string&) const override { return false; }
  void MoveInspector(int, int, int, int) override {}
  std::array<int, 4> InspectorRect() const override { return {}; }
  std::size_t SnapshotCount() const override { return 0; }
  ui::FileDialogState dialog_;
  std::string problem;

 private:
  ui::Document document_;
};

// The script parser: any bytes; a script that parses runs to its end or to a failure naming its line.
inline std::string CheckScriptText(std::string_view data) {
  std::string error;
  std::unique_ptr<app::EditorScript> script = app::ParseEditorScript("fuzz.txt", data, &error);
  if (!script) return error.starts_with("fuzz.txt:") ? std::string() : "an error without FILE:LINE: " + error;
  NullEditor editor;
  while (!script->Done()) {
    const std::string failure = script->Step(editor);
    if (!editor.problem.empty()) return editor.problem;
    if (!failure.empty())
      return failure.starts_with("fuzz.txt:") ? std::string() : "a failure without FILE:LINE";
  }
  return {};
}

}  // namespace sky::fuzz
