// Editor scripts: every command's arguments are checked when the script is read, the same way
// outside and inside expect-fail; scripts come only from regular files of bounded size; a command
// that throws fails the script instead of ending the editor.
#include "app/editor/editor_script.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace sky::app {
namespace {

std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream stream(line);
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

// Each command with too few arguments, alone and inside expect-fail, is an error naming it.
TEST(CheckScriptCommand, MissingArgumentsAreErrorsOutsideAndInsideExpectFail) {
  for (const char* line : {"open", "set", "set /mie/g", "drag /mie/g", "expect /mie/g", "expect-dirty",
                           "frames", "screenshot a.png b.png", "window-screenshot", "apply-cheapest",
                           "export", "export a.exr", "export a.exr 64", "expect-fail"}) {
    SCOPED_TRACE(line);
    const std::string outer = CheckScriptCommand(Words(line));
    EXPECT_NE(outer.find("wrong number of arguments for " + Words(line)[0]), std::string::npos) << outer;
    if (std::string(line) == "expect-fail") continue;
    const std::string inner = CheckScriptCommand(Words(std::string("expect-fail ") + line));
    EXPECT_EQ(inner, "expect-fail: " + outer);
  }
}

TEST(CheckScriptCommand, TooManyArgumentsAreErrors) {
  for (const char* line : {"new x", "undo x", "redo 1", "mark x", "expect-marked x", "measure-accuracy 1",
                           "save a b", "export a.exr 1 2 3", "expect-fail new x"}) {
    EXPECT_NE(CheckScriptCommand(Words(line)).find("wrong number of arguments"), std::string::npos) << line;
  }
}

TEST(CheckScriptCommand, ArgumentFormsAreChecked) {
  EXPECT_EQ(CheckScriptCommand(Words("expect-dirty maybe")),
            "expect-dirty: expected true or false, got \"maybe\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-fail expect-dirty TRUE")),
            "expect-fail: expect-dirty: expected true or false, got \"TRUE\"");
  for (const char* frames : {"0", "-1", "2000000000", "1000001", "1e3", "0x10", "abc", "+5"}) {
    EXPECT_NE(CheckScriptCommand({"frames", frames})
                  .find("frames: expected a whole number of frames from 1 to 1000000"),
              std::string::npos)
        << frames;
  }
  EXPECT_EQ(CheckScriptCommand(Words("frames 1000000")), "");
  EXPECT_EQ(CheckScriptCommand(Words("export e.exr 100000000 1")),
            "export: the width must be a whole number from 1 to 16384, got \"100000000\"");
  EXPECT_EQ(CheckScriptCommand(Words("export e.exr 64 0")),
            "export: the height must be a whole number from 1 to 16384, got \"0\"");
  EXPECT_NE(CheckScriptCommand(Words("export e.exr 0x40 32")).find("width"), std::string::npos);
  EXPECT_EQ(CheckScriptCommand(Words("export e.exr 16384 32")), "");
  for (const char* percent : {"0", "-5", "101", "nan", "inf", "5%"}) {
    EXPECT_NE(CheckScriptCommand({"apply-cheapest", percent}).find("a percentage"), std::string::npos)
        << percent;
  }
  EXPECT_EQ(CheckScriptCommand(Words("apply-cheapest 2.5")), "");
  EXPECT_EQ(CheckScriptCommand(Words("export-pipeline cube c.exr 100000")),
            "export-pipeline: the face size must be a whole number from 1 to 16384, got \"100000\"");
  EXPECT_EQ(CheckScriptCommand(Words("export-pipeline sphere s.exr")),
            "export-pipeline: expected cube, sh or unreal, got \"sphere\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-fail export-pipeline cube c.exr x")),
            "expect-fail: export-pipeline: the face size must be a whole number from 1 to 16384, got \"x\"");
  EXPECT_EQ(CheckScriptCommand(Words("export-pipeline cube c.exr 64")), "");
  EXPECT_EQ(CheckScriptCommand(Words("export-pipeline sh sh.json")), "");
}

TEST(CheckScriptCommand, UnknownAndNestedExpectFailAreErrors) {
  EXPECT_EQ(CheckScriptCommand(Words("frobnicate")), "unknown command \"frobnicate\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-fail frobnicate 1")),
            "expect-fail: unknown command \"frobnicate\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-fail expect-fail open x")),
            "expect-fail: the inner command cannot be expect-fail");
}

