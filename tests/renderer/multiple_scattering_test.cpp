// The LUT method with multiple scattering against the Monte Carlo path tracer (core::PathTracer, all
// orders, the preset's Lambertian ground): sky pixels of a 64 x 32 equirect image at 64 probes above the
// horizon, more than 10 degrees from the sun, 8192 paths per probe and channel (noise median 2.6 %).
// Hillaire 2020's multiple-scattering LUT is an approximation (isotropic phase from the second order on,
// a geometric series of equal ratios); its ground is lit by the sun and, since issue 12, by the sky
// irradiance LUT in kGroundBounceRounds further rounds (the interreflection, docs/conventions.md). Two kinds
// of test: the measured errors held near their values (characterisation), and a bound that follows from
// physics (energy). Measured at 8192 paths (lut / path tracer, mean), before -> after the interreflection:
// - default Earth (albedo 0.3): median 6.27 -> 3.00 %, p95 8.39 -> 5.09 % (noise 2.58 %); lut 0.947 -> 0.994
//   of the path tracer: as right as over a black ground (below), within the noise.
// - black ground: median 3.58 %, p95 5.81 % (noise 2.61 %), lut 0.992: the air's own multiple scattering.
// - thick and bright (Rayleigh x4, albedo 0.9): median 30.0 -> 3.63 %, p95 35.0 -> 5.24 % (noise 1.80 %), lut
//   0.713 -> 0.971 (docs/limitations.md has the table over albedo and optical depth, with 32768 paths); with
//   the rounds as the LUT's ground update (GROUND_UPDATE) 3.64 % / 5.25 %, lut 0.971 (2026-12-15; the black
//   ground reads 3.60 % / 5.80 %, which that change does not touch).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"
#include "renderer/sky_params.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

constexpr int kW = 64;
constexpr int kH = 32;

// One probe: the LUT method's pixel and the path tracer's estimate with its standard error.
struct Probe {
  glm::dvec3 lut;
  glm::dvec3 path_tracer;
  glm::dvec3 sigma;
};

// The LUT method with multiple scattering (64 view samples, no terrain, no disk) at probes of a 64 x 32
// equirect image (rows 2, 6, 10, 14: above the horizon; more than 10 degrees from the sun), and the path
// tracer at the same directions.
std::vector<Probe> ProbeLutAndPathTracer(core::Scene scene, core::PathTracerOptions options) {
  scene.terrain.enabled = false;
  scene.sun.show_disk = false;
  scene.render.method = core::Method::kLut;
  scene.render.multiple_scattering = true;
  scene.render.view_samples = 64;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kEquirect);
  const std::vector<float> image = renderer.ReadLinearRgba();
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  options.threads = 0;
  const core::PathTracer tracer(scene.atmosphere, options);
  std::vector<glm::dvec3> directions;
  std::vector<std::size_t> pixels;
  for (const int j : {2, 6, 10, 14}) {
    for (int i = 1; i < kW; i += 4) {
      const glm::dvec3 direction = EquirectDirection(i, j, kW, kH);
      if (core::Degrees(std::acos(std::clamp(glm::dot(direction, sun), -1.0, 1.0))) < 10.0) continue;
      directions.push_back(direction);
      pixels.push_back((static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i)) * 4);
    }
  }
  const std::vector<core::RadianceEstimate> estimates =
      tracer.RadianceBatch(RenderedCameraKm(scene), directions, sun, scene.sun.irradiance);
  std::vector<Probe> probes;
  for (std::size_t k = 0; k < directions.size(); ++k) {
    probes.push_back({glm::dvec3(image[pixels[k]], image[pixels[k] + 1], image[pixels[k] + 2]),
                      estimates[k].radiance, estimates[k].standard_error});
  }
  return probes;
}

struct MsError {
  double median;
  double p95;
  double sigma_median;  // the path tracer's relative standard error
  double mean_ratio;    // mean of |lut| / |path tracer|
};

MsError CompareWithPathTracer(const core::Scene& scene) {
  core::PathTracerOptions options;
  options.paths = 8192;
  std::vector<double> errors;
  std::vector<double> sigmas;
  double ratio_sum = 0.0;
  const std::vector<Probe> probes = ProbeLutAndPathTracer(scene, options);
  for (const Probe& probe : probes) {
    const double norm = glm::length(probe.path_tracer);
    errors.push_back(glm::length(probe.lut - probe.path_tracer) / norm);
    sigmas.push_back(glm::length(probe.sigma) / norm);
    ratio_sum += glm::length(probe.lut) / norm;
  }
  return {test::Percentile(errors, 0.5), test::Percentile(errors, 0.95), test::Percentile(sigmas, 0.5),
          ratio_sum / static_cast<double>(probes.size())};
}

