// The LUT method (Hillaire 2020): single scattering against the CPU reference, multiple scattering
// brighter and bounded, finiteness on stiff scenes, the seamless switch from the sky-view LUT to the
// direct march, pruned variants equal to the full shader, and LUT passes that run only when their
// inputs change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;
using test::AllFinite;
using test::CompareWithReference;
using test::ErrorStats;
using test::HighSamples;
using test::kHeight;
using test::kWidth;
using test::NamedScene;
using test::Percentile;
using test::SkyOnly;

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool Ran(const SkyRenderer& renderer, const char* pass) { return Contains(renderer.report().ran, pass); }

// The LUT method, single scattering only, at the reference test's sample counts.
core::Scene LutSingleScattering(core::Scene scene) {
  scene = HighSamples(scene, core::Method::kLut);
  scene.render.multiple_scattering = false;
  return scene;
}

std::vector<float> RenderEquirect(const core::Scene& scene, const RendererOverrides& overrides = {}) {
  SkyRenderer renderer;
  renderer.set_overrides(overrides);
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  return renderer.ReadLinearRgba();
}

// Relative differences |a - b| / |b| over the RGB vector of every pixel whose |b| is above 1e-3 of
// the median |b|.
std::vector<double> RelativeDifferences(const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<double> norms;
  for (std::size_t p = 0; p < b.size(); p += 4) {
    norms.push_back(std::sqrt(b[p] * b[p] + b[p + 1] * b[p + 1] + b[p + 2] * b[p + 2]));
  }
  const double floor = 1e-3 * Percentile(norms, 0.5);
  std::vector<double> differences;
  for (std::size_t p = 0, k = 0; p < b.size(); p += 4, ++k) {
    if (norms[k] <= floor || norms[k] == 0.0) continue;
    const double dr = a[p] - b[p];
    const double dg = a[p + 1] - b[p + 1];
    const double db = a[p + 2] - b[p + 2];
    differences.push_back(std::sqrt(dr * dr + dg * dg + db * db) / norms[k]);
  }
  return differences;
}

class LutReferenceTest : public GlTest, public ::testing::WithParamInterface<NamedScene> {};

