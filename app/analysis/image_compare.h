// Image comparison for render tests: per-pixel relative error of linear RGB against an approved image,
// with a floor for dark pixels, summarised as mean, median, 99th percentile, maximum and failing fraction,
// checked against tolerances; and a false-colour picture of the error. Pure (no GL, no files).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace sky::app {

// Channel c of a pixel has the error |actual_c - expected_c| / max(|expected_c|, floor): relative where
// the approved image is brighter than `floor`, absolute in units of `floor` where it is darker. A floor
// at or above every value (255 for 8-bit images) makes every error absolute.
struct CompareTolerance {
  double floor = 1e-3;                 // in the images' units (radiance per unit sun irradiance)
  double pixel_threshold = 0.05;       // a pixel fails when its error (largest channel) exceeds this
  double max_failing_fraction = 1e-3;  // of all pixels
  double max_median = 2e-3;            // of the pixel errors
  double max_p99 = 2e-2;
  double max_mean = std::numeric_limits<double>::infinity();   // of the channel errors
  double max_error = std::numeric_limits<double>::infinity();  // largest channel error
};

struct CompareStats {
  int width = 0;
  int height = 0;
  double mean = 0.0;    // mean channel error over all pixels and RGB channels
  double median = 0.0;  // pixel error (largest of its channels), nearest rank
  double p99 = 0.0;     // pixel error, nearest rank: at least 99 % of the pixels are at or below it
  double max = 0.0;     // largest channel error
  double failing_fraction = 0.0;
  std::size_t failing_pixels = 0;
  double pixel_threshold = 0.0;  // the threshold `failing_*` counted against
};

// `actual` and `expected`: width * height RGBA values each (alpha ignored), row 0 at the top. A non-finite
// value in either gives that channel an infinite error. Sizes must match (checked by the caller).
CompareStats CompareImages(std::span<const float> actual, std::span<const float> expected, int width,
                           int height, double floor, double pixel_threshold);

// The limits of `tolerance` that `stats` exceeds, each as "p99 6.1 % > 2 %"; empty when it passes.
std::vector<std::string> ExceededLimits(const CompareStats& stats, const CompareTolerance& tolerance);

// "median 0.012 %, p99 0.081 %, max 1.2 %, mean 0.02 %, failing 0.000 % (error > 5 %)".
std::string FormatStats(const CompareStats& stats);

// A false-colour picture of the error, RGBA8: black where the error is below 1e-4, then blue, cyan, green
// and yellow on a log scale up to `pixel_threshold`; magenta where the pixel fails.
std::vector<std::uint8_t> FalseColourDiff(std::span<const float> actual, std::span<const float> expected,
                                          int width, int height, double floor, double pixel_threshold);

// RGBA8 -> RGBA float with the same values (0..255), for comparing 8-bit images with floor 255.
std::vector<float> ToFloat(std::span<const std::uint8_t> rgba8);

}  // namespace sky::app
