// The sky irradiance LUT (resources/shaders/sky_irradiance_lut.frag.glsl) against the CPU table's nodes
// (core::SkyIrradianceTable: the same directions with 8 points per piece where the shader has 4, and the
// rays integrated in double, the shader's 16 march segments): single scattering, both methods; and the
// passes that build it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "presets/builtin_presets.h"
#include "renderer/core/sky_irradiance.h"
#include "renderer/sky_params.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

// Relative errors of the LUT's texels against the table's nodes at terrain altitudes and above, suns from
// the zenith to just below the horizon.
std::vector<double> LutErrors(const core::Scene& scene) {
  SkyRenderer renderer;
  renderer.set_overrides({.every_irradiance_row = true});  // rows above any terrain too
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  int width = 0;
  int height = 0;
  const std::vector<float> texels = renderer.ReadLut("sky_irradiance_lut", &width, &height);
  EXPECT_EQ(width, core::kSkyIrradianceColumns);
  EXPECT_EQ(height, core::kSkyIrradianceRows);
  if (width != core::kSkyIrradianceColumns || height != core::kSkyIrradianceRows) return {};
  const std::shared_ptr<const core::SkyIrradianceTable> table = core::SharedSkyIrradianceTable(scene.atmosphere);
  std::vector<double> errors;
  for (const int row : {0, 1, 3, 8, 15}) {  // 0, 0.09, 0.8, 5.7, 20 km
    for (const int column : {63, 48, 37, 33, 31}) {  // mu_s 1, 0.52, 0.17, 0.05, -0.02
      const core::Rgb expected = table->Node(column, row);
      const std::size_t at = (static_cast<std::size_t>(row) * width + column) * 4;
      for (int c = 0; c < 3; ++c) errors.push_back(std::abs(texels[at + c] - expected[c]) / expected[c]);
    }
  }
  return errors;
}

TEST_F(GlTest, SkyIrradianceLutMatchesTheCpuTable) {
  core::Scene scene;
  scene.terrain.enabled = false;
  scene.render.multiple_scattering = false;
  const std::vector<double> lut = LutErrors(scene);
  scene.render.method = core::Method::kRaymarch;
  scene.render.light_samples = 32;
  const std::vector<double> raymarch = LutErrors(scene);
  ASSERT_FALSE(lut.empty());
  ASSERT_FALSE(raymarch.empty());
  std::printf("sky irradiance LUT vs CPU nodes: lut median %.3f %%, max %.3f %%; raymarch median %.3f %%, max %.3f %%\n",
              100.0 * test::Percentile(lut, 0.5), 100.0 * *std::max_element(lut.begin(), lut.end()),
              100.0 * test::Percentile(raymarch, 0.5), 100.0 * *std::max_element(raymarch.begin(), raymarch.end()));
  // Measured: median 0.35 %, max 1.45 % (both: the raymarch builds it with the LUT method's variant).
  EXPECT_LT(test::Percentile(lut, 0.5), 0.01);
  EXPECT_LT(*std::max_element(lut.begin(), lut.end()), 0.025);
  EXPECT_LT(test::Percentile(raymarch, 0.5), 0.01);
  EXPECT_LT(*std::max_element(raymarch.begin(), raymarch.end()), 0.025);
}

// The LUT is built with the atmosphere and skipped under a black ground; with multiple scattering the
// multiple-scattering and irradiance passes run 1 + kGroundBounceRounds times (the interreflection).
TEST_F(GlTest, SkyIrradiancePassRunsWhenTheGroundReflects) {
  core::Scene scene;
  scene.terrain.enabled = false;
  SkyRenderer renderer;
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  const auto count = [&](const char* pass) {
    return std::count(renderer.report().ran.begin(), renderer.report().ran.end(), pass);
  };
  EXPECT_EQ(count(kSkyIrradiancePass), 1 + kGroundBounceRounds);
  EXPECT_EQ(count(kMultipleScatteringPass), 1 + kGroundBounceRounds);
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  EXPECT_EQ(count(kSkyIrradiancePass), 0);
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  EXPECT_EQ(count(kSkyIrradiancePass), 0);
  EXPECT_EQ(count(kMultipleScatteringPass), 1);
  scene.render.method = core::Method::kRaymarch;
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.3);
  renderer.Render(scene, 8, 8, Projection::kPerspective);
  EXPECT_EQ(count(kSkyIrradiancePass), 1);
  EXPECT_EQ(count(kMultipleScatteringPass), 0);
}