// Tolerances as for the raymarch: median relative error <= 1%, 95th percentile <= 3%, probes more than
// 5 degrees from the sun (tests/renderer/reference_support.h). The LUT method adds the transmittance
// LUT's and the sky-view LUT's interpolation to the raymarch's float and segment errors.
// Measured on llvmpipe (median / p95, %): earth-clear 0.022 / 0.075, earth-sunset 0.048 / 0.115,
// earth-hazy 0.154 / 0.174, mars 0.031 / 0.169, sun at 1 degree 0.087 / 0.116, sun at -2 degrees
// 0.073 / 0.116, camera at 80 km (direct march) 0.0005 / 0.022, camera at 1000 km 0.018 / 0.021,
// Mie only 0.012 / 0.254, Rayleigh only 0.013 / 0.075.
TEST_P(LutReferenceTest, MatchesCpuReference) {
  const ErrorStats stats = CompareWithReference(LutSingleScattering(GetParam().scene));
  std::printf("lut %s: %d probes, median %.4f%%, p95 %.4f%%\n", GetParam().name.c_str(), stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  EXPECT_LE(stats.median, 0.01);
  EXPECT_LE(stats.p95, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LutReferenceTest, ::testing::ValuesIn(test::ReferenceCases()),
                         [](const auto& info) { return test::TestName(info.param.name); });

// Civil twilight (sun 6 degrees below the horizon): the sun's light reaches only air above the shadow, along
// rays that graze the planet, where the transmittance LUT's values change fastest. Same tolerances.
// Measured on llvmpipe: median 0.093 %, p95 1.33 % (the raymarch: 0.052 %, 0.149 %; the LUT method's
// direct march 0.069 %, 0.151 %): the sky-view LUT's longitude steps (1.9 degrees opposite the sun)
// blur the edge of the planet's shadow, where a few anti-solar probes 8 degrees up see 1e-6..1e-9 of
// the day sky's radiance (errors of 1-3 %, and 44 % and 258 % on the two darkest). Deeper the
// errors of both grow with the dark (sun at -10 degrees, 35 probes: lut 0.88 % / 9.8 %, raymarch
// 0.30 % / 10.5 %), which this test leaves out.
TEST_F(GlTest, LutTwilightMatchesCpuReference) {
  core::Scene scene = LutSingleScattering(SkyOnly());
  scene.sun.elevation_deg = -6.0;
  const ErrorStats stats = CompareWithReference(scene);
  std::printf("lut, sun at -6 degrees: %d probes, median %.4f%%, p95 %.4f%%\n", stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  EXPECT_LE(stats.median, 0.01);
  EXPECT_LE(stats.p95, 0.03);
}

// The error against the reference falls as render.view_samples (the sky-view LUT's march) grows
// (earth-sunset, single scattering); the 95th percentile, since the median is already at the LUTs'
// floor with 8 samples (no light march to converge). Measured on llvmpipe, median (p95): 8 samples
// 0.084 % (2.74 %), 32 (the default) 0.088 % (0.157 %), 128 0.043 % (0.111 %).
TEST_F(GlTest, LutErrorFallsWithViewSamples) {
  core::Scene scene = LutSingleScattering(test::Builtin("earth-sunset"));
  std::vector<double> p95s;
  for (const int view_samples : {8, 32, 128}) {
    scene.render.view_samples = view_samples;
    const ErrorStats stats = CompareWithReference(scene);
    std::printf("lut, %d view samples: median %.4f%%, p95 %.4f%%\n", view_samples, 100.0 * stats.median,
                100.0 * stats.p95);
    p95s.push_back(stats.p95);
    if (view_samples == 32) {
      EXPECT_LE(stats.median, 0.01);
      EXPECT_LE(stats.p95, 0.03);
    }
  }
  EXPECT_GT(p95s[0], p95s[1]);
  EXPECT_GT(p95s[1], p95s[2]);
}

// LUT sizes (the report's reduced and raised resolutions): new sizes rebuild every LUT once, the same sizes
// again rebuild nothing, and the image stays close to the default one — half-size LUTs within a few
// percent (measured p95 0.30 %), double-size ones within 1 % (measured 0.058 %).
TEST_F(GlTest, LutSizesRebuildOnceAndStayClose) {
  core::Scene scene = LutSingleScattering(SkyOnly());
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> reference = renderer.ReadLinearRgba();
  for (const double factor : {0.5, 2.0}) {
    renderer.SetLutSizes(LutSizes{}.Scaled(factor));
    EXPECT_EQ(renderer.lut_sizes().sky_view_height % 2, 0);
    renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
    EXPECT_TRUE(Ran(renderer, kTransmittancePass));
    EXPECT_TRUE(Ran(renderer, kSkyViewPass));
    const std::vector<float> image = renderer.ReadLinearRgba();
    EXPECT_TRUE(AllFinite(image));
    const double p95 = Percentile(RelativeDifferences(image, reference), 0.95);
    std::printf("LUTs x%.1f: p95 difference from the default sizes %.3f%%\n", factor, 100.0 * p95);
    EXPECT_LT(p95, factor < 1.0 ? 0.03 : 0.01);
    renderer.SetLutSizes(LutSizes{}.Scaled(factor));
    renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
    EXPECT_FALSE(Ran(renderer, kTransmittancePass));
    EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  }
  EXPECT_EQ(LutSizes{}.Scaled(1.0), LutSizes{});
  EXPECT_EQ(LutSizes{}.Scaled(0.01).transmittance_height, 4);
}

// The perspective projection through the sky-view LUT (camera 1.5 km up, yaw, pitch and a wide field):
// every 4th pixel of a 64 x 36 view against the reference. Measured on llvmpipe: median 0.035 %,
// p95 0.093 %.
TEST_F(GlTest, LutPerspectiveMatchesCpuReference) {
  core::Scene scene = LutSingleScattering(SkyOnly());
  scene.camera.yaw_deg = 120.0;
  scene.camera.pitch_deg = 20.0;
  scene.camera.fov_y_deg = 90.0;
  scene.sun.azimuth_deg = -60.0;
  constexpr int kW = 64;
  constexpr int kH = 36;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  EXPECT_TRUE(Ran(renderer, kSkyViewPass));
  const std::vector<float> image = renderer.ReadLinearRgba();
  const core::ReferenceIntegrator reference(scene.atmosphere);
  std::vector<double> errors;
  for (int j = 2; j < kH; j += 4) {
    for (int i = 2; i < kW; i += 4) {
      const glm::dvec3 ref =
          ExpectedRadiance(reference, scene, PerspectiveDirection(scene.camera, i, j, kW, kH));
      const std::size_t p = (static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i)) * 4;
      ASSERT_GT(glm::length(ref), 0.0);
      errors.push_back(glm::length(glm::dvec3(image[p], image[p + 1], image[p + 2]) - ref) /
                       glm::length(ref));
    }
  }
  std::printf("lut perspective: %zu probes, median %.4f%%, p95 %.4f%%\n", errors.size(),
              100.0 * Percentile(errors, 0.5), 100.0 * Percentile(errors, 0.95));
  EXPECT_LE(Percentile(errors, 0.5), 0.01);
  EXPECT_LE(Percentile(errors, 0.95), 0.03);
}

// The sky-view LUT just below the switch altitude against the direct march there (forced): the
// switch is seamless. Measured on llvmpipe at 29.99 km, sun at 10 degrees: median 0.046 %, p95 0.27 %.
TEST_F(GlTest, LutSkyViewSwitchIsSeamless) {
  core::Scene scene = SkyOnly();
  scene.render.method = core::Method::kLut;
  scene.sun.show_disk = false;
  scene.sun.elevation_deg = 10.0;
  const double top = scene.atmosphere.planet.atmosphere_height_km;
  scene.camera.position_km = {0.0, kSkyViewMaxAltitudeFraction * top - 0.01, 0.0};
  SkyRenderer renderer;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_TRUE(Ran(renderer, kSkyViewPass));
  const std::vector<float> lut = renderer.ReadLinearRgba();
  const std::vector<float> direct = RenderEquirect(scene, {.direct_sky_march = true});
  const std::vector<double> differences = RelativeDifferences(lut, direct);
  std::printf("sky-view LUT vs direct march at %.2f km: median %.4f%%, p95 %.4f%%\n",
              scene.camera.position_km.y, 100.0 * Percentile(differences, 0.5),
              100.0 * Percentile(differences, 0.95));
  EXPECT_LE(Percentile(differences, 0.5), 0.01);
  EXPECT_LE(Percentile(differences, 0.95), 0.03);
  // Just above the switch the sky-view LUT is not built.
  scene.camera.position_km.y = kSkyViewMaxAltitudeFraction * top + 0.01;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  EXPECT_EQ(renderer.report().variant_key.find("SKY_VIEW_LUT"), std::string::npos);
}

// Multiple scattering adds light: with it every probe is at least as bright as without, the sky is
// brighter overall, and every pixel is finite. Extreme cases (Rayleigh x100, albedo 1; coefficients of
// 10/km) stay bounded: the series 1 / (1 - r) is clamped at r <= 0.99. Measured on llvmpipe: the default
// sky's total radiance x1.18 with multiple scattering; brightest values 0.051 and 3e-25 in the extremes
// (at 10/km the sun's light is extinguished within the first kilometres).
TEST_F(GlTest, LutMultipleScatteringIsBrighterAndBounded) {
  core::Scene scene = SkyOnly();
  scene.render.method = core::Method::kLut;
  scene.sun.show_disk = false;
  scene.render.multiple_scattering = false;
  const std::vector<float> off = RenderEquirect(scene);
  scene.render.multiple_scattering = true;
  const std::vector<float> on = RenderEquirect(scene);
  ASSERT_TRUE(AllFinite(on));
  double sum_off = 0.0;
  double sum_on = 0.0;
  int darker = 0;
  for (std::size_t p = 0; p < on.size(); p += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      sum_off += off[p + c];
      sum_on += on[p + c];
      if (on[p + c] < off[p + c] * (1.0f - 1e-5f)) ++darker;
    }
  }
  std::printf("multiple scattering: total radiance %.4g on vs %.4g off (x%.3f)\n", sum_on, sum_off,
              sum_on / sum_off);
  EXPECT_EQ(darker, 0);
  EXPECT_GT(sum_on, 1.05 * sum_off);

  core::Scene extreme = scene;
  extreme.atmosphere.rayleigh.scattering_per_km *= 100.0;
  extreme.atmosphere.planet.ground_albedo = core::Rgb(1.0);
  core::Scene dense = scene;
  dense.atmosphere.rayleigh.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  dense.atmosphere.planet.ground_albedo = core::Rgb(1.0);
  for (const core::Scene& bounded : {extreme, dense}) {
    const std::vector<float> image = RenderEquirect(bounded);
    ASSERT_TRUE(AllFinite(image));
    float brightest = 0.0f;
    for (std::size_t p = 0; p < image.size(); p += 4)
      brightest = std::max({brightest, image[p], image[p + 1], image[p + 2]});
    std::printf("extreme scene: brightest value %.4g\n", brightest);
    EXPECT_LT(brightest, 10.0f);
  }
}

class LutStiffTest : public GlTest, public ::testing::WithParamInterface<NamedScene> {};

// No NaN or Inf reaches a pixel, in either projection (the perspective renders draw the terrain and its
// aerial-perspective volume), with and without multiple scattering.
TEST_P(LutStiffTest, EveryPixelIsFinite) {
  core::Scene scene = GetParam().scene;
  scene.render.method = core::Method::kLut;
  SkyRenderer renderer;
  for (const bool multiple_scattering : {false, true}) {
    scene.render.multiple_scattering = multiple_scattering;
    for (const Projection projection : {Projection::kEquirect, Projection::kPerspective}) {
      renderer.Render(scene, 48, 24, projection);
      EXPECT_TRUE(AllFinite(renderer.ReadLinearRgba()))
          << ProjectionName(projection) << ", multiple scattering " << multiple_scattering;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, LutStiffTest, ::testing::ValuesIn(test::StiffCases()),
                         [](const auto& info) { return info.param.name; });

// A scene without Mie and ozone gets the pruned variant (NO_MIE, NO_OZONE), which renders the same image
// as the full shader (forced by the test hook) within float tolerance, for both methods and with the
// terrain and its aerial perspective.
TEST_F(GlTest, LutPrunedVariantMatchesTheFullShader) {
  core::Scene scene;
  scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  for (const core::Method method : {core::Method::kLut, core::Method::kRaymarch}) {
    scene.render.method = method;
    for (const Projection projection : {Projection::kEquirect, Projection::kPerspective}) {
      SkyRenderer pruned;
      pruned.Render(scene, 48, 24, projection);
      const std::string key = pruned.report().variant_key;
      EXPECT_NE(key.find("NO_MIE"), std::string::npos) << key;
      EXPECT_NE(key.find("NO_OZONE"), std::string::npos) << key;
      SkyRenderer full;
      full.set_overrides({.full_variants = true});
      full.Render(scene, 48, 24, projection);
      EXPECT_EQ(full.report().variant_key.find("NO_"), std::string::npos) << full.report().variant_key;
      const std::vector<float> a = pruned.ReadLinearRgba();
      const std::vector<float> b = full.ReadLinearRgba();
      ASSERT_EQ(a.size(), b.size());
      int mismatches = 0;
      for (std::size_t p = 0; p < a.size(); ++p) {
        if (std::abs(a[p] - b[p]) > 1e-5f * std::max(std::abs(a[p]), std::abs(b[p])) + 1e-12f) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0) << MethodName(method) << " " << ProjectionName(projection);
    }
  }
}

// The LUT passes run only when their inputs change: a second identical frame runs none; the sun alone
// rebuilds the view LUTs but not the transmittance or multiple-scattering LUTs; the camera's
// orientation alone only the aerial-perspective volume; the atmosphere all of them; multiple scattering
// off skips its LUT; a camera in space skips the sky-view LUT.
TEST_F(GlTest, LutPassesRunOnlyWhenTheirInputsChange) {
  core::Scene scene;
  scene.render.method = core::Method::kLut;
  SkyRenderer renderer;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  for (const char* pass : {kTransmittancePass, kMultipleScatteringPass, kSkyViewPass, kAerialPerspectivePass,
                           kTerrainPass, kSkyPass, kTonemapPass}) {
    EXPECT_TRUE(Ran(renderer, pass)) << pass;
  }

  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_EQ(renderer.report().ran, (std::vector<std::string>{kTerrainPass, kSkyPass, kTonemapPass}));
  EXPECT_EQ(renderer.report().skipped, (std::vector<std::string>{kTransmittancePass, kMultipleScatteringPass,
                                                                 kSkyViewPass, kAerialPerspectivePass}));

  scene.sun.elevation_deg = 12.0;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTransmittancePass));
  EXPECT_FALSE(Ran(renderer, kMultipleScatteringPass));
  EXPECT_TRUE(Ran(renderer, kSkyViewPass));
  EXPECT_TRUE(Ran(renderer, kAerialPerspectivePass));

  scene.camera.yaw_deg = 30.0;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTransmittancePass));
  EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  EXPECT_TRUE(Ran(renderer, kAerialPerspectivePass));

  scene.camera.exposure_ev = 1.0;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_EQ(renderer.report().ran, (std::vector<std::string>{kTerrainPass, kSkyPass, kTonemapPass}));

  scene.atmosphere.rayleigh.scale_height_km = 7.0;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  for (const char* pass :
       {kTransmittancePass, kMultipleScatteringPass, kSkyViewPass, kAerialPerspectivePass}) {
    EXPECT_TRUE(Ran(renderer, pass)) << pass;
  }

  scene.render.multiple_scattering = false;
  scene.terrain.enabled = false;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTransmittancePass));
  EXPECT_FALSE(Ran(renderer, kMultipleScatteringPass));
  EXPECT_FALSE(Ran(renderer, kAerialPerspectivePass));
  EXPECT_FALSE(Ran(renderer, kTerrainPass));
  EXPECT_TRUE(Ran(renderer, kSkyViewPass));  // its variant lost MULTIPLE_SCATTERING
  EXPECT_EQ(renderer.report().variant_key.find("MULTIPLE_SCATTERING"), std::string::npos);

  scene.camera.position_km = {0.0, 400.0, 0.0};
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  EXPECT_TRUE(Contains(renderer.report().skipped, kSkyViewPass));

  // The raymarch runs no LUT pass.
  scene.render.method = core::Method::kRaymarch;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_EQ(renderer.report().ran, (std::vector<std::string>{kSkyPass, kTonemapPass}));
  EXPECT_EQ(renderer.report().variant_key.rfind("raymarch", 0), 0u) << renderer.report().variant_key;
}

