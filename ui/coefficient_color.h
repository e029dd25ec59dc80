// Coefficients edited the way engines present them: an HDR colour whose largest channel is 1,
// times a scale on a logarithmic slider (per km). Pure functions, no ImGui.
#pragma once

#include "renderer/core/scene.h"

namespace sky::ui {

struct ColorScale {
  core::Rgb color{1.0, 1.0, 1.0};  // largest channel 1 (or all 1 for a zero coefficient)
  double scale = 0.0;               // the largest channel of the coefficient, per km
};

// coefficients = color * scale. A zero (or negative, clamped to 0) coefficient keeps a white
// colour and scale 0, so raising the scale again starts from grey rather than from black.
ColorScale ToColorScale(const core::Rgb& coefficients);
core::Rgb ToCoefficients(const ColorScale& color_scale);

// A logarithmic slider over [min, max] (min > 0): position in [0, 1] <-> value. Values at or below
// `min` map to 0, so a slider can still reach an exact zero through a separate toggle or field.
double LogSliderValue(double position, double min, double max);
double LogSliderPosition(double value, double min, double max);

}  // namespace sky::ui