// The interreflection's rounds update only the multiple-scattering LUT's ground term (GROUND_UPDATE: the
// ground's transmittance from the transmittance LUT, the rest of the sum kept from the full pass); marching
// the whole LUT again in each round (the full pass, its ground transmittance marched) gives the same LUTs but
// for that transmittance. Checked where the ground's light matters most (Rayleigh x 4, albedo 0.9), against
// how far the rounds move the LUTs at all (0 rounds).
TEST_F(GlTest, GroundUpdateMatchesTheFullPass) {
  core::Scene scene;
  scene.terrain.enabled = false;
  scene.atmosphere.rayleigh.scattering_per_km *= 4.0;
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.9);
  struct Luts {
    std::vector<float> ms;
    std::vector<float> irradiance;
  };
  const auto build = [&](RendererOverrides overrides) {
    SkyRenderer renderer;
    renderer.set_overrides(overrides);
    renderer.Render(scene, 8, 8, Projection::kPerspective);
    int width = 0;
    int height = 0;
    Luts luts{renderer.ReadLut("multiple_scattering_lut", &width, &height), {}};
    luts.irradiance = renderer.ReadLut("sky_irradiance_lut", &width, &height);
    return luts;
  };
  RendererOverrides full;
  full.full_ground_rounds = true;
  full.every_irradiance_row = true;
  RendererOverrides none;
  none.ground_bounce_rounds = 0;
  none.every_irradiance_row = true;
  const Luts update = build({.every_irradiance_row = true});
  const Luts marched = build(full);
  const Luts without = build(none);
  // The largest relative difference from `marched` over the texels above 1e-6 of its largest (the night's are
  // 0 or nearly), RGB.
  const auto worst = [](const std::vector<float>& value, const std::vector<float>& expected) {
    EXPECT_EQ(value.size(), expected.size());
    EXPECT_FALSE(expected.empty());
    if (value.size() != expected.size() || expected.empty()) return 1.0;
    const float largest = *std::max_element(expected.begin(), expected.end());
    double result = 0.0;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i % 4 == 3 || !(expected[i] > 1e-6f * largest)) continue;
      result = std::max(result, std::abs(static_cast<double>(value[i]) - expected[i]) / expected[i]);
    }
    return result;
  };
  const double ms = worst(update.ms, marched.ms);
  const double irradiance = worst(update.irradiance, marched.irradiance);
  const double ms_moved = worst(without.ms, marched.ms);
  const double irradiance_moved = worst(without.irradiance, marched.irradiance);
  std::printf(
      "ground update vs full rounds: MS LUT max %.3f %%, irradiance LUT max %.3f %%; the rounds move them by "
      "up to %.1f %% and %.1f %%\n",
      100.0 * ms, 100.0 * irradiance, 100.0 * ms_moved, 100.0 * irradiance_moved);
  // Measured: MS LUT 1.04 % (blue, rows above 60 km, where the full pass's 20 midpoint steps down to the
  // ground overestimate the transmittance through the densest air; the update's transmittance LUT is the
  // finer integral), irradiance LUT 0.075 %; the rounds move them by 99.9 % and 95.1 %.
  EXPECT_LT(ms, 0.015);
  EXPECT_LT(irradiance, 0.002);
  EXPECT_GT(ms_moved, 0.5);
  EXPECT_GT(irradiance_moved, 0.1);
}

// Only the texels a lookup reads are built: the rows up to the terrain's highest point
// (core::SkyIrradianceRowsRead) and above the ground's row only the columns of the cos sun zeniths in view
// (core::SkyIrradianceColumnsRead). The images are those with every texel built, for built-ins whose hills
// reach different rows, a low sun and the view from orbit; the texels left out are the pass's clear.
TEST_F(GlTest, OnlyTheIrradianceRowsReadAreBuilt) {
  SkyRenderer partial;
  SkyRenderer every;
  every.set_overrides({.every_irradiance_row = true});
  for (const char* name : {"earth-clear", "red-dwarf", "mars", "earth-sunset", "earth-orbit"}) {
    SCOPED_TRACE(name);
    const presets::LoadResult loaded = presets::LoadBuiltinPreset(name);
    ASSERT_TRUE(loaded.Ok());
    const core::Scene& scene = loaded.preset->scene;
    ASSERT_TRUE(scene.terrain.enabled);
    constexpr int kW = 160;
    constexpr int kH = 90;
    partial.Render(scene, kW, kH, Projection::kPerspective);
    every.Render(scene, kW, kH, Projection::kPerspective);
    const std::vector<float> a = partial.ReadLinearRgba();
    const std::vector<float> b = every.ReadLinearRgba();
    const test::ImageDifference difference = test::CompareImages(a, b);
    EXPECT_EQ(difference.differing, 0u) << "worst relative difference " << difference.worst;
    int width = 0;
    int height = 0;
    const std::vector<float> texels = partial.ReadLut("sky_irradiance_lut", &width, &height);
    const int read = core::SkyIrradianceRowsRead(scene.terrain.max_height_km,
                                                 scene.atmosphere.planet.atmosphere_height_km, height);
    ASSERT_LT(read, height) << "the hills reach the table's top: nothing left out";
    const SkyParams params = MakeSkyParams(scene, kW, kH, Projection::kPerspective);
    const core::SkyIrradianceColumns columns = core::SkyIrradianceColumnsRead(
        glm::dvec3(params.camera_from_center_km), glm::dvec3(params.sun_direction),
        scene.atmosphere.planet.radius_km, scene.terrain.max_height_km, width);
    ASSERT_LT(columns.count, width / 2) << "the sun's columns in view: most left out";
    double left_out = 0.0;
    for (int row = 1; row < height; ++row) {
      for (int column = 0; column < width; ++column) {
        const bool built = row < read && column >= columns.first && column < columns.first + columns.count;
        if (built) continue;
        const std::size_t at = (static_cast<std::size_t>(row) * width + column) * 4;
        for (int c = 0; c < 3; ++c) left_out = std::max(left_out, std::abs(double(texels[at + c])));
      }
    }
    EXPECT_EQ(left_out, 0.0) << "texels outside rows [1, " << read << ") x columns [" << columns.first << ", "
                             << columns.first + columns.count << ") were built";
  }
}

}  // namespace
}  // namespace sky::render
