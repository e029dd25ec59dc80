// Colour × scale <-> per-km coefficients, and the logarithmic slider mapping; see coefficient_color.h.
#include "ui/coefficient_color.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace sky::ui {

ColorScale ToColorScale(const core::Rgb& coefficients) {
  const core::Rgb c = glm::max(coefficients, core::Rgb(0.0));
  const double scale = std::max({c.r, c.g, c.b});
  if (!(scale > 0.0) || !std::isfinite(scale)) return {core::Rgb(1.0), 0.0};
  return {c / scale, scale};
}

core::Rgb ToCoefficients(const ColorScale& color_scale) {
  const core::Rgb color = glm::clamp(color_scale.color, core::Rgb(0.0), core::Rgb(1.0));
  return color * std::max(color_scale.scale, 0.0);
}

double LogSliderValue(double position, double min, double max) {
  const double t = std::clamp(position, 0.0, 1.0);
  return min * std::pow(max / min, t);
}

double LogSliderPosition(double value, double min, double max) {
  if (!(value > min)) return 0.0;
  if (value >= max) return 1.0;
  return std::log(value / min) / std::log(max / min);
}

}  // namespace sky::ui
