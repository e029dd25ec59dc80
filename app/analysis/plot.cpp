// The plot renderer: axes and layout from the data, then an RGBA8 canvas with coverage-based
// anti-aliased lines, discs and rectangles; text from stb_easy_font's quads, scaled and rotated.
#include "app/analysis/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace sky::app {
namespace {

using Point = std::pair<double, double>;

constexpr PlotColor kWhite{255, 255, 255};
constexpr PlotColor kText{40, 40, 40};
constexpr PlotColor kFrame{70, 70, 70};
constexpr PlotColor kMajorGrid{218, 218, 218};
constexpr PlotColor kMinorGrid{238, 238, 238};
constexpr PlotColor kReference{120, 120, 120};
constexpr PlotColor kFront{25, 25, 25};
constexpr PlotColor kFrontBandColor{200, 200, 200};
constexpr PlotColor kHighlight{20, 20, 20};
constexpr PlotColor kLegendBorder{170, 170, 170};

constexpr double kCapHeight = 7.0;       // stb_easy_font's glyph height above the baseline, in font units
constexpr double kPercentAdvance = 7.0;  // stb_easy_font's advance for '%', in font units
constexpr double kInset = 14.0;          // pixels between the frame and the data rectangle
constexpr double kTickLength = 6.0;
constexpr double kMarkerRadius = 4.5;
constexpr double kSeriesLine = 2.5;
constexpr double kFrontBand = 12.0;
constexpr double kFrontRing = 7.5;
constexpr double kCrossArm = 10.0;
constexpr int kMinSize = 64;
constexpr double kMaxMinorDecades = 6;  // log axes spanning more get no 2..9 grid lines

// An RGBA8 image with a clip rectangle; every primitive blends by its pixel coverage.
class Canvas {
 public:
  Canvas(int width, int height)
      : width_(width), height_(height), rgba_(std::size_t(width) * height * 4, 255) {
    ResetClip();
  }

  std::vector<std::uint8_t> Take() { return std::move(rgba_); }

  // Pixels whose centres lie in [x0, x1) x [y0, y1), within the image.
  void SetClip(double x0, double y0, double x1, double y1) {
    clip_x0_ = std::clamp(static_cast<int>(std::ceil(x0 - 0.5)), 0, width_);
    clip_y0_ = std::clamp(static_cast<int>(std::ceil(y0 - 0.5)), 0, height_);
    clip_x1_ = std::clamp(static_cast<int>(std::ceil(x1 - 0.5)), clip_x0_, width_);
    clip_y1_ = std::clamp(static_cast<int>(std::ceil(y1 - 0.5)), clip_y0_, height_);
  }
  void ResetClip() { SetClip(0, 0, width_, height_); }

  void Blend(int x, int y, PlotColor c, double alpha) {
    if (x < clip_x0_ || x >= clip_x1_ || y < clip_y0_ || y >= clip_y1_ || !(alpha > 0)) return;
    alpha = std::min(alpha, 1.0);
    std::uint8_t* p = &rgba_[(std::size_t(y) * width_ + x) * 4];
    const std::array<std::uint8_t, 3> src{c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k) {
      p[k] = static_cast<std::uint8_t>(std::lround(p[k] + (src[k] - p[k]) * alpha));
    }
    p[3] = 255;
  }

  // Axis-aligned rectangle with fractional edges.
  void FillRect(double x0, double y0, double x1, double y1, PlotColor c, double alpha = 1.0) {
    if (!(x1 > x0) || !(y1 > y0)) return;
    const auto [i0, i1] = Span(x0, x1, clip_x0_, clip_x1_);
    const auto [j0, j1] = Span(y0, y1, clip_y0_, clip_y1_);
    for (int j = j0; j < j1; ++j) {
      const double cy = std::min<double>(y1, j + 1) - std::max<double>(y0, j);
      for (int i = i0; i < i1; ++i) {
        const double cx = std::min<double>(x1, i + 1) - std::max<double>(x0, i);
        Blend(i, j, c, alpha * cx * cy);
      }
    }
  }

