// The render-test comparison (app/analysis/image_compare.h): each statistic on images built so its value is
// known, the floor for dark pixels, the 8-bit golden semantics through a floor of 255, the false-colour diff.
#include "app/analysis/image_compare.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace sky::app {
namespace {

std::vector<float> Uniform(int pixels, float value) {
  std::vector<float> rgba(static_cast<std::size_t>(pixels) * 4, value);
  for (std::size_t p = 3; p < rgba.size(); p += 4) rgba[p] = 1.0f;
  return rgba;
}

TEST(CompareImages, EqualImagesHaveNoError) {
  const std::vector<float> image = Uniform(12, 0.3f);
  const CompareStats stats = CompareImages(image, image, 4, 3, 1e-3, 0.05);
  EXPECT_EQ(stats.mean, 0.0);
  EXPECT_EQ(stats.median, 0.0);
  EXPECT_EQ(stats.p99, 0.0);
  EXPECT_EQ(stats.max, 0.0);
  EXPECT_EQ(stats.failing_pixels, 0u);
  EXPECT_TRUE(ExceededLimits(stats, CompareTolerance{}).empty());
}

// 100 pixels: pixel p is off by p/1000 relative in its green channel only.
TEST(CompareImages, RankStatisticsOfARamp) {
  const std::vector<float> expected = Uniform(100, 2.0f);
  std::vector<float> actual = expected;
  for (int p = 0; p < 100; ++p) actual[static_cast<std::size_t>(p) * 4 + 1] = 2.0f * (1.0f + 0.001f * p);
  const CompareStats stats = CompareImages(actual, expected, 10, 10, 1e-3, 0.0905);
  EXPECT_NEAR(stats.median, 0.049, 1e-6);  // rank 50 of 0, 0.001, ..., 0.099
  EXPECT_NEAR(stats.p99, 0.098, 1e-6);     // rank 99
  EXPECT_NEAR(stats.max, 0.099, 1e-6);
  EXPECT_NEAR(stats.mean, 0.0495 / 3.0, 1e-6);  // one channel of three
  EXPECT_EQ(stats.failing_pixels, 9u);          // 0.091 .. 0.099
  EXPECT_NEAR(stats.failing_fraction, 0.09, 1e-12);

  CompareTolerance tolerance;
  tolerance.max_median = 0.05;
  tolerance.max_p99 = 0.1;
  tolerance.max_failing_fraction = 0.1;
  EXPECT_TRUE(ExceededLimits(stats, tolerance).empty());
  tolerance.max_p99 = 0.09;
  tolerance.max_failing_fraction = 0.05;
  const std::vector<std::string> exceeded = ExceededLimits(stats, tolerance);
  ASSERT_EQ(exceeded.size(), 2u);
  EXPECT_EQ(exceeded[0], "p99 9.80 % > 9.00 %");
  EXPECT_EQ(exceeded[1], "failing 9.00 % > 5.00 %");
}

// Below the floor the error is absolute in units of the floor: a black pixel that becomes 1e-4 is off by
// 0.1 with a floor of 1e-3, not infinitely.
TEST(CompareImages, FloorBoundsTheErrorOfDarkPixels) {
  const std::vector<float> expected = Uniform(1, 0.0f);
  const std::vector<float> actual = Uniform(1, 1e-4f);
  EXPECT_NEAR(CompareImages(actual, expected, 1, 1, 1e-3, 0.05).max, 0.1, 1e-6);
  EXPECT_NEAR(CompareImages(actual, expected, 1, 1, 1e-2, 0.05).max, 0.01, 1e-6);
  // Above the floor the error is relative to the approved value.
  EXPECT_NEAR(CompareImages(Uniform(1, 11.0f), Uniform(1, 10.0f), 1, 1, 1e-3, 0.05).max, 0.1, 1e-6);
}

TEST(CompareImages, NonFiniteValuesFail) {
  std::vector<float> actual = Uniform(4, 1.0f);
  actual[2] = std::numeric_limits<float>::quiet_NaN();
  const CompareStats stats = CompareImages(actual, Uniform(4, 1.0f), 2, 2, 1e-3, 0.05);
  EXPECT_TRUE(std::isinf(stats.max));
  EXPECT_EQ(stats.failing_pixels, 1u);
  EXPECT_FALSE(ExceededLimits(stats, CompareTolerance{}).empty());
}

// The golden tests' tolerance in 8-bit steps (tests/renderer/golden_test.cpp) through a floor of 255:
// errors are then steps / 255.
TEST(CompareImages, EightBitStepsWithAFloorOf255) {
  std::vector<std::uint8_t> expected(1000 * 4, 100);
  std::vector<std::uint8_t> actual = expected;
  actual[0] = 104;  // 4 steps: not failing (threshold: more than 4)
  actual[4] = 105;  // 5 steps: failing
  actual[8] = 30;   // 70 steps: over the largest allowed difference
  const CompareStats stats = CompareImages(ToFloat(actual), ToFloat(expected), 1000, 1, 255.0, 4.0 / 255.0);
  EXPECT_EQ(stats.failing_pixels, 2u);
  EXPECT_NEAR(stats.max * 255.0, 70.0, 1e-9);
  EXPECT_NEAR(stats.mean * 255.0 * 3000.0, 79.0, 1e-6);
  CompareTolerance tolerance;
  tolerance.floor = 255.0;
  tolerance.pixel_threshold = 4.0 / 255.0;
  tolerance.max_failing_fraction = 0.001;
  tolerance.max_mean = 0.25 / 255.0;
  tolerance.max_error = 64.0 / 255.0;
  tolerance.max_median = tolerance.max_p99 = std::numeric_limits<double>::infinity();
  const std::vector<std::string> exceeded = ExceededLimits(stats, tolerance);
  ASSERT_EQ(exceeded.size(), 2u);
  EXPECT_EQ(exceeded[0].rfind("max ", 0), 0u) << exceeded[0];
  EXPECT_EQ(exceeded[1].rfind("failing ", 0), 0u) << exceeded[1];
}

TEST(FormatStats, NamesEveryFigure) {
  CompareStats stats;
  stats.median = 1.2e-4;
  stats.p99 = 0.0081;
  stats.max = 0.25;
  stats.pixel_threshold = 0.05;
  EXPECT_EQ(FormatStats(stats),
            "median 0.012 %, p99 0.810 %, max 25.00 %, mean 0.000 %, failing 0.000 % (error > 5.00 %)");
}

TEST(FalseColourDiff, BlackWhereEqualMagentaWhereFailingRampBetween) {
  const std::vector<float> expected = Uniform(3, 1.0f);
  std::vector<float> actual = expected;
  actual[4] = 1.01f;  // pixel 1: 1 %, under the 5 % threshold
  actual[8] = 1.5f;   // pixel 2: 50 %, failing
  const std::vector<std::uint8_t> diff = FalseColourDiff(actual, expected, 3, 1, 1e-3, 0.05);
  ASSERT_EQ(diff.size(), 12u);
  const auto pixel = [&](std::size_t p) {
    return std::array<int, 4>{diff[p * 4], diff[p * 4 + 1], diff[p * 4 + 2], diff[p * 4 + 3]};
  };
  EXPECT_EQ(pixel(0), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_GT(int(diff[5]) + int(diff[6]), 0);  // lit, not magenta
  EXPECT_FALSE(diff[4] == 255 && diff[5] == 0 && diff[6] == 255);
  EXPECT_EQ(pixel(2), (std::array<int, 4>{255, 0, 255, 255}));
}

}  // namespace
}  // namespace sky::app
