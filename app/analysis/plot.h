// A small CPU plot renderer (no GL, no GUI) for reports such as error against time: series of
// markers and lines on linear or log axes, a Pareto front, highlighted points, reference lines,
// labelled axes and a legend, rendered into an RGBA8 image (encode it with EncodePng).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sky::app {

struct PlotColor {
  std::uint8_t r, g, b;
};

// Well-separated colours (Tableau 10), cycling for index >= 10; negative indices give the first.
PlotColor DefaultColor(int index);

struct PlotSeries {
  std::string name;                               // legend entry
  std::vector<std::pair<double, double>> points;  // (x, y); markers, connected in this order when `connect`
  PlotColor color = DefaultColor(0);
  bool connect = true;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
  std::vector<PlotSeries> series;
  // The Pareto front: drawn on top as a thick dashed line with ring markers, legend "Pareto front".
  std::vector<std::pair<double, double>> front;
  // Points drawn as large crosses (e.g. the current setting), legend entry `highlight_name`.
  std::vector<std::pair<double, double>> highlight;
  std::string highlight_name = "current";
  // Horizontal dotted lines (e.g. 0.01, 0.02, 0.05 error), labelled with their value.
  std::vector<double> y_reference_lines;
  bool y_percent = true;   // y tick and reference labels as percentages (0.01 -> "1%")
  bool x_seconds = false;  // x tick labels as times in seconds with SI prefixes (0.001 -> "1 ms")
  int width = 1200, height = 800;
};

// RGBA8, row 0 at the top, width * height * 4 bytes (sizes below 64 x 64 are raised to that).
// Never throws on data: non-finite values and, on log axes, values <= 0 are skipped; a plot
// without any drawable point still draws its axes and says "no data".
std::vector<std::uint8_t> RenderPlot(const PlotSpec& spec);

// An axis range and its labelled tick values. Log axes span whole decades (at least one) that
// cover the data; ticks are the decades, plus 2 and 5 times them when there are at most three
// decades. Linear axes are padded by 5% and rounded outwards to a step of 1, 2 or 5 times a power
// of ten. An empty or invalid range (min > max, non-finite, log with max <= 0) gives [1, 10] on
// log axes and [0, 1] on linear ones.
struct Axis {
  double min, max;
  bool log;
  std::vector<double> ticks;
};
Axis MakeAxis(double data_min, double data_max, bool log);

// Where `value` falls on `axis`: 0 at min, 1 at max (in log10 space for log axes).
double AxisFraction(const Axis& axis, double value);

// A tick label: the shortest plain decimal for 1e-4 <= |v| < 1e5 ("0.001", "0.05", "1000"),
// otherwise "<mantissa>e<exponent>" ("1e6", "2.5e-7"); with `percent` the value times 100 in the
// same format with a "%" suffix (0.01 -> "1%", 0.0005 -> "0.05%").
std::string TickLabel(double value, bool percent);
// A time in seconds with an SI prefix: 0.0001 -> "0.1 ms", 0.02 -> "20 ms", 1 -> "1 s", 3e-6 -> "3 us".
std::string TimeLabel(double seconds);

// The axes RenderPlot uses for `spec` and the pixel rectangle their ranges map onto (exposed so
// tests can find where a value is drawn): x = left at x.min, right at x.max; y = bottom at y.min,
// top at y.max. Pixel (i, j) covers [i, i + 1) x [j, j + 1).
struct PlotLayout {
  Axis x, y;
  double left, top, right, bottom;
};
PlotLayout LayoutPlot(const PlotSpec& spec);
// The pixel position of data point (x, y) under `layout` (not clipped).
std::pair<double, double> ToPixel(const PlotLayout& layout, double x, double y);

}  // namespace sky::app
