// Golden-image comparison; see golden_image.h. stb's functions are static to this file so the test
// binaries can also link the application's own image code.
#include "tests/support/golden_image.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace sky::testing {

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
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  Rgba8Image diff{image.width, image.height, std::vector<std::uint8_t>(pixels * 4, 255)};
  double sum = 0.0;
  std::size_t failing = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int pixel_max = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(image.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c]));
      sum += d;
      pixel_max = std::max(pixel_max, d);
      diff.pixels[p * 4 + c] = static_cast<std::uint8_t>(std::min(255, d * 4));
    }
    result.max_difference = std::max(result.max_difference, pixel_max);
    if (pixel_max > tolerance.pixel_threshold) {
      ++failing;
      diff.pixels[p * 4 + 0] = 255;
      diff.pixels[p * 4 + 1] = 0;
      diff.pixels[p * 4 + 2] = 255;
    }
  }
  result.mean_difference = sum / (3.0 * pixels);
  result.failing_fraction = double(failing) / pixels;
  result.ok = result.mean_difference <= tolerance.max_mean_difference &&
              result.failing_fraction <= tolerance.max_failing_fraction &&
              result.max_difference <= tolerance.max_difference;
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
  WritePng(diff_path, diff);
  result.message = golden.string() + ": " + figures + "; wrote " + actual_path.string() + " and " +
                   diff_path.string() + " (SKY_UPDATE_GOLDEN=1 accepts the new image)";
  return result;
}

}  // namespace sky::testing
