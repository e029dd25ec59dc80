// The editor's document and its files without a window (app/editor/document_files.h): the unsaved-changes
// question in front of open, new and quit, its Save through Save As, Save As's "Replace?" that keeps the
// file until answered, a failed open that keeps the scene and names the path, the file dialog's listing.
#include "app/editor/document_files.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "presets/builtin_presets.h"

namespace sky::app {
namespace {

class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "skyeditor-document-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& Path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Messages {
  std::vector<std::string> lines;
  std::vector<bool> errors;
  StatusSink Sink() {
    return [this](const std::string& message, bool error) {
      lines.push_back(message);
      errors.push_back(error);
    };
  }
};

const std::string kClear = std::string(presets::kBuiltinPrefix) + "earth-clear";
const std::string kSunset = std::string(presets::kBuiltinPrefix) + "earth-sunset";

// An edit that makes the document dirty.
void EditMieG(DocumentFiles& files, double g) {
  core::Scene scene = files.document().scene();
  scene.atmosphere.mie.g = g;
  files.Commit(scene, {});
}

TEST(DocumentFiles, OpenWhileDirtyWaitsForTheAnswerAndDiscardOpens) {
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EditMieG(files, 0.5);
  ASSERT_TRUE(files.document().Dirty());

  EXPECT_TRUE(files.Handle({ui::IntentType::kOpenBuiltin, "earth-sunset"}));
  EXPECT_TRUE(files.guard().Waiting());
  EXPECT_EQ(files.document().scene().atmosphere.mie.g, 0.5);  // not opened yet
  EXPECT_NE(messages.lines.back().find("unsaved changes"), std::string::npos);

  EXPECT_TRUE(files.Handle({ui::IntentType::kUnsavedDiscard, {}}));
  EXPECT_FALSE(files.guard().Waiting());
  EXPECT_FALSE(files.document().Dirty());
  EXPECT_EQ(files.document().name(), presets::LoadPreset(kSunset).preset->name);
}

TEST(DocumentFiles, CancelKeepsTheEditsAndAnAnswerWithoutAQuestionFails) {
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EXPECT_FALSE(files.Handle({ui::IntentType::kUnsavedCancel, {}}));
  EXPECT_FALSE(files.Handle({ui::IntentType::kUnsavedDiscard, {}}));
  EditMieG(files, 0.5);
  EXPECT_TRUE(files.Handle({ui::IntentType::kNew, {}}));
  EXPECT_TRUE(files.Handle({ui::IntentType::kUnsavedCancel, {}}));
  EXPECT_FALSE(files.guard().Waiting());
  EXPECT_TRUE(files.document().Dirty());
  EXPECT_EQ(files.document().scene().atmosphere.mie.g, 0.5);
}

TEST(DocumentFiles, QuitWhileDirtyQuitsOnlyAfterDiscard) {
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EXPECT_TRUE(files.Handle({ui::IntentType::kQuit, {}}));
  EXPECT_TRUE(files.quit_requested());  // clean: at once

  DocumentFiles dirty(messages.Sink());
  ASSERT_TRUE(dirty.Open(kClear));
  EditMieG(dirty, 0.5);
  EXPECT_TRUE(dirty.Handle({ui::IntentType::kQuit, {}}));
  EXPECT_FALSE(dirty.quit_requested());
  EXPECT_TRUE(dirty.Handle({ui::IntentType::kUnsavedDiscard, {}}));
  EXPECT_TRUE(dirty.quit_requested());
}

TEST(DocumentFiles, TheQuestionsSaveOfAnUnsavedDocumentGoesThroughSaveAsThenContinues) {
  ScratchFolder folder;
  Messages messages;
  DocumentFiles files(messages.Sink());
  files.New();
  EditMieG(files, 0.5);
  EXPECT_TRUE(files.Handle({ui::IntentType::kOpenBuiltin, "earth-sunset"}));
  EXPECT_TRUE(files.Handle({ui::IntentType::kUnsavedSave, {}}));
  EXPECT_EQ(files.dialog().mode, ui::FileDialogMode::kSaveAs);  // no file yet: Save As asks where
  EXPECT_TRUE(files.guard().Waiting());

  const std::string path = folder.File("mine.json");
  EXPECT_TRUE(files.Handle({ui::IntentType::kSaveAs, path}));
  EXPECT_FALSE(files.guard().Waiting());
  EXPECT_NE(Read(path).find("0.5"), std::string::npos);                           // saved, with the edit
  EXPECT_EQ(files.document().name(), presets::LoadPreset(kSunset).preset->name);  // then opened
}

TEST(DocumentFiles, SaveAsOverAnExistingFileKeepsItUntilReplace) {
  ScratchFolder folder;
  const std::string path = folder.File("taken.json");
  { std::ofstream(path) << "not a preset, keep me"; }
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EXPECT_TRUE(files.SaveAs(path));
  EXPECT_EQ(files.overwrite_path(), path);
  EXPECT_EQ(Read(path), "not a preset, keep me");
  EXPECT_TRUE(files.Handle({ui::IntentType::kOverwriteCancel, {}}));
  EXPECT_EQ(Read(path), "not a preset, keep me");
  EXPECT_FALSE(files.AnswerOverwrite(true));  // nothing waits any more

  EXPECT_TRUE(files.SaveAs(path));
  EXPECT_TRUE(files.Handle({ui::IntentType::kOverwriteReplace, {}}));
  EXPECT_TRUE(presets::LoadPreset(path).Ok());
  EXPECT_EQ(files.document().path(), path);
  EXPECT_FALSE(files.document().Dirty());
}

TEST(DocumentFiles, AFailedOpenKeepsTheSceneAndNamesThePath) {
  ScratchFolder folder;
  const std::string bad = folder.File("bad.json");
  { std::ofstream(bad) << R"({"format": "skyeditor-preset", "version": 1, "mie": {"g": 7}})"; }
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EditMieG(files, 0.5);
  const core::Result result = files.Open(bad);
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().find(bad), std::string::npos);
  EXPECT_NE(result.error().find("/mie/g"), std::string::npos);
  EXPECT_EQ(files.document().scene().atmosphere.mie.g, 0.5);
  EXPECT_TRUE(files.document().Dirty());
  EXPECT_FALSE(files.load_errors().empty());
  EXPECT_TRUE(messages.errors.back());
}