TEST(ParseEditorScript, ReportsTheLineOfTheFirstBadCommand) {
  std::string error;
  EXPECT_EQ(ParseEditorScript("s.txt", "new\n# comment\n\nexpect-fail open\nundo\n", &error), nullptr);
  EXPECT_EQ(error, "s.txt:4: expect-fail: wrong number of arguments for open: expected 1, got 0");
  const auto script = ParseEditorScript("s.txt", "new   # a comment\n  undo\r\nredo", &error);
  ASSERT_NE(script, nullptr) << error;
  EXPECT_FALSE(script->Done());
}

// Records the calls; Set throws on request to show that an escaping exception fails only the script.
class FakeEditor : public EditorActions {
 public:
  // The menu's intents: open fails, the others record what they carry.
  core::Result Dispatch(const ui::Intent& intent) override {
    intents.push_back(intent.type);
    switch (intent.type) {
      case ui::IntentType::kOpen:
        return core::Result::Error("cannot open " + intent.path);
      case ui::IntentType::kExportEnvironment:
        exported_width = intent.width;
        exported_height = intent.height;
        return {};
      case ui::IntentType::kExportCubeMap:
        pipeline_size = intent.width;
        return {};
      case ui::IntentType::kSaveAs:
        saved_as = intent.path;
        return {};
      case ui::IntentType::kOverwriteCancel:
        return core::Result::Error("nothing waits");
      case ui::IntentType::kGoToHistory:
        history_step = intent.width;
        return {};
      case ui::IntentType::kUnsavedDiscard:
        question = false;
        return {};
      default:
        return {};
    }
  }
  bool UnsavedQuestion() const override { return question; }
  std::vector<ui::IntentType> intents;
  bool question = true;
  core::Result Set(const std::string& pointer, const std::string&, const std::string&) override {
    if (pointer == "/throw") throw std::runtime_error("boom");
    return {};
  }
  void EndEdit() override {}
  const ui::Document& document() const override { return document_; }
  void RenderFrames(int count) override { frames += count; }
  core::Result WindowScreenshot(const std::string& path) override {
    return path.ends_with(".png") ? core::Result::Ok() : core::Result::Error("not png");
  }
  core::Result MeasureAccuracy() override { return {}; }
  bool MeasuringAccuracy() const override { return false; }
  core::Result ApplyCheapest(double budget) override {
    budget_ = budget;
    return {};
  }
  core::Result SetTimeOfDay(double hours) override {
    time_of_day = hours;
    return {};
  }
  void PlayTimeOfDay(double hours_per_second) override { speed = hours_per_second; }
  void PauseTimeOfDay() override { speed = 0.0; }
  core::Result RenderSequence(const std::string& sweep_text, const std::string& pattern, int width,
                              int height) override {
    sweep = sweep_text + " " + pattern + " " + std::to_string(width) + "x" + std::to_string(height);
    return {};
  }
  bool RenderingSequence() const override { return false; }
  core::Result ResetField(const std::string& pointer, bool to_default) override {
    reset = pointer + (to_default ? " default" : " opened");
    return {};
  }
  core::Result OpenDialog(const std::string& kind) override {
    dialog_.Open(ui::FileDialogMode::kExportEnvironment, "/d", "/d/" + kind + ".exr");
    return {};
  }
  const ui::FileDialogState& dialog() const override { return dialog_; }
  void ShowHelp(bool show) override { help = show; }
  bool HintShown() const override { return true; }
  void SetFalseColour(bool on) override { false_colour = on; }
  void ShowOverlay(bool show) override { overlay = show; }
  void ShowExposure(bool show) override { exposure_panel = show; }
  std::optional<double> ViewportExposureEv() const override { return viewport_ev; }
  void ShowHistory(bool show) override { history = show; }
  core::Result CopySection(const std::string& section) override {
    clipboard = "{\"" + section + "\": {\"g\": 0.5}}";
    return {};
  }
  core::Result PasteSection(const std::string& section) override {
    pasted = section + " " + clipboard;
    return {};
  }
  void SetClipboard(const std::string& text) override { clipboard = text; }
  std::string Clipboard() const override { return clipboard; }
  core::Result TakeSnapshot(const std::string& name) override {
    snapshot = name;
    return {};
  }
  core::Result RemoveSnapshot(const std::string&) override { return {}; }
  core::Result RestoreSnapshot(const std::string&) override { return {}; }
  core::Result Compare(const std::string& mode, const std::string& name) override {
    compare = mode + " " + name;
    return {};
  }
  void ShowSnapshots(bool) override {}
  void ShowBrowser(bool) override {}
  void WaitForBrowser() override {}
  core::Result OpenBrowserCard(int) override { return {}; }
  std::size_t BrowserCardCount() const override { return 0; }
  core::Result SetSectionOpen(const std::string&, bool) override { return {}; }
  bool SectionOpen(const std::string&) const override { return false; }
  void MoveInspector(int, int, int, int) override {}
  std::array<int, 4> InspectorRect() const override { return {}; }
  std::size_t SnapshotCount() const override { return snapshot.empty() ? 0 : 1; }
  std::string snapshot;
  std::string compare;
  int history_step = -1;
  bool history = false;
  std::string clipboard;
  std::string pasted;
  std::string saved_as;
  std::string reset;
  bool help = false;
  bool false_colour = false;
  bool exposure_panel = false;
  bool overlay = true;
  std::optional<double> viewport_ev;
  ui::FileDialogState dialog_;

