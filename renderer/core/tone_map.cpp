// The display transform in double (renderer/core/tone_map.h).
#include "renderer/core/tone_map.h"

#include <algorithm>
#include <cmath>

namespace sky::core {

double AcesCurve(double x) {
  return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

double EncodeSrgb(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

Rgb DisplayValue(const Rgb& radiance, double exposure_ev, Tonemap tonemap) {
  const double scale = std::exp2(exposure_ev);
  Rgb display(0.0);
  for (int c = 0; c < 3; ++c) {
    double x = radiance[c] * scale;
    if (!std::isfinite(x) || x < 0.0) x = 0.0;
    double mapped = 0.0;
    switch (tonemap) {
      case Tonemap::kAces: mapped = AcesCurve(x); break;
      case Tonemap::kReinhard: mapped = x / (1.0 + x); break;
      case Tonemap::kNone: mapped = std::min(x, 1.0); break;
    }
    display[c] = EncodeSrgb(mapped);
  }
  return display;
}

}  // namespace sky::core
