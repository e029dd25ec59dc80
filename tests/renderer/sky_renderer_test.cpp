// The GPU raymarch (SkyRenderer) against the double-precision CPU reference at probe directions (sky,
// and ground pixels with the ground term added on the CPU), its convergence in the sample counts,
// finiteness on stiff and extreme scenes, and image properties. Terrain is off here except where said.
#include "renderer/sky_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "presets/builtin_presets.h"
#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/expected_radiance.h"
#include "tests/gl/gl_test_context.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

// A built-in preset with its terrain turned off: the reference has no terrain (tests/renderer/
// terrain_test.cpp covers it).
core::Scene Builtin(const std::string& name) {
  const presets::LoadResult result = presets::LoadBuiltinPreset(name);
  EXPECT_TRUE(result.Ok()) << name;
  core::Scene scene = result.Ok() ? result.preset->scene : core::Scene{};
  scene.terrain.enabled = false;
  return scene;
}

// The default scene without terrain.
core::Scene SkyOnly() {
  core::Scene scene;
  scene.terrain.enabled = false;
  return scene;
}

// 64 x 32 equirect: every probe pixel below is one the shader draws; a small image keeps the
// GPU cost on llvmpipe (2 cores) to a fraction of a second at 256 x 64 samples.
constexpr int kWidth = 64;
constexpr int kHeight = 32;
constexpr int kProbeStride = 4;  // probes at every 4th column and row: 16 x 8 = 128 directions

struct ErrorStats {
  double median = 0.0;
  double p95 = 0.0;
  int probes = 0;
};

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(fraction * values.size())) - 1);
  return values[index];
}

// Renders `scene` as a linear equirect image and compares it at the probe pixels with the
// reference (ExpectedRadiance: ground pixels include the ground term). Relative error per probe: |gpu - ref|
// / |ref| over the RGB vector. Skipped: probes within 5 degrees of the sun (the disk and the Mie peak, where
// the phase function is steep) and probes whose reference is below 1e-3 of the median reference over the
// probes (the night side, ground in the planet's shadow: a relative error there means nothing).
ErrorStats CompareWithReference(const core::Scene& scene) {
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> image = renderer.ReadLinearRgba();

  const core::ReferenceIntegrator reference(scene.atmosphere);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const double cos_skip = std::cos(core::Radians(5.0));
  std::vector<glm::dvec3> gpu;
  std::vector<glm::dvec3> ref;
  for (int j = kProbeStride / 2; j < kHeight; j += kProbeStride) {
    for (int i = kProbeStride / 2; i < kWidth; i += kProbeStride) {
      const glm::dvec3 direction = EquirectDirection(i, j, kWidth, kHeight);
      if (glm::dot(direction, sun) > cos_skip) continue;
      const std::size_t p = (static_cast<std::size_t>(j) * kWidth + static_cast<std::size_t>(i)) * 4;
      gpu.emplace_back(image[p], image[p + 1], image[p + 2]);
      ref.push_back(ExpectedRadiance(reference, scene, direction));
    }
  }
  std::vector<double> norms;
  for (const glm::dvec3& r : ref) norms.push_back(glm::length(r));
  const double floor = 1e-3 * Percentile(norms, 0.5);
  std::vector<double> errors;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (norms[k] <= floor || norms[k] == 0.0) continue;
    errors.push_back(glm::length(gpu[k] - ref[k]) / norms[k]);
  }
  return {Percentile(errors, 0.5), Percentile(errors, 0.95), static_cast<int>(errors.size())};
}

core::Scene HighSamples(core::Scene scene) {
  scene.render.view_samples = 256;
  scene.render.light_samples = 64;
  scene.sun.show_disk = false;
  return scene;
}

struct ReferenceCase {
  std::string name;
  core::Scene scene;
};