TEST(DocumentFiles, ABadPasteNamesThePointerAndChangesNothing) {
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  const core::Result bad = files.PasteSection("mie", R"({"g": 3})");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("/mie/g"), std::string::npos);
  EXPECT_FALSE(files.document().Dirty());
  EXPECT_TRUE(files.PasteSection("mie", R"({"g": 0.5})"));
  EXPECT_EQ(files.document().scene().atmosphere.mie.g, 0.5);
  EXPECT_EQ(files.document().History().size(), 2u);  // one undo step
}

TEST(DocumentFiles, TheDialogStartsInThePresetsFolderAndListsFoldersFirst) {
  ScratchFolder folder;
  const std::string path = folder.File("dawn.json");
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  ASSERT_TRUE(files.Save(path));
  std::filesystem::create_directory(folder.Path() / "zz-folder");
  { std::ofstream(folder.File("a.json")) << "{}"; }
  ASSERT_TRUE(files.OpenDialog("open"));
  EXPECT_EQ(std::filesystem::path(files.dialog().directory), folder.Path());
  files.ListDialogDirectory();
  ASSERT_EQ(files.dialog().entries.size(), 3u);
  EXPECT_EQ(files.dialog().entries[0].name, "zz-folder");
  EXPECT_TRUE(files.dialog().entries[0].is_directory);
  EXPECT_EQ(files.dialog().entries[1].name, "a.json");
  EXPECT_FALSE(files.OpenDialog("nope"));
}

// A script's `set` goes through ui::SetField as the inspector does: out of range is clamped with the
// inspector's message; a wrong type, an unknown choice or deep nesting is an error naming the field, and
// nothing changes; one channel of a vector; the name as a preset file gives it.
TEST(DocumentFiles, SetClampsAsTheInspectorAndRefusesWrongTypesNamingTheField) {
  Messages messages;
  DocumentFiles files(messages.Sink());
  ASSERT_TRUE(files.Open(kClear));
  EXPECT_TRUE(files.SetField("/mie/g", "1.5", {}));
  EXPECT_EQ(files.document().scene().atmosphere.mie.g, 0.999);
  EXPECT_EQ(messages.lines.back(), "/mie/g: 1.5 is outside [-0.999, 0.999], set to 0.999");
  EXPECT_EQ(files.document().History().size(), 2u);

  const core::Scene before = files.document().scene();
  for (const char* bad : {"high", "true", "[1, 2, 3]", "[[[[[[[[0.5]]]]]]]]"}) {
    const core::Result result = files.SetField("/mie/g", bad, {});
    ASSERT_FALSE(result) << bad;
    EXPECT_NE(result.error().find("/mie/g: expected a number"), std::string::npos) << result.error();
  }
  const core::Result method = files.SetField("/render/method", "fast", {});
  ASSERT_FALSE(method);
  EXPECT_NE(method.error().find("expected one of raymarch, lut"), std::string::npos) << method.error();
  EXPECT_FALSE(files.SetField("/mie/gg", "0.5", {}));
  EXPECT_FALSE(files.SetField("/sun/irradiance/3", "1", {}));
  EXPECT_EQ(files.document().scene(), before);

  EXPECT_TRUE(files.SetField("/render/method", "raymarch", {}));
  EXPECT_EQ(files.document().scene().render.method, core::Method::kRaymarch);
  EXPECT_TRUE(files.SetField("/sun/irradiance/1", "2", {}));
  EXPECT_EQ(files.document().scene().sun.irradiance.y, 2.0);
  EXPECT_EQ(files.document().scene().sun.irradiance.x, before.sun.irradiance.x);
  EXPECT_TRUE(files.SetField("/name", "Dawn", {}));
  EXPECT_EQ(files.document().name(), "Dawn");
}

}  // namespace
}  // namespace sky::app
