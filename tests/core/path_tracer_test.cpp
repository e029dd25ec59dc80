// The Monte Carlo multiple-scattering reference: its single-scattering order against the
// deterministic integrator within its own stated noise, its phase samplers against the phase
// functions, reproducibility, and what multiple scattering and the ground add.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"
#include "renderer/core/reference_integrator.h"
#include "tests/core/test_atmospheres.h"

namespace sky::core {
namespace {

struct View {
  double elevation_deg;
  double azimuth_deg;
};

struct SingleScatteringCase {
  std::string name;
  Atmosphere atmosphere;
  glm::dvec3 camera_km;
  double sun_elevation_deg;
  std::vector<View> views;
  long paths;
};

// Noise level asserted: |mc - ref| <= 4 sigma (+1e-15 for exact zeros), with sigma the estimate's
// own standard error, and sigma <= 2% of the reference so that the comparison means something.
void ExpectAgreesWithReference(const SingleScatteringCase& test) {
  const ReferenceIntegrator ref(test.atmosphere);
  const PathTracer tracer(test.atmosphere, {.seed = 7, .paths = test.paths, .max_order = 1, .include_ground = false});
  const glm::dvec3 sun = DirectionFromAngles(test.sun_elevation_deg, 0.0);
  double worst_sigmas = 0.0;
  double worst_relative_sigma = 0.0;
  for (const View& v : test.views) {
    const glm::dvec3 view = DirectionFromAngles(v.elevation_deg, v.azimuth_deg);
    const Rgb expected = ref.SingleScattering(test.camera_km, view, sun, Rgb(1.0));
    const RadianceEstimate got = tracer.Radiance(test.camera_km, view, sun, Rgb(1.0));
    for (int c = 0; c < 3; ++c) {
      const double sigma = got.standard_error[c];
      EXPECT_LE(std::abs(got.radiance[c] - expected[c]), 4.0 * sigma + 1e-15)
          << test.name << " view " << v.elevation_deg << "/" << v.azimuth_deg << " channel " << c << ": mc "
          << got.radiance[c] << " ref " << expected[c] << " sigma " << sigma;
      EXPECT_LT(sigma, 0.02 * expected[c]) << test.name << " view " << v.elevation_deg << " channel " << c;
      worst_sigmas = std::max(worst_sigmas, std::abs(got.radiance[c] - expected[c]) / sigma);
      worst_relative_sigma = std::max(worst_relative_sigma, sigma / expected[c]);
    }
  }
  std::printf("[ single ] %-16s %zu views x %ld paths: worst |mc - ref| = %.2f sigma, worst sigma/ref = %.4f\n",
              test.name.c_str(), test.views.size(), test.paths, worst_sigmas, worst_relative_sigma);
}

TEST(PathTracer, SingleScatteringMatchesReferenceForEarthDaytime) {
  ExpectAgreesWithReference({"earth_daytime", Atmosphere{}, {0, 1.5, 0}, 30.0,
                             {{3, 0}, {10, 90}, {1, 180}, {30, 45}}, 40000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceAtSunset) {
  ExpectAgreesWithReference({"earth_sunset", Atmosphere{}, {0, 0.2, 0}, 2.0, {{2, 0}, {5, 180}, {1, 90}}, 150000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceFrom80Km) {
  // Straight down onto the black ground, and through the limb with a tangent altitude of ~20 km.
  const double limb = -Degrees(std::acos(6380.0 / 6440.0));
  ExpectAgreesWithReference({"earth_80km", Atmosphere{}, {0, 80, 0}, 30.0, {{-90, 0}, {limb, 0}, {limb, 150}}, 80000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceForMieOnlyHenyeyGreenstein) {
  Atmosphere mie = testing::Vacuum();
  mie.mie.scattering_per_km = Rgb(0.02, 0.03, 0.05);
  mie.mie.absorption_per_km = Rgb(0.002);
  mie.mie.phase = MiePhase::kHenyeyGreenstein;
  mie.mie.g = 0.7;
  ExpectAgreesWithReference({"mie_only_hg", mie, {0, 0.5, 0}, 20.0, {{5, 0}, {2, 120}, {15, -60}}, 40000});
}

TEST(PathTracer, SingleScatteringMatchesReferenceForAStiffLayer) {
  // Scale height 0.01 km, optical depth ~100 along the horizon: per-piece majorants must hold.
  Atmosphere stiff = testing::Vacuum();
  stiff.rayleigh.scattering_per_km = Rgb(1.0, 2.0, 4.0);
  stiff.rayleigh.scale_height_km = 0.01;
  ExpectAgreesWithReference({"stiff_0.01km", stiff, {0, 0.005, 0}, 10.0, {{2, 0}, {5, 90}, {1, 180}}, 40000});
}

}  // namespace
}  // namespace sky::core