  // A segment of the given thickness with round caps: coverage from the distance of each pixel
  // centre to the segment.
  void Line(double x0, double y0, double x1, double y1, double thickness, PlotColor c) {
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
    const double half = 0.5 * thickness;
    const auto [i0, i1] = Span(std::min(x0, x1) - half - 1, std::max(x0, x1) + half + 1, clip_x0_, clip_x1_);
    const auto [j0, j1] = Span(std::min(y0, y1) - half - 1, std::max(y0, y1) + half + 1, clip_y0_, clip_y1_);
    const double dx = x1 - x0, dy = y1 - y0;
    const double length2 = dx * dx + dy * dy;
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        const double px = i + 0.5 - x0, py = j + 0.5 - y0;
        const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
        const double distance = std::hypot(px - t * dx, py - t * dy);
        Blend(i, j, c, half + 0.5 - distance);
      }
    }
  }

  void Disc(double cx, double cy, double radius, PlotColor c) { Line(cx, cy, cx, cy, 2 * radius, c); }

  void Ring(double cx, double cy, double radius, double thickness, PlotColor c) {
    if (!std::isfinite(cx) || !std::isfinite(cy)) return;
    const double reach = radius + thickness;
    const auto [i0, i1] = Span(cx - reach, cx + reach, clip_x0_, clip_x1_);
    const auto [j0, j1] = Span(cy - reach, cy + reach, clip_y0_, clip_y1_);
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        const double distance = std::abs(std::hypot(i + 0.5 - cx, j + 0.5 - cy) - radius);
        Blend(i, j, c, 0.5 * thickness + 0.5 - distance);
      }
    }
  }

 private:
  // The pixel indices [first, last) that [a, b) touches, within [lo, hi).
  static std::pair<int, int> Span(double a, double b, int lo, int hi) {
    const double first = std::clamp(std::floor(a), double(lo), double(hi));
    const double last = std::clamp(std::ceil(b), double(lo), double(hi));
    return {static_cast<int>(first), static_cast<int>(last)};
  }

  int width_, height_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = 0, clip_y1_ = 0;
  std::vector<std::uint8_t> rgba_;
};

// Text through stb_easy_font. Alignment: align_x/align_y are 0 (left/top), 0.5 (centre) or
// 1 (right/bottom) of the box [text width x cap height]; `rotated` turns it 90 degrees
// counter-clockwise (reading upwards), the alignment then applying along and across the text.
struct TextBox {
  double x0, y0, x1, y1;
};

double TextWidth(const std::string& text, double scale) {
  std::string copy = text;
  // stb_easy_font_width counts one spacing column after the last glyph.
  return text.empty() ? 0.0 : (stb_easy_font_width(copy.data()) - 1) * scale;
}

double TextHeight(double scale) { return kCapHeight * scale; }

// Font scale of tick labels, axis labels and the legend: 2 (14 px capitals), 1 on small images.
double TextScale(const PlotSpec& spec) { return spec.width >= 600 && spec.height >= 400 ? 2.0 : 1.0; }
double TitleScale(const PlotSpec& spec) { return 1.5 * TextScale(spec); }

TextBox PlaceText(double x, double y, const std::string& text, double scale, double align_x, double align_y,
                  bool rotated) {
  const double w = TextWidth(text, scale), h = TextHeight(scale);
  const double along = std::round(-align_x * w), across = std::round(-align_y * h);
  const double ox = std::round(x), oy = std::round(y);
  if (!rotated) return {ox + along, oy + across, ox + along + w, oy + across + h};
  return {ox + across, oy - along - w, ox + across + h, oy - along};
}

// Font units (u rightwards, v downwards from the top of the capitals) to pixels.
struct FontTransform {
  TextBox box;
  double scale;
  bool rotated;  // u upwards, v rightwards

  Point operator()(double u, double v) const {
    if (!rotated) return {box.x0 + u * scale, box.y0 + v * scale};
    return {box.x0 + v * scale, box.y1 - u * scale};
  }
  void FillRect(Canvas& canvas, double u0, double v0, double u1, double v1, PlotColor color) const {
    const auto [xa, ya] = (*this)(u0, v0);
    const auto [xb, yb] = (*this)(u1, v1);
    canvas.FillRect(std::min(xa, xb), std::min(ya, yb), std::max(xa, xb), std::max(ya, yb), color);
  }
};

