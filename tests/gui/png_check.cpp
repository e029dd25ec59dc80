// png_check FILE WIDTH HEIGHT [--like REFERENCE]: exits 0 when FILE is a PNG of that size whose pixels are
// not all the same (a blank or failed render is uniform) and, with --like, that matches REFERENCE (another
// PNG of the same size: mean channel difference at most a quarter step, at most 0.1 % of the pixels more
// than 4 steps off in any channel, as the golden images, through the same comparison); otherwise prints why
// and exits 1.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app/analysis/image_compare.h"
#include "tests/support/golden_image.h"

namespace {

bool Read(const char* path, sky::testing::Rgba8Image* image) {
  if (sky::testing::ReadPng(path, image)) return true;
  std::printf("png_check: %s: not a readable PNG\n", path);
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && !(argc == 6 && std::strcmp(argv[4], "--like") == 0)) {
    std::fprintf(stderr, "usage: png_check FILE WIDTH HEIGHT [--like REFERENCE]\n");
    return 2;
  }
  sky::testing::Rgba8Image image;
  if (!Read(argv[1], &image)) return 1;
  const int width = std::atoi(argv[2]);
  const int height = std::atoi(argv[3]);
  if (image.width != width || image.height != height) {
    std::printf("png_check: %s: %dx%d, expected %dx%d\n", argv[1], image.width, image.height, width, height);
    return 1;
  }
  int distinct_min[3] = {255, 255, 255};
  int distinct_max[3] = {0, 0, 0};
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      distinct_min[c] = std::min<int>(distinct_min[c], image.pixels[i + c]);
      distinct_max[c] = std::max<int>(distinct_max[c], image.pixels[i + c]);
    }
  }
  const int spread = std::max({distinct_max[0] - distinct_min[0], distinct_max[1] - distinct_min[1],
                               distinct_max[2] - distinct_min[2]});
  if (spread < 16) {
    std::printf("png_check: %s: nearly uniform (channel spread %d of 255)\n", argv[1], spread);
    return 1;
  }
  std::printf("png_check: %s: %dx%d, channel spread %d\n", argv[1], width, height, spread);
  if (argc == 4) return 0;

  sky::testing::Rgba8Image reference;
  if (!Read(argv[5], &reference)) return 1;
  if (reference.width != width || reference.height != height) {
    std::printf("png_check: %s: %dx%d, the reference %s is %dx%d\n", argv[1], width, height, argv[5],
                reference.width, reference.height);
    return 1;
  }
  // The golden images' tolerance through the one comparison (app/analysis/image_compare.h), 8-bit steps /
  // 255.
  sky::testing::GoldenTolerance golden;
  golden.max_mean_difference = 0.25;
  golden.pixel_threshold = 4;
  golden.max_failing_fraction = 0.001;
  golden.max_difference = 255;
  const sky::app::CompareTolerance tolerance = sky::testing::ToCompareTolerance(golden);
  const sky::app::CompareStats stats =
      sky::app::CompareImages(sky::app::ToFloat(image.pixels), sky::app::ToFloat(reference.pixels), width, height,
                              tolerance.floor, tolerance.pixel_threshold);
  const std::vector<std::string> exceeded = sky::app::ExceededLimits(stats, tolerance);
  std::printf("png_check: %s against %s: mean difference %.3f steps, %.4f of the pixels over 4 steps\n", argv[1],
              argv[5], 255.0 * stats.mean, stats.failing_fraction);
  for (const std::string& limit : exceeded) std::printf("png_check: exceeded: %s\n", limit.c_str());
  return exceeded.empty() ? 0 : 1;
}
