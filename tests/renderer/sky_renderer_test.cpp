// The GPU raymarch (SkyRenderer) against the double-precision CPU reference at probe directions,
// its convergence in the sample counts, finiteness on stiff and extreme scenes, and image properties.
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
#include "tests/gl/gl_test_context.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

core::Scene Builtin(const std::string& name) {
  const presets::LoadResult result = presets::LoadBuiltinPreset(name);
  EXPECT_TRUE(result.Ok()) << name;
  return result.Ok() ? result.preset->scene : core::Scene{};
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
// reference. Relative error per probe: |gpu - ref| / |ref| over the RGB vector. Skipped: probes
// within 5 degrees of the sun (the disk and the Mie peak, where the phase function is steep) and
// probes whose reference is below 1e-3 of the median reference over the probes (black ground,
// night side: a relative error there means nothing).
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
      ref.push_back(reference.SingleScattering(scene.camera.position_km, direction, sun, scene.sun.irradiance));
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
  core::Scene sun_1;
  sun_1.sun.elevation_deg = 1.0;
  cases.push_back({"sun_at_1deg", sun_1});
  core::Scene sun_minus_2;
  sun_minus_2.sun.elevation_deg = -2.0;
  cases.push_back({"sun_at_minus_2deg", sun_minus_2});
  core::Scene at_80km;
  at_80km.camera.position_km = {0.0, 80.0, 0.0};
  cases.push_back({"camera_at_80km", at_80km});
  core::Scene at_1000km;
  at_1000km.camera.position_km = {0.0, 1000.0, 0.0};
  cases.push_back({"camera_at_1000km", at_1000km});
  core::Scene mie_only;
  mie_only.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
  mie_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  cases.push_back({"mie_only", mie_only});
  core::Scene rayleigh_only;
  rayleigh_only.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  cases.push_back({"rayleigh_only", rayleigh_only});
  return cases;
}

class ReferenceTest : public GlTest, public ::testing::WithParamInterface<ReferenceCase> {};

// Tolerances: median relative error <= 1%, 95th percentile <= 3%. The GPU computes in float32
// (altitudes ~1e-4 km, sums of 256 segments) and with a finite number of uniform segments (256
// along the view, 64 toward the sun) and midpoint sampling, so it cannot match the 1e-8 quadrature
// of the reference; the measured errors at these counts are well below these bounds (see the
// printed figures), which leave room for other drivers' transcendental functions.
TEST_P(ReferenceTest, MatchesCpuReference) {
  const ErrorStats stats = CompareWithReference(HighSamples(GetParam().scene));
  std::printf("%s: %d probes, median %.4f%%, p95 %.4f%%\n", GetParam().name.c_str(), stats.probes,
              100.0 * stats.median, 100.0 * stats.p95);
  EXPECT_GT(stats.probes, 20);
  EXPECT_LE(stats.median, 0.01);
  EXPECT_LE(stats.p95, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceTest, ::testing::ValuesIn(ReferenceCases()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace sky::render
