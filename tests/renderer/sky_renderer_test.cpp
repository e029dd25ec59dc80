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
#include "renderer/core/sun_disk.h"
#include "renderer/core/tone_map.h"
#include "renderer/expected_radiance.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

using test::AllFinite;
using test::Builtin;
using test::CompareWithReference;
using test::ErrorStats;
using test::HighSamples;
using test::kHeight;
using test::kWidth;
using test::NamedScene;
using test::Percentile;
using test::SkyOnly;

class ReferenceTest : public GlTest, public ::testing::WithParamInterface<NamedScene> {};

// Each case is held at 3x its measured error (test::Bound; the figures are in ReferenceCases,
// tests/renderer/reference_support.cpp). What the GPU cannot match is the 1e-8 quadrature of the
// reference: it computes in float32 (altitudes ~1e-4 km, sums of 256 segments) with a finite number of
// segments (256 along the view, 64 toward the sun) with their mean densities and midpoint sources; that
// floor is 0.00002 % to 0.005 % median here (0.0005 % to 0.03 % before the samples were placed by optical
// depth, issue 15), so a 0.5 % change in any scattering term stands out.
TEST_P(ReferenceTest, MatchesCpuReference) {
  const ErrorStats stats = CompareWithReference(HighSamples(GetParam().scene));
  std::printf("%s: %d probes, median %.5f%%, p95 %.5f%%\n", GetParam().name.c_str(), stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  test::ExpectWithinMeasured(stats, GetParam().raymarch, GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceTest, ::testing::ValuesIn(test::ReferenceCases()),
                         [](const auto& info) { return test::TestName(info.param.name); });

// Error against the reference falls as the sample counts grow (earth-sunset: the light march
// matters at a low sun), and each count stays near its measured error (median, p95): (8, 2) 1.97 %,
// 4.05 %; (32, 8), the defaults, 0.123 %, 0.194 %; (128, 32) 0.0111 %, 0.196 % (with the ozone tent by
// Simpson's rule across its corners, atmosphere_common.glsl's MeanDensities: 4.59 % / 17.6 %, 0.125 % /
// 0.192 %, 0.0142 % / 0.188 %; the ground's sky light from the sky irradiance LUT, issue 12, sets the floor:
// 0.0091 % / 0.126 % and 0.0092 % / 0.0375 % before). Since the samples are placed by optical depth (issue 15; before: 31.8 % / 1.60 % / 0.095 % median) and the ozone's corners
// integrated exactly, the median falls tenfold with each step of the counts while the 95th percentile, the
// ground's, stays at the sky irradiance LUT's 0.19 % from the defaults on. The coarse counts,
// whose error is the scheme's and not the float's, are held at 1.25x of their figures both ways (a 0.5 %
// change of a term moves them by about that much of their own size); the others at 3x (test::Bound).
TEST_F(GlTest, ErrorFallsWithSamples) {
  core::Scene scene = Builtin("earth-sunset");
  scene.render.method = core::Method::kRaymarch;
  scene.sun.show_disk = false;
  struct Step {
    int view, light;
    test::MeasuredError measured;
    bool coarse;
  };
  const Step steps[] = {{8, 2, {1.965e-2, 4.054e-2}, true},
                        {32, 8, {1.230e-3, 1.935e-3}, false},
                        {128, 32, {1.11e-4, 1.962e-3}, false}};
  std::vector<double> p95s;
  std::vector<double> medians;
  for (const Step& step : steps) {
    scene.render.view_samples = step.view;
    scene.render.light_samples = step.light;
    const ErrorStats stats = CompareWithReference(scene);
    std::printf("(%d, %d): median %.4f%%, p95 %.4f%%\n", step.view, step.light, 100.0 * stats.median,
                100.0 * stats.p95);
    p95s.push_back(stats.p95);
    medians.push_back(stats.median);
    if (step.coarse) {
      EXPECT_LE(stats.median, 1.25 * step.measured.median) << step.view << " x " << step.light;
      EXPECT_LE(stats.p95, 1.25 * step.measured.p95) << step.view << " x " << step.light;
      EXPECT_GE(stats.median, step.measured.median / 1.25) << step.view << " x " << step.light;
    } else {
      test::ExpectWithinMeasured(stats, step.measured,
                                 std::to_string(step.view) + " x " + std::to_string(step.light));
    }
  }
  EXPECT_GT(medians[0], medians[1]);
  EXPECT_GT(medians[1], medians[2]);
  EXPECT_GT(p95s[0], p95s[1]);
  // At the defaults and above the 95th percentile is the ground's, whose sky light comes from the sky
  // irradiance LUT (0.19 % at both counts): it must not grow with the counts beyond that LUT's noise.
  EXPECT_LT(p95s[2], 1.05 * p95s[1]);
}

class StiffTest : public GlTest, public ::testing::WithParamInterface<NamedScene> {};

// No NaN or Inf reaches a pixel, in either projection, with and without the light march. These scenes
// keep the default terrain on, so the perspective renders draw it too.
TEST_P(StiffTest, EveryPixelIsFinite) {
  core::Scene scene = GetParam().scene;
  scene.render.method = core::Method::kRaymarch;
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

INSTANTIATE_TEST_SUITE_P(Scenes, StiffTest, ::testing::ValuesIn(test::StiffCases()),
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

// The sun disk through an airless atmosphere (the pixels are the disk alone), camera looking at the sun:
// its radiance integrated over the image's pixel solid angles is the sun's irradiance; the profile is
// limb-darkened as core::SunDiskRadiance (pixels more than 1.5 pixels inside the edge); the edge is
// anti-aliased (pixels within 0.4 pixels of it take values strictly between 0 and the disk's there, none
// beyond one pixel outside); the planet hides the disk below the horizon. A small disk is sampled by few
// pixel centres, so its sum depends on where the centre falls between them: the 3.2-pixel disk is rendered
// at 5 sub-pixel positions, each held to 3 % (the CPU's pixel sums of core::SunDiskPixelRadiance at such
// positions: 0.985-1.008) and their mean to 0.5 %. Measured (llvmpipe, both methods): 1.00015 at 57 pixels of
// radius (the default sun, 0.2678 deg, fov 1.2 deg), 0.99987 for a 2 deg disk at 20 pixels (each held to
// 5e-4); at 3.2 pixels 0.991-1.014 by position, mean 1.0011; the profile within 1.8e-4 of the CPU's (held
// to 6e-4).
struct SunDiskView {
  const char* name;
  double radius_deg;
  double fov_deg;
  int size;
  std::vector<double> offsets_px;  // the camera turned by these fractions of a pixel (yaw and pitch)
  double each_tolerance;
  double mean_tolerance;
};

TEST_F(GlTest, SunDiskIsLimbDarkenedAntiAliasedAndIntegratesToTheIrradiance) {
  const std::vector<SunDiskView> views = {
      {"default sun, 57 px radius", 0.2678, 1.2, 256, {0.0}, 5e-4, 5e-4},
      {"default sun, 3.2 px radius", 0.2678, 8.0, 96, {0.0, 0.2, 0.4, 0.6, 0.8}, 3e-2, 5e-3},
      {"red dwarf, 2 deg", 2.0, 10.0, 128, {0.0}, 5e-4, 5e-4}};
  for (const core::Method method : {core::Method::kRaymarch, core::Method::kLut}) {
    for (const SunDiskView& view : views) {
      double mean = 0.0;
      for (const double offset : view.offsets_px) {
        core::Scene scene = SkyOnly();
        scene.render.method = method;
        scene.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
        scene.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
        scene.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
        scene.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
        scene.sun.irradiance = core::Rgb(1.0, 0.55, 0.25);
        scene.sun.angular_radius_deg = view.radius_deg;
        scene.sun.elevation_deg = 45.0;
        const int n = view.size;
        const double pixel_deg = view.fov_deg / n;
        scene.camera.yaw_deg = scene.sun.azimuth_deg + offset * pixel_deg / std::cos(core::Radians(45.0));
        scene.camera.pitch_deg = 45.0 + 0.7 * offset * pixel_deg;
        scene.camera.fov_y_deg = view.fov_deg;
        SkyRenderer renderer;
        renderer.Render(scene, n, n, Projection::kPerspective);
        const std::vector<float> pixels = renderer.ReadLinearRgba();
        const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
        const double a = core::Radians(view.radius_deg);
        const double tan_half = std::tan(core::Radians(view.fov_deg) * 0.5);
        const double side = 2.0 * tan_half / n;  // a pixel's side on the image plane at distance 1
        glm::dvec3 integral(0.0);
        int edge = 0;
        int intermediate = 0;
        int outside_lit = 0;
        double profile_error = 0.0;
        for (int j = 0; j < n; ++j) {
          for (int i = 0; i < n; ++i) {
            const std::size_t p = (static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)) * 4;
            const glm::dvec3 value(pixels[p], pixels[p + 1], pixels[p + 2]);
            const double x = (2.0 * (i + 0.5) / n - 1.0) * tan_half;
            const double y = (1.0 - 2.0 * (j + 0.5) / n) * tan_half;
            const double solid_angle = side * side / std::pow(1.0 + x * x + y * y, 1.5);
            integral += value * solid_angle;
            const glm::dvec3 d = PerspectiveDirection(scene.camera, i, j, n, n);
            const double rho = std::atan2(glm::length(glm::cross(d, sun)), glm::dot(d, sun));
            const double pixel = side / (1.0 + x * x + y * y);  // the pixel's angular size near the axis
            const double full = core::SunDiskRadiance(std::min(rho, a), a);  // without the edge's coverage
            if (rho < a - 1.5 * pixel) {
              const double expected = core::SunDiskRadiance(rho, a);
              profile_error = std::max(profile_error, std::abs(value.x - expected) / expected);
            } else if (std::abs(rho - a) < 0.4 * pixel) {
              ++edge;
              if (value.x > 0.05 * full && value.x < 0.95 * full) ++intermediate;
            } else if (rho > a + pixel) {
              outside_lit += value.x != 0.0 ? 1 : 0;
            }
          }
        }
        const glm::dvec3 relative = integral / scene.sun.irradiance;
        std::printf(
            "%s, %s, offset %.1f px: integral / irradiance %.5f %.5f %.5f; profile max error %.2g; edge "
            "pixels %d, intermediate %d\n",
            MethodName(method), view.name, offset, relative.x, relative.y, relative.z, profile_error, edge,
            intermediate);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(relative[c], 1.0, view.each_tolerance) << view.name;
        mean += relative.x / static_cast<double>(view.offsets_px.size());
        EXPECT_LT(profile_error, 6e-4) << view.name;
        EXPECT_GT(edge, 8) << view.name;
        EXPECT_GE(intermediate, edge * 9 / 10) << view.name;
        EXPECT_EQ(outside_lit, 0) << view.name;
      }
      std::printf("%s, %s: mean integral %.5f\n", MethodName(method), view.name, mean);
      EXPECT_NEAR(mean, 1.0, view.mean_tolerance) << view.name;
    }
  }
  core::Scene scene = SkyOnly();
  scene.sun.elevation_deg = -45.0;
  scene.camera.yaw_deg = scene.sun.azimuth_deg;
  scene.camera.pitch_deg = -45.0;
  scene.camera.fov_y_deg = 2.0;
  scene.atmosphere.planet.ground_albedo = core::Rgb(0.0);
  SkyRenderer renderer;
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

// The display image is the CPU twin's display transform (renderer/core/tone_map.h) of the HDR image, pixel
// by pixel, within the pass's dither (+-0.5/255) and the 8-bit rounding: every channel within one step,
// and unbiased (the dither's mean is 0: the mean signed difference under a tenth of a step). Each tone
// curve; the terrain's view and the sunset's, at exposures that put the sky across the curve's range.
TEST_F(GlTest, DisplayImageIsTheCpuDisplayTransform) {
  SkyRenderer renderer;
  constexpr int kW = 160;
  constexpr int kH = 90;
  for (const char* name : {"earth-clear", "earth-sunset"}) {
    for (const core::Tonemap tonemap : {core::Tonemap::kAces, core::Tonemap::kReinhard, core::Tonemap::kNone}) {
      const presets::LoadResult loaded = presets::LoadBuiltinPreset(name);  // with its terrain
      ASSERT_TRUE(loaded.Ok()) << name;
      core::Scene scene = loaded.preset->scene;
      scene.render.tonemap = tonemap;
      SCOPED_TRACE(std::string(name) + " " + std::to_string(static_cast<int>(tonemap)));
      renderer.Render(scene, kW, kH, Projection::kPerspective);
      const std::vector<float> hdr = renderer.ReadLinearRgba();
      const std::vector<std::uint8_t> display = renderer.ReadDisplayRgba8();
      ASSERT_EQ(hdr.size(), display.size());
      double worst = 0.0;
      double signed_sum = 0.0;
      std::size_t mid_tones = 0;
      for (std::size_t p = 0; p < hdr.size() / 4; ++p) {
        const core::Rgb expected = core::DisplayValue(
            {hdr[4 * p], hdr[4 * p + 1], hdr[4 * p + 2]}, renderer.exposure().ev, tonemap);
        for (int c = 0; c < 3; ++c) {
          const double difference = display[4 * p + static_cast<std::size_t>(c)] - 255.0 * expected[c];
          worst = std::max(worst, std::abs(difference));
          if (expected[c] > 0.05 && expected[c] < 0.95) {
            signed_sum += difference;
            ++mid_tones;
          }
        }
      }
      EXPECT_LE(worst, 1.0);
      ASSERT_GT(mid_tones, hdr.size() / 8) << "the exposure leaves too few mid tones to test";
      EXPECT_LT(std::abs(signed_sum / static_cast<double>(mid_tones)), 0.1);
    }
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
  std::printf("perspective: %zu probes, median %.5f%%, p95 %.5f%%\n", errors.size(),
              100.0 * Percentile(errors, 0.5), 100.0 * Percentile(errors, 0.95));
  // Measured on llvmpipe: median 0.0020 %, p95 0.055 % (the ground's sky light from the sky irradiance LUT;
  // 0.0090 % and 0.0177 % with the constant ambient).
  test::ExpectWithinMeasured({Percentile(errors, 0.5), Percentile(errors, 0.95), 0}, {2.04e-5, 5.54e-4},
                             "perspective");
}

}  // namespace
}  // namespace sky::render