// stb_easy_font's '%' reads as "Z" with dots; this one has round-ish dots and a clear slash
// within the same 7-unit advance.
void DrawPercent(Canvas& canvas, const FontTransform& transform, double u, PlotColor color) {
  transform.FillRect(canvas, u, 0, u + 2, 2, color);
  transform.FillRect(canvas, u + 4, 5, u + 6, 7, color);
  const auto [xa, ya] = transform(u + 5.6, 0.3);
  const auto [xb, yb] = transform(u + 0.4, 6.7);
  canvas.Line(xa, ya, xb, yb, 1.1 * transform.scale, color);
}

TextBox DrawText(Canvas& canvas, double x, double y, const std::string& text, double scale, PlotColor color,
                 double align_x = 0, double align_y = 0, bool rotated = false) {
  const TextBox box = PlaceText(x, y, text, scale, align_x, align_y, rotated);
  const FontTransform transform{box, scale, rotated};
  constexpr int kVertexBytes = 16;  // x, y, z floats and an RGBA8 colour
  std::vector<char> vertices(text.size() * 1200 + 64);
  double u = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('%', begin), text.size());
    std::string run = text.substr(begin, end - begin);
    if (!run.empty()) {
      const int quads = stb_easy_font_print(static_cast<float>(u), 0, run.data(), nullptr, vertices.data(),
                                            static_cast<int>(vertices.size()));
      for (int q = 0; q < quads; ++q) {
        float u0 = std::numeric_limits<float>::max(), v0 = u0, u1 = -u0, v1 = -u0;
        for (int k = 0; k < 4; ++k) {
          float uv[2];
          std::memcpy(uv, &vertices[std::size_t(q * 4 + k) * kVertexBytes], sizeof(uv));
          u0 = std::min(u0, uv[0]), u1 = std::max(u1, uv[0]);
          v0 = std::min(v0, uv[1]), v1 = std::max(v1, uv[1]);
        }
        transform.FillRect(canvas, u0, v0, u1, v1, color);
      }
      u += stb_easy_font_width(run.data());
    }
    if (end < text.size()) {
      DrawPercent(canvas, transform, u, color);
      u += kPercentAdvance;
    }
    begin = end + 1;
  }
  return box;
}

bool Overlaps(const TextBox& a, const TextBox& b, double gap) {
  return a.x0 < b.x1 + gap && b.x0 < a.x1 + gap && a.y0 < b.y1 + gap && b.y0 < a.y1 + gap;
}

bool Valid(const Point& p, const PlotSpec& spec) {
  return std::isfinite(p.first) && std::isfinite(p.second) && (!spec.log_x || p.first > 0) &&
         (!spec.log_y || p.second > 0);
}

std::vector<Point> ValidPoints(const std::vector<Point>& points, const PlotSpec& spec) {
  std::vector<Point> valid;
  for (const Point& p : points) {
    if (Valid(p, spec)) valid.push_back(p);
  }
  return valid;
}

std::string FormatFixed(double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", precision, value);
  return buffer;
}

// The shortest fixed-point form that reads back as `value` to 1e-9 relative, at most 12 decimals.
std::string ShortestFixed(double value) {
  for (int precision = 0; precision < 12; ++precision) {
    const std::string text = FormatFixed(value, precision);
    if (std::abs(std::strtod(text.c_str(), nullptr) - value) <= 1e-9 * std::abs(value)) return text;
  }
  return FormatFixed(value, 12);
}

std::string NumberLabel(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";
  const double magnitude = std::abs(value);
  if (magnitude >= 1e-4 && magnitude < 1e5) return ShortestFixed(value);
  int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  double mantissa = value / std::pow(10.0, exponent);
  std::string digits = ShortestFixed(std::round(mantissa * 1e6) / 1e6);
  if (digits == "10" || digits == "-10") {
    ++exponent;
    digits = mantissa > 0 ? "1" : "-1";
  }
  return digits + "e" + std::to_string(exponent);
}

// 1, 2 or 5 times a power of ten, at least `raw`.
double NiceStep(double raw) {
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * decade >= raw * (1 - 1e-9)) return factor * decade;
  }
  return 10 * decade;
}

double Decade(int exponent) { return std::strtod(("1e" + std::to_string(exponent)).c_str(), nullptr); }

bool IsDecade(double value) {
  const double l = std::log10(value);
  return std::abs(l - std::round(l)) < 1e-9;
}