std::vector<ReferenceCase> ReferenceCases() {
  std::vector<ReferenceCase> cases;
  for (const char* name : {"earth-clear", "earth-sunset", "earth-hazy", "mars"}) {
    cases.push_back({name, Builtin(name)});
  }
  core::Scene sun_1 = SkyOnly();
  sun_1.sun.elevation_deg = 1.0;
  cases.push_back({"sun_at_1deg", sun_1});
  core::Scene sun_minus_2 = SkyOnly();
  sun_minus_2.sun.elevation_deg = -2.0;
  cases.push_back({"sun_at_minus_2deg", sun_minus_2});
  core::Scene at_80km = SkyOnly();
  at_80km.camera.position_km = {0.0, 80.0, 0.0};
  cases.push_back({"camera_at_80km", at_80km});
  core::Scene at_1000km = SkyOnly();
  at_1000km.camera.position_km = {0.0, 1000.0, 0.0};
  cases.push_back({"camera_at_1000km", at_1000km});
  core::Scene mie_only = SkyOnly();
  mie_only.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
  mie_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  cases.push_back({"mie_only", mie_only});
  core::Scene rayleigh_only = SkyOnly();
  rayleigh_only.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  cases.push_back({"rayleigh_only", rayleigh_only});
  return cases;
}

class ReferenceTest : public GlTest, public ::testing::WithParamInterface<ReferenceCase> {};

