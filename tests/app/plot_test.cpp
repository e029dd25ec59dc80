// The plot renderer: axes and tick labels, points drawn where the layout maps them, invalid data
// skipped, "no data" for empty plots, legend colours; writes plot_example.png for a person to look at.
#include "app/analysis/plot.h"

#include "app/io/image_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace sky::app {
namespace {

struct Image {
  std::vector<std::uint8_t> rgba;
  int width, height;

  const std::uint8_t* At(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
  bool Is(int x, int y, PlotColor c) const {
    const std::uint8_t* p = At(x, y);
    return p[0] == c.r && p[1] == c.g && p[2] == c.b;
  }
  bool IsDark(int x, int y) const {
    const std::uint8_t* p = At(x, y);
    return p[0] < 100 && p[1] < 100 && p[2] < 100;
  }
};

Image Render(const PlotSpec& spec) {
  return {RenderPlot(spec), std::max(spec.width, 64), std::max(spec.height, 64)};
}

int CountColor(const Image& image, PlotColor c) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += image.Is(x, y, c);
  }
  return count;
}

// Dark pixels in the central part of the data rectangle (where "no data" is written).
int DarkPixelsInCentre(const Image& image, const PlotLayout& layout) {
  const int cx = static_cast<int>(0.5 * (layout.left + layout.right));
  const int cy = static_cast<int>(0.5 * (layout.top + layout.bottom));
  int count = 0;
  for (int y = cy - 30; y < cy + 30; ++y) {
    for (int x = cx - 100; x < cx + 100; ++x) count += image.IsDark(x, y);
  }
  return count;
}

bool IsDecade(double v) { return std::abs(std::log10(v) - std::round(std::log10(v))) < 1e-12; }

TEST(PlotAxis, LogSpansWholeDecadesCoveringTheData) {
  const Axis axis = MakeAxis(0.0013, 7.2, true);
  EXPECT_TRUE(axis.log);
  EXPECT_DOUBLE_EQ(axis.min, 0.001);
  EXPECT_DOUBLE_EQ(axis.max, 10.0);
  ASSERT_EQ(axis.ticks.size(), 5u);  // four decades: no 2 and 5 subdivisions
  for (double t : axis.ticks) EXPECT_TRUE(IsDecade(t)) << t;
  EXPECT_DOUBLE_EQ(axis.ticks.front(), axis.min);
  EXPECT_DOUBLE_EQ(axis.ticks.back(), axis.max);
  EXPECT_TRUE(std::is_sorted(axis.ticks.begin(), axis.ticks.end()));
}

TEST(PlotAxis, LogShowsAtLeastOneDecadeWithSubdivisions) {
  const Axis narrow = MakeAxis(0.02, 0.05, true);
  EXPECT_DOUBLE_EQ(narrow.min, 0.01);
  EXPECT_DOUBLE_EQ(narrow.max, 0.1);
  EXPECT_EQ(narrow.ticks, (std::vector<double>{0.01, 0.02, 0.05, 0.1}));

  const Axis single = MakeAxis(1.0, 1.0, true);  // exactly a decade: still one decade shown
  EXPECT_DOUBLE_EQ(single.min, 1.0);
  EXPECT_DOUBLE_EQ(single.max, 10.0);

  const Axis exact = MakeAxis(0.001, 10.0, true);  // data on decades is not widened
  EXPECT_DOUBLE_EQ(exact.min, 0.001);
  EXPECT_DOUBLE_EQ(exact.max, 10.0);
}

TEST(PlotAxis, LinearRoundsOutwardsToANiceStep) {
  const Axis axis = MakeAxis(0.3, 0.97, false);
  EXPECT_FALSE(axis.log);
  EXPECT_LE(axis.min, 0.3);
  EXPECT_GE(axis.max, 0.97);
  ASSERT_GE(axis.ticks.size(), 3u);
  const double step = axis.ticks[1] - axis.ticks[0];
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
      << step;
  for (std::size_t i = 1; i < axis.ticks.size(); ++i)
    EXPECT_NEAR(axis.ticks[i] - axis.ticks[i - 1], step, 1e-12);
  EXPECT_DOUBLE_EQ(axis.ticks.front(), axis.min);
  EXPECT_NEAR(axis.ticks.back(), axis.max, 1e-12);
}

