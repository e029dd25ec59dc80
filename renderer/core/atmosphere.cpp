// Density profiles, phase functions and extinction; see atmosphere.h.
#include "renderer/core/atmosphere.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/geometry.h"

namespace sky::core {

double ExpNegative(double x) { return x < kExpUnderflow ? std::exp(-x) : 0.0; }

double ExponentialDensity(double altitude_km, double scale_height_km) {
  return ExpNegative(std::max(altitude_km, 0.0) / scale_height_km);
}

double TentDensity(double altitude_km, double peak_altitude_km, double half_width_km) {
  return std::max(0.0, 1.0 - std::abs(altitude_km - peak_altitude_km) / half_width_km);
}

Densities DensitiesAt(const Atmosphere& atmosphere, double altitude_km) {
  const double h = std::clamp(altitude_km, 0.0, atmosphere.planet.atmosphere_height_km);
  return {ExponentialDensity(h, atmosphere.rayleigh.scale_height_km),
          ExponentialDensity(h, atmosphere.mie.scale_height_km),
          TentDensity(h, atmosphere.ozone.peak_altitude_km, atmosphere.ozone.half_width_km)};
}

Rgb Extinction(const Atmosphere& atmosphere, const Densities& densities) {
  return atmosphere.rayleigh.scattering_per_km * densities.rayleigh +
         (atmosphere.mie.scattering_per_km + atmosphere.mie.absorption_per_km) * densities.mie +
         atmosphere.ozone.absorption_per_km * densities.ozone;
}

double RayleighPhase(double cos_theta) {
  const double c = ClampCos(cos_theta);
  return 3.0 / (16.0 * kPi) * (1.0 + c * c);
}

double CornetteShanksPhase(double cos_theta, double g) {
  const double c = ClampCos(cos_theta);
  const double g2 = g * g;
  const double denom = 1.0 + g2 - 2.0 * g * c;
  return 3.0 / (8.0 * kPi) * (1.0 - g2) * (1.0 + c * c) / ((2.0 + g2) * denom * std::sqrt(denom));
}

double HenyeyGreensteinPhase(double cos_theta, double g) {
  const double c = ClampCos(cos_theta);
  const double g2 = g * g;
  const double denom = 1.0 + g2 - 2.0 * g * c;
  return (1.0 - g2) / (4.0 * kPi * denom * std::sqrt(denom));
}

double MiePhaseValue(const Mie& mie, double cos_theta) {
  const double g = std::clamp(mie.g, -kMaxAbsG, kMaxAbsG);
  return mie.phase == MiePhase::kCornetteShanks ? CornetteShanksPhase(cos_theta, g)
                                                : HenyeyGreensteinPhase(cos_theta, g);
}

}  // namespace sky::core
