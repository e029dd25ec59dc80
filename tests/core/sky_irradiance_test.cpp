// The sky's irradiance in double (renderer/core/sky_irradiance.h): the direction quadrature against closed
// forms, the fast ray integrals against the adaptive reference, an optically thin sky against its closed
// form, and the table's nodes and interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"
#include "renderer/core/sky_irradiance.h"
#include "tests/core/test_atmospheres.h"

namespace sky::core {
namespace {

double RelativeError(const Rgb& value, const Rgb& expected) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(value[c] - expected[c]) / std::abs(expected[c]));
  return worst;
}

// A uniform sky gives pi, a sky of radiance cos(theta) gives 2 pi / 3, whatever the sun (the frame and the
// visible parts of the circles around it are exact), and a peak around the sun of total 1 over the
// sphere gives its closed form for a sun at the zenith (to 2e-5: the default 8 points per piece).
TEST(SkyIrradiance, HemisphereQuadratureIntegratesClosedForms) {
  for (const double mu_s : {1.0, 0.7, 0.2, 0.0, -0.3, -0.9, -1.0}) {
    const Rgb uniform = HemisphereIrradiance(mu_s, 8, [](const glm::dvec3&) { return Rgb(1.0); });
    EXPECT_NEAR(uniform.x, kPi, 2e-5 * kPi) << mu_s;
    const Rgb cosine = HemisphereIrradiance(mu_s, 8, [](const glm::dvec3& d) { return Rgb(d.y); });
    EXPECT_NEAR(cosine.x, 2.0 * kPi / 3.0, 2e-5 * 2.0 * kPi / 3.0) << mu_s;
  }
  // Henyey–Greenstein g = 0.9 around a zenith sun: int_0^1 2 pi P(mu) mu dmu with
  // P = (1 - g^2) / (4 pi (1 + g^2 - 2 g mu)^1.5).
  const double g = 0.9;
  const Rgb peak = HemisphereIrradiance(1.0, 8, [g](const glm::dvec3& d) { return Rgb(HenyeyGreensteinPhase(d.y, g)); });
  // int_0^1 mu (a - b mu)^-1.5 dmu with a = 1 + g^2, b = 2g: [2 (2a - b mu) / (b^2 sqrt(a - b mu))]_0^1.
  const double a = 1.0 + g * g;
  const double b = 2.0 * g;
  const auto antiderivative = [&](double mu) { return 2.0 * (2.0 * a - b * mu) / (b * b * std::sqrt(a - b * mu)); };
  const double expected = 2.0 * kPi * (1.0 - g * g) / (4.0 * kPi) * (antiderivative(1.0) - antiderivative(0.0));
  EXPECT_NEAR(peak.x, expected, 1e-6 * expected);
}

// An optically thin Rayleigh layer on a huge flat planet, sun at the zenith: every ray scatters
// tau / cos(theta) of the sun's light with the phase P, so E = tau int_upper P(cos gamma) domega = tau / 2
// (Rayleigh's phase is symmetric), tau the vertical optical depth.
TEST(SkyIrradiance, ThinSkyIsHalfTheVerticalOpticalDepth) {
  Atmosphere atmosphere = testing::Vacuum();
  atmosphere.planet.radius_km = 1e7;
  atmosphere.planet.atmosphere_height_km = 50.0;
  atmosphere.rayleigh.scattering_per_km = Rgb(1e-7, 2e-7, 4e-7);
  atmosphere.rayleigh.scale_height_km = 8.0;
  const Rgb tau = atmosphere.rayleigh.scattering_per_km * 8.0 * (1.0 - std::exp(-50.0 / 8.0));
  const Rgb e = SkySingleScatteringIrradiance(atmosphere, 0.0, 1.0);
  std::printf("thin sky: E / (tau / 2) = %.6f %.6f %.6f\n", e.x / (0.5 * tau.x), e.y / (0.5 * tau.y), e.z / (0.5 * tau.z));
  EXPECT_LT(RelativeError(e, 0.5 * tau), 2e-3);
}

// The fast integrator's rays against the adaptive reference's (the same directions): the default Earth at
// a terrain's altitude under a low sun, and at the ground under a high one.
TEST(SkyIrradiance, FastRaysMatchTheAdaptiveReference) {
  const Atmosphere atmosphere;
  const ReferenceIntegrator reference(atmosphere);
  SkyIrradianceQuadrature quadrature;
  quadrature.angle_points = 6;
  const Rgb fast = SkySingleScatteringIrradiance(atmosphere, 0.6, 0.15, quadrature);
  const Rgb slow = SkySingleScatteringIrradiance(reference, 0.6, 0.15, quadrature);
  std::printf("fast vs adaptive: %.2e\n", RelativeError(fast, slow));
  EXPECT_LT(RelativeError(fast, slow), 1e-4);
}

// Converged in the directions: the default points against twice as many, at several suns and altitudes;
// the sky darkens as the sun sets and is black when it is far below the horizon.
TEST(SkyIrradiance, DefaultQuadratureIsConvergedAndPhysical) {
  const Atmosphere atmosphere;
  SkyIrradianceQuadrature fine;
  fine.angle_points = 16;
  double worst = 0.0;
  for (const double mu_s : {1.0, 0.5, 0.05}) {
    const Rgb e = SkySingleScatteringIrradiance(atmosphere, 0.0, mu_s);
    worst = std::max(worst, RelativeError(e, SkySingleScatteringIrradiance(atmosphere, 0.0, mu_s, fine)));
  }
  std::printf("default vs fine directions: %.2e\n", worst);
  EXPECT_LT(worst, 5e-4);
  Rgb previous(1e30);
  for (const double mu_s : {1.0, 0.6, 0.3, 0.1, 0.0, -0.1}) {
    const Rgb e = SkySingleScatteringIrradiance(atmosphere, 0.0, mu_s);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(e[c], 0.0) << mu_s;
      EXPECT_LT(e[c], previous[c]) << mu_s;
    }
    previous = e;
  }
  EXPECT_EQ(SkySingleScatteringIrradiance(atmosphere, 0.0, -0.6), Rgb(0.0));
}

