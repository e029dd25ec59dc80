// The sky pass in regions (renderer/core/sky_regions.h; SkyRenderer::Render): the whole program over the
// ground's cone, the sun's program over its cone, the open sky's elsewhere. The image must be the one the
// whole program gives on every pixel (RendererOverrides::whole_sky_pass): a pixel whose ray hits the sphere
// outside the ground's cone would lose its ground, one on the disk outside the sun's cone its sun. Scenes
// where the horizon, the limb or the sun cross the image: the built-ins as shipped and without terrain,
// both methods, a camera 1 m up, one looking straight down and up, the sun on the horizon and in view.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "presets/builtin_presets.h"
#include "renderer/core/scene.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

constexpr int kWidth = 240;
constexpr int kHeight = 136;

// One renderer for each way across the scenes: its programs are compiled once (a sanitizer run compiles
// without Mesa's shader cache), its LUTs rebuilt whenever the scene differs.
std::vector<float> RenderSky(SkyRenderer& renderer, const core::Scene& scene) {
  renderer.Render(scene, kWidth, kHeight, Projection::kPerspective);
  return renderer.ReadLinearRgba();
}

core::Scene Shipped(const std::string& name) {
  const presets::LoadResult loaded = presets::LoadBuiltinPreset(name);
  EXPECT_TRUE(loaded.Ok()) << name;
  return loaded.Ok() ? loaded.preset->scene : core::Scene{};
}

struct Case {
  std::string name;
  core::Scene scene;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) {
    cases.push_back({info.name, Shipped(info.name)});
    cases.push_back({info.name + " without terrain", test::Builtin(info.name)});
  }
  core::Scene scene = test::SkyOnly();
  scene.camera.position_km = {0.0, 0.001, 0.0};
  scene.camera.pitch_deg = -2.0;
  cases.push_back({"1 m up, the horizon across the image", scene});
  scene.render.method = core::Method::kRaymarch;
  cases.push_back({"1 m up, raymarch", scene});
  scene = test::SkyOnly();
  scene.camera.position_km = {0.0, 2.0, 0.0};
  scene.camera.pitch_deg = -90.0;
  cases.push_back({"looking straight down", scene});
  scene.camera.pitch_deg = 90.0;
  cases.push_back({"looking straight up", scene});
  scene = test::SkyOnly();
  scene.sun.elevation_deg = 0.1;
  scene.sun.azimuth_deg = scene.camera.yaw_deg;
  scene.camera.pitch_deg = 0.0;
  cases.push_back({"the sun on the horizon in view", scene});
  scene.sun.elevation_deg = 10.0;
  scene.sun.angular_radius_deg = 3.0;
  scene.render.method = core::Method::kRaymarch;
  cases.push_back({"a large sun in view, raymarch", scene});
  scene = test::SkyOnly();
  scene.camera.position_km = {0.0, 400.0, 0.0};
  scene.camera.pitch_deg = -30.0;
  cases.push_back({"400 km up, the limb across the image", scene});
  return cases;
}

TEST_F(GlTest, SkyRegionsGiveTheWholeSkyPassesImage) {
  SkyRenderer in_regions;
  SkyRenderer whole_pass;
  whole_pass.set_overrides({.whole_sky_pass = true});
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const std::vector<float> regions = RenderSky(in_regions, c.scene);
    const std::vector<float> whole = RenderSky(whole_pass, c.scene);
    ASSERT_EQ(regions.size(), whole.size());
    std::size_t differing = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < whole.size(); ++i) {
      const double difference = std::abs(double(regions[i]) - double(whole[i]));
      const double relative = difference / std::max(std::abs(double(whole[i])), 1e-12);
      if (relative > 1e-6) ++differing;
      worst = std::max(worst, relative);
    }
    EXPECT_EQ(differing, 0u) << "worst relative difference " << worst;
    EXPECT_TRUE(test::AllFinite(regions));
  }
}

}  // namespace
}  // namespace sky::render