struct Frame {
  double left, top, right, bottom;  // the axes' box; the data rectangle is inset by kInset
};

Frame FrameOf(const PlotLayout& layout) {
  return {layout.left - kInset, layout.top - kInset, layout.right + kInset, layout.bottom + kInset};
}

std::string XLabel(double value, const PlotSpec& spec) {
  return spec.x_seconds ? TimeLabel(value) : TickLabel(value, false);
}
std::string YLabel(double value, const PlotSpec& spec) { return TickLabel(value, spec.y_percent); }

void DrawGrid(Canvas& canvas, const PlotLayout& layout) {
  const Frame f = FrameOf(layout);
  auto minor_ticks = [](const Axis& axis) {
    std::vector<double> minor;
    if (!axis.log || std::log10(axis.max / axis.min) > kMaxMinorDecades) return minor;
    for (int d = static_cast<int>(std::floor(std::log10(axis.min))); d < std::ceil(std::log10(axis.max));
         ++d) {
      for (int k = 2; k <= 9; ++k) minor.push_back(k * Decade(d));
    }
    return minor;
  };
  auto in_range = [](const Axis& axis, double v) {
    return v >= axis.min * (1 - 1e-12) && v <= axis.max * (1 + 1e-12);
  };
  for (double v : minor_ticks(layout.x)) {
    if (!in_range(layout.x, v)) continue;
    const double x = std::floor(ToPixel(layout, v, layout.y.min).first) + 0.5;
    canvas.Line(x, f.top, x, f.bottom, 1.0, kMinorGrid);
  }
  for (double v : minor_ticks(layout.y)) {
    if (!in_range(layout.y, v)) continue;
    const double y = std::floor(ToPixel(layout, layout.x.min, v).second) + 0.5;
    canvas.Line(f.left, y, f.right, y, 1.0, kMinorGrid);
  }
  for (double v : layout.x.ticks) {
    const double x = std::floor(ToPixel(layout, v, layout.y.min).first) + 0.5;
    canvas.Line(x, f.top, x, f.bottom, 1.0, kMajorGrid);
  }
  for (double v : layout.y.ticks) {
    const double y = std::floor(ToPixel(layout, layout.x.min, v).second) + 0.5;
    canvas.Line(f.left, y, f.right, y, 1.0, kMajorGrid);
  }
}

// Draws `points` (pixels) as a polyline, dashed when dash > 0 (on dash, off gap, phase carried
// over the vertices).
void Polyline(Canvas& canvas, const std::vector<Point>& points, double thickness, PlotColor color,
              double dash = 0, double gap = 0) {
  double phase = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const auto [x0, y0] = points[i - 1];
    const auto [x1, y1] = points[i];
    if (dash <= 0) {
      canvas.Line(x0, y0, x1, y1, thickness, color);
      continue;
    }
    const double length = std::hypot(x1 - x0, y1 - y0);
    if (!(length > 0) || !std::isfinite(length)) continue;
    double s = 0;
    while (s < length) {
      const double period_left = phase < dash ? dash - phase : dash + gap - phase;
      const double step = std::min(period_left, length - s);
      if (phase < dash) {
        const double a = s / length, b = (s + step) / length;
        canvas.Line(x0 + a * (x1 - x0), y0 + a * (y1 - y0), x0 + b * (x1 - x0), y0 + b * (y1 - y0), thickness,
                    color);
      }
      s += step;
      phase = std::fmod(phase + step, dash + gap);
    }
  }
}

void Marker(Canvas& canvas, double x, double y, PlotColor color) {
  canvas.Disc(x, y, kMarkerRadius + 1.2, kWhite);
  canvas.Disc(x, y, kMarkerRadius, color);
}

void FrontMarker(Canvas& canvas, double x, double y) { canvas.Ring(x, y, kFrontRing, 2.0, kFront); }

void Cross(Canvas& canvas, double x, double y) {
  for (auto [thickness, color] : {std::pair{7.0, kWhite}, std::pair{3.5, kHighlight}}) {
    canvas.Line(x - kCrossArm, y - kCrossArm, x + kCrossArm, y + kCrossArm, thickness, color);
    canvas.Line(x - kCrossArm, y + kCrossArm, x + kCrossArm, y - kCrossArm, thickness, color);
  }
}

