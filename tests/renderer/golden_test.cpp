// Golden images of the built-in presets: each rendered small (perspective, and one equirect) with the
// raymarch method pinned, tone-mapped to 8 bits and compared with tests/renderer/golden/NAME.png.
// SKY_UPDATE_GOLDEN=1 rewrites the goldens; a failure writes NAME.actual.png and NAME.diff.png under
// the build tree's tests/renderer/golden-diff/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "presets/builtin_presets.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/support/golden_image.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

constexpr int kWidth = 160;
constexpr int kHeight = 90;

// The tolerance, in 8-bit display steps. Measured drift on llvmpipe, run to run and between the GL 4.5 and
// the capped GL 3.3 context: 0 (every pixel equal). A golden recorded on one driver should still pass on
// another (llvmpipe versions, GPU drivers): float rounding in a 48-step march moves a channel by a step,
// the dither by one; the sun disk's and the terrain silhouette's edge pixels can flip by more. What must
// fail: a shift of 4 steps over more than 0.1 % of the image (14 of 14400 pixels), a mean shift of a
// quarter step, a removed or moved sun disk (the sun-disk goldens: hundreds of pixels), a lost hill.
testing::GoldenTolerance Tolerance() {
  testing::GoldenTolerance tolerance;
  tolerance.max_mean_difference = 0.25;
  tolerance.pixel_threshold = 4;
  tolerance.max_failing_fraction = 0.001;
  tolerance.max_difference = 64;
  return tolerance;
}

void ExpectMatchesGolden(const std::string& name, const core::Scene& scene, Projection projection,
                         int width, int height) {
  SkyRenderer renderer;
  renderer.Render(scene, width, height, projection);
  const testing::Rgba8Image image{width, height, renderer.ReadDisplayRgba8()};
  const testing::GoldenResult result = testing::CompareWithGolden(
      image, std::string(SKY_GOLDEN_DIR) + "/" + name + ".png", SKY_GOLDEN_DIFF_DIR, Tolerance());
  EXPECT_TRUE(result.ok) << result.message;
  std::printf("%s: mean %.3f, max %d, failing %.4f%s\n", name.c_str(), result.mean_difference,
              result.max_difference, result.failing_fraction, result.updated ? " (golden updated)" : "");
}

core::Scene Builtin(const std::string& name) {
  presets::LoadResult loaded = presets::LoadBuiltinPreset(name);
  EXPECT_TRUE(loaded.Ok()) << name;
  core::Scene scene = loaded.Ok() ? loaded.preset->scene : core::Scene{};
  scene.render.method = core::Method::kRaymarch;
  return scene;
}

class BuiltinGolden : public GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(BuiltinGolden, PerspectiveMatchesGolden) {
  ExpectMatchesGolden(GetParam(), Builtin(GetParam()), Projection::kPerspective, kWidth, kHeight);
}

INSTANTIATE_TEST_SUITE_P(Builtins, BuiltinGolden,
                         ::testing::Values("earth-clear", "earth-sunset", "earth-hazy", "earth-orbit", "mars",
                                           "red-dwarf"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// The environment map of the sunset: sky and planet ground over the whole sphere (no terrain).
TEST_F(GlTest, SunsetEquirectMatchesGolden) {
  ExpectMatchesGolden("earth-sunset.equirect", Builtin("earth-sunset"), Projection::kEquirect, 128, 64);
}

// A large sun disk (3 degrees across, 20 degrees up) in the middle of the view, by both methods (their
// disks differ: the raymarch's transmittance is marched, the LUT method's read from its LUT): the disk,
// its edge and the forward-scattered glow around it.
class SunDiskGolden : public GlTest, public ::testing::WithParamInterface<core::Method> {};

TEST_P(SunDiskGolden, MatchesGolden) {
  core::Scene scene = Builtin("earth-clear");
  scene.render.method = GetParam();
  scene.sun.elevation_deg = 20.0;
  scene.sun.angular_radius_deg = 1.5;
  scene.camera.yaw_deg = scene.sun.azimuth_deg;
  scene.camera.pitch_deg = 20.0;
  scene.camera.fov_y_deg = 20.0;
  ExpectMatchesGolden(std::string("sun-disk.") + MethodName(GetParam()), scene, Projection::kPerspective,
                      kWidth, kHeight);
}

INSTANTIATE_TEST_SUITE_P(Methods, SunDiskGolden,
                         ::testing::Values(core::Method::kRaymarch, core::Method::kLut),
                         [](const auto& info) { return std::string(MethodName(info.param)); });

// Every built-in has a golden: a new preset without one fails here instead of going untested.
TEST(GoldenCoverage, EveryBuiltinIsCovered) {
  const std::vector<std::string> covered = {"earth-clear", "earth-sunset", "earth-hazy",
                                            "earth-orbit", "mars",         "red-dwarf"};
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) {
    EXPECT_NE(std::find(covered.begin(), covered.end(), info.name), covered.end()) << info.name;
  }
}

}  // namespace
}  // namespace sky::render
