// Atomic saves: success paths (new file, kept permission bits, symlinks) and failures (read-only
// folder, a write cut off by RLIMIT_FSIZE, missing folder, a folder as target, an invalid preset)
// that must leave the old file byte-identical and no temporary file behind.
#include "presets/atomic_file.h"

#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "presets/preset.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::ScratchDir;
using testing::WriteFile;

constexpr uid_t kNobody = 65534;
constexpr int kCannotDropRoot = 10;  // the child could not switch to nobody (e.g. a rootless container)

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

mode_t Mode(const fs::path& path) {
  struct stat info {};
  EXPECT_EQ(stat(path.c_str(), &info), 0) << path;
  return info.st_mode & 07777;
}

// Runs `body` in a forked child and returns its exit status (the child's return value), or -1 if it
// did not exit normally. Only async-signal-safe-ish work and _exit happen in the child.
int InChild(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) _exit(body());
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Preset SamplePreset() {
  Preset preset;
  preset.name = "sample";
  preset.scene.sun.elevation_deg = 12.5;
  return preset;
}

TEST(WriteFileAtomically, CreatesANewFileWithTheUmaskApplied) {
  ScratchDir dir;
  const mode_t old_umask = umask(027);
  const fs::path path = dir.Path() / "new.json";
  const WriteResult result = WriteFileAtomically(path, "hello\n");
  umask(old_umask);
  ASSERT_TRUE(result.Ok()) << result.error;
  EXPECT_EQ(ReadFile(path), "hello\n");
  EXPECT_EQ(Mode(path), 0640u);
  EXPECT_EQ(Entries(dir.Path()), std::vector<std::string>{"new.json"});
}

TEST(WriteFileAtomically, ReplacesAndKeepsPermissionBits) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "kept.json";
  WriteFile(path, "old contents, longer than the new ones\n");
  ASSERT_EQ(chmod(path.c_str(), 0604), 0);
  const WriteResult result = WriteFileAtomically(path, "new\n");
  ASSERT_TRUE(result.Ok()) << result.error;
  EXPECT_EQ(ReadFile(path), "new\n");
  EXPECT_EQ(Mode(path), 0604u);
  EXPECT_EQ(Entries(dir.Path()), std::vector<std::string>{"kept.json"});
}

TEST(WriteFileAtomically, WritesThroughASymbolicLink) {
  ScratchDir dir;
  const fs::path target = dir.Path() / "target.json";
  const fs::path link = dir.Path() / "link.json";
  WriteFile(target, "old\n");
  fs::create_symlink(target, link);
  const WriteResult result = WriteFileAtomically(link, "new\n");
  ASSERT_TRUE(result.Ok()) << result.error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadFile(target), "new\n");
  EXPECT_EQ(Entries(dir.Path()), (std::vector<std::string>{"link.json", "target.json"}));
}

TEST(WriteFileAtomically, EmptyContentsAreFine) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "empty";
  ASSERT_TRUE(WriteFileAtomically(path, "").Ok());
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(fs::file_size(path), 0u);
}

TEST(WriteFileAtomically, MissingFolderNamesThePath) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "no-such-folder" / "preset.json";
  const WriteResult result = WriteFileAtomically(path, "x");
  ASSERT_FALSE(result.Ok());
  EXPECT_NE(result.error.find(path.string()), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("No such file or directory"), std::string::npos) << result.error;
  EXPECT_TRUE(Entries(dir.Path()).empty());
}

TEST(WriteFileAtomically, FolderAsTargetIsRefusedAndUntouched) {
  ScratchDir dir;
  const fs::path folder = dir.Path() / "folder";
  fs::create_directory(folder);
  WriteFile(folder / "inside", "keep");
  const WriteResult result = WriteFileAtomically(folder, "x");
  ASSERT_FALSE(result.Ok());
  EXPECT_NE(result.error.find(folder.string()), std::string::npos) << result.error;
  EXPECT_EQ(ReadFile(folder / "inside"), "keep");
  EXPECT_EQ(Entries(dir.Path()), std::vector<std::string>{"folder"});
}