// Tolerances: median relative error <= 1%, 95th percentile <= 3%. The GPU computes in float32
// (altitudes ~1e-4 km, sums of 256 segments) and with a finite number of segments (256 along the
// view, 64 toward the sun) sampled at their midpoints, so it cannot match the 1e-8 quadrature of
// the reference. Measured on llvmpipe: median <= 0.03 %, p95 <= 0.1 % (printed per case); the
// bounds leave room for other drivers' float transcendentals and for coarser future schemes.
TEST_P(ReferenceTest, MatchesCpuReference) {
  const ErrorStats stats = CompareWithReference(HighSamples(GetParam().scene));
  std::printf("%s: %d probes, median %.4f%%, p95 %.4f%%\n", GetParam().name.c_str(), stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  EXPECT_LE(stats.median, 0.01);
  EXPECT_LE(stats.p95, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceTest, ::testing::ValuesIn(ReferenceCases()), [](const auto& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
});

// Error against the reference falls as the sample counts grow (earth-sunset: the light march
// matters at a low sun).
TEST_F(GlTest, ErrorFallsWithSamples) {
  core::Scene scene = Builtin("earth-sunset");
  scene.sun.show_disk = false;
  std::vector<double> medians;
  for (const auto& [view, light] : {std::pair{8, 2}, std::pair{32, 8}, std::pair{128, 32}}) {
    scene.render.view_samples = view;
    scene.render.light_samples = light;
    const ErrorStats stats = CompareWithReference(scene);
    std::printf("(%d, %d): median %.4f%%, p95 %.4f%%\n", view, light, 100.0 * stats.median,
                100.0 * stats.p95);
    medians.push_back(stats.median);
  }
  EXPECT_GT(medians[0], medians[1]);
  EXPECT_GT(medians[1], medians[2]);
}

bool AllFinite(const std::vector<float>& pixels) {
  return std::all_of(pixels.begin(), pixels.end(), [](float v) { return std::isfinite(v) && v >= 0.0f; });
}

struct StiffCase {
  std::string name;
  core::Scene scene;
};

std::vector<StiffCase> StiffCases() {
  std::vector<StiffCase> cases;
  core::Scene thin;
  thin.atmosphere.rayleigh.scale_height_km = 0.001;
  thin.atmosphere.mie.scale_height_km = 0.001;
  cases.push_back({"scale_height_1m", thin});
  core::Scene dense;
  dense.atmosphere.rayleigh.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.absorption_per_km = core::Rgb(10.0);
  dense.atmosphere.ozone.absorption_per_km = core::Rgb(10.0);
  cases.push_back({"coefficients_10_per_km", dense});
  for (const double g : {0.999, -0.999}) {
    for (const core::MiePhase phase : {core::MiePhase::kCornetteShanks, core::MiePhase::kHenyeyGreenstein}) {
      core::Scene scene;
      scene.atmosphere.mie.g = g;
      scene.atmosphere.mie.phase = phase;
      cases.push_back({std::string(g > 0 ? "g_plus" : "g_minus") +
                           (phase == core::MiePhase::kHenyeyGreenstein ? "_hg" : "_cs"),
                       scene});
    }
  }
  core::Scene on_ground;
  on_ground.camera.position_km = {0.0, 0.0, 0.0};
  cases.push_back({"camera_on_ground", on_ground});
  core::Scene below_ground;
  below_ground.camera.position_km = {0.0, -5.0, 0.0};
  cases.push_back({"camera_below_ground", below_ground});
  core::Scene limb;
  limb.camera.position_km = {0.0, 10000.0, 0.0};
  limb.camera.pitch_deg = -35.0;
  cases.push_back({"camera_at_10000km_limb", limb});
  core::Scene tiny;
  tiny.atmosphere.planet.radius_km = 1.0;
  tiny.atmosphere.planet.atmosphere_height_km = 0.1;
  tiny.camera.position_km = {0.0, 0.01, 0.0};
  cases.push_back({"planet_1km", tiny});
  core::Scene huge;
  huge.atmosphere.planet.radius_km = 1e6;
  cases.push_back({"planet_1e6km", huge});
  return cases;
}

class StiffTest : public GlTest, public ::testing::WithParamInterface<StiffCase> {};

// No NaN or Inf reaches a pixel, in either projection, with and without the light march. These scenes
// keep the default terrain on, so the perspective renders draw it too.
TEST_P(StiffTest, EveryPixelIsFinite) {
  core::Scene scene = GetParam().scene;
  SkyRenderer renderer;
  for (const int light_samples : {0, 8}) {
    scene.render.light_samples = light_samples;
    for (const Projection projection : {Projection::kEquirect, Projection::kPerspective}) {
      renderer.Render(scene, 48, 24, projection);
      EXPECT_TRUE(AllFinite(renderer.ReadLinearRgba()))
          << ProjectionName(projection) << ", light samples " << light_samples;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, StiffTest, ::testing::ValuesIn(StiffCases()),
                         [](const auto& info) { return info.param.name; });

// Mirroring the sun's azimuth (a -> -a) mirrors the equirect image left to right: column i looks
// at azimuth -(azimuth of column W - 1 - i). Float tolerance: 1e-4 relative.
TEST_F(GlTest, MirroredSunAzimuthMirrorsTheImage) {
  core::Scene scene = SkyOnly();
  scene.sun.elevation_deg = 8.0;
  scene.sun.azimuth_deg = 40.0;
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> a = renderer.ReadLinearRgba();
  scene.sun.azimuth_deg = -40.0;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> b = renderer.ReadLinearRgba();
  int mismatches = 0;
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      for (int c = 0; c < 3; ++c) {
        const float x = a[(static_cast<std::size_t>(j) * kWidth + static_cast<std::size_t>(i)) * 4 + c];
        const float y =
            b[(static_cast<std::size_t>(j) * kWidth + static_cast<std::size_t>(kWidth - 1 - i)) * 4 + c];
        if (std::abs(x - y) > 1e-4f * std::max(std::abs(x), std::abs(y)) + 1e-9f) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// Zero coefficients, sun disk off, black ground: every pixel is exactly black.
TEST_F(GlTest, ZeroCoefficientsGiveABlackSky) {
  core::Scene scene = SkyOnly();
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  scene.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  scene.sun.show_disk = false;
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> pixels = renderer.ReadLinearRgba();
  for (std::size_t p = 0; p < pixels.size(); p += 4) {
    ASSERT_EQ(pixels[p], 0.0f);
    ASSERT_EQ(pixels[p + 1], 0.0f);
    ASSERT_EQ(pixels[p + 2], 0.0f);
  }
}

// The sun disk: radiance E / (pi a^2) x transmittance where the view is inside the disk, and it
// is hidden below the horizon.
TEST_F(GlTest, SunDiskHasTheDiskRadiance) {
  core::Scene scene = SkyOnly();
  scene.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  scene.sun.angular_radius_deg = 5.0;
  scene.sun.elevation_deg = 45.0;
  scene.camera.yaw_deg = scene.sun.azimuth_deg;  // looking straight at the sun
  scene.camera.pitch_deg = 45.0;
  scene.camera.fov_y_deg = 2.0;
  SkyRenderer renderer;
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  const std::vector<float> pixels = renderer.ReadLinearRgba();
  const double alpha = core::Radians(5.0);
  EXPECT_NEAR(pixels[(4 * 8 + 4) * 4], 1.0 / (core::kPi * alpha * alpha), 1e-3);
  scene.sun.elevation_deg = -45.0;
  scene.camera.pitch_deg = -45.0;
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  EXPECT_EQ(renderer.ReadLinearRgba()[(4 * 8 + 4) * 4], 0.0f);
}

// The display image, for each tone map: 8-bit, row 0 at the top (bright sky above, a black ground
// and its thin air below: a lit ground's blue is too close to the zenith's to tell them apart), opaque.
TEST_F(GlTest, DisplayImageIsToneMappedTopDown) {
  core::Scene scene = SkyOnly();
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  scene.sun.show_disk = false;
  scene.camera.exposure_ev = 3.0;
  SkyRenderer renderer;
  for (const core::Tonemap tonemap : {core::Tonemap::kAces, core::Tonemap::kReinhard, core::Tonemap::kNone}) {
    scene.render.tonemap = tonemap;
    renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
    const std::vector<std::uint8_t> display = renderer.ReadDisplayRgba8();
    ASSERT_EQ(display.size(), std::size_t{kWidth * kHeight * 4});
    const std::size_t top = (2 * kWidth + 10) * 4;
    const std::size_t bottom = ((kHeight - 1) * kWidth + 10) * 4;
    EXPECT_GT(display[top + 2], display[bottom + 2] + 20) << static_cast<int>(tonemap);
    EXPECT_EQ(display[top + 3], 255);
  }
}

// Radiance is linear in the sun's irradiance, per channel.
TEST_F(GlTest, BrighterSunScalesRadianceLinearly) {
  core::Scene scene;
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> base = renderer.ReadLinearRgba();
  scene.sun.irradiance = {2.0, 3.0, 0.5};
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> bright = renderer.ReadLinearRgba();
  for (std::size_t p = 0; p < base.size(); p += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double expected = base[p + c] * scene.sun.irradiance[static_cast<int>(c)];
      ASSERT_NEAR(bright[p + c], expected, 1e-6 * expected + 1e-12) << p / 4 << " " << c;
    }
  }
}

// The perspective mapping: the shader's pixel directions are PerspectiveDirection's (checked
// through the reference at every 4th pixel of a 64 x 36 view with yaw, pitch and a wide field).
TEST_F(GlTest, PerspectiveMatchesCpuReference) {
  core::Scene scene = HighSamples(SkyOnly());
  scene.camera.yaw_deg = 120.0;
  scene.camera.pitch_deg = 20.0;
  scene.camera.fov_y_deg = 90.0;
  scene.sun.azimuth_deg = -60.0;
  constexpr int kW = 64;
  constexpr int kH = 36;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  const core::ReferenceIntegrator reference(scene.atmosphere);
  std::vector<double> errors;
  for (int j = 2; j < kH; j += 4) {
    for (int i = 2; i < kW; i += 4) {
      const glm::dvec3 ref =
          ExpectedRadiance(reference, scene, PerspectiveDirection(scene.camera, i, j, kW, kH));
      const std::size_t p = (static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i)) * 4;
      ASSERT_GT(glm::length(ref), 0.0);  // every probe sees sky or the lit ground
      errors.push_back(glm::length(glm::dvec3(image[p], image[p + 1], image[p + 2]) - ref) /
                       glm::length(ref));
    }
  }
  std::printf("perspective: %zu probes, median %.4f%%, p95 %.4f%%\n", errors.size(),
              100.0 * Percentile(errors, 0.5), 100.0 * Percentile(errors, 0.95));
  EXPECT_LE(Percentile(errors, 0.5), 0.01);
  EXPECT_LE(Percentile(errors, 0.95), 0.03);
}

}  // namespace
}  // namespace sky::render
