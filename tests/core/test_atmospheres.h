// Atmospheres built for the core tests: vacuum, uniform layers and single constituents.
#pragma once

#include "renderer/core/scene.h"

namespace sky::core::testing {

inline Atmosphere Vacuum() {
  Atmosphere a;
  a.rayleigh.scattering_per_km = Rgb(0.0);
  a.mie.scattering_per_km = Rgb(0.0);
  a.mie.absorption_per_km = Rgb(0.0);
  a.ozone.absorption_per_km = Rgb(0.0);
  return a;
}

// A Rayleigh-only layer whose density is 1 to 1e-10 everywhere in it: exp(-h / 1e12).
inline Atmosphere UniformRayleigh(const Rgb& scattering_per_km) {
  Atmosphere a = Vacuum();
  a.rayleigh.scattering_per_km = scattering_per_km;
  a.rayleigh.scale_height_km = 1e12;
  return a;
}

}  // namespace sky::core::testing
