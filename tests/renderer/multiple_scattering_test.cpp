// The LUT method with multiple scattering against the Monte Carlo path tracer (core::PathTracer, all
// orders, the preset's Lambertian ground): sky pixels of a 64 x 32 equirect image at 64 probes above the
// horizon, more than 10 degrees from the sun, 8192 paths per probe and channel (noise median 2.6 %).
// Hillaire 2020's multiple-scattering LUT is an approximation (isotropic phase from the second order on,
// a geometric series of equal ratios, the ground lit by the sun only), so the tolerances are the measured
// errors plus the path tracer's noise, not the single-scattering 1 %. Measured (lut / path tracer, mean):
// - default Earth (albedo 0.3): median 6.1 %, p95 8.3 % at 32768 paths (noise 1.3 %); lut 0.945 of the
//   path tracer. Tolerance: median 9 %, p95 13 %.
// - black ground: median 3.6 %, p95 5.8 % (noise 2.6 %), lut 0.992: the air's own multiple scattering is
//   right to within the noise; the deficit above is the ground's: its light scattered back down and
//   reflected again is not in the series. Tolerance: median 6 %.
// - thick and bright (Rayleigh x4, albedo 0.9): median 30 %, p95 35 %, lut 0.71 — the error grows with
//   optical depth and albedo as expected. Asserted: above the default Earth's, below 45 %.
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

struct MsError {
  double median;
  double p95;
  double sigma_median;  // the path tracer's relative standard error
  double mean_ratio;    // mean of |lut| / |path tracer|
};

MsError CompareWithPathTracer(core::Scene scene) {
  scene.terrain.enabled = false;
  scene.sun.show_disk = false;
  scene.render.method = core::Method::kLut;
  scene.render.multiple_scattering = true;
  scene.render.view_samples = 64;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kEquirect);
  const std::vector<float> image = renderer.ReadLinearRgba();
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  core::PathTracerOptions options;
  options.paths = 8192;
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
  std::vector<double> errors;
  std::vector<double> sigmas;
  double ratio_sum = 0.0;
  for (std::size_t k = 0; k < directions.size(); ++k) {
    const glm::dvec3 lut(image[pixels[k]], image[pixels[k] + 1], image[pixels[k] + 2]);
    const double norm = glm::length(estimates[k].radiance);
    errors.push_back(glm::length(lut - estimates[k].radiance) / norm);
    sigmas.push_back(glm::length(estimates[k].standard_error) / norm);
    ratio_sum += glm::length(lut) / norm;
  }
  return {test::Percentile(errors, 0.5), test::Percentile(errors, 0.95), test::Percentile(sigmas, 0.5),
          ratio_sum / static_cast<double>(directions.size())};
}

TEST_F(GlTest, LutMultipleScatteringMatchesThePathTracer) {
  const MsError earth = CompareWithPathTracer(core::Scene{});
  std::printf("default Earth: median %.2f%%, p95 %.2f%% (path tracer noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * earth.median, 100.0 * earth.p95, 100.0 * earth.sigma_median, earth.mean_ratio);
  EXPECT_LT(earth.median, 0.09);
  EXPECT_LT(earth.p95, 0.13);
  EXPECT_LT(earth.sigma_median, 0.04);  // the comparison means something

  core::Scene black_ground;
  black_ground.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  const MsError black = CompareWithPathTracer(black_ground);
  std::printf("black ground: median %.2f%%, p95 %.2f%% (noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * black.median, 100.0 * black.p95, 100.0 * black.sigma_median, black.mean_ratio);
  EXPECT_LT(black.median, 0.06);
  EXPECT_LT(black.median, earth.median);

  core::Scene thick;
  thick.atmosphere.rayleigh.scattering_per_km *= 4.0;
  thick.atmosphere.planet.ground_albedo = core::Rgb(0.9);
  const MsError bright = CompareWithPathTracer(thick);
  std::printf("Rayleigh x4, albedo 0.9: median %.2f%%, p95 %.2f%% (noise %.2f%%), lut / path tracer %.3f\n",
              100.0 * bright.median, 100.0 * bright.p95, 100.0 * bright.sigma_median, bright.mean_ratio);
  EXPECT_GT(bright.median, earth.median);
  EXPECT_LT(bright.median, 0.45);
}

}  // namespace
}  // namespace sky::render
