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
#include "renderer/core/path_tracer.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/sun_disk.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_params.h"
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

using test::Ran;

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

// Each case at 3x its measured error, as for the raymarch (test::Bound; the figures are in
// ReferenceCases, tests/renderer/reference_support.cpp), probes more than 5 degrees from the sun. The LUT
// method adds the transmittance LUT's and the sky-view LUT's interpolation to the raymarch's float and
// segment errors: 0.0005 % (camera at 80 km, the direct march) to 0.15 % median (earth-hazy).
TEST_P(LutReferenceTest, MatchesCpuReference) {
  const ErrorStats stats = CompareWithReference(LutSingleScattering(GetParam().scene));
  std::printf("lut %s: %d probes, median %.5f%%, p95 %.5f%%\n", GetParam().name.c_str(), stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  test::ExpectWithinMeasured(stats, GetParam().lut, "lut " + GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LutReferenceTest, ::testing::ValuesIn(test::ReferenceCases()),
                         [](const auto& info) { return test::TestName(info.param.name); });

// Civil twilight (sun 6 degrees below the horizon): the sun's light reaches only air above the shadow, along
// rays that graze the planet, where the transmittance LUT's values change fastest. Same tolerances.
// Measured on llvmpipe: median 1.69 %, p95 1.80 %, since the ground is lit by the sky irradiance LUT (issue 12):
// at -6 degrees only the sky lights it, and the LUT's texels there (long grazing paths through the high,
// sunlit air, 16 segments) are a few % off the CPU table's. Before: median 0.072 %, p95 1.31 % (before the
// view samples were placed by optical depth,
// issue 15: 0.093 %, 1.33 %; the raymarch then 0.052 %, 0.149 %, the LUT method's direct march 0.069 %,
// 0.151 %): the sky-view LUT's longitude steps (1.9 degrees opposite the sun) blur the edge of the planet's
// shadow, where a few anti-solar probes 8 degrees up see 1e-6..1e-9 of the day sky's radiance (errors of
// 1-3 %, and 44 % and 258 % on the two darkest). Deeper the errors of both grow with the dark (sun at -10
// degrees, 35 probes: lut 0.88 % / 9.8 %, raymarch 0.30 % / 10.5 %), which this test leaves out. Held at 3x
// the measured figures.
TEST_F(GlTest, LutTwilightMatchesCpuReference) {
  core::Scene scene = LutSingleScattering(SkyOnly());
  scene.sun.elevation_deg = -6.0;
  const ErrorStats stats = CompareWithReference(scene);
  std::printf("lut, sun at -6 degrees: %d probes, median %.5f%%, p95 %.5f%%\n", stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  test::ExpectWithinMeasured(stats, {1.686e-2, 1.801e-2}, "lut twilight");
}

// The error against the reference falls as render.view_samples (the sky-view LUT's march) grows
// (earth-sunset, single scattering); the 95th percentile, since the median is already at the LUTs'
// floor with 8 samples (no light march to converge). Measured on llvmpipe, median (p95): 8 samples
// 0.075 % (1.81 %), 32 (the default) 0.037 % (0.095 %), 128 0.027 % (0.075 %); each held at 3x (before the
// samples were placed by optical depth, issue 15: 0.102 % (2.47 %), 0.099 % (0.154 %), 0.045 % (0.105 %)).
TEST_F(GlTest, LutErrorFallsWithViewSamples) {
  core::Scene scene = LutSingleScattering(test::Builtin("earth-sunset"));
  std::vector<double> p95s;
  const std::pair<int, test::MeasuredError> steps[] = {
      {8, {0.751e-3, 1.806e-2}}, {32, {0.366e-3, 0.950e-3}}, {128, {0.273e-3, 0.751e-3}}};
  for (const auto& [view_samples, measured] : steps) {
    scene.render.view_samples = view_samples;
    const ErrorStats stats = CompareWithReference(scene);
    std::printf("lut, %d view samples: median %.5f%%, p95 %.5f%%\n", view_samples, 100.0 * stats.median,
                100.0 * stats.p95);
    p95s.push_back(stats.p95);
    test::ExpectWithinMeasured(stats, measured, "lut " + std::to_string(view_samples) + " view samples");
  }
  EXPECT_GT(p95s[0], p95s[1]);
  EXPECT_GT(p95s[1], p95s[2]);
}

// LUT sizes (the report's reduced and raised resolutions): new sizes rebuild every LUT once, the same sizes
// again rebuild nothing, and the image stays close to the default one — half-size LUTs within a few
// percent (measured p95 0.30 %), double-size ones within 1 % (measured 0.058 %). Held at 3x.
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
    EXPECT_LT(p95, test::Bound(factor < 1.0 ? 3.0e-3 : 0.58e-3));
    renderer.SetLutSizes(LutSizes{}.Scaled(factor));
    renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
    EXPECT_FALSE(Ran(renderer, kTransmittancePass));
    EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  }
  EXPECT_EQ(LutSizes{}.Scaled(1.0), LutSizes{});
  EXPECT_EQ(LutSizes{}.Scaled(0.01).transmittance_height, 4);
}

// The scene's render.lut_scale (a preset field; the Accuracy panel's Apply sets it) renders as the base
// sizes scaled by it: the same pixels as SetLutSizes(Scaled(0.5)) at scale 1; back at 1 the defaults.
TEST_F(GlTest, TheScenesLutScaleScalesTheLuts) {
  core::Scene scene = LutSingleScattering(SkyOnly());
  SkyRenderer by_renderer;
  by_renderer.SetLutSizes(LutSizes{}.Scaled(0.5));
  by_renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  scene.render.lut_scale = 0.5;
  SkyRenderer by_scene;
  by_scene.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_EQ(by_scene.built_lut_sizes(), LutSizes{}.Scaled(0.5));
  EXPECT_EQ(by_scene.ReadLinearRgba(), by_renderer.ReadLinearRgba());
  by_scene.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_FALSE(Ran(by_scene, kTransmittancePass));  // same scale: nothing rebuilt
  scene.render.lut_scale = 1.0;
  by_scene.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_TRUE(Ran(by_scene, kTransmittancePass));
  EXPECT_EQ(by_scene.built_lut_sizes(), LutSizes{});
}

// The perspective projection through the sky-view LUT (camera 1.5 km up, yaw, pitch and a wide field):
// every 4th pixel of a 64 x 36 view against the reference. Measured on llvmpipe: median 0.035 %,
// p95 0.093 %; held at 3x.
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
  std::printf("lut perspective: %zu probes, median %.5f%%, p95 %.5f%%\n", errors.size(),
              100.0 * Percentile(errors, 0.5), 100.0 * Percentile(errors, 0.95));
  test::ExpectWithinMeasured({Percentile(errors, 0.5), Percentile(errors, 0.95), 0}, {3.10e-4, 9.20e-4},
                             "lut perspective");
}

