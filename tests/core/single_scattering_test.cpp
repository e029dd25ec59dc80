// The reference's single scattering: closed forms for uniform slabs, an independent brute-force
// integration of the default Earth, convergence in its tolerance, the planet's shadow, symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "tests/core/test_atmospheres.h"

namespace sky::core {
namespace {

double MaxRelativeDifference(const Rgb& a, const Rgb& b) {
  double m = 0.0;
  for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a[c] - b[c]) / std::max(std::abs(b[c]), 1e-300));
  return m;
}

TEST(SingleScattering, UniformSlabWithSunAtZenithMatchesClosedForm) {
  // Looking up with the sun overhead, every scattering point sees view + sun paths summing to the
  // layer thickness H, so L = E beta P(0) H exp(-beta H) exactly, thin or thick.
  const Rgb beta{1e-3, 0.01, 0.05};
  const Atmosphere atmosphere = testing::UniformRayleigh(beta);
  const ReferenceIntegrator ref(atmosphere);
  const double h = atmosphere.planet.atmosphere_height_km;
  const Rgb sun{1.0, 2.0, 0.5};
  const Rgb got = ref.SingleScattering({0, 0, 0}, {0, 1, 0}, {0, 1, 0}, sun);
  for (int c = 0; c < 3; ++c) {
    const double expected = sun[c] * beta[c] * RayleighPhase(1.0) * h * std::exp(-beta[c] * h);
    EXPECT_NEAR(got[c], expected, 1e-8 * expected);
  }
}

TEST(SingleScattering, OpticallyThinSlabIsBetaTimesPhaseTimesChord) {
  // Optical depth <= 1e-6 along every path: L = E beta P(theta) * (chord length) to 1e-6.
  const double beta = 1e-9;
  const Atmosphere atmosphere = testing::UniformRayleigh(Rgb(beta));
  const ReferenceIntegrator ref(atmosphere);
  const glm::dvec3 camera{0, 2, 0};
  const glm::dvec3 sun = DirectionFromAngles(20.0, 30.0);
  const glm::dvec3 center = PlanetCenter(atmosphere.planet.radius_km);
  for (const auto& [elevation, azimuth] : {std::pair{90.0, 0.0}, {45.0, 10.0}, {5.0, 180.0}, {0.0, -60.0}}) {
    const glm::dvec3 view = DirectionFromAngles(elevation, azimuth);
    const double chord = IntersectSphere(camera, view, center, atmosphere.planet.radius_km + 100.0)->t1;
    const double expected = beta * RayleighPhase(glm::dot(view, sun)) * chord;
    EXPECT_NEAR(ref.SingleScattering(camera, view, sun, Rgb(1.0)).g, expected, 2e-6 * expected) << elevation;
  }
}

TEST(SingleScattering, ZeroCoefficientsGiveExactlyZero) {
  const ReferenceIntegrator ref(testing::Vacuum());
  for (double elevation : {-10.0, 0.0, 0.5, 30.0, 90.0}) {
    EXPECT_EQ(ref.SingleScattering({0, 1, 0}, DirectionFromAngles(elevation, 20), DirectionFromAngles(10, 0), Rgb(1)),
              Rgb(0.0));
  }
}