// Characterisation: each case near its measured figures (above). The bounds are the measured values
// plus twice the path tracer's noise: the comparison is deterministic (fixed seeds), so they fail
// when the LUT method moves by more than the noise it is measured with.
TEST_F(GlTest, LutMultipleScatteringMatchesThePathTracer) {
  const MsError earth = CompareWithPathTracer(core::Scene{});
  std::printf("default Earth: median %.2f%%, p95 %.2f%% (path tracer noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * earth.median, 100.0 * earth.p95, 100.0 * earth.sigma_median, earth.mean_ratio);
  EXPECT_LT(earth.sigma_median, 0.04);  // the comparison means something
  EXPECT_NEAR(earth.median, 0.0300, 2.0 * earth.sigma_median);
  EXPECT_NEAR(earth.p95, 0.0509, 2.0 * earth.sigma_median);
  EXPECT_NEAR(earth.mean_ratio, 0.994, 0.01);

  core::Scene black_ground;
  black_ground.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  const MsError black = CompareWithPathTracer(black_ground);
  std::printf("black ground: median %.2f%%, p95 %.2f%% (noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * black.median, 100.0 * black.p95, 100.0 * black.sigma_median, black.mean_ratio);
  EXPECT_NEAR(black.median, 0.0358, 2.0 * black.sigma_median);
  EXPECT_NEAR(black.mean_ratio, 0.992, 0.01);
  // The ground's light is in the series: a reflecting ground is as close to the path tracer as a black one.
  EXPECT_NEAR(earth.mean_ratio, black.mean_ratio, 0.01);

  core::Scene thick;
  thick.atmosphere.rayleigh.scattering_per_km *= 4.0;
  thick.atmosphere.planet.ground_albedo = core::Rgb(0.9);
  const MsError bright = CompareWithPathTracer(thick);
  std::printf("Rayleigh x4, albedo 0.9: median %.2f%%, p95 %.2f%% (noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * bright.median, 100.0 * bright.p95, 100.0 * bright.sigma_median, bright.mean_ratio);
  EXPECT_NEAR(bright.median, 0.0363, 2.0 * bright.sigma_median);
  EXPECT_NEAR(bright.mean_ratio, 0.971, 0.02);
}

// Energy: the multiple-scattering LUT redistributes light that the air scatters; it must not make
// light. In a conservative atmosphere (Rayleigh and Mie scattering, no Mie or ozone absorption) over a
// black ground the path tracer's sum over all orders is the radiance itself; Hillaire 2020's series
// (sec. 5.5: orders from the second on with an isotropic phase, summed as 1 / (1 - r) with r <= 0.99)
// may fall short of it but may not exceed it by more than the path tracer's noise: per probe and
// channel by 4 standard errors, and in the mean over the probes by 3 standard errors of that mean.
// Measured on the default Earth so: worst probe +3.0 sigma, means -4.5 / -9.1 / -10.0 sigma (R, G, B).
// Not so at Rayleigh x4 (optical depth 0.4 at 440 nm): there the blue exceeds the path tracer by up to
// 6 sigma on single probes and +5.7 sigma (+0.5 %) in the mean (docs/limitations.md).
TEST_F(GlTest, LutMultipleScatteringMakesNoLight) {
  core::Scene scene;
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  core::PathTracerOptions options;
  options.paths = 8192;
  options.max_order = 1000;
  const std::vector<Probe> probes = ProbeLutAndPathTracer(scene, options);
  ASSERT_GT(probes.size(), 40u);
  glm::dvec3 excess_sum(0.0);
  glm::dvec3 path_tracer_sum(0.0);
  glm::dvec3 variance_sum(0.0);
  double worst = -1e30;
  for (const Probe& probe : probes) {
    const glm::dvec3 excess = probe.lut - probe.path_tracer;
    excess_sum += excess;
    path_tracer_sum += probe.path_tracer;
    variance_sum += probe.sigma * probe.sigma;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, excess[c] / probe.sigma[c]);
      EXPECT_LE(excess[c], 4.0 * probe.sigma[c]) << "channel " << c;
    }
  }
  const glm::dvec3 mean_sigma = glm::sqrt(variance_sum);
  std::printf(
      "black ground, no absorption: worst probe excess %.2f sigma; mean excess (%.2f, %.2f, %.2f) sigma, "
      "(%.2f, %.2f, %.2f) %%\n",
      worst, excess_sum.r / mean_sigma.r, excess_sum.g / mean_sigma.g, excess_sum.b / mean_sigma.b,
      100.0 * excess_sum.r / path_tracer_sum.r, 100.0 * excess_sum.g / path_tracer_sum.g,
      100.0 * excess_sum.b / path_tracer_sum.b);
  for (int c = 0; c < 3; ++c) EXPECT_LE(excess_sum[c], 3.0 * mean_sigma[c]) << "channel " << c;
}

}  // namespace
}  // namespace sky::render
