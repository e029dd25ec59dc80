// Shared renderer-test support: scene builders, the reference comparison at equirect probes, case lists.
#include "tests/renderer/reference_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "presets/builtin_presets.h"
#include "renderer/core/geometry.h"
#include "renderer/expected_radiance.h"

namespace sky::render::test {

core::Scene Builtin(const std::string& name) {
  const presets::LoadResult result = presets::LoadBuiltinPreset(name);
  EXPECT_TRUE(result.Ok()) << name;
  core::Scene scene = result.Ok() ? result.preset->scene : core::Scene{};
  scene.terrain.enabled = false;
  return scene;
}

core::Scene SkyOnly() {
  core::Scene scene;
  scene.terrain.enabled = false;
  return scene;
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index =
      std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(fraction * values.size())) - 1);
  return values[index];
}

ErrorStats CompareImageWithReference(const std::vector<float>& image, const core::Scene& scene) {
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

ErrorStats CompareWithReference(const core::Scene& scene, const RendererOverrides& overrides) {
  SkyRenderer renderer;
  renderer.set_overrides(overrides);
  renderer.Render(scene, kWidth, kHeight, Projection::kEquirect);
  return CompareImageWithReference(renderer.ReadLinearRgba(), scene);
}

core::Scene HighSamples(core::Scene scene, core::Method method) {
  scene.render.method = method;
  scene.render.view_samples = 256;
  scene.render.light_samples = 64;
  scene.sun.show_disk = false;
  return scene;
}

void ExpectWithinMeasured(const ErrorStats& stats, const MeasuredError& measured, const std::string& what) {
  EXPECT_LE(stats.median, Bound(measured.median))
      << what << ": median " << 100.0 * stats.median << " %, measured " << 100.0 * measured.median << " %";
  EXPECT_LE(stats.p95, Bound(measured.p95))
      << what << ": p95 " << 100.0 * stats.p95 << " %, measured " << 100.0 * measured.p95 << " %";
}

std::vector<NamedScene> ReferenceCases() {
  // Measured figures (median, p95 as fractions): raymarch 256 x 64, then lut (single scattering), since the
  // ground is lit by the sky irradiance LUT (issue 12): its texels' error against the CPU table's nodes
  // (median 0.4 %, tests/renderer/sky_irradiance_lut_test.cpp) now sets the ground pixels' p95.
  std::vector<NamedScene> cases;
  const auto add = [&](const std::string& name, const core::Scene& scene, MeasuredError raymarch,
                       MeasuredError lut) {
    cases.push_back({name, scene, raymarch, lut});
  };
  add("earth-clear", Builtin("earth-clear"), {3.69e-05, 0.0004767}, {0.0004124, 0.0006669});
  add("earth-sunset", Builtin("earth-sunset"), {2.7e-05, 0.001925}, {0.0008014, 0.001818});
  add("earth-hazy", Builtin("earth-hazy"), {5.92e-05, 0.003815}, {0.001208, 0.003665});
  add("mars", Builtin("mars"), {1.73e-05, 0.001302}, {0.001323, 0.001566});
  core::Scene sun_1 = SkyOnly();
  sun_1.sun.elevation_deg = 1.0;
  add("sun_at_1deg", sun_1, {2.57e-05, 0.004531}, {0.001252, 0.004554});
  core::Scene sun_minus_2 = SkyOnly();
  sun_minus_2.sun.elevation_deg = -2.0;
  add("sun_at_minus_2deg", sun_minus_2, {5.48e-05, 0.009928}, {0.00227, 0.009978});
  core::Scene at_80km = SkyOnly();
  at_80km.camera.position_km = {0.0, 80.0, 0.0};
  add("camera_at_80km", at_80km, {5.5e-06, 0.000498}, {5.5e-06, 0.0004901});
  core::Scene at_1000km = SkyOnly();
  at_1000km.camera.position_km = {0.0, 1000.0, 0.0};
  add("camera_at_1000km", at_1000km, {0.0004646, 0.0004953}, {0.0004533, 0.0004873});
  core::Scene mie_only = SkyOnly();
  mie_only.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
  mie_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  add("mie_only", mie_only, {5.75e-05, 8.44e-05}, {7.39e-05, 0.002684});
  core::Scene rayleigh_only = SkyOnly();
  rayleigh_only.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
  rayleigh_only.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
  add("rayleigh_only", rayleigh_only, {2.97e-05, 0.0006338}, {0.000654, 0.0007497});
  return cases;
}

bool AllFinite(const std::vector<float>& pixels) {
  return std::all_of(pixels.begin(), pixels.end(), [](float v) { return std::isfinite(v) && v >= 0.0f; });
}

double PixelDifference(const std::vector<float>& a, const std::vector<float>& b, std::size_t p) {
  double worst = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    const double difference = std::abs(double(a[4 * p + c]) - double(b[4 * p + c]));
    worst = std::max(worst, difference / std::max(std::abs(double(b[4 * p + c])), 1e-12));
  }
  return worst;
}