TEST(PlotAxis, InvalidRangesGiveDefaults) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Axis empty_log = MakeAxis(inf, -inf, true);
  EXPECT_DOUBLE_EQ(empty_log.min, 1.0);
  EXPECT_DOUBLE_EQ(empty_log.max, 10.0);
  const Axis nan_linear = MakeAxis(nan, 1.0, false);
  EXPECT_DOUBLE_EQ(nan_linear.min, 0.0);
  EXPECT_DOUBLE_EQ(nan_linear.max, 1.0);
  const Axis negative_log = MakeAxis(-5.0, -1.0, true);
  EXPECT_DOUBLE_EQ(negative_log.min, 1.0);
  EXPECT_FALSE(negative_log.ticks.empty());
}

TEST(PlotAxis, FractionIsLogarithmicOnLogAxes) {
  const Axis axis = MakeAxis(0.001, 10.0, true);
  EXPECT_DOUBLE_EQ(AxisFraction(axis, 0.001), 0.0);
  EXPECT_DOUBLE_EQ(AxisFraction(axis, 10.0), 1.0);
  EXPECT_NEAR(AxisFraction(axis, 0.1), 0.5, 1e-12);
}

TEST(PlotLabels, TickLabels) {
  EXPECT_EQ(TickLabel(0.01, true), "1%");
  EXPECT_EQ(TickLabel(0.001, true), "0.1%");
  EXPECT_EQ(TickLabel(0.0005, true), "0.05%");
  EXPECT_EQ(TickLabel(0.5, true), "50%");
  EXPECT_EQ(TickLabel(1, true), "100%");
  // Plain decimals from 1e-4 up to below 1e5, exponent form outside: 1000 -> "1000", 1e6 -> "1e6".
  EXPECT_EQ(TickLabel(1000, false), "1000");
  EXPECT_EQ(TickLabel(1, false), "1");
  EXPECT_EQ(TickLabel(10, false), "10");
  EXPECT_EQ(TickLabel(0.1, false), "0.1");
  EXPECT_EQ(TickLabel(0.001, false), "0.001");
  EXPECT_EQ(TickLabel(-20, false), "-20");
  EXPECT_EQ(TickLabel(0, false), "0");
  EXPECT_EQ(TickLabel(1e6, false), "1e6");
  EXPECT_EQ(TickLabel(2.5e-7, false), "2.5e-7");
  EXPECT_EQ(TickLabel(std::numeric_limits<double>::quiet_NaN(), false), "nan");
}

TEST(PlotLabels, TimeLabels) {
  EXPECT_EQ(TimeLabel(0.001), "1 ms");
  EXPECT_EQ(TimeLabel(0.0001), "100 us");
  EXPECT_EQ(TimeLabel(0.02), "20 ms");
  EXPECT_EQ(TimeLabel(1), "1 s");
  EXPECT_EQ(TimeLabel(10), "10 s");
  EXPECT_EQ(TimeLabel(3e-9), "3 ns");
}

TEST(RenderPlot, ImageSizeAndBackground) {
  PlotSpec spec;
  spec.title = "title";
  spec.series.push_back({"a", {{0.001, 0.5}, {0.01, 0.1}, {1, 0.001}}, DefaultColor(0)});
  const Image image = Render(spec);
  ASSERT_EQ(image.rgba.size(), 1200u * 800u * 4u);
  int white = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    EXPECT_EQ(image.rgba[i + 3], 255);
    white += image.rgba[i] == 255 && image.rgba[i + 1] == 255 && image.rgba[i + 2] == 255;
  }
  const int pixels = 1200 * 800;
  EXPECT_GT(white, pixels * 7 / 10);
  EXPECT_LT(white, pixels);

  spec.width = 640;
  spec.height = 480;
  EXPECT_EQ(RenderPlot(spec).size(), 640u * 480u * 4u);
  spec.width = 3;
  spec.height = -1;
  EXPECT_EQ(RenderPlot(spec).size(), 64u * 64u * 4u);  // raised to the minimum size
}

