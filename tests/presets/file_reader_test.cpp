// The guarded reader (presets/file_reader.h): regular files only, never blocking, a size cap; and the
// preset loader that uses it.
#include "presets/file_reader.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <future>

#include "presets/preset.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

using testing::ScratchDir;
using testing::WriteFile;

// Runs `read` on another thread and fails (instead of hanging the suite) if it takes over 5 s.
ReadResult WithinSeconds(std::function<ReadResult()> read) {
  auto future = std::async(std::launch::async, std::move(read));
  if (future.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ADD_FAILURE() << "the read blocked";
    std::abort();  // the thread cannot be cancelled; a hang here is the bug under test
  }
  return future.get();
}

TEST(ReadRegularFile, ReadsARegularFile) {
  ScratchDir dir;
  WriteFile(dir.Path() / "a.txt", std::string("one\0two", 7));
  const ReadResult read = ReadRegularFile(dir.Path() / "a.txt", 100, "a test file");
  ASSERT_TRUE(read.Ok()) << read.error;
  EXPECT_EQ(read.text, std::string("one\0two", 7));
}

TEST(ReadRegularFile, RefusesWhatIsNotARegularFile) {
  ScratchDir dir;
  const std::filesystem::path fifo = dir.Path() / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink("/dev/zero", dir.Path() / "zero-link");
  std::filesystem::create_symlink(fifo, dir.Path() / "fifo-link");
  std::filesystem::create_directory(dir.Path() / "folder");
  for (const std::filesystem::path& path :
       {fifo, dir.Path() / "zero-link", dir.Path() / "fifo-link", std::filesystem::path("/dev/zero"),
        std::filesystem::path("/dev/null"), dir.Path() / "folder"}) {
    SCOPED_TRACE(path.string());
    const ReadResult read = WithinSeconds([&] { return ReadRegularFile(path, 1 << 20, "a test file"); });
    EXPECT_FALSE(read.Ok());
    EXPECT_NE(read.error.find(path.string()), std::string::npos) << read.error;
    EXPECT_TRUE(read.error.find("not a regular file") != std::string::npos ||
                read.error.find("Is a directory") != std::string::npos)
        << read.error;
    EXPECT_TRUE(read.text.empty());
  }
}

TEST(ReadRegularFile, RefusesAFileOverTheCap) {
  ScratchDir dir;
  WriteFile(dir.Path() / "big", std::string(101, 'x'));
  WriteFile(dir.Path() / "exact", std::string(100, 'x'));
  const ReadResult big = ReadRegularFile(dir.Path() / "big", 100, "a test file");
  EXPECT_FALSE(big.Ok());
  EXPECT_NE(big.error.find("larger than 100 bytes; it is not a test file"), std::string::npos) << big.error;
  EXPECT_TRUE(ReadRegularFile(dir.Path() / "exact", 100, "a test file").Ok());
}

TEST(ReadRegularFile, AMissingFileNamesThePathAndTheReason) {
  const ReadResult read = ReadRegularFile("/nonexistent-skyeditor-dir/x", 100, "a test file");
  EXPECT_FALSE(read.Ok());
  EXPECT_EQ(read.error, "cannot open /nonexistent-skyeditor-dir/x: No such file or directory");
}

TEST(LoadPresetFile, ALinkToDevZeroIsRefusedWithoutReading) {
  ScratchDir dir;
  std::filesystem::create_symlink("/dev/zero", dir.Path() / "zero.json");
  const ReadResult outcome = WithinSeconds([&] {
    const LoadResult loaded = LoadPresetFile(dir.Path() / "zero.json");
    return ReadResult{{},
                      loaded.Ok() || loaded.diagnostics.empty() ? "loaded" : loaded.diagnostics[0].message};
  });
  EXPECT_NE(outcome.error.find("not a regular file"), std::string::npos) << outcome.error;
}

}  // namespace
}  // namespace sky::presets