bool InRange(const PlotLayout& layout, const Point& p) {
  const double fx = AxisFraction(layout.x, p.first), fy = AxisFraction(layout.y, p.second);
  return fx >= -1e-9 && fx <= 1 + 1e-9 && fy >= -1e-9 && fy <= 1 + 1e-9;
}

std::vector<Point> ToPixels(const PlotLayout& layout, const std::vector<Point>& points) {
  std::vector<Point> pixels;
  for (const Point& p : points) pixels.push_back(ToPixel(layout, p.first, p.second));
  return pixels;
}

void DrawTicks(Canvas& canvas, const PlotLayout& layout, const PlotSpec& spec) {
  const double text_scale = TextScale(spec);
  const Frame f = FrameOf(layout);
  canvas.ResetClip();
  // Labels that would overlap one already drawn are left out; decades are drawn first.
  auto by_priority = [](const Axis& axis) {
    std::vector<double> ticks = axis.ticks;
    if (axis.log) std::stable_partition(ticks.begin(), ticks.end(), IsDecade);
    return ticks;
  };
  std::vector<TextBox> drawn;
  for (double v : by_priority(layout.x)) {
    const double x = std::floor(ToPixel(layout, v, layout.y.min).first) + 0.5;
    canvas.Line(x, f.bottom, x, f.bottom + kTickLength, 1.5, kFrame);
    const std::string label = XLabel(v, spec);
    const TextBox box = PlaceText(x, f.bottom + kTickLength + 6, label, text_scale, 0.5, 0, false);
    if (std::none_of(drawn.begin(), drawn.end(), [&](const TextBox& b) { return Overlaps(b, box, 10); })) {
      drawn.push_back(DrawText(canvas, x, f.bottom + kTickLength + 6, label, text_scale, kText, 0.5, 0));
    }
  }
  drawn.clear();
  for (double v : by_priority(layout.y)) {
    const double y = std::floor(ToPixel(layout, layout.x.min, v).second) + 0.5;
    canvas.Line(f.left - kTickLength, y, f.left, y, 1.5, kFrame);
    const std::string label = YLabel(v, spec);
    const TextBox box = PlaceText(f.left - kTickLength - 6, y, label, text_scale, 1, 0.5, false);
    if (std::none_of(drawn.begin(), drawn.end(), [&](const TextBox& b) { return Overlaps(b, box, 6); })) {
      drawn.push_back(DrawText(canvas, f.left - kTickLength - 6, y, label, text_scale, kText, 1, 0.5));
    }
  }
}

enum class EntryKind { kSeries, kFront, kHighlight };
struct LegendEntry {
  std::string name;
  EntryKind kind;
  PlotColor color;
  bool connect;
};