// A lone marker is centred where LayoutPlot/ToPixel put it, and its colour appears nowhere else
// but in one legend-marker-sized blob.
TEST(RenderPlot, SinglePointLandsWhereTheAxesMapIt) {
  const PlotColor colour{200, 0, 200};
  for (bool log : {true, false}) {
    SCOPED_TRACE(log ? "log axes" : "linear axes");
    PlotSpec spec;
    spec.log_x = spec.log_y = log;
    spec.y_percent = false;
    spec.series.push_back({"one", {{0.05, 0.003}}, colour, false});
    const PlotLayout layout = LayoutPlot(spec);
    EXPECT_DOUBLE_EQ(layout.x.min, MakeAxis(0.05, 0.05, log).min);
    EXPECT_DOUBLE_EQ(layout.y.max, MakeAxis(0.003, 0.003, log).max);
    const auto [ex, ey] = ToPixel(layout, 0.05, 0.003);
    EXPECT_GT(ex, layout.left);
    EXPECT_LT(ex, layout.right);
    EXPECT_GT(ey, layout.top);
    EXPECT_LT(ey, layout.bottom);

    const Image image = Render(spec);
    double sum_x = 0, sum_y = 0;
    int near = 0, far_x0 = image.width, far_x1 = -1, far_y0 = image.height, far_y1 = -1;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (!image.Is(x, y, colour)) continue;
        if (std::hypot(x + 0.5 - ex, y + 0.5 - ey) < 8) {
          sum_x += x + 0.5, sum_y += y + 0.5, ++near;
        } else {
          far_x0 = std::min(far_x0, x), far_x1 = std::max(far_x1, x);
          far_y0 = std::min(far_y0, y), far_y1 = std::max(far_y1, y);
        }
      }
    }
    ASSERT_GT(near, 20);
    EXPECT_NEAR(sum_x / near, ex, 1.0);
    EXPECT_NEAR(sum_y / near, ey, 1.0);
    ASSERT_GE(far_x1, 0) << "the legend shows the series' marker";
    EXPECT_LE(far_x1 - far_x0, 12);
    EXPECT_LE(far_y1 - far_y0, 12);
  }
}

TEST(RenderPlot, InvalidPointsAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  PlotSpec spec;
  spec.series.push_back({"mixed",
                         {{nan, 0.1}, {0.01, inf}, {-1, 0.1}, {0.01, 0}, {0.02, 0.03}, {0.5, 0.004}},
                         DefaultColor(0)});
  spec.front = {{nan, nan}, {0.02, 0.03}, {0.0, 0.01}};
  spec.highlight = {{inf, 1}};
  spec.y_reference_lines = {nan, -0.01, 0.0, 0.01};
  const PlotLayout layout = LayoutPlot(spec);
  EXPECT_DOUBLE_EQ(layout.x.min, 0.01);
  EXPECT_DOUBLE_EQ(layout.x.max, 1.0);
  EXPECT_DOUBLE_EQ(layout.y.min, 0.001);
  EXPECT_DOUBLE_EQ(layout.y.max, 0.1);
  std::vector<std::uint8_t> rgba;
  EXPECT_NO_THROW(rgba = RenderPlot(spec));
  EXPECT_EQ(rgba.size(), 1200u * 800u * 4u);

  // Only invalid points on log axes: nothing to draw.
  PlotSpec invalid;
  invalid.series.push_back({"bad", {{-1, 1}, {0, 0}, {nan, nan}}, DefaultColor(1)});
  const Image image = Render(invalid);
  EXPECT_GT(DarkPixelsInCentre(image, LayoutPlot(invalid)), 50) << "no data";
}

TEST(RenderPlot, EmptySpecSaysNoData) {
  const PlotSpec empty;
  const Image image = Render(empty);
  ASSERT_EQ(image.rgba.size(), 1200u * 800u * 4u);
  EXPECT_GT(DarkPixelsInCentre(image, LayoutPlot(empty)), 50);

  // A plot with data has no such text: its only point is in a corner.
  PlotSpec data;
  data.series.push_back({"a", {{0.001, 0.001}, {0.002, 0.002}}, DefaultColor(0), false});
  const Image with_data = Render(data);
  EXPECT_EQ(DarkPixelsInCentre(with_data, LayoutPlot(data)), 0);
}