// An independent integration: composite Simpson along the view ray with a cumulative trapezoid
// for the view optical depth and Simpson toward the sun. Valid for a daytime sun (no shadow edge).
Rgb BruteForce(const Atmosphere& atmosphere, const glm::dvec3& camera, const glm::dvec3& view,
               const glm::dvec3& sun, int n) {
  const glm::dvec3 center = PlanetCenter(atmosphere.planet.radius_km);
  const double top = atmosphere.planet.radius_km + atmosphere.planet.atmosphere_height_km;
  const double length = IntersectSphere(camera, view, center, top)->t1;
  const auto sigma = [&](const glm::dvec3& x) {
    return Extinction(atmosphere, DensitiesAt(atmosphere, glm::length(x - center) - atmosphere.planet.radius_km));
  };
  const auto sun_depth = [&](const glm::dvec3& x) {
    const double l = IntersectSphere(x, sun, center, top)->t1;
    const int m = 600;
    Rgb sum = sigma(x) + sigma(x + sun * l);
    for (int j = 1; j < m; ++j) sum += (j % 2 ? 4.0 : 2.0) * sigma(x + sun * (l * j / m));
    return sum * (l / m / 3.0);
  };
  const double cos_theta = glm::dot(view, sun);
  const Rgb rs = atmosphere.rayleigh.scattering_per_km * RayleighPhase(cos_theta);
  const Rgb ms = atmosphere.mie.scattering_per_km * MiePhaseValue(atmosphere.mie, cos_theta);
  const double h = length / n;
  Rgb depth(0.0);
  Rgb previous_sigma = sigma(camera);
  Rgb sum(0.0);
  for (int i = 0; i <= n; ++i) {
    const glm::dvec3 x = camera + view * (h * i);
    const Rgb s = sigma(x);
    if (i > 0) depth += 0.5 * h * (s + previous_sigma);
    previous_sigma = s;
    const Densities d = DensitiesAt(atmosphere, glm::length(x - center) - atmosphere.planet.radius_km);
    const Rgb tau = depth + sun_depth(x);
    const Rgb f = (rs * d.rayleigh + ms * d.mie) * Rgb(std::exp(-tau.r), std::exp(-tau.g), std::exp(-tau.b));
    sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * f;
  }
  return sum * (h / 3.0);
}

TEST(SingleScattering, DefaultEarthAgreesWithBruteForceTo1e5) {
  const Atmosphere earth;
  const ReferenceIntegrator ref(earth);
  const glm::dvec3 sun = DirectionFromAngles(30.0, 0.0);
  for (const auto& [elevation, azimuth] : {std::pair{90.0, 0.0}, {20.0, 0.0}, {10.0, 90.0}, {3.0, 180.0}}) {
    const glm::dvec3 view = DirectionFromAngles(elevation, azimuth);
    const Rgb brute = BruteForce(earth, {0, 0, 0}, view, sun, 20000);
    EXPECT_LT(MaxRelativeDifference(ref.SingleScattering({0, 0, 0}, view, sun, Rgb(1)), brute), 1e-5)
        << "elevation " << elevation;
  }
}

TEST(SingleScattering, DefaultToleranceHasConvergedTo1e5) {
  // Against a 1000x tighter tolerance, over sky, horizon, ground, sunset and twilight geometry.
  const Atmosphere earth;
  const ReferenceIntegrator ref(earth);
  const ReferenceIntegrator tight(earth, {.relative_tolerance = 1e-11, .max_depth = 20, .max_subdivisions = 20000});
  for (double sun_elevation : {45.0, 2.0, -3.0}) {
    const glm::dvec3 sun = DirectionFromAngles(sun_elevation, 0.0);
    for (double elevation : {89.0, 10.0, 1.0, 0.0, -0.5, -20.0}) {
      for (double azimuth : {0.0, 120.0}) {
        for (const glm::dvec3 camera : {glm::dvec3(0, 0.2, 0), glm::dvec3(0, 60, 0)}) {
          const glm::dvec3 view = DirectionFromAngles(elevation, azimuth);
          const Rgb a = ref.SingleScattering(camera, view, sun, Rgb(1));
          const Rgb b = tight.SingleScattering(camera, view, sun, Rgb(1));
          if (b == Rgb(0.0)) {
            EXPECT_EQ(a, b);
            continue;
          }
          EXPECT_LT(MaxRelativeDifference(a, b), 1e-5)
              << "sun " << sun_elevation << " view " << elevation << "/" << azimuth << " camera " << camera.y;
        }
      }
    }
  }
}