void DrawLegend(Canvas& canvas, const PlotLayout& layout, const PlotSpec& spec,
                const std::vector<std::vector<Point>>& pixel_lines) {
  const double text_scale = TextScale(spec);
  std::vector<LegendEntry> entries;
  for (const PlotSeries& s : spec.series) entries.push_back({s.name, EntryKind::kSeries, s.color, s.connect});
  if (!spec.front.empty()) entries.push_back({"Pareto front", EntryKind::kFront, kFront, true});
  if (!spec.highlight.empty())
    entries.push_back({spec.highlight_name, EntryKind::kHighlight, kHighlight, false});
  if (entries.empty()) return;

  constexpr double kPad = 10, kSample = 40, kMargin = 10;
  const double row = TextHeight(text_scale) + 12;
  double text_width = 0;
  for (const LegendEntry& e : entries) text_width = std::max(text_width, TextWidth(e.name, text_scale));
  const double w = kPad + kSample + kPad + text_width + kPad + 2;
  const double h =
      kPad + row * static_cast<double>(entries.size()) + kPad - (row - TextHeight(text_scale)) + 4;
  const Frame f = FrameOf(layout);
  if (w + 2 * kMargin > f.right - f.left || h + 2 * kMargin > f.bottom - f.top) return;  // no room

  // The corner that covers the fewest drawn points (lines sampled every few pixels); ties go to
  // top right, top left, bottom right, bottom left.
  const std::array<Point, 4> corners{
      Point{f.right - kMargin - w, f.top + kMargin}, Point{f.left + kMargin, f.top + kMargin},
      Point{f.right - kMargin - w, f.bottom - kMargin - h}, Point{f.left + kMargin, f.bottom - kMargin - h}};
  std::array<int, 4> covered{};
  for (const std::vector<Point>& line : pixel_lines) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const Point a = line[i], b = i + 1 < line.size() ? line[i + 1] : line[i];
      const int steps =
          std::clamp(static_cast<int>(std::hypot(b.first - a.first, b.second - a.second) / 4), 1, 1000);
      for (int k = 0; k < steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        const double x = a.first + t * (b.first - a.first), y = a.second + t * (b.second - a.second);
        for (int c = 0; c < 4; ++c) {
          const auto [cx, cy] = corners[c];
          if (x > cx - 8 && x < cx + w + 8 && y > cy - 8 && y < cy + h + 8) ++covered[c];
        }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(covered.begin(), covered.end()) - covered.begin());
  const auto [x0, y0] = corners[best];

  canvas.ResetClip();
  canvas.FillRect(x0, y0, x0 + w, y0 + h, kWhite, 0.92);
  canvas.FillRect(x0, y0, x0 + w, y0 + 1, kLegendBorder);
  canvas.FillRect(x0, y0 + h - 1, x0 + w, y0 + h, kLegendBorder);
  canvas.FillRect(x0, y0, x0 + 1, y0 + h, kLegendBorder);
  canvas.FillRect(x0 + w - 1, y0, x0 + w, y0 + h, kLegendBorder);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = y0 + kPad + 2 + row * static_cast<double>(i) + 0.5 * TextHeight(text_scale);
    const double sx0 = x0 + kPad, sx1 = sx0 + kSample, sxm = 0.5 * (sx0 + sx1);
    switch (e.kind) {
      case EntryKind::kSeries:
        if (e.connect) canvas.Line(sx0, cy, sx1, cy, kSeriesLine, e.color);
        Marker(canvas, sxm, cy, e.color);
        break;
      case EntryKind::kFront:
        canvas.Line(sx0 + 0.5 * kFrontBand, cy, sx1 - 0.5 * kFrontBand, cy, kFrontBand, kFrontBandColor);
        FrontMarker(canvas, sxm, cy);
        break;
      case EntryKind::kHighlight:
        Cross(canvas, sxm, cy);
        break;
    }
    DrawText(canvas, sx1 + kPad, cy, e.name, text_scale, kText, 0, 0.5);
  }
}

}  // namespace

PlotColor DefaultColor(int index) {
  static constexpr std::array<PlotColor, 10> kTableau10{{{31, 119, 180},
                                                         {255, 127, 14},
                                                         {44, 160, 44},
                                                         {214, 39, 40},
                                                         {148, 103, 189},
                                                         {140, 86, 75},
                                                         {227, 119, 194},
                                                         {127, 127, 127},
                                                         {188, 189, 34},
                                                         {23, 190, 207}}};
  return kTableau10[static_cast<std::size_t>(std::max(index, 0)) % kTableau10.size()];
}

Axis MakeAxis(double data_min, double data_max, bool log) {
  Axis axis{log ? 1.0 : 0.0, log ? 10.0 : 1.0, log, {}};
  if (log) {
    const bool valid =
        std::isfinite(data_min) && std::isfinite(data_max) && data_max > 0 && data_min <= data_max;
    if (valid) {
      if (!(data_min > 0)) data_min = data_max;
      const int lo = static_cast<int>(std::floor(std::log10(data_min) + 1e-9));
      int hi = static_cast<int>(std::ceil(std::log10(data_max) - 1e-9));
      if (hi <= lo) hi = lo + 1;
      axis.min = Decade(lo);
      axis.max = Decade(hi);
    }
    const int lo = static_cast<int>(std::round(std::log10(axis.min)));
    const int hi = static_cast<int>(std::round(std::log10(axis.max)));
    for (int d = lo; d <= hi; ++d) {
      axis.ticks.push_back(Decade(d));
      if (hi - lo <= 3 && d < hi) {
        axis.ticks.push_back(2 * Decade(d));
        axis.ticks.push_back(5 * Decade(d));
      }
    }
    return axis;
  }
  if (std::isfinite(data_min) && std::isfinite(data_max) && data_min <= data_max) {
    if (data_min == data_max) {
      const double pad = data_min == 0 ? 1.0 : 0.1 * std::abs(data_min);
      data_min -= pad;
      data_max += pad;
    }
    const double step = NiceStep((data_max - data_min) / 6);
    axis.min = std::floor(data_min / step * (1 + 1e-12)) * step;
    axis.max = std::ceil(data_max / step * (1 - 1e-12)) * step;
    const int count = static_cast<int>(std::lround((axis.max - axis.min) / step));
    for (int i = 0; i <= count; ++i) {
      const double t = axis.min + i * step;
      axis.ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
    }
    return axis;
  }
  for (int i = 0; i <= 5; ++i) axis.ticks.push_back(0.2 * i);
  return axis;
}