  int frames = 0;
  int pipeline_size = 0;
  int exported_width = 0;
  int exported_height = 0;
  double budget_ = 0.0;
  double time_of_day = -1.0;
  double speed = 0.0;
  std::string sweep;

 private:
  ui::Document document_;
};

TEST(EditorScript, RunsCheckedCommandsAndTurnsExceptionsIntoFailures) {
  std::string error;
  auto script = ParseEditorScript("s.txt",
                                  "frames 3\nexport e.exr 64 32\napply-cheapest 5\nexpect-fail open x.json\n"
                                  "window-screenshot w.hdr\nset /throw 1\n",
                                  &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.frames, 3);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.exported_width, 64);
  EXPECT_EQ(editor.exported_height, 32);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_DOUBLE_EQ(editor.budget_, 0.05);
  EXPECT_EQ(script->Step(editor), "");  // open fails, as expected
  EXPECT_EQ(script->Step(editor), "s.txt:5: not png");
  EXPECT_EQ(script->Where(), "s.txt:5");
  EXPECT_EQ(script->Step(editor), "s.txt:6: failed: boom");
  EXPECT_TRUE(script->Done());
}

// The menu's actions reach the editor as the menu's intents (EditorActions::Dispatch), the answers too.
TEST(EditorScript, MenuActionsGoThroughTheIntents) {
  std::string error;
  auto script =
      ParseEditorScript("s.txt",
                        "new\nopen a.json\nsave\nsave b.json\nundo\nredo\nscreenshot\n"
                        "export-pipeline cube c.png 64\nexpect-unsaved true\nanswer-unsaved discard\n"
                        "expect-unsaved true\nanswer-overwrite replace\n",
                        &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "s.txt:2: cannot open a.json");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.pipeline_size, 64);
  EXPECT_EQ(script->Step(editor), "");  // the question waits
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "s.txt:11: expected the unsaved-changes question asked");
  EXPECT_EQ(script->Step(editor), "");
  using T = ui::IntentType;
  EXPECT_EQ(editor.intents,
            (std::vector<T>{T::kNew, T::kOpen, T::kSave, T::kSave, T::kUndo, T::kRedo, T::kScreenshot,
                            T::kExportCubeMap, T::kUnsavedDiscard, T::kOverwriteReplace}));
  EXPECT_EQ(CheckScriptCommand({"expect-unsaved", "maybe"}),
            "expect-unsaved: expected true or false, got \"maybe\"");
}

TEST(CheckScriptCommand, TimeOfDayArgumentsAreChecked) {
  EXPECT_EQ(CheckScriptCommand(Words("time-of-day 25")),
            "time-of-day: expected hours from 0 to 24, got \"25\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-time-of-day noon")),
            "expect-time-of-day: expected hours from 0 to 24, got \"noon\"");
  EXPECT_EQ(CheckScriptCommand(Words("play 0")),
            "play: expected a speed from 0.01 to 24 hours per second, got \"0\"");
  EXPECT_NE(CheckScriptCommand(Words("pause now")).find("wrong number of arguments"), std::string::npos);
  EXPECT_EQ(CheckScriptCommand(Words("time-of-day 17.5")), "");
}