// Root ignores permission bits, so the save runs in a child that drops to nobody when it is root.
TEST(SavePresetFile, ReadOnlyFolderFailsCleanlyAndKeepsTheOldFile) {
  ScratchDir dir;
  ASSERT_EQ(chmod(dir.Path().c_str(), 0755), 0);  // nobody must reach the folder inside
  const fs::path folder = dir.Path() / "read-only";
  fs::create_directory(folder);
  const fs::path path = folder / "preset.json";
  const std::string old_bytes = "{\"old\": \"bytes that must survive\"}\n";
  WriteFile(path, old_bytes);
  ASSERT_EQ(chmod(path.c_str(), 0644), 0);
  ASSERT_EQ(chmod(folder.c_str(), 0555), 0);

  const int status = InChild([&] {
    if (geteuid() == 0) {
      if (setgroups(0, nullptr) != 0 || setgid(kNobody) != 0 || setuid(kNobody) != 0) return kCannotDropRoot;
    }
    const WriteResult result = SavePresetFile(path, SamplePreset());
    if (result.Ok()) return 11;
    if (result.error.find(path.string()) == std::string::npos) return 12;
    if (result.error.find("Permission denied") == std::string::npos) return 13;
    return 0;
  });
  chmod(folder.c_str(), 0755);
  if (status == kCannotDropRoot) GTEST_SKIP() << "cannot drop root privileges here; root ignores permission bits";
  EXPECT_EQ(status, 0)
      << "10: cannot drop privileges, 11: the save succeeded, 12/13: the error lacks the path "
         "or the reason";
  EXPECT_EQ(ReadFile(path), old_bytes);
  EXPECT_EQ(Entries(folder), std::vector<std::string>{"preset.json"});
}

TEST(SavePresetFile, WriteCutOffMidwayKeepsTheOldFileAndLeavesNoTemporary) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "preset.json";
  const std::string old_bytes = ToJson(Preset{});
  WriteFile(path, old_bytes);
  ASSERT_GT(ToJson(SamplePreset()).size(), 200u);

  const int status = InChild([&] {
    signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing the process
    const rlimit limit{100, 100};
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) return 10;
    const WriteResult result = SavePresetFile(path, SamplePreset());
    if (result.Ok()) return 11;
    if (result.error.find(path.string()) == std::string::npos) return 12;
    if (result.error.find("File too large") == std::string::npos) return 13;
    return 0;
  });
  EXPECT_EQ(status, 0)
      << "10: setrlimit failed, 11: the save succeeded, 12/13: the error lacks the path or reason";
  EXPECT_EQ(ReadFile(path), old_bytes);
  EXPECT_EQ(Entries(dir.Path()), std::vector<std::string>{"preset.json"});
}

TEST(SavePresetFile, MissingFolderNamesThePath) {
  const fs::path path = "/nonexistent-skyeditor-dir/sub/preset.json";
  const WriteResult result = SavePresetFile(path, SamplePreset());
  ASSERT_FALSE(result.Ok());
  EXPECT_NE(result.error.find(path.string()), std::string::npos) << result.error;
}

TEST(SavePresetFile, RefusesAPresetThatWouldNotLoadBack) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "preset.json";
  WriteFile(path, "old");
  Preset broken = SamplePreset();
  broken.scene.atmosphere.mie.g = std::nan("");
  const WriteResult nan = SavePresetFile(path, broken);
  ASSERT_FALSE(nan.Ok());
  EXPECT_NE(nan.error.find("/mie/g"), std::string::npos) << nan.error;
  broken.scene.atmosphere.mie.g = 0.5;
  broken.scene.render.view_samples = 0;
  const WriteResult zero = SavePresetFile(path, broken);
  ASSERT_FALSE(zero.Ok());
  EXPECT_NE(zero.error.find("/render/view_samples"), std::string::npos) << zero.error;
  EXPECT_EQ(ReadFile(path), "old");
  EXPECT_EQ(Entries(dir.Path()), std::vector<std::string>{"preset.json"});
}

TEST(SavePresetFile, SavedFileLoadsBackEqual) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "preset.json";
  const Preset preset = SamplePreset();
  ASSERT_TRUE(SavePresetFile(path, preset).Ok());
  const LoadResult loaded = LoadPresetFile(path);
  ASSERT_TRUE(loaded.Ok()) << testing::Dump(loaded.diagnostics);
  EXPECT_EQ(*loaded.preset, preset);
  EXPECT_EQ(ReadFile(path), ToJson(preset));
}

}  // namespace
}  // namespace sky::presets

namespace sky::presets {
namespace {

TEST(WriteFileAtomically, CreatesTheTargetOfADanglingRelativeLink) {
  ScratchDir dir;
  fs::create_directory(dir.Path() / "sub");
  const fs::path link = dir.Path() / "link.json";
  fs::create_symlink("sub/new.json", link);  // relative to the link's folder, not the cwd
  const WriteResult result = WriteFileAtomically(link, "made\n");
  ASSERT_TRUE(result.Ok()) << result.error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadFile(dir.Path() / "sub" / "new.json"), "made\n");
  EXPECT_EQ(Entries(dir.Path() / "sub"), std::vector<std::string>{"new.json"});  // temp was beside the target
}

TEST(WriteFileAtomically, LongestFileNameStillSaves) {
  ScratchDir dir;
  const fs::path path = dir.Path() / (std::string(250, 'n') + ".json");  // 255 bytes, NAME_MAX
  const WriteResult result = WriteFileAtomically(path, "x\n");
  ASSERT_TRUE(result.Ok()) << result.error;
  EXPECT_EQ(ReadFile(path), "x\n");
}

}  // namespace
}  // namespace sky::presets