double AxisFraction(const Axis& axis, double value) {
  if (axis.log)
    return (std::log10(value) - std::log10(axis.min)) / (std::log10(axis.max) - std::log10(axis.min));
  return (value - axis.min) / (axis.max - axis.min);
}

std::string TickLabel(double value, bool percent) {
  return percent ? NumberLabel(value * 100) + "%" : NumberLabel(value);
}

std::string TimeLabel(double seconds) {
  const double magnitude = std::abs(seconds);
  if (!std::isfinite(seconds) || seconds == 0 || magnitude >= 1) return NumberLabel(seconds) + " s";
  if (magnitude >= 1e-3) return NumberLabel(seconds * 1e3) + " ms";
  if (magnitude >= 1e-6) return NumberLabel(seconds * 1e6) + " us";
  return NumberLabel(seconds * 1e9) + " ns";
}

PlotLayout LayoutPlot(const PlotSpec& spec) {
  const double text_scale = TextScale(spec);
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  auto extend = [&](const std::vector<Point>& points) {
    for (const Point& p : ValidPoints(points, spec)) {
      x_min = std::min(x_min, p.first), x_max = std::max(x_max, p.first);
      y_min = std::min(y_min, p.second), y_max = std::max(y_max, p.second);
    }
  };
  for (const PlotSeries& s : spec.series) extend(s.points);
  extend(spec.front);
  extend(spec.highlight);

  PlotLayout layout{MakeAxis(x_min, x_max, spec.log_x), MakeAxis(y_min, y_max, spec.log_y), 0, 0, 0, 0};
  const double width = std::max(spec.width, kMinSize), height = std::max(spec.height, kMinSize);
  double y_labels = 0, x_label_half = 0;
  for (double v : layout.y.ticks) y_labels = std::max(y_labels, TextWidth(YLabel(v, spec), text_scale));
  for (double v : layout.x.ticks)
    x_label_half = std::max(x_label_half, 0.5 * TextWidth(XLabel(v, spec), text_scale));
  const double text_h = TextHeight(text_scale);

  const double frame_top = spec.title.empty() ? 24 : 20 + TextHeight(TitleScale(spec)) + 22;
  const double frame_left = 16 + (spec.y_label.empty() ? 0 : text_h + 16) + y_labels + 6 + kTickLength;
  const double frame_bottom =
      height - (16 + (spec.x_label.empty() ? 0 : text_h + 14) + text_h + 6 + kTickLength);
  const double frame_right = width - std::max(24.0, x_label_half + 8 - kInset);
  layout.left = frame_left + kInset;
  layout.top = frame_top + kInset;
  // Keep a usable data rectangle even for tiny images.
  layout.right = std::max(frame_right - kInset, layout.left + 8);
  layout.bottom = std::max(frame_bottom - kInset, layout.top + 8);
  return layout;
}

std::pair<double, double> ToPixel(const PlotLayout& layout, double x, double y) {
  return {layout.left + AxisFraction(layout.x, x) * (layout.right - layout.left),
          layout.bottom - AxisFraction(layout.y, y) * (layout.bottom - layout.top)};
}