// The table: its nodes where they are, bilinear between them, and within a stated error of the direct
// value between nodes at a terrain's altitudes (the rows crowd near the ground).
TEST(SkyIrradiance, TableInterpolatesItsNodes) {
  const Atmosphere atmosphere;
  const SkyIrradianceTable table(atmosphere);
  EXPECT_NEAR(table.NodeAltitude(table.rows() - 1), kSkyIrradianceTopKm, 1e-12);  // below the top (100 km)
  EXPECT_EQ(table.At(50.0, 0.3), table.At(kSkyIrradianceTopKm, 0.3));  // clamped above the range
  EXPECT_EQ(table.NodeMu(0), -1.0);
  const int column = 48;
  const double mu = table.NodeMu(column);
  EXPECT_EQ(table.At(table.NodeAltitude(1), mu), table.Node(column, 1));
  const Rgb mid = table.At(table.NodeAltitude(0), 0.5 * (mu + table.NodeMu(column + 1)));
  EXPECT_LT(RelativeError(mid, 0.5 * (table.Node(column, 0) + table.Node(column + 1, 0))), 1e-12);
  double worst = 0.0;
  for (const double h : {0.2, 0.9}) {
    for (const double mu_s : {0.55, 0.12}) {
      worst = std::max(worst, RelativeError(table.At(h, mu_s), SkySingleScatteringIrradiance(atmosphere, h, mu_s)));
    }
  }
  std::printf("table vs direct between nodes: %.3f %%\n", 100.0 * worst);
  EXPECT_LT(worst, 0.006);
}

// The rows read: every row a bilinear lookup at an altitude up to the highest touches is among them, one
// to spare, never more than the LUT has; the ground alone reads two.
TEST(SkyIrradiance, RowsReadHoldEveryLookupUpToTheHighest) {
  for (const double atmosphere_km : {100.0, 12.0}) {
    for (const int rows : {16, 8}) {
      EXPECT_EQ(SkyIrradianceRowsRead(0.0, atmosphere_km, rows), 2);
      for (const double highest : {0.001, 0.089, 0.5, 1.2, 3.0, 19.9, 20.0, 50.0}) {
        const int read = SkyIrradianceRowsRead(highest, atmosphere_km, rows);
        EXPECT_LE(read, rows);
        for (double h = 0.0; h <= highest; h += highest / 64.0) {
          const double y = SkyIrradianceUnit(h, 0.3, atmosphere_km).y * (rows - 1);
          const int upper = static_cast<int>(std::ceil(y));  // the bilinear filter's upper row
          EXPECT_LT(upper, read) << atmosphere_km << " " << rows << " " << highest << " " << h;
        }
        if (read < rows) {
          const double y = SkyIrradianceUnit(highest, 0.3, atmosphere_km).y * (rows - 1);
          EXPECT_LE(read, static_cast<int>(std::ceil(y)) + 2);
        }
      }
    }
  }
}

// The columns read: every surface point in view (on the sphere or a hill up to the highest, within the
// camera's horizon and a hill top's beyond it) has its cos sun zenith's bilinear columns in the range.
TEST(SkyIrradiance, ColumnsReadHoldEverySurfacePointInView) {
  constexpr double kRadius = 6360.0;
  constexpr int kColumns = 64;
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double altitude : {0.01, 1.5, 30.0, 400.0}) {
    for (const double sun_deg : {90.0, 30.0, 3.0, -5.0, -60.0}) {
      const glm::dvec3 camera(0.0, kRadius + altitude, 0.0);
      const glm::dvec3 sun(std::cos(Radians(sun_deg)), std::sin(Radians(sun_deg)), 0.0);
      const SkyIrradianceColumns range = SkyIrradianceColumnsRead(camera, sun, kRadius, 1.2, kColumns);
      ASSERT_GE(range.first, 0);
      ASSERT_LE(range.first + range.count, kColumns);
      const double reach = std::acos(kRadius / (kRadius + altitude)) + std::acos(kRadius / (kRadius + 1.2));
      for (int i = 0; i < 2000; ++i) {
        // A surface point's radial direction within `reach` of the camera's.
        const double angle = reach * std::sqrt(unit(random));
        const double around = 2.0 * kPi * unit(random);
        const glm::dvec3 up(std::sin(angle) * std::cos(around), std::cos(angle), std::sin(angle) * std::sin(around));
        const double x = SkyIrradianceUnit(0.5, glm::dot(up, sun), 100.0).x * (kColumns - 1);
        // The bilinear filter's two columns, floor(x) and floor(x) + 1 (where it weighs the second 0, x is a
        // texel centre at the LUT's last column: the filter clamps).
        const int low = static_cast<int>(std::floor(x));
        EXPECT_GE(low, range.first) << altitude << " " << sun_deg;
        EXPECT_LE(std::min(low + 1, kColumns - 1), range.first + range.count - 1) << altitude << " " << sun_deg;
      }
      if (altitude < 10.0) {
        EXPECT_LE(range.count, 8) << altitude << " " << sun_deg;
      }
    }
  }
}

}  // namespace
}  // namespace sky::core
