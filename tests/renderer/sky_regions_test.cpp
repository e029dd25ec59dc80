// The sky pass in regions (renderer/core/sky_regions.h; SkyRenderer::Render): the whole program over the
// ground's cone, the sun's program over its cone, the open sky's elsewhere. The image must be the one the
// whole program gives on every pixel (RendererOverrides::whole_sky_pass): a pixel whose ray hits the sphere
// outside the ground's cone would lose its ground, one on the disk outside the sun's cone its sun. Scenes
// where the horizon, the limb or the sun cross the image: the built-ins as shipped and without terrain,
// both methods, a camera 1 m up, one looking straight down and up, the sun on the horizon and in view.
// With the terrain drawn the sky-view LUT holds only its sky half, and the ground's pixels that the terrain
// leaves (a few at the horizon, where the mesh's chords dip under the sphere) are marched: those must be the
// whole program's with the direct march (RendererOverrides::direct_sky_march), and few.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "presets/builtin_presets.h"
#include "renderer/core/scene.h"
#include "renderer/sky_params.h"
#include "renderer/silhouette_band.h"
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
  SkyRenderer whole_march;
  whole_march.set_overrides({.direct_sky_march = true, .whole_sky_pass = true});
  std::size_t marched_total = 0;
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const std::vector<float> regions = RenderSky(in_regions, c.scene);
    const std::vector<float> whole = RenderSky(whole_pass, c.scene);
    ASSERT_EQ(regions.size(), whole.size());
    // Only the LUT method with the terrain drawn marches the ground it leaves.
    const bool ground_marched = c.scene.render.method == core::Method::kLut && in_regions.info().terrain;
    const std::vector<float> march = ground_marched ? RenderSky(whole_march, c.scene) : std::vector<float>{};
    std::size_t differing = 0;
    std::size_t marched = 0;
    double worst = 0.0;
    for (std::size_t p = 0; p < whole.size() / 4; ++p) {
      const double relative = test::PixelDifference(regions, whole, p);
      if (relative <= 1e-6) continue;
      if (ground_marched && test::PixelDifference(regions, march, p) <= 1e-6) {
        ++marched;
        continue;
      }
      ++differing;
      worst = std::max(worst, relative);
    }
    EXPECT_EQ(differing, 0u) << "worst relative difference " << worst;
    // The terrain covers the ground's cone: what is marched is a few pixels along the horizon.
    EXPECT_LE(marched, std::size_t{kWidth / 4}) << marched << " pixels marched";
    marched_total += marched;
    EXPECT_TRUE(test::AllFinite(regions));
  }
  std::cout << "ground pixels the terrain left, marched: " << marched_total << " over the scenes\n";
}

// The aerial-perspective volume's froxel rows whose rays stay above the hills' top (core::FirstRowAboveSphere)
// hold no terrain pixel and no light shaft: only the first two of them are drawn, without the shafts' shadow
// taps, the rest left at 0. The images are those of the whole volume with the taps on every row
// (RendererOverrides::whole_volume), for the built-ins with terrain and shafts, the split in use.
TEST_F(GlTest, VolumeRowsAboveTheHillsGiveTheWholeVolumesImage) {
  SkyRenderer split;
  SkyRenderer tapped;
  tapped.set_overrides({.whole_volume = true});
  int scenes_split = 0;
  for (const char* name : {"earth-clear", "earth-sunset", "red-dwarf", "mars"}) {
    SCOPED_TRACE(name);
    const core::Scene scene = Shipped(name);
    const std::vector<float> a = RenderSky(split, scene);
    const std::vector<float> b = RenderSky(tapped, scene);
    ASSERT_TRUE(split.info().light_shafts);
    const test::ImageDifference difference = test::CompareImages(a, b);
    EXPECT_EQ(difference.differing, 0u) << "worst relative difference " << difference.worst;
    const SkyParams params = MakeSkyParams(scene, kWidth, kHeight, Projection::kPerspective);
    const int first = VolumeFirstRowAboveHills(scene, params, kAerialPerspectiveSize);
    if (first > 0 && first < kAerialPerspectiveSize) ++scenes_split;
  }
  EXPECT_GE(scenes_split, 2);
}

// The composite's far mask and march (the terrain beyond the aerial-perspective volume) drawn only on the
// rows where such terrain can lie (FarTerrainRows), its volume's draw on the rows of terrain and the open
// sky on the rows of sky (TerrainRows, SkyRows): the images are those with every draw over every row, for
// the built-ins with terrain and views from 6 and 30 km, where the bands lie elsewhere in the image.
TEST_F(GlTest, RowBandsGiveTheEveryRowImage) {
  SkyRenderer banded;
  SkyRenderer every;
  every.set_overrides({.every_row = true});
  std::vector<Case> cases;
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) cases.push_back({info.name, Shipped(info.name)});
  for (const double altitude : {6.0, 30.0}) {
    core::Scene scene = Shipped("earth-clear");
    scene.camera.position_km = {0.0, altitude, 0.0};
    scene.camera.pitch_deg = -20.0;
    cases.push_back({"earth-clear " + std::to_string(altitude) + " km up", scene});
  }
  int with_band = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<float> a = RenderSky(banded, c.scene);
    const std::vector<float> b = RenderSky(every, c.scene);
    const test::ImageDifference difference = test::CompareImages(a, b);
    EXPECT_EQ(difference.differing, 0u) << "worst relative difference " << difference.worst;
    const SkyParams params = MakeSkyParams(c.scene, kWidth, kHeight, Projection::kPerspective);
    const RowBand rows = FarTerrainRows(c.scene, params, kHeight, kAerialPerspectiveDepthKm);
    if (!rows.empty() && rows.hi - rows.lo < kHeight / 2) ++with_band;
  }
  EXPECT_GE(with_band, 3);  // the band is a narrow part of the image in most of the views
}

}  // namespace
}  // namespace sky::render