TEST(EditorScript, TimeOfDayCommandsReachTheEditor) {
  std::string error;
  auto script =
      ParseEditorScript("s.txt", "time-of-day 17.5\nplay 2\npause\nexpect-time-of-day 12\n", &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.time_of_day, 17.5);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.speed, 2.0);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.speed, 0.0);
  EXPECT_EQ(script->Step(editor), "");  // the default scene's sun is at noon on its arc
}

TEST(CheckScriptCommand, ExposureCommandsAreChecked) {
  EXPECT_EQ(CheckScriptCommand(Words("false-colour on")), "false-colour: expected true or false, got \"on\"");
  EXPECT_EQ(CheckScriptCommand(Words("exposure-panel yes")),
            "exposure-panel: expected true or false, got \"yes\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-exposure bright 1")),
            "expect-exposure: expected an EV, got \"bright\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-exposure 3 -1")),
            "expect-exposure: expected a tolerance >= 0, got \"-1\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-exposure 3.5 0.01")), "");
}

// The view toggles reach the editor; expect-exposure compares the viewport's EV and fails before a frame.
TEST(EditorScript, ExposureCommandsReachTheEditor) {
  std::string error;
  auto script = ParseEditorScript("s.txt",
                                  "expect-exposure 3 1\nfalse-colour true\nexposure-panel "
                                  "true\nexpect-exposure 7 0.5\nexpect-exposure 7 0.1\n",
                                  &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "s.txt:1: expect-exposure: the viewport has not rendered yet");
  editor.viewport_ev = 7.25;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_TRUE(editor.false_colour);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_TRUE(editor.exposure_panel);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "s.txt:5: expected the viewport's exposure 7 +- 0.1 EV, got 7.25 EV");
}

TEST(CheckScriptCommand, RenderSequenceArgumentsAreChecked) {
  EXPECT_EQ(CheckScriptCommand(Words("render-sequence /mie/gg=0:1:2 f_%d.png 64 32"))
                .find("render-sequence: /mie/gg:"),
            0u);
  EXPECT_EQ(CheckScriptCommand(Words("render-sequence /mie/g=0:0.5:0 f_%d.png 64 32")),
            "render-sequence: /mie/g: COUNT must be a whole number from 1 to 100000, got \"0\"");
  EXPECT_NE(
      CheckScriptCommand(Words("render-sequence /mie/g=0:0.5:3 f.png 64 32")).find("exactly one frame index"),
      std::string::npos);
  EXPECT_EQ(CheckScriptCommand(Words("render-sequence /mie/g=0:0.5:3 f_%d.png 64 0")),
            "render-sequence: the height must be a whole number from 1 to 16384, got \"0\"");
  EXPECT_EQ(CheckScriptCommand(Words("expect-fail render-sequence /mie/g=0:0.5:3 f_%d.png 64 32")), "");
  std::string error;
  auto script =
      ParseEditorScript("s.txt", "render-sequence /sun/time_of_day_h=6:18:13 out/f_%03d.png 64 32\n", &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.sweep, "/sun/time_of_day_h=6:18:13 out/f_%03d.png 64x32");
}

TEST(EditorScript, PresetManagementCommandsReachTheEditor) {
  EXPECT_EQ(CheckScriptCommand(Words("answer-overwrite yes")),
            "answer-overwrite: expected replace or cancel, got \"yes\"");
  EXPECT_NE(CheckScriptCommand(Words("open-dialog export")).find("expected open, save-as"),
            std::string::npos);
  EXPECT_EQ(CheckScriptCommand(Words("help maybe")), "help: expected true or false, got \"maybe\"");
  std::string error;
  auto script =
      ParseEditorScript("s.txt",
                        "save-as a.json\nanswer-overwrite cancel\nreset /mie/g\nreset-default /mie/g\n"
                        "open-dialog export-sh\nexpect-dialog-file export-sh.exr\nexpect-dialog-file x.exr\n"
                        "help true\nexpect-hint false\n",
                        &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.saved_as, "a.json");
  EXPECT_EQ(script->Step(editor), "s.txt:2: nothing waits");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.reset, "/mie/g opened");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.reset, "/mie/g default");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "s.txt:7: expected the dialog's file \"x.exr\", got \"export-sh.exr\"");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_TRUE(editor.help);
  EXPECT_EQ(script->Step(editor), "s.txt:9: expected the first-start hint hidden");
}