// The sky-view LUT just below the switch altitude against the direct march there (forced): the
// switch is seamless. Measured on llvmpipe at 29.99 km, sun at 10 degrees: median 0.046 %, p95 0.27 %;
// held at 3x.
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
  test::ExpectWithinMeasured({Percentile(differences, 0.5), Percentile(differences, 0.95), 0},
                             {3.06e-4, 2.702e-3}, "sky-view switch");
  // Just above the switch the sky-view LUT is not built.
  scene.camera.position_km.y = kSkyViewMaxAltitudeFraction * top + 0.01;
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  EXPECT_EQ(renderer.report().variant_key.find("SKY_VIEW_LUT"), std::string::npos);
}

// Multiple scattering adds light: with it every probe is at least as bright as without, the sky is
// brighter overall (measured: total radiance x1.180), and every pixel is finite.
TEST_F(GlTest, LutMultipleScatteringIsBrighter) {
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
  // 1.180 with the constant ambient; the sky irradiance (with multiple scattering) lights the ground more.
  EXPECT_NEAR(sum_on / sum_off, 1.255, 0.01);
}

// An extreme atmosphere (Rayleigh x100: optical depth 26 at 440 nm; a white ground) stays bounded: the
// series 1 / (1 - r) is clamped at r <= 0.99, and the clamped series must not make light. At 8 sky probes
// the LUT method's radiance is at most the all-orders path tracer's plus 4 standard errors per channel,
// plus 1e-4 of the brightest estimate (the blue, 1e-8 of the red, is below what 256 paths resolve).
// Measured before issue 12's interreflection round: lut / path tracer 0.15 to 0.54 in red, 0.003 to 0.23 in
// green (the ground's interreflection dominates here; one round of it, kGroundBounceRounds, recovers part).
// A denser atmosphere (10 /km) stays finite.
TEST_F(GlTest, LutMultipleScatteringStaysBelowThePathTracerWhenExtreme) {
  core::Scene scene = SkyOnly();
  scene.render.method = core::Method::kLut;
  scene.render.multiple_scattering = true;
  scene.sun.show_disk = false;
  scene.atmosphere.rayleigh.scattering_per_km *= 100.0;
  scene.atmosphere.planet.ground_albedo = core::Rgb(1.0);
  const std::vector<float> image = RenderEquirect(scene);
  ASSERT_TRUE(AllFinite(image));
  core::PathTracerOptions options;
  options.paths = 256;
  options.max_order = 100000;
  options.threads = 0;
  const core::PathTracer tracer(scene.atmosphere, options);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  std::vector<glm::dvec3> directions;
  std::vector<std::size_t> pixels;
  for (int i = 5; i < kWidth; i += 8) {
    const int j = (i / 8) % 2 == 0 ? 4 : 12;
    directions.push_back(EquirectDirection(i, j, kWidth, kHeight));
    pixels.push_back((static_cast<std::size_t>(j) * kWidth + static_cast<std::size_t>(i)) * 4);
  }
  const std::vector<core::RadianceEstimate> estimates =
      tracer.RadianceBatch(RenderedCameraKm(scene), directions, sun, scene.sun.irradiance);
  double brightest = 0.0;
  for (const core::RadianceEstimate& estimate : estimates) {
    brightest = std::max({brightest, estimate.radiance.r, estimate.radiance.g, estimate.radiance.b});
  }
  ASSERT_GT(brightest, 0.01);
  for (std::size_t k = 0; k < directions.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const double lut = image[pixels[k] + static_cast<std::size_t>(c)];
      const double reference = estimates[k].radiance[c];
      std::printf("probe %zu channel %d: lut %.4g, path tracer %.4g +- %.2g\n", k, c, lut, reference,
                  estimates[k].standard_error[c]);
      EXPECT_LE(lut, reference + 4.0 * estimates[k].standard_error[c] + 1e-4 * brightest)
          << "probe " << k << ", channel " << c;
    }
  }
  core::Scene dense = SkyOnly();
  dense.render.method = core::Method::kLut;
  dense.atmosphere.rayleigh.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  dense.atmosphere.planet.ground_albedo = core::Rgb(1.0);
  EXPECT_TRUE(AllFinite(RenderEquirect(dense)));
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
  for (const char* pass : {kTerrainShadowPass, kTransmittancePass, kMultipleScatteringPass, kSkyIrradiancePass,
                           kSkyViewPass, kAerialPerspectivePass, kTerrainPass, kAerialCompositePass, kSkyPass,
                           kAntialiasPass, kTonemapPass}) {
    EXPECT_TRUE(Ran(renderer, pass)) << pass;
  }

  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_EQ(renderer.report().ran, (std::vector<std::string>{kTerrainPass, kAerialCompositePass, kSkyPass,
                                                             kAntialiasPass, kTonemapPass}));
  EXPECT_EQ(renderer.report().skipped,
            (std::vector<std::string>{kTerrainShadowPass, kTransmittancePass, kMultipleScatteringPass,
                                      kSkyIrradiancePass, kSkyViewPass, kAerialPerspectivePass, kExposurePass}));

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
  EXPECT_EQ(renderer.report().ran, (std::vector<std::string>{kTerrainPass, kAerialCompositePass, kSkyPass,
                                                             kAntialiasPass, kTonemapPass}));

  scene.atmosphere.rayleigh.scale_height_km = 7.0;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  for (const char* pass : {kTransmittancePass, kMultipleScatteringPass, kSkyIrradiancePass, kSkyViewPass,
                           kAerialPerspectivePass}) {
    EXPECT_TRUE(Ran(renderer, pass)) << pass;
  }

  scene.render.multiple_scattering = false;
  scene.terrain.enabled = false;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTransmittancePass));
  EXPECT_FALSE(Ran(renderer, kMultipleScatteringPass));
  EXPECT_FALSE(Ran(renderer, kAerialPerspectivePass));
  EXPECT_FALSE(Ran(renderer, kTerrainPass));
  EXPECT_FALSE(Ran(renderer, kAerialCompositePass));
  EXPECT_TRUE(Ran(renderer, kSkyViewPass));  // its variant lost MULTIPLE_SCATTERING
  EXPECT_EQ(renderer.report().variant_key.find("MULTIPLE_SCATTERING"), std::string::npos);

  scene.camera.position_km = {0.0, 400.0, 0.0};
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kSkyViewPass));
  EXPECT_TRUE(Contains(renderer.report().skipped, kSkyViewPass));

  // The raymarch needs only the transmittance and sky irradiance LUTs (its ground's sky light), built with
  // the LUT method's single-scattering variant: the ones just built serve, and no LUT pass runs.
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

