// Faults around atomic writes: a cleanup signal (SIGTERM, SIGINT, SIGHUP, SIGQUIT) removes the
// temporary file and still ends the program; a handler chosen before (SIG_IGN) is kept; a link of
// another user in a sticky world-writable folder is not followed; a read-only target is not replaced.
#include "presets/atomic_file.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::ScratchDir;
using testing::WriteFile;

constexpr uid_t kNobody = 65534;

// Runs `body` in a forked child; returns its wait status.
int ChildStatus(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) _exit(body());
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return status;
}

TEST(TempFileCleanup, EachCleanupSignalRemovesTheTemporaryFileAndStillEndsTheProgram) {
  for (const int signal_number : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) {
    SCOPED_TRACE(strsignal(signal_number));
    ScratchDir dir;
    const fs::path temp = dir.Path() / ".out.png.tmp-abcdef";
    const fs::path other = dir.Path() / "unregistered";
    const int status = ChildStatus([&] {
      signal(signal_number, SIG_DFL);
      WriteFile(temp, "partial image");
      WriteFile(other, "kept");
      if (RegisterTempFile(temp.c_str()) < 0) return 20;
      raise(signal_number);
      return 21;  // not reached: the signal ends the child
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_TRUE(fs::exists(other));
  }
}

TEST(TempFileCleanup, AnUnregisteredFileStaysAndAnIgnoredSignalStaysIgnored) {
  ScratchDir dir;
  const fs::path done = dir.Path() / "done.tmp";
  const fs::path ignored = dir.Path() / "ignored.tmp";
  const int status = ChildStatus([&] {
    signal(SIGHUP, SIG_IGN);  // as under nohup: set before the first write
    WriteFile(done, "renamed already");
    WriteFile(ignored, "being written");
    const int slot = RegisterTempFile(done.c_str());
    UnregisterTempFile(slot);
    if (RegisterTempFile(ignored.c_str()) < 0) return 20;
    raise(SIGHUP);  // ignored: nothing happens
    if (!fs::exists(ignored)) return 22;
    raise(SIGTERM);
    return 21;
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_TRUE(fs::exists(done));
  EXPECT_FALSE(fs::exists(ignored));
}

// Real writes interrupted: a POSIX timer delivers each signal to a child that keeps replacing a
// 32 MB file, so the signal lands during a write, an fsync or between two; never a temporary is left,
// and the target holds one whole version.
TEST(TempFileCleanup, ASignalDuringLargeWritesLeavesNoTemporaryAndAWholeTarget) {
  for (const int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
    SCOPED_TRACE(strsignal(signal_number));
    ScratchDir dir;
    const fs::path target = dir.Path() / "out.exr";
    const std::string old_bytes(32u << 20, 'o');
    const std::string new_bytes(32u << 20, 'n');
    WriteFile(target, old_bytes);
    const int status = ChildStatus([&] {
      signal(signal_number, SIG_DFL);
      sigevent event{};
      event.sigev_notify = SIGEV_SIGNAL;
      event.sigev_signo = signal_number;
      timer_t timer;
      if (timer_create(CLOCK_MONOTONIC, &event, &timer) != 0) return 30;
      itimerspec when{};
      when.it_value.tv_nsec = 30'000'000;  // 30 ms
      if (timer_settime(timer, 0, &when, nullptr) != 0) return 31;
      for (int i = 0; i < 10000; ++i) {
        if (!WriteFileAtomically(target, i % 2 ? old_bytes : new_bytes).Ok()) return 32;
      }
      return 33;  // the signal never came
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir.Path()))
      names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"out.exr"});
    const std::string bytes = ReadFile(target);
    EXPECT_TRUE(bytes == old_bytes || bytes == new_bytes) << "a torn target of " << bytes.size() << " bytes";
  }
}

TEST(WriteFileAtomically, DoesNotFollowAnotherUsersLinkInAStickyWorldWritableFolder) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to give a link to another user";
  ScratchDir dir;
  const fs::path sticky = dir.Path() / "tmp";
  fs::create_directory(sticky);
  ASSERT_EQ(chmod(sticky.c_str(), 01777), 0);
  const fs::path secret = dir.Path() / "secret";
  WriteFile(secret, "root only");
  ASSERT_EQ(chmod(secret.c_str(), 0600), 0);
  const fs::path planted = sticky / "out.png";
  fs::create_symlink(secret, planted);
  ASSERT_EQ(lchown(planted.c_str(), kNobody, kNobody), 0);

  const WriteResult result = WriteFileAtomically(planted, "attacker chose this");
  EXPECT_FALSE(result.Ok());
  EXPECT_NE(result.error.find("refusing to follow the symbolic link"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("protected_symlinks"), std::string::npos) << result.error;
  EXPECT_EQ(ReadFile(secret), "root only");
  EXPECT_TRUE(fs::is_symlink(planted));

  // Our own link there, or one in a folder that is not sticky, is followed as before.
  const fs::path own = sticky / "own.png";
  fs::create_symlink(secret, own);
  EXPECT_TRUE(WriteFileAtomically(own, "ours").Ok());
  EXPECT_EQ(ReadFile(secret), "ours");
  ASSERT_EQ(chmod(sticky.c_str(), 0777), 0);
  EXPECT_TRUE(WriteFileAtomically(planted, "not sticky").Ok());
  EXPECT_EQ(ReadFile(secret), "not sticky");
}

TEST(WriteFileAtomically, TheFolderOwnersLinkInAStickyFolderIsFollowed) {
  // The rule's other half: the folder owner's links are followed. As root, make the folder nobody's
  // and the link nobody's: followed (the link's owner owns the folder).
  if (geteuid() != 0) GTEST_SKIP() << "needs root to give a folder and a link to another user";
  ScratchDir dir;
  const fs::path sticky = dir.Path() / "tmp";
  fs::create_directory(sticky);
  ASSERT_EQ(chmod(sticky.c_str(), 01777), 0);
  ASSERT_EQ(chown(sticky.c_str(), kNobody, kNobody), 0);
  const fs::path target = dir.Path() / "target";
  WriteFile(target, "old");
  const fs::path link = sticky / "link";
  fs::create_symlink(target, link);
  ASSERT_EQ(lchown(link.c_str(), kNobody, kNobody), 0);
  EXPECT_TRUE(WriteFileAtomically(link, "new").Ok());
  EXPECT_EQ(ReadFile(target), "new");
}

TEST(WriteFileAtomically, AReadOnlyTargetIsNotReplaced) {
  ScratchDir dir;
  const fs::path path = dir.Path() / "locked.png";
  WriteFile(path, "keep me");
  ASSERT_EQ(chmod(path.c_str(), 0444), 0);  // no write bit at all: refused even for root
  const WriteResult result = WriteFileAtomically(path, "new");
  EXPECT_FALSE(result.Ok());
  EXPECT_NE(result.error.find("read-only"), std::string::npos) << result.error;
  EXPECT_EQ(ReadFile(path), "keep me");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.Path()))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"locked.png"});
  // Through a link as well.
  fs::create_symlink(path, dir.Path() / "link.png");
  EXPECT_FALSE(WriteFileAtomically(dir.Path() / "link.png", "new").Ok());
  EXPECT_EQ(ReadFile(path), "keep me");
}

}  // namespace
}  // namespace sky::presets
