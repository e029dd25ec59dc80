// Shared by the renderer tests: scenes without terrain, the equirect probe comparison with the CPU oracle
// with its error statistics, and the reference and stiff scene lists.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/reference_integrator.h"
#include "renderer/core/scene.h"
#include "renderer/sky_renderer.h"

namespace sky::render::test {

// A built-in preset with its terrain turned off: the reference has no terrain (tests/renderer/
// terrain_test.cpp covers it).
core::Scene Builtin(const std::string& name);
// The default scene without terrain.
core::Scene SkyOnly();

// 64 x 32 equirect: every probe pixel below is one the shader draws; a small image keeps the
// GPU cost on llvmpipe (2 cores) to a fraction of a second at 256 x 64 samples.
inline constexpr int kWidth = 64;
inline constexpr int kHeight = 32;
inline constexpr int kProbeStride = 4;  // probes at every 4th column and row: 16 x 8 = 128 directions

struct ErrorStats {
  double median = 0.0;
  double p95 = 0.0;
  int probes = 0;
};

double Percentile(std::vector<double> values, double fraction);

// Compares a linear equirect image of `scene` (kWidth x kHeight) at the probe pixels with the reference
// (render::ExpectedRadiance, renderer/expected_radiance.h: ground pixels include the ground term). Relative
// error per probe: |gpu - ref| / |ref| over the RGB vector. Skipped: probes within 5 degrees of the sun (the
// disk and the Mie peak, where the phase function is steep) and probes whose reference is below 1e-3 of the
// median reference over the probes (the night side, ground in the planet's shadow: a relative error there
// means nothing).
ErrorStats CompareImageWithReference(const std::vector<float>& image, const core::Scene& scene);
// Renders `scene` with a fresh renderer (and `overrides`) and compares it.
ErrorStats CompareWithReference(const core::Scene& scene, const RendererOverrides& overrides = {});

// 256 view and 64 light samples, no sun disk, the given method.
core::Scene HighSamples(core::Scene scene, core::Method method = core::Method::kRaymarch);

// Errors measured on llvmpipe (Mesa 22.3, 2026-12-15) for a case, as fractions (not percent).
struct MeasuredError {
  double median = 0.0;
  double p95 = 0.0;
};

struct NamedScene {
  std::string name;
  core::Scene scene;
  MeasuredError raymarch;  // HighSamples(scene) with the raymarch
  MeasuredError lut;       // HighSamples(scene, kLut), multiple scattering off
};

// The bound a measured figure is held to: 3x the measured error plus 1e-5 (0.001 %, a floor for the
// figures near zero). A 0.5 % change of any scattering term moves the errors of the cases it matters in
// well past it (docs/testing.md, the mutation check), while other drivers' float rounding keeps room.
inline double Bound(double measured) { return 3.0 * measured + 1e-5; }

// EXPECT_LE of the statistics against Bound of the measured figures, with `what` in the message.
void ExpectWithinMeasured(const ErrorStats& stats, const MeasuredError& measured, const std::string& what);

// The built-in presets (terrain off) and the extra cases: sun at 1 and -2 degrees, camera at 80 and
// 1000 km, Mie only, Rayleigh only, each with its measured errors for both methods.
std::vector<NamedScene> ReferenceCases();
// Stiff and extreme scenes (default terrain on): 1 m scale heights, coefficients of 10/km, |g| = 0.999
// with both phases, cameras on and below the ground and at 10000 km, 1 km and 1e6 km planets.
std::vector<NamedScene> StiffCases();

// Every value finite and >= 0.
bool AllFinite(const std::vector<float>& pixels);

// The largest relative difference between pixel p's three channels in RGBA float images a and b (relative
// to b's, with 1e-12 as the smallest denominator).
double PixelDifference(const std::vector<float>& a, const std::vector<float>& b, std::size_t p);

// How two same-sized RGBA float images differ: the pixels differing by more than `tolerance` relative
// (PixelDifference), and the largest difference.
struct ImageDifference {
  std::size_t differing = 0;
  double worst = 0.0;
};
ImageDifference CompareImages(const std::vector<float>& a, const std::vector<float>& b, double tolerance = 1e-6);

// Pixel (i, j) of an RGBA float image `width` wide (row 0 at the top), its RGB in double.
glm::dvec3 Pixel(const std::vector<float>& image, int width, int i, int j);

// Whether the last Render ran `pass` (the FrameReport's ran list).
bool Ran(const SkyRenderer& renderer, const char* pass);

// A test name from a case name: '-' becomes '_'.
std::string TestName(std::string name);

}  // namespace sky::render::test