std::vector<std::uint8_t> RenderPlot(const PlotSpec& spec) {
  const double text_scale = TextScale(spec);
  const int width = std::max(spec.width, kMinSize), height = std::max(spec.height, kMinSize);
  Canvas canvas(width, height);
  const PlotLayout layout = LayoutPlot(spec);
  const Frame f = FrameOf(layout);

  DrawGrid(canvas, layout);
  canvas.SetClip(f.left + 1, f.top + 1, f.right - 1, f.bottom - 1);

  for (double v : spec.y_reference_lines) {
    if (!Valid({layout.x.min, v}, spec) || !InRange(layout, {layout.x.min, v})) continue;
    const double y = std::floor(ToPixel(layout, layout.x.min, v).second) + 0.5;
    Polyline(canvas, {{f.left, y}, {f.right, y}}, 1.5, kReference, 3, 4);
  }

  // The front as a wide band under the series (so they stay visible where they lie on it), the
  // series' lines under all markers, then the front's rings and the highlighted points on top.
  std::vector<std::vector<Point>> pixel_lines;
  bool any_point = false;
  const std::vector<Point> front = ValidPoints(spec.front, spec);
  const std::vector<Point> front_pixels = ToPixels(layout, front);
  Polyline(canvas, front_pixels, kFrontBand, kFrontBandColor);
  for (const PlotSeries& s : spec.series) {
    pixel_lines.push_back(ToPixels(layout, ValidPoints(s.points, spec)));
    if (s.connect) Polyline(canvas, pixel_lines.back(), kSeriesLine, s.color);
  }
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    for (const Point& p : ValidPoints(spec.series[i].points, spec)) {
      if (!InRange(layout, p)) continue;
      const auto [x, y] = ToPixel(layout, p.first, p.second);
      Marker(canvas, x, y, spec.series[i].color);
      any_point = true;
    }
  }
  pixel_lines.push_back(front_pixels);
  for (const Point& p : front) {
    if (!InRange(layout, p)) continue;
    const auto [x, y] = ToPixel(layout, p.first, p.second);
    FrontMarker(canvas, x, y);
    any_point = true;
  }
  const std::vector<Point> highlight = ValidPoints(spec.highlight, spec);
  pixel_lines.push_back(ToPixels(layout, highlight));
  for (const Point& p : highlight) {
    if (!InRange(layout, p)) continue;
    const auto [x, y] = ToPixel(layout, p.first, p.second);
    Cross(canvas, x, y);
    any_point = true;
  }

  // Reference labels above their line at the right end, on a white backing.
  canvas.ResetClip();
  for (double v : spec.y_reference_lines) {
    if (!Valid({layout.x.min, v}, spec) || !InRange(layout, {layout.x.min, v})) continue;
    const double y = std::floor(ToPixel(layout, layout.x.min, v).second) + 0.5;
    const std::string label = TickLabel(v, spec.y_percent);
    const TextBox box = PlaceText(f.right - 6, y - 4, label, text_scale, 1, 1, false);
    canvas.FillRect(box.x0 - 3, box.y0 - 3, box.x1 + 3, box.y1 + 2, kWhite, 0.85);
    DrawText(canvas, f.right - 6, y - 4, label, text_scale, kReference, 1, 1);
  }

  // The frame, ticks and labels.
  canvas.Line(f.left, f.top, f.right, f.top, 1.5, kFrame);
  canvas.Line(f.left, f.bottom, f.right, f.bottom, 1.5, kFrame);
  canvas.Line(f.left, f.top, f.left, f.bottom, 1.5, kFrame);
  canvas.Line(f.right, f.top, f.right, f.bottom, 1.5, kFrame);
  DrawTicks(canvas, layout, spec);
  if (!spec.title.empty())
    DrawText(canvas, 0.5 * (f.left + f.right), 20, spec.title, TitleScale(spec), kText, 0.5, 0);
  if (!spec.x_label.empty()) {
    DrawText(canvas, 0.5 * (f.left + f.right), height - 16, spec.x_label, text_scale, kText, 0.5, 1);
  }
  if (!spec.y_label.empty()) {
    DrawText(canvas, 16, 0.5 * (f.top + f.bottom), spec.y_label, text_scale, kText, 0.5, 0, true);
  }
  if (!any_point) {
    DrawText(canvas, 0.5 * (f.left + f.right), 0.5 * (f.top + f.bottom), "no data", TitleScale(spec), kFrame,
             0.5, 0.5);
  }
  DrawLegend(canvas, layout, spec, pixel_lines);
  return canvas.Take();
}

}  // namespace sky::app
