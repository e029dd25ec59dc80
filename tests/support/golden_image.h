// Golden-image comparison for render tests: tolerances on mean and maximum channel difference and
// on the fraction of failing pixels; SKY_UPDATE_GOLDEN=1 rewrites the golden file; a failure writes
// a diff image beside the test's output so a person can see what changed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/analysis/image_compare.h"

namespace sky::testing {

struct Rgba8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA, row 0 at the top
};

struct GoldenTolerance {
  double max_mean_difference = 1.0;      // mean |a - b| over RGB channels, in 8-bit steps
  int pixel_threshold = 8;               // a pixel fails when any RGB channel differs by more
  double max_failing_fraction = 0.002;   // of all pixels
  int max_difference = 64;               // no channel may differ by more
};

struct GoldenResult {
  bool ok = false;
  bool updated = false;  // SKY_UPDATE_GOLDEN was set and the golden file was (re)written
  double mean_difference = 0.0;
  int max_difference = 0;
  double failing_fraction = 0.0;
  std::string message;  // what failed, with the figures and the diff image's path
};

// Compares `image` with the PNG at `golden` through app/analysis/image_compare.h (the comparison `skyeditor
// test` uses), with errors in 8-bit steps (a floor of 255). On failure writes `diff_dir`/NAME.actual.png and
// NAME.diff.png (app::FalseColourDiff: the error on a log scale, failing pixels in magenta).
GoldenResult CompareWithGolden(const Rgba8Image& image, const std::filesystem::path& golden,
                               const std::filesystem::path& diff_dir, const GoldenTolerance& tolerance = {});

// `tolerance` as app/analysis/image_compare.h's limits on errors of steps / 255 (median and p99 unlimited).
app::CompareTolerance ToCompareTolerance(const GoldenTolerance& tolerance);

bool WritePng(const std::filesystem::path& path, const Rgba8Image& image);
bool ReadPng(const std::filesystem::path& path, Rgba8Image* image);

}  // namespace sky::testing
