// The golden-image comparison itself: identical passes, small noise passes, real changes fail with
// a diff image, the update mode writes the golden file.
#include "tests/support/golden_image.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

namespace sky::testing {
namespace {

Rgba8Image Gradient(int w, int h) {
  Rgba8Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * w + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = 128;
      p[3] = 255;
    }
  }
  return image;
}

class GoldenImage : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/sky-golden-XXXXXX";
    dir_ = mkdtemp(pattern);
    unsetenv("SKY_UPDATE_GOLDEN");
    ASSERT_TRUE(WritePng(dir_ / "ref.png", Gradient(64, 32)));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(GoldenImage, IdenticalPasses) {
  const GoldenResult r = CompareWithGolden(Gradient(64, 32), dir_ / "ref.png", dir_ / "diff");
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.max_difference, 0);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "diff"));
}

TEST_F(GoldenImage, DitherSizedNoisePasses) {
  Rgba8Image image = Gradient(64, 32);
  for (std::size_t i = 0; i < image.pixels.size(); i += 7) image.pixels[i] ^= 1;
  const GoldenResult r = CompareWithGolden(image, dir_ / "ref.png", dir_ / "diff");
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_LE(r.max_difference, 1);
}

TEST_F(GoldenImage, ABlockOfChangedPixelsFailsAndWritesADiff) {
  Rgba8Image image = Gradient(64, 32);
  for (int y = 10; y < 20; ++y) {
    for (int x = 10; x < 20; ++x) image.pixels[(y * 64 + x) * 4 + 2] = 0;
  }
  const GoldenResult r = CompareWithGolden(image, dir_ / "ref.png", dir_ / "diff");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.max_difference, 128);
  EXPECT_NEAR(r.failing_fraction, 100.0 / (64 * 32), 1e-12);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "diff" / "ref.diff.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "diff" / "ref.actual.png"));
  EXPECT_NE(r.message.find("ref.diff.png"), std::string::npos) << r.message;
}

TEST_F(GoldenImage, SizeMismatchAndMissingGoldenFail) {
  EXPECT_FALSE(CompareWithGolden(Gradient(32, 32), dir_ / "ref.png", dir_ / "diff").ok);
  const GoldenResult missing = CompareWithGolden(Gradient(64, 32), dir_ / "none.png", dir_ / "diff");
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.message.find("SKY_UPDATE_GOLDEN"), std::string::npos);
}

TEST_F(GoldenImage, UpdateModeWritesTheGolden) {
  setenv("SKY_UPDATE_GOLDEN", "1", 1);
  Rgba8Image image = Gradient(64, 32);
  image.pixels[0] = 7;
  const GoldenResult r = CompareWithGolden(image, dir_ / "new" / "g.png", dir_ / "diff");
  unsetenv("SKY_UPDATE_GOLDEN");
  ASSERT_TRUE(r.ok && r.updated) << r.message;
  Rgba8Image read;
  ASSERT_TRUE(ReadPng(dir_ / "new" / "g.png", &read));
  EXPECT_EQ(read.pixels, image.pixels);
}

}  // namespace
}  // namespace sky::testing