TEST(RenderPlot, LegendShowsEverySeriesColour) {
  PlotSpec spec;
  spec.series.push_back({"with points", {{0.001, 0.3}, {0.1, 0.002}}, DefaultColor(0)});
  // Series without points appear in the legend only.
  for (int i = 1; i < 4; ++i) spec.series.push_back({"empty " + std::to_string(i), {}, DefaultColor(i)});
  const Image image = Render(spec);
  for (int i = 0; i < 4; ++i) EXPECT_GT(CountColor(image, DefaultColor(i)), 20) << "series " << i;
}

TEST(RenderPlot, DefaultColoursAreDistinct) {
  for (int i = 0; i < 10; ++i) {
    for (int j = i + 1; j < 10; ++j) {
      const PlotColor a = DefaultColor(i), b = DefaultColor(j);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 60) << i << " " << j;
    }
  }
  EXPECT_EQ(DefaultColor(10).r, DefaultColor(0).r);
}

TEST(RenderPlot, ReferenceLinesAreDrawnAtTheirValue) {
  PlotSpec spec;
  spec.series.push_back({"a", {{0.001, 0.5}, {10, 0.0005}}, DefaultColor(0), false});
  spec.y_reference_lines = {0.02};
  const PlotLayout layout = LayoutPlot(spec);
  const int y = static_cast<int>(std::floor(ToPixel(layout, 1, 0.02).second));
  const Image image = Render(spec);
  int grey = 0;
  for (int x = static_cast<int>(layout.left); x < static_cast<int>(layout.right); ++x) {
    const std::uint8_t* p = image.At(x, y);
    grey += p[0] < 200 && p[0] == p[1] && p[1] == p[2];
  }
  const int width = static_cast<int>(layout.right - layout.left);
  EXPECT_GT(grey, width / 4);  // dotted: about half of the row
  EXPECT_LT(grey, width * 9 / 10);

  // Lines outside the axis range (the axes follow the data, not the lines) are left out.
  PlotSpec outside = spec;
  outside.y_reference_lines = {1000.0, 1e-9};
  PlotSpec none = spec;
  none.y_reference_lines.clear();
  EXPECT_EQ(LayoutPlot(outside).y.max, LayoutPlot(none).y.max);
  EXPECT_EQ(RenderPlot(outside), RenderPlot(none));
}

// The readable-at-a-glance example of issue 6: an error-against-time report.
PlotSpec ExampleSpec() {
  PlotSpec spec;
  spec.title = "Sky error against render time";
  spec.x_label = "time per frame";
  spec.y_label = "relative error (95th percentile)";
  spec.x_seconds = true;
  PlotSeries raymarch{"raymarch", {}, DefaultColor(0)};
  for (int i = 0; i < 40; ++i) {
    const double t = 1e-3 * std::pow(10.0, 4.0 * i / 39);
    const double error = 0.5 * std::pow(t / 1e-3, -0.75) * (1 + 0.25 * std::sin(1.7 * i));
    raymarch.points.push_back({t, std::max(error, 0.0005)});
  }
  PlotSeries lut{"lut",
                 {{0.0008, 0.03}, {0.0015, 0.012}, {0.003, 0.006}, {0.008, 0.0035}, {0.02, 0.003}},
                 DefaultColor(1)};
  spec.series = {raymarch, lut};
  std::vector<std::pair<double, double>> all = raymarch.points;
  all.insert(all.end(), lut.points.begin(), lut.points.end());
  std::sort(all.begin(), all.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : all) {
    if (p.second < best) spec.front.push_back(p), best = p.second;
  }
  spec.highlight = {{0.003, 0.006}};
  spec.highlight_name = "current setting";
  spec.y_reference_lines = {0.01, 0.02, 0.05};
  return spec;
}

TEST(RenderPlot, WritesTheExample) {
  const PlotSpec spec = ExampleSpec();
  const std::vector<std::uint8_t> rgba = RenderPlot(spec);
  const EncodedImage png = EncodePng(rgba, spec.width, spec.height);
  ASSERT_TRUE(png.Ok()) << png.error;
  std::ofstream file(SKY_PLOT_EXAMPLE_PATH, std::ios::binary);
  file << png.bytes;
  EXPECT_TRUE(file.good()) << SKY_PLOT_EXAMPLE_PATH;
  for (int i = 0; i < 2; ++i) EXPECT_GT(CountColor({rgba, spec.width, spec.height}, DefaultColor(i)), 100);
}

}  // namespace
}  // namespace sky::app