// Zero coefficients: the disk has the limb-darkened radiance of core::SunDiskRadiance (transmittance 1 from
// the LUT; the disk's profile and integral: tests/renderer/sky_renderer_test.cpp); a black ground and no
// disk give an exactly black image.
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
  const glm::dvec3 d = PerspectiveDirection(scene.camera, 4, 4, 8, 8);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const double rho = std::atan2(glm::length(glm::cross(d, sun)), glm::dot(d, sun));
  const double expected = core::SunDiskRadiance(rho, alpha);
  EXPECT_NEAR(renderer.ReadLinearRgba()[(4 * 8 + 4) * 4], expected, 1e-5 * expected);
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
// over the image. Measured on llvmpipe: median 0.017 %, p95 0.093 % (0.75 % while the volume's froxels
// stopped at the planet's sphere, which the terrain to the horizon stands on: docs/limitations.md); held
// at 3x.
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
  test::ExpectWithinMeasured({Percentile(differences, 0.5), Percentile(differences, 0.95), 0},
                             {1.65e-4, 9.26e-4}, "lut terrain vs raymarch");
}

// The transmittance LUT's texels against the CPU reference integrator's optical depth along the same rays
// (Bruneton 2017's parameterization, lut_common.glsl's TransmittanceHMu, redone here in double): default
// Earth and the stability suite's fog layer and dense haze (a 0.2 km Mie layer of 1/km; Mie 1/km at Earth's
// scale height), where a step across the thin layer must keep its optical depth. The error is the optical
// depth's, relative (absolute below kDepthFloor), over the texels whose transmittance is above 1e-4 (below
// it the sun's light is gone). Measured on llvmpipe (transmittance_lut.frag.glsl's 16 steps a piece, the
// ozone tent integrated apart between its corners): medians 1.7e-6 in all three, max 3.3e-5 (earth),
// 3.6e-4 (fog layer), 3.4e-5 (dense haze); 32 steps 4.4e-7 / 1.2e-5 / 5.8e-5 / 1.8e-5, 8 steps 8.4e-6 /
// 1.4e-3 / 1.1e-2 / 5.0e-4. With the ozone in the steps' Simpson rule (a corner inside a step) the medians
// were 5.2e-5 at 32 steps and 1.8e-5 at 64. Held at 3x.
struct TransmittanceLutErrors {
  double median = 0.0;
  double max = 0.0;
};

