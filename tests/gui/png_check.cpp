// png_check FILE WIDTH HEIGHT [--like REFERENCE | --in REFERENCE X Y | --colour R G B MIN MAX]: exits 0
// when FILE is a PNG of that size whose pixels are not all the same (a blank or failed render is uniform)
// and, with --like, that matches REFERENCE (another PNG of the same size: mean channel difference at most
// a quarter step, at most 0.1 % of the pixels more than 4 steps off in any channel, as the golden images,
// through the same comparison); with --in, that matches REFERENCE's WIDTH x HEIGHT region whose top-left
// pixel is (X, Y) the same way (a capture against the window it was framed in); with --colour, that the
// fraction of its pixels exactly (R, G, B) lies in [MIN, MAX]; with --part X0 X1 REFERENCE X Y, as --in
// but only FILE's columns [X0, X1) against the same columns of the region (one half of a split view);
// otherwise prints why and exits 1.
#include <algorithm>
#include <cstdint>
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
  const bool like = argc == 6 && std::strcmp(argv[4], "--like") == 0;
  const bool in = argc == 8 && std::strcmp(argv[4], "--in") == 0;
  const bool colour = argc == 10 && std::strcmp(argv[4], "--colour") == 0;
  const bool part = argc == 10 && std::strcmp(argv[4], "--part") == 0;
  if (argc != 4 && !like && !in && !colour && !part) {
    std::fprintf(stderr,
                 "usage: png_check FILE WIDTH HEIGHT [--like REFERENCE | --in REFERENCE X Y | --colour R G B "
                 "MIN MAX | --part X0 X1 REFERENCE X Y]\n");
    return 2;
  }
  sky::testing::Rgba8Image image;
  if (!Read(argv[1], &image)) return 1;
  int width = std::atoi(argv[2]);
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
  if (colour) {
    const int rgb[3] = {std::atoi(argv[5]), std::atoi(argv[6]), std::atoi(argv[7])};
    std::size_t count = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
      count += image.pixels[i] == rgb[0] && image.pixels[i + 1] == rgb[1] && image.pixels[i + 2] == rgb[2];
    }
    const double fraction = static_cast<double>(count) / static_cast<double>(image.pixels.size() / 4);
    const double min = std::atof(argv[8]);
    const double max = std::atof(argv[9]);
    std::printf("png_check: %s: %.5f of the pixels are (%d, %d, %d), expected [%g, %g]\n", argv[1], fraction,
                rgb[0], rgb[1], rgb[2], min, max);
    return fraction >= min && fraction <= max ? 0 : 1;
  }

  // --part: the reference and its place follow the columns.
  const char* reference_path = part ? argv[7] : argv[5];
  sky::testing::Rgba8Image reference;
  if (!Read(reference_path, &reference)) return 1;
  if (in || part) {  // REFERENCE's region at (X, Y), the size of FILE
    const int x0 = std::atoi(argv[part ? 8 : 6]);
    const int y0 = std::atoi(argv[part ? 9 : 7]);
    if (x0 < 0 || y0 < 0 || x0 + width > reference.width || y0 + height > reference.height) {
      std::printf("png_check: %s: a %dx%d region at (%d, %d) is outside %s (%dx%d)\n", argv[1], width, height,
                  x0, y0, reference_path, reference.width, reference.height);
      return 1;
    }
    std::vector<std::uint8_t> region(static_cast<std::size_t>(width) * height * 4);
    for (int y = 0; y < height; ++y) {
      const std::size_t from = (static_cast<std::size_t>(y0 + y) * reference.width + x0) * 4;
      std::copy_n(reference.pixels.begin() + static_cast<std::ptrdiff_t>(from),
                  static_cast<std::size_t>(width) * 4,
                  region.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * width * 4));
    }
    reference.pixels = std::move(region);
    reference.width = width;
    reference.height = height;
  }
  if (part) {  // the columns [X0, X1) of both
    const int c0 = std::atoi(argv[5]);
    const int c1 = std::atoi(argv[6]);
    if (c0 < 0 || c1 <= c0 || c1 > width) {
      std::printf("png_check: columns [%d, %d) are not inside %s\n", c0, c1, argv[1]);
      return 1;
    }
    const auto columns = [&](const std::vector<std::uint8_t>& pixels) {
      std::vector<std::uint8_t> out(static_cast<std::size_t>(c1 - c0) * height * 4);
      for (int y = 0; y < height; ++y) {
        std::copy_n(
            pixels.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(y) * width + c0) * 4),
            static_cast<std::size_t>(c1 - c0) * 4,
            out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * (c1 - c0) * 4));
      }
      return out;
    };
    image.pixels = columns(image.pixels);
    reference.pixels = columns(reference.pixels);
    image.width = reference.width = c1 - c0;
    width = c1 - c0;
  }
  if (reference.width != width || reference.height != height) {
    std::printf("png_check: %s: %dx%d, the reference %s is %dx%d\n", argv[1], width, height, reference_path,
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
  std::printf("png_check: %s against %s: mean difference %.3f steps, %.4f of the pixels over 4 steps\n",
              argv[1], reference_path, 255.0 * stats.mean, stats.failing_fraction);
  for (const std::string& limit : exceeded) std::printf("png_check: exceeded: %s\n", limit.c_str());
  return exceeded.empty() ? 0 : 1;
}
