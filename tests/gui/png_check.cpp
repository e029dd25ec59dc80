// png_check FILE WIDTH HEIGHT: exits 0 when FILE is a PNG of that size whose pixels are not all the
// same (a blank or failed render is uniform); otherwise prints why and exits 1.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/golden_image.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: png_check FILE WIDTH HEIGHT\n");
    return 2;
  }
  sky::testing::Rgba8Image image;
  if (!sky::testing::ReadPng(argv[1], &image)) {
    std::printf("png_check: %s: not a readable PNG\n", argv[1]);
    return 1;
  }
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
  return 0;
}
