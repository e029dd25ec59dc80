// Suggested file names (Save As and the exports start from the preset's name, not an empty path) and
// the Open dialog's preset files (screenshot sidecars, .shot.json, are kept apart).
#include "ui/file_names.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

TEST(FileNames, StemFromThePresetName) {
  EXPECT_EQ(FileStemFromName("Earth, sunset"), "earth-sunset");
  EXPECT_EQ(FileStemFromName("Red-dwarf super-Earth"), "red-dwarf-super-earth");
  EXPECT_EQ(FileStemFromName("  My sky #2!  "), "my-sky-2");
  EXPECT_EQ(FileStemFromName("../../etc/passwd"), "etc-passwd");  // never a path
  EXPECT_EQ(FileStemFromName(""), "untitled");
  EXPECT_EQ(FileStemFromName("\xc3\xa9t\xc3\xa9"), "t");  // non-ASCII letters are separators
  EXPECT_EQ(FileStemFromName("***"), "untitled");
  EXPECT_EQ(FileStemFromName(std::string(200, 'a')).size(), 64u);
}

TEST(FileNames, EachDialogSuggestsAFileInTheFolder) {
  EXPECT_EQ(SuggestedPath(FileDialogMode::kSaveAs, "/home/me", "Earth, sunset"),
            "/home/me/earth-sunset.json");
  EXPECT_EQ(SuggestedPath(FileDialogMode::kExportEnvironment, "/home/me/", "Mars"), "/home/me/mars.exr");
  EXPECT_EQ(SuggestedPath(FileDialogMode::kExportCubeMap, "/d", "Mars"), "/d/mars-cube.exr");
  EXPECT_EQ(SuggestedPath(FileDialogMode::kExportSh, "/d", "Mars"), "/d/mars-sh.json");
  EXPECT_EQ(SuggestedPath(FileDialogMode::kExportUnreal, "/d", "Mars"), "/d/mars.t3d");
  EXPECT_EQ(SuggestedPath(FileDialogMode::kOpen, "/d", "Mars"), "");
}

TEST(FileNames, ScreenshotSidecarsAreNotOfferedAsPresets) {
  EXPECT_TRUE(IsPresetFileName("sunset.json"));
  EXPECT_FALSE(IsPresetFileName("skyeditor-20261215-041500.shot.json"));
  EXPECT_FALSE(IsPresetFileName("sunset.png"));
  EXPECT_FALSE(IsPresetFileName("json"));
}

}  // namespace
}  // namespace sky::ui