// The sun disk's code is compiled in only when the disk is shown and the planet does not hide it.
TEST_F(GlTest, LutSunDiskVariant) {
  core::Scene scene = SkyOnly();
  scene.render.method = core::Method::kLut;
  SkyRenderer renderer;
  renderer.Render(scene, 16, 8, Projection::kEquirect);
  EXPECT_NE(renderer.report().variant_key.find("SUN_DISK"), std::string::npos);
  scene.sun.elevation_deg = -5.0;  // below the horizon of a camera 1.5 km up (dip ~1.2 degrees)
  renderer.Render(scene, 16, 8, Projection::kEquirect);
  EXPECT_EQ(renderer.report().variant_key.find("SUN_DISK"), std::string::npos);
  scene.sun.elevation_deg = -1.0;  // below the origin's horizon, still above the camera's
  renderer.Render(scene, 16, 8, Projection::kEquirect);
  EXPECT_NE(renderer.report().variant_key.find("SUN_DISK"), std::string::npos);
  scene.sun.show_disk = false;
  renderer.Render(scene, 16, 8, Projection::kEquirect);
  EXPECT_EQ(renderer.report().variant_key.find("SUN_DISK"), std::string::npos);
}

// Zero coefficients: the disk has radiance E / (pi a^2) (transmittance 1 from the LUT); a black ground
// and no disk give an exactly black image.
TEST_F(GlTest, LutSunDiskAndBlackSky) {
  core::Scene scene = SkyOnly();
  scene.render.method = core::Method::kLut;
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
  const double alpha = core::Radians(5.0);
  EXPECT_NEAR(renderer.ReadLinearRgba()[(4 * 8 + 4) * 4], 1.0 / (core::kPi * alpha * alpha), 1e-3);
  scene.sun.show_disk = false;
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  const std::vector<float> pixels = renderer.ReadLinearRgba();
  for (std::size_t p = 0; p < pixels.size(); p += 4) {
    ASSERT_EQ(pixels[p] + pixels[p + 1] + pixels[p + 2], 0.0f) << p / 4;
  }
}

