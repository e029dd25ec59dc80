// Golden-image comparison through the render tests' comparison (app/analysis/image_compare.h); see
// golden_image.h. stb's functions are static to this file so the test
// binaries can also link the application's own image code.
#include "tests/support/golden_image.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <limits>

#include "app/analysis/image_compare.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace sky::testing {

app::CompareTolerance ToCompareTolerance(const GoldenTolerance& tolerance) {
  app::CompareTolerance limits;
  limits.floor = 255.0;
  limits.pixel_threshold = tolerance.pixel_threshold / 255.0;
  limits.max_failing_fraction = tolerance.max_failing_fraction;
  limits.max_mean = tolerance.max_mean_difference / 255.0;
  limits.max_error = tolerance.max_difference / 255.0;
  limits.max_median = std::numeric_limits<double>::infinity();
  limits.max_p99 = std::numeric_limits<double>::infinity();
  return limits;
}

bool WritePng(const std::filesystem::path& path, const Rgba8Image& image) {
  return stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), image.width * 4) != 0;
}

bool ReadPng(const std::filesystem::path& path, Rgba8Image* image) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return false;
  image->width = w;
  image->height = h;
  image->pixels.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

GoldenResult CompareWithGolden(const Rgba8Image& image, const std::filesystem::path& golden,
                               const std::filesystem::path& diff_dir, const GoldenTolerance& tolerance) {
  GoldenResult result;
  const char* update = std::getenv("SKY_UPDATE_GOLDEN");
  if (update && std::strcmp(update, "0") != 0 && *update) {
    std::filesystem::create_directories(golden.parent_path());
    result.ok = WritePng(golden, image);
    result.updated = result.ok;
    result.message = result.ok ? "updated " + golden.string() : "cannot write " + golden.string();
    return result;
  }
  Rgba8Image expected;
  if (!ReadPng(golden, &expected)) {
    result.message = "cannot read golden image " + golden.string() + " (run with SKY_UPDATE_GOLDEN=1 to create it)";
    return result;
  }
  if (expected.width != image.width || expected.height != image.height) {
    result.message = "size " + std::to_string(image.width) + "x" + std::to_string(image.height) + " differs from " +
                     golden.string() + " (" + std::to_string(expected.width) + "x" + std::to_string(expected.height) + ")";
    return result;
  }
  // The statistics are app/analysis/image_compare.h's, with a floor of 255: errors are 8-bit steps / 255.
  const std::vector<float> actual = app::ToFloat(image.pixels);
  const std::vector<float> approved = app::ToFloat(expected.pixels);
  const app::CompareTolerance limits = ToCompareTolerance(tolerance);
  const app::CompareStats stats =
      app::CompareImages(actual, approved, image.width, image.height, limits.floor, limits.pixel_threshold);
  result.mean_difference = stats.mean * 255.0;
  result.max_difference = static_cast<int>(std::lround(stats.max * 255.0));
  result.failing_fraction = stats.failing_fraction;
  result.ok = app::ExceededLimits(stats, limits).empty();
  const std::string figures = "mean difference " + std::to_string(result.mean_difference) + " (max " +
                              std::to_string(tolerance.max_mean_difference) + "), largest " +
                              std::to_string(result.max_difference) + " (max " +
                              std::to_string(tolerance.max_difference) + "), failing pixels " +
                              std::to_string(100.0 * result.failing_fraction) + "% (max " +
                              std::to_string(100.0 * tolerance.max_failing_fraction) + "%)";
  if (result.ok) {
    result.message = figures;
    return result;
  }
  std::filesystem::create_directories(diff_dir);
  const std::string stem = golden.stem().string();
  const auto actual_path = diff_dir / (stem + ".actual.png");
  const auto diff_path = diff_dir / (stem + ".diff.png");
  WritePng(actual_path, image);
  WritePng(diff_path, Rgba8Image{image.width, image.height,
                                 app::FalseColourDiff(actual, approved, image.width, image.height, limits.floor,
                                                      limits.pixel_threshold)});
  result.message = golden.string() + ": " + figures + "; wrote " + actual_path.string() + " and " +
                   diff_path.string() + " (SKY_UPDATE_GOLDEN=1 accepts the new image)";
  return result;
}

}  // namespace sky::testing