ImageDifference CompareImages(const std::vector<float>& a, const std::vector<float>& b, double tolerance) {
  ImageDifference result;
  if (a.size() != b.size()) return {std::max(a.size(), b.size()) / 4, 1.0};
  for (std::size_t p = 0; p < b.size() / 4; ++p) {
    const double relative = PixelDifference(a, b, p);
    if (relative > tolerance) ++result.differing;
    result.worst = std::max(result.worst, relative);
  }
  return result;
}

glm::dvec3 Pixel(const std::vector<float>& image, int width, int i, int j) {
  const std::size_t p =
      (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)) * 4;
  return {image[p], image[p + 1], image[p + 2]};
}

bool Ran(const SkyRenderer& renderer, const char* pass) {
  const std::vector<std::string>& ran = renderer.report().ran;
  return std::find(ran.begin(), ran.end(), pass) != ran.end();
}

std::vector<NamedScene> StiffCases() {
  std::vector<NamedScene> cases;
  core::Scene thin;
  thin.atmosphere.rayleigh.scale_height_km = 0.001;
  thin.atmosphere.mie.scale_height_km = 0.001;
  cases.push_back({"scale_height_1m", thin, {}, {}});
  core::Scene dense;
  dense.atmosphere.rayleigh.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.scattering_per_km = core::Rgb(10.0);
  dense.atmosphere.mie.absorption_per_km = core::Rgb(10.0);
  dense.atmosphere.ozone.absorption_per_km = core::Rgb(10.0);
  cases.push_back({"coefficients_10_per_km", dense, {}, {}});
  for (const double g : {0.999, -0.999}) {
    for (const core::MiePhase phase : {core::MiePhase::kCornetteShanks, core::MiePhase::kHenyeyGreenstein}) {
      core::Scene scene;
      scene.atmosphere.mie.g = g;
      scene.atmosphere.mie.phase = phase;
      cases.push_back({std::string(g > 0 ? "g_plus" : "g_minus") +
                           (phase == core::MiePhase::kHenyeyGreenstein ? "_hg" : "_cs"),
                       scene,
                       {},
                       {}});
    }
  }
  core::Scene on_ground;
  on_ground.camera.position_km = {0.0, 0.0, 0.0};
  cases.push_back({"camera_on_ground", on_ground, {}, {}});
  core::Scene below_ground;
  below_ground.camera.position_km = {0.0, -5.0, 0.0};
  cases.push_back({"camera_below_ground", below_ground, {}, {}});
  core::Scene limb;
  limb.camera.position_km = {0.0, 10000.0, 0.0};
  limb.camera.pitch_deg = -35.0;
  cases.push_back({"camera_at_10000km_limb", limb, {}, {}});
  core::Scene tiny;
  tiny.atmosphere.planet.radius_km = 1.0;
  tiny.atmosphere.planet.atmosphere_height_km = 0.1;
  tiny.camera.position_km = {0.0, 0.01, 0.0};
  cases.push_back({"planet_1km", tiny, {}, {}});
  core::Scene huge;
  huge.atmosphere.planet.radius_km = 1e6;
  cases.push_back({"planet_1e6km", huge, {}, {}});
  return cases;
}

std::string TestName(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

}  // namespace sky::render::test
