// Atmosphere physics shared by every method: density profiles, phase functions, extinction.
// Formulas: shared/design/references.md (Hillaire 2020, Bruneton 2017).
#pragma once

#include "renderer/core/scene.h"

namespace sky::core {

// Relative densities (1 at the reference altitude) of the three constituents at an altitude in km.
// Altitudes are clamped to [0, atmosphere height]: below the ground counts as the ground.
struct Densities {
  double rayleigh;
  double mie;
  double ozone;
};
Densities DensitiesAt(const Atmosphere& atmosphere, double altitude_km);
// exp(-x), flushed to 0 where it would leave the normal range (x >= 690, exp(-690) ~ 1e-300):
// subnormal values are physically irrelevant here, slow, and defeat relative error tolerances.
inline constexpr double kExpUnderflow = 690.0;
double ExpNegative(double x);
double ExponentialDensity(double altitude_km, double scale_height_km);
double TentDensity(double altitude_km, double peak_altitude_km, double half_width_km);

// Extinction per km for densities integrated (or sampled) per constituent:
// sigma_t = beta_R rho_R + (beta_Ms + beta_Ma) rho_M + beta_O rho_O.
Rgb Extinction(const Atmosphere& atmosphere, const Densities& densities);

// Phase functions in 1/sr of cos_theta, the cosine between the view direction and the direction
// toward the sun. Each integrates to 1 over the sphere.
double RayleighPhase(double cos_theta);
double CornetteShanksPhase(double cos_theta, double g);
double HenyeyGreensteinPhase(double cos_theta, double g);
double MiePhaseValue(const Mie& mie, double cos_theta);

// Clamp limits for g (shared with preset validation): |g| <= 0.999 keeps both phases finite.
inline constexpr double kMaxAbsG = 0.999;

}  // namespace sky::core