class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "skyeditor-app-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  const std::filesystem::path& Path() const { return path_; }

 private:
  std::filesystem::path path_;
};

TEST(LoadEditorScript, OnlyRegularFilesOfBoundedSizeAreRead) {
  ScratchFolder dir;
  const std::filesystem::path fifo = dir.Path() / "fifo.txt";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink("/dev/zero", dir.Path() / "zero.txt");
  std::filesystem::create_directory(dir.Path() / "folder");
  for (const std::filesystem::path& path :
       {fifo, dir.Path() / "zero.txt", dir.Path() / "folder", std::filesystem::path("/dev/zero")}) {
    std::string error;
    EXPECT_EQ(LoadEditorScript(path.string(), &error), nullptr) << path;
    EXPECT_NE(error.find(path.string()), std::string::npos) << error;
    EXPECT_TRUE(error.find("not a regular file") != std::string::npos ||
                error.find("Is a directory") != std::string::npos)
        << error;
  }
  {
    std::ofstream big(dir.Path() / "big.txt");
    big << std::string(kMaxScriptBytes + 1, '\n');
  }
  std::string error;
  EXPECT_EQ(LoadEditorScript((dir.Path() / "big.txt").string(), &error), nullptr);
  EXPECT_NE(error.find("larger than"), std::string::npos) << error;
}

}  // namespace
}  // namespace sky::app

namespace sky::app {
namespace {

TEST(EditorScript, HistoryAndClipboardCommandsAreChecked) {
  EXPECT_EQ(CheckScriptCommand({"history-go", "0"}), "");
  EXPECT_NE(CheckScriptCommand({"history-go", "-1"}), "");
  EXPECT_NE(CheckScriptCommand({"expect-history", "3", "x"}), "");
  EXPECT_EQ(CheckScriptCommand({"expect-undo-label"}), "");
  EXPECT_NE(CheckScriptCommand({"copy-section"}), "");
  EXPECT_NE(CheckScriptCommand({"expect-clipboard", "/mie/g"}), "");
  EXPECT_NE(CheckScriptCommand({"history", "maybe"}), "");
  EXPECT_EQ(CheckScriptCommand({"compare", "split", "noon"}), "");
  EXPECT_EQ(CheckScriptCommand({"compare", "a"}), "");
  EXPECT_NE(CheckScriptCommand({"compare", "c"}), "");
  EXPECT_NE(CheckScriptCommand({"expect-snapshots", "x"}), "");
  EXPECT_EQ(CheckScriptCommand({"answer-unsaved", "discard"}), "");
  EXPECT_NE(CheckScriptCommand({"answer-unsaved", "later"}), "");
  EXPECT_NE(CheckScriptCommand({"browser-open", "-1"}), "");
  EXPECT_EQ(CheckScriptCommand({"browser-wait"}), "");
}

TEST(EditorScript, HistoryAndClipboardCommandsReachTheEditor) {
  std::string error;
  auto script =
      ParseEditorScript("s.txt",
                        "expect-undo-label\nexpect-undo-label Mie g\nexpect-history 1 0\n"
                        "expect-history 2 1\nhistory-go 3\nhistory true\n"
                        "set-clipboard {\"g\":   0.25}\npaste-section mie\ncopy-section sun\n"
                        "expect-clipboard /sun/g 0.5\nexpect-clipboard /sun/g 0.6\nexpect-clipboard /x 1\n",
                        &error);
  ASSERT_NE(script, nullptr) << error;
  FakeEditor editor;
  EXPECT_EQ(script->Step(editor), "");  // a new document: nothing to undo
  EXPECT_EQ(script->Step(editor), "s.txt:2: expected the undo label \"Mie g\", got nothing");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_NE(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.history_step, 3);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_TRUE(editor.history);
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.clipboard, "{\"g\": 0.25}");  // the words joined by one blank
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(editor.pasted, "mie {\"g\": 0.25}");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_EQ(script->Step(editor), "");
  EXPECT_NE(script->Step(editor).find("got 0.5"), std::string::npos);
  EXPECT_NE(script->Step(editor).find("nothing at /x"), std::string::npos);
}

}  // namespace
}  // namespace sky::app
