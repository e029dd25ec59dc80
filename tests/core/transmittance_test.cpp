// The reference's optical depth and transmittance against closed forms: Beer–Lambert, vertical
// exponential layers, the ozone tent, and the default Earth's zenith transmittance.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "tests/core/test_atmospheres.h"

namespace sky::core {
namespace {

TEST(Transmittance, ZeroDensityGivesOne) {
  const ReferenceIntegrator ref(testing::Vacuum());
  const Rgb t = ref.TransmittanceToSpace({0, 0, 0}, glm::normalize(glm::dvec3(1, 0.2, 0)));
  EXPECT_EQ(t, Rgb(1.0));
}

TEST(Transmittance, UniformLayerIsBeerLambert) {
  const Rgb beta{0.01, 0.02, 0.05};
  const ReferenceIntegrator ref(testing::UniformRayleigh(beta));
  // Oblique and horizontal chords inside the layer, of known length.
  const glm::dvec3 a{0, 1, 0};
  for (const glm::dvec3 dir : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, 0.1, 0.3)), glm::dvec3(0, 0, -1)}) {
    for (double length : {0.5, 7.0, 40.0}) {
      const Rgb t = ref.Transmittance(a, a + dir * length);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], std::exp(-beta[c] * length), 1e-9) << length;
    }
  }
}

class VerticalExponential : public ::testing::TestWithParam<double> {};

TEST_P(VerticalExponential, OpticalDepthMatchesClosedForm) {
  const double h_scale = GetParam();
  Atmosphere atmosphere = testing::Vacuum();
  atmosphere.rayleigh.scattering_per_km = Rgb(1.0);
  atmosphere.rayleigh.scale_height_km = h_scale;
  const ReferenceIntegrator ref(atmosphere);
  for (double h0 : {0.0, 0.3, 5.0}) {
    for (double h1 : {h0 + 0.002, h0 + 2.0, 100.0}) {
      const double expected = h_scale * (std::exp(-h0 / h_scale) - std::exp(-h1 / h_scale));
      const double got = ref.DensityIntegral({0, h0, 0}, {0, h1, 0}).rayleigh;
      EXPECT_NEAR(got, expected, 1e-9 * expected + 1e-300) << "H=" << h_scale << " h0=" << h0 << " h1=" << h1;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ScaleHeights, VerticalExponential, ::testing::Values(0.001, 0.1, 1.2, 8.0, 1000.0));

TEST(Transmittance, VerticalOzoneTentIntegratesToItsHalfWidth) {
  Atmosphere atmosphere = testing::Vacuum();
  atmosphere.ozone.absorption_per_km = Rgb(1.0);
  const ReferenceIntegrator ref(atmosphere);
  const Densities d = ref.DensityIntegral({0, 0, 0}, {0, 100, 0});
  EXPECT_NEAR(d.ozone, atmosphere.ozone.half_width_km, 1e-9);
  // Half the tent lies below the peak.
  EXPECT_NEAR(ref.DensityIntegral({0, 0, 0}, {0, 25, 0}).ozone, 7.5, 1e-9);
}

TEST(Transmittance, DefaultEarthZenith) {
  // references.md: sea-level zenith transmittance with ozone is 0.9404 / 0.8677 / 0.7624.
  const ReferenceIntegrator ref{Atmosphere{}};
  const Rgb t = ref.TransmittanceToSpace({0, 0, 0}, {0, 1, 0});
  EXPECT_NEAR(t.r, 0.9404, 1e-3);
  EXPECT_NEAR(t.g, 0.8677, 1e-3);
  EXPECT_NEAR(t.b, 0.7624, 1e-3);
}

TEST(Transmittance, BlockedByTheGround) {
  const ReferenceIntegrator ref{Atmosphere{}};
  EXPECT_EQ(ref.TransmittanceToSpace({0, 1, 0}, {0, -1, 0}), Rgb(0.0));
  // Below the ground counts as on it.
  const Rgb below = ref.TransmittanceToSpace({0, -3, 0}, {0, 1, 0});
  const Rgb on = ref.TransmittanceToSpace({0, 0, 0}, {0, 1, 0});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(below[c], on[c], 1e-12);
}

TEST(Transmittance, FallsTowardTheHorizon) {
  const ReferenceIntegrator ref{Atmosphere{}};
  double previous = 1.0;
  for (double elevation : {90.0, 30.0, 10.0, 3.0, 1.0, 0.0}) {
    const double t = ref.TransmittanceToSpace({0, 0, 0}, DirectionFromAngles(elevation, 0)).g;
    EXPECT_LT(t, previous) << elevation;
    EXPECT_GT(t, 0.0);
    previous = t;
  }
}

}  // namespace
}  // namespace sky::core
