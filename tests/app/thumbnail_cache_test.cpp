// The preset browser's thumbnail cache: where it lives, what names a file, reading one back.
#include "app/editor/thumbnail_cache.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

#include "app/io/image_io.h"
#include "presets/atomic_file.h"

namespace sky::app {
namespace {

// Sets an environment variable for one test and puts the old value back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(ThumbnailCache, LivesUnderXdgCacheHomeElseHomeCache) {
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/c");
    EXPECT_EQ(ThumbnailDirectory(), std::filesystem::path("/tmp/c/skyeditor/thumbnails"));
  }
  ScopedEnv home("HOME", "/home/artist");
  {
    ScopedEnv relative("XDG_CACHE_HOME", "relative");  // not absolute: ignored, as the XDG spec says
    EXPECT_EQ(ThumbnailDirectory(), std::filesystem::path("/home/artist/.cache/skyeditor/thumbnails"));
  }
  ScopedEnv unset("XDG_CACHE_HOME", nullptr);
  EXPECT_EQ(ThumbnailDirectory(), std::filesystem::path("/home/artist/.cache/skyeditor/thumbnails"));
  ScopedEnv no_home("HOME", nullptr);
  EXPECT_TRUE(ThumbnailDirectory().empty());
}

TEST(ThumbnailCache, TheNameFollowsTheSceneNotItsNameOrDescription) {
  presets::Preset a;
  presets::Preset b = a;
  b.name = "Other";
  b.description = "words";
  const std::string name = ThumbnailFileName(a, 160, 90);
  EXPECT_EQ(name.size(), 16u + std::string("-160x90.png").size());
  EXPECT_EQ(name.substr(16), "-160x90.png");
  EXPECT_EQ(ThumbnailFileName(b, 160, 90), name);
  b.scene.atmosphere.mie.g = 0.5;
  EXPECT_NE(ThumbnailFileName(b, 160, 90).substr(0, 16), name.substr(0, 16));
  EXPECT_NE(ThumbnailFileName(a, 80, 45), name);
}

TEST(ThumbnailCache, ReadsBackAPngAndRefusesOtherFiles) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "skyeditor-thumbnail-test";
  std::filesystem::create_directories(folder);
  std::vector<std::uint8_t> rgba(4 * 3 * 2);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 9);
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  const EncodedImage png = EncodePng(rgba, 3, 2);
  ASSERT_TRUE(png.Ok());
  ASSERT_TRUE(presets::WriteFileAtomically(folder / "t.png", png.bytes).Ok());
  const Thumbnail read = ReadThumbnail(folder / "t.png");
  EXPECT_EQ(read.error, "");
  EXPECT_EQ(read.width, 3);
  EXPECT_EQ(read.height, 2);
  EXPECT_EQ(read.rgba, rgba);
  ASSERT_TRUE(presets::WriteFileAtomically(folder / "bad.png", "not a png").Ok());
  EXPECT_NE(ReadThumbnail(folder / "bad.png").error, "");
  EXPECT_NE(ReadThumbnail(folder / "missing.png").error, "");
  EXPECT_NE(ReadThumbnail(folder).error, "");  // a directory
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace sky::app