TEST(SingleScattering, SunBelowHorizonLeavesShadowedSkyDark) {
  const ReferenceIntegrator ref{Atmosphere{}};
  const glm::dvec3 up{0, 1, 0};
  // At -30 deg the whole zenith column (up to 100 km) is in the planet's shadow: exactly black.
  EXPECT_EQ(ref.SingleScattering({0, 0, 0}, up, DirectionFromAngles(-30, 0), Rgb(1)), Rgb(0.0));
  EXPECT_EQ(ref.SingleScattering({0, 0, 0}, DirectionFromAngles(20, 180), DirectionFromAngles(-30, 0), Rgb(1)),
            Rgb(0.0));
  // At -10 deg only the thin top of the column (above ~98 km) is lit.
  const Rgb night = ref.SingleScattering({0, 0, 0}, up, DirectionFromAngles(-10, 0), Rgb(1));
  const Rgb day = ref.SingleScattering({0, 0, 0}, up, DirectionFromAngles(10, 0), Rgb(1));
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(day[c], 0.0);
    EXPECT_LT(night[c], 1e-4 * day[c]);
  }
}

TEST(SingleScattering, GroundIsBlackAndEndsTheRay) {
  const ReferenceIntegrator ref{Atmosphere{}};
  const glm::dvec3 sun = DirectionFromAngles(30, 0);
  EXPECT_EQ(ref.SingleScattering({0, 0, 0}, {0, -1, 0}, sun, Rgb(1)), Rgb(0.0));
  // From 10 km up, looking down gives only the light scattered in the 10 km above the ground.
  const Rgb down = ref.SingleScattering({0, 10, 0}, {0, -1, 0}, sun, Rgb(1));
  const Rgb up = ref.SingleScattering({0, 10, 0}, {0, 1, 0}, sun, Rgb(1));
  EXPECT_GT(down.b, 0.0);
  EXPECT_GT(down.b, up.b);  // the dense lower layer dominates
}

TEST(SingleScattering, MirroredSunAzimuthMirrorsTheSky) {
  const ReferenceIntegrator ref{Atmosphere{}};
  for (double azimuth : {10.0, 75.0, 160.0}) {
    const Rgb a = ref.SingleScattering({0, 1, 0}, DirectionFromAngles(5, azimuth), DirectionFromAngles(8, 30), Rgb(1));
    const Rgb b = ref.SingleScattering({0, 1, 0}, DirectionFromAngles(5, -azimuth), DirectionFromAngles(8, -30), Rgb(1));
    EXPECT_LT(MaxRelativeDifference(a, b), 1e-9);
  }
}

TEST(SingleScattering, IsLinearInSunIrradiance) {
  const ReferenceIntegrator ref{Atmosphere{}};
  const glm::dvec3 view = DirectionFromAngles(15, 40), sun = DirectionFromAngles(20, 0);
  const Rgb one = ref.SingleScattering({0, 1, 0}, view, sun, Rgb(1));
  const Rgb scaled = ref.SingleScattering({0, 1, 0}, view, sun, Rgb(3.0, 0.5, 1e4));
  EXPECT_LT(MaxRelativeDifference(scaled, one * Rgb(3.0, 0.5, 1e4)), 1e-14);
}

TEST(SingleScattering, CameraInSpaceSeesTheAtmosphereFromOutside) {
  const ReferenceIntegrator ref{Atmosphere{}};
  const glm::dvec3 sun = DirectionFromAngles(30, 0);
  // Looking away from the planet from 1000 km: nothing to scatter.
  EXPECT_EQ(ref.SingleScattering({0, 1000, 0}, {0, 1, 0}, sun, Rgb(1)), Rgb(0.0));
  // Looking down onto the sunlit side: the whole column, like looking down from the top.
  const Rgb from_space = ref.SingleScattering({0, 1000, 0}, {0, -1, 0}, sun, Rgb(1));
  const Rgb from_top = ref.SingleScattering({0, 100, 0}, {0, -1, 0}, sun, Rgb(1));
  EXPECT_LT(MaxRelativeDifference(from_space, from_top), 1e-8);
}

}  // namespace
}  // namespace sky::core
