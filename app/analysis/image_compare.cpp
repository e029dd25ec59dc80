// Image comparison statistics and the false-colour diff; see image_compare.h.
#include "app/analysis/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sky::app {
namespace {

double ChannelError(float actual, float expected, double floor) {
  if (!std::isfinite(actual) || !std::isfinite(expected)) return std::numeric_limits<double>::infinity();
  const double a = actual;
  const double e = expected;
  return std::abs(a - e) / std::max(std::abs(e), floor);
}

double PixelError(std::span<const float> actual, std::span<const float> expected, std::size_t p,
                  double floor) {
  double error = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    error = std::max(error, ChannelError(actual[p * 4 + c], expected[p * 4 + c], floor));
  }
  return error;
}

// Nearest rank: the smallest value with at least `fraction` of the values at or below it.
double NearestRank(std::vector<double>& values, double fraction) {
  if (values.empty()) return 0.0;
  const double rank = std::ceil(fraction * static_cast<double>(values.size()));
  const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, double(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

std::string Percent(double value) {
  if (std::isinf(value)) return "inf";
  char text[32];
  std::snprintf(text, sizeof text, value < 0.01 ? "%.3f %%" : "%.2f %%", 100.0 * value);
  return text;
}

}  // namespace

CompareStats CompareImages(std::span<const float> actual, std::span<const float> expected, int width,
                           int height, double floor, double pixel_threshold) {
  CompareStats stats;
  stats.width = width;
  stats.height = height;
  stats.pixel_threshold = pixel_threshold;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (pixels == 0 || actual.size() < pixels * 4 || expected.size() < pixels * 4) return stats;
  std::vector<double> errors(pixels);
  double sum = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    double pixel = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      const double error = ChannelError(actual[p * 4 + c], expected[p * 4 + c], floor);
      sum += error;
      pixel = std::max(pixel, error);
    }
    errors[p] = pixel;
    stats.max = std::max(stats.max, pixel);
    if (pixel > pixel_threshold) ++stats.failing_pixels;
  }
  stats.mean = sum / (3.0 * static_cast<double>(pixels));
  stats.failing_fraction = static_cast<double>(stats.failing_pixels) / static_cast<double>(pixels);
  stats.p99 = NearestRank(errors, 0.99);
  stats.median = NearestRank(errors, 0.5);
  return stats;
}

std::vector<std::string> ExceededLimits(const CompareStats& stats, const CompareTolerance& tolerance) {
  std::vector<std::string> exceeded;
  const auto check = [&](const char* name, double value, double limit) {
    if (!(value <= limit))
      exceeded.push_back(std::string(name) + " " + Percent(value) + " > " + Percent(limit));
  };
  check("median", stats.median, tolerance.max_median);
  check("p99", stats.p99, tolerance.max_p99);
  check("max", stats.max, tolerance.max_error);
  check("mean", stats.mean, tolerance.max_mean);
  check("failing", stats.failing_fraction, tolerance.max_failing_fraction);
  return exceeded;
}

std::string FormatStats(const CompareStats& stats) {
  return "median " + Percent(stats.median) + ", p99 " + Percent(stats.p99) + ", max " + Percent(stats.max) +
         ", mean " + Percent(stats.mean) + ", failing " + Percent(stats.failing_fraction) + " (error > " +
         Percent(stats.pixel_threshold) + ")";
}

std::vector<std::uint8_t> FalseColourDiff(std::span<const float> actual, std::span<const float> expected,
                                          int width, int height, double floor, double pixel_threshold) {
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<std::uint8_t> diff(pixels * 4, 255);
  if (actual.size() < pixels * 4 || expected.size() < pixels * 4) return diff;
  // Stops of the ramp from 1e-4 (black) to the threshold (yellow), on log10 of the error.
  constexpr float kStops[5][3] = {{0, 0, 0}, {0, 0, 200}, {0, 200, 255}, {0, 220, 0}, {255, 255, 0}};
  const double low = std::log10(1e-4);
  const double high = std::log10(std::max(pixel_threshold, 2e-4));
  for (std::size_t p = 0; p < pixels; ++p) {
    const double error = PixelError(actual, expected, p, floor);
    std::uint8_t* out = &diff[p * 4];
    if (error > pixel_threshold) {
      out[0] = 255, out[1] = 0, out[2] = 255;
      continue;
    }
    const double u = error <= 0.0 ? 0.0 : std::clamp((std::log10(error) - low) / (high - low), 0.0, 1.0);
    const double position = u * 4.0;
    const int stop = std::min(3, static_cast<int>(position));
    const double t = position - stop;
    for (int c = 0; c < 3; ++c) {
      out[c] = static_cast<std::uint8_t>(
          std::lround(kStops[stop][c] + t * (kStops[stop + 1][c] - kStops[stop][c])));
    }
  }
  return diff;
}

std::vector<float> ToFloat(std::span<const std::uint8_t> rgba8) {
  return std::vector<float>(rgba8.begin(), rgba8.end());
}

}  // namespace sky::app
