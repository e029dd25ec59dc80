// The recent-files list: read only from a regular file of bounded size (a FIFO or a link to
// /dev/zero gives an empty list at once), and a path that is not UTF-8 never throws.
#include "app/editor/config_store.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>

namespace sky::app {
namespace {

class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "skyeditor-recent-test-XXXXXX").string();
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

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RecentFiles, AFifoOrALinkToDevZeroGivesAnEmptyListWithoutBlocking) {
  ScratchFolder dir;
  const std::filesystem::path fifo = dir.Path() / "fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink("/dev/zero", dir.Path() / "zero.json");
  for (const std::filesystem::path& path : {fifo, dir.Path() / "zero.json"}) {
    auto future = std::async(std::launch::async, [&] { return RecentFiles(path).paths().size(); });
    ASSERT_EQ(future.wait_for(std::chrono::seconds(5)), std::future_status::ready) << path << " blocked";
    EXPECT_EQ(future.get(), 0u) << path;
  }
}

TEST(RecentFiles, APathThatIsNotUtf8IsKeptInMemoryButNotWritten) {
  ScratchFolder dir;
  const std::filesystem::path file = dir.Path() / "recent.json";
  RecentFiles recent(file);
  EXPECT_EQ(recent.Add("/presets/good.json"), "");
  std::string error;
  EXPECT_NO_THROW(error = recent.Add("/presets/lat\xe9.json"));
  EXPECT_EQ(error, "");
  ASSERT_EQ(recent.paths().size(), 2u);
  EXPECT_EQ(recent.paths()[0], "/presets/lat\xe9.json");
  const std::string written = Read(file);
  EXPECT_NE(written.find("/presets/good.json"), std::string::npos) << written;
  EXPECT_EQ(written.find("lat"), std::string::npos) << written;
  EXPECT_EQ(RecentFiles(file).paths(), std::vector<std::string>{"/presets/good.json"});
}

TEST(RecentFiles, ReadsBackWhatItWrote) {
  ScratchFolder dir;
  const std::filesystem::path file = dir.Path() / "sub" / "recent.json";
  RecentFiles recent(file);
  for (int i = 0; i < 12; ++i) recent.Add("/p/" + std::to_string(i) + ".json");
  const RecentFiles reread(file);
  ASSERT_EQ(reread.paths().size(), kMaxRecentFiles);
  EXPECT_EQ(reread.paths().front(), "/p/11.json");
}

}  // namespace
}  // namespace sky::app

namespace sky::app {
namespace {

TEST(OpenSections, RoundTripAndBadFilesGiveTheDefaults) {
  ScratchFolder folder;
  const std::filesystem::path file = folder.Path() / "sub" / "inspector.json";
  EXPECT_FALSE(ReadOpenSections(file));  // missing
  EXPECT_EQ(WriteOpenSections(file, {"mie", "sun"}), "");
  EXPECT_EQ(ReadOpenSections(file), (std::set<std::string>{"mie", "sun"}));
  std::ofstream(file) << R"({"open_sections": ["mie", "nonsense", 3]})";
  EXPECT_EQ(ReadOpenSections(file), (std::set<std::string>{"mie"}));  // unknown names dropped
  std::ofstream(file) << R"({"open_sections": 5})";
  EXPECT_FALSE(ReadOpenSections(file));
  std::ofstream(file) << "[";
  EXPECT_FALSE(ReadOpenSections(file));
  EXPECT_FALSE(ReadOpenSections(folder.Path()));  // a directory
  EXPECT_EQ(ReadOpenSections({}), std::nullopt);
}

}  // namespace
}  // namespace sky::app