// Below this optical depth the error is taken as absolute, in units of it: a float transmittance near 1
// holds its optical depth to about 1e-7 (6e-8 of T), so relative errors there say nothing of the LUT.
constexpr double kDepthFloor = 1e-2;

TransmittanceLutErrors TransmittanceLutAgainstTheReference(const core::Scene& scene) {
  SkyRenderer renderer;
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  int width = 0;
  int height = 0;
  const std::vector<float> texels = renderer.ReadLut("transmittance_lut", &width, &height);
  EXPECT_GT(width, 1);
  EXPECT_GT(height, 1);
  const core::ReferenceIntegrator reference(scene.atmosphere);
  const double ground = scene.atmosphere.planet.radius_km;
  const double top = scene.atmosphere.planet.atmosphere_height_km;
  const double big_h = std::sqrt(top * (top + 2.0 * ground));
  std::vector<double> errors;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      // TransmittanceHMu of the texel's unit coordinates (texel centres at the ends).
      const double x = static_cast<double>(i) / (width - 1);
      const double rho = big_h * static_cast<double>(j) / (height - 1);
      const double r = std::sqrt(rho * rho + ground * ground);
      const double h = std::min(rho * rho / (r + ground), top);
      const double d_min = top - h;
      const double d = d_min + x * (rho + big_h - d_min);
      const double mu =
          d <= 0.0 ? 1.0 : std::clamp(((top - h) * (top + h + 2.0 * ground) - d * d) / (2.0 * r * d), -1.0, 1.0);
      const glm::dvec3 point(0.0, h, 0.0);  // scene coordinates: the ground at y = 0 under the origin
      const glm::dvec3 direction(std::sqrt(std::max(0.0, 1.0 - mu * mu)), mu, 0.0);
      const core::Rgb depth = reference.OpticalDepth(point, point + d * direction);
      const std::size_t at = (static_cast<std::size_t>(j) * width + i) * 4;
      for (int c = 0; c < 3; ++c) {
        if (std::exp(-depth[c]) < 1e-4) continue;
        const double gpu = -std::log(std::max(static_cast<double>(texels[at + c]), 1e-38));
        errors.push_back(std::abs(gpu - depth[c]) / std::max(depth[c], kDepthFloor));
      }
    }
  }
  EXPECT_FALSE(errors.empty());
  if (errors.empty()) return {};
  return {Percentile(errors, 0.5), *std::max_element(errors.begin(), errors.end())};
}

TEST_F(GlTest, TransmittanceLutMatchesTheReference) {
  core::Scene earth = SkyOnly();
  core::Scene fog = SkyOnly();
  fog.atmosphere.mie.scattering_per_km = core::Rgb(1.0);
  fog.atmosphere.mie.scale_height_km = 0.2;
  core::Scene haze = SkyOnly();
  haze.atmosphere.mie.scattering_per_km = core::Rgb(1.0);
  struct Case {
    const char* name;
    core::Scene scene;
    double median;  // measured
    double max;
  };
  for (const Case& c : {Case{"earth", earth, 1.7e-6, 3.3e-5}, Case{"fog layer", fog, 1.7e-6, 3.6e-4},
                        Case{"dense haze", haze, 1.7e-6, 3.4e-5}}) {
    const TransmittanceLutErrors e = TransmittanceLutAgainstTheReference(c.scene);
    std::printf("transmittance LUT vs reference, %s: optical depth median %.2e, max %.2e relative\n", c.name,
                e.median, e.max);
    EXPECT_LE(e.median, 3.0 * c.median) << c.name;
    EXPECT_LE(e.max, 3.0 * c.max) << c.name;
  }
}

}  // namespace
}  // namespace sky::render