// The terrain through the aerial-perspective volume against the raymarch at high sample counts (the
// same surface model; the LUT method's sun light comes from the transmittance LUT): small differences
// over the image. Measured on llvmpipe: median 0.051 %, p95 0.106 %.
TEST_F(GlTest, LutTerrainMatchesTheRaymarch) {
  core::Scene scene;
  scene.sun.show_disk = false;
  scene.render.multiple_scattering = false;
  scene.render.view_samples = 128;
  scene.render.light_samples = 32;
  scene.camera.pitch_deg = -10.0;
  constexpr int kW = 64;
  constexpr int kH = 36;
  SkyRenderer renderer;
  scene.render.method = core::Method::kRaymarch;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  const std::vector<float> raymarch = renderer.ReadLinearRgba();
  scene.render.method = core::Method::kLut;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  ASSERT_TRUE(Ran(renderer, kAerialPerspectivePass));
  const std::vector<float> lut = renderer.ReadLinearRgba();
  const std::vector<double> differences = RelativeDifferences(lut, raymarch);
  std::printf("terrain scene, lut vs raymarch: median %.4f%%, p95 %.4f%%\n",
              100.0 * Percentile(differences, 0.5), 100.0 * Percentile(differences, 0.95));
  EXPECT_LE(Percentile(differences, 0.5), 0.01);
  EXPECT_LE(Percentile(differences, 0.95), 0.03);
}

}  // namespace
}  // namespace sky::render
