// The terrain pass and the shaded ground: coverage and the untouched sky above, no cracks and no bare
// ground from 10 m to orbit, aerial perspective (far hills fade toward the horizon sky), finiteness (also
// from inside a hill), mesh rebuilds only on change, and the lit planet ground from 10 km and from orbit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_albedo.h"
#include "renderer/expected_radiance.h"
#include "renderer/gl/gl.h"
#include "renderer/sky_params.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

using test::AllFinite;
using test::Pixel;

// The default scene (camera 1.5 km up, planet-wide terrain up to 1.2 km high) without the sun disk.
core::Scene DefaultScene() {
  core::Scene scene;
  scene.sun.show_disk = false;
  return scene;
}

// Every terrain point lies below the camera's height (1.2 km hills, camera at 1.5 km, and the planet
// curves away), so every pixel looking above the horizontal must be the sky alone, bit for bit; every
// pixel looking down more than 6 degrees lands on the terrain (which covers the planet).
TEST_F(GlTest, TerrainCoversThePixelsBelowAndLeavesTheSkyAbove) {
  constexpr int kW = 96;
  constexpr int kH = 54;
  core::Scene scene = DefaultScene();
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  EXPECT_TRUE(renderer.info().terrain);
  const std::vector<float> with_terrain = renderer.ReadLinearRgba();
  const std::vector<float> distance = renderer.ReadTerrainDistanceKm();
  scene.terrain.enabled = false;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  EXPECT_FALSE(renderer.info().terrain);
  const std::vector<float> without = renderer.ReadLinearRgba();
  int sky = 0;
  int sky_changed = 0;
  int below = 0;
  int below_covered = 0;
  for (int j = 0; j < kH; ++j) {
    for (int i = 0; i < kW; ++i) {
      const glm::dvec3 direction = PerspectiveDirection(scene.camera, i, j, kW, kH);
      const bool changed = Pixel(with_terrain, kW, i, j) != Pixel(without, kW, i, j);
      if (direction.y > 0.0) {
        ++sky;
        sky_changed += changed ? 1 : 0;
      } else if (direction.y < -0.1) {
        ++below;
        below_covered +=
            std::isfinite(distance[static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i)]) ? 1 : 0;
      }
    }
  }
  std::printf("sky pixels %d (changed %d), pixels below %d (terrain %d)\n", sky, sky_changed, below,
              below_covered);
  EXPECT_GT(sky, kW * kH / 4);
  EXPECT_EQ(sky_changed, 0);
  EXPECT_GT(below, kW * 4);
  EXPECT_EQ(below_covered, below);
  EXPECT_TRUE(AllFinite(with_terrain));
}

// No cracks and no bare ground, from 10 m to orbit, looking at and below the horizon. Per pixel, the CPU
// casts the pixel's ray at the mesh the renderer drew (core::IntersectTerrainMesh) and at the planet's
// sphere. A crack is a pixel the CPU's ray hits the mesh but the GPU left uncovered, away from the mesh's
// silhouette (all 8 neighbours hit on the CPU too); bare ground is a pixel whose ray reaches the sphere
// but shows no terrain (the old tile's straight edge was such pixels, and the terrain covers the planet
// now). Both must be none; the GPU and the CPU may disagree only on silhouette pixels.
TEST_F(GlTest, TerrainHasNoCracksAndNoBareGroundFromTheGroundToOrbit) {
  constexpr int kW = 64;
  constexpr int kH = 36;
  struct View {
    double altitude_km, pitch_deg;
  };
  for (const View view : {View{0.01, -2.0}, View{2.0, -8.0}, View{6.0, -20.0}, View{30.0, -20.0},
                          View{30.0, -60.0}, View{400.0, -18.0}}) {
    core::Scene scene = DefaultScene();
    scene.terrain.max_height_km = 2.0;
    scene.camera.position_km = {0.0, view.altitude_km, 0.0};
    scene.camera.pitch_deg = view.pitch_deg;
    SkyRenderer renderer;
    renderer.Render(scene, kW, kH, Projection::kPerspective);
    const std::vector<float> gpu = renderer.ReadTerrainDistanceKm();
    const core::TerrainMesh& mesh = renderer.terrain_mesh().mesh();
    const glm::dvec3 camera = RenderedCameraKm(scene);
    const double radius = scene.atmosphere.planet.radius_km;
    std::vector<int> cpu_hit(static_cast<std::size_t>(kW * kH), 0);
    int sphere = 0;
    int bare = 0;
    for (int j = 0; j < kH; ++j) {
      for (int i = 0; i < kW; ++i) {
        const glm::dvec3 direction = PerspectiveDirection(scene.camera, i, j, kW, kH);
        const std::size_t p = static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i);
        cpu_hit[p] = core::IntersectTerrainMesh(mesh, camera, direction).has_value() ? 1 : 0;
        if (core::DistanceToGround(camera, direction, core::PlanetCenter(radius), radius)) {
          ++sphere;
          if (!std::isfinite(gpu[p])) ++bare;
        }
      }
    }
    int terrain = 0;
    int cracks = 0;
    int silhouette_disagreements = 0;
    for (int j = 0; j < kH; ++j) {
      for (int i = 0; i < kW; ++i) {
        const std::size_t p = static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i);
        terrain += cpu_hit[p];
        if (cpu_hit[p] == (std::isfinite(gpu[p]) ? 1 : 0)) continue;
        bool interior = cpu_hit[p] == 1;
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            const int x = std::clamp(i + di, 0, kW - 1), y = std::clamp(j + dj, 0, kH - 1);
            interior =
                interior && cpu_hit[static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)] == 1;
          }
        }
        if (interior)
          ++cracks;
        else
          ++silhouette_disagreements;
      }
    }
    std::printf(
        "%.2f km, pitch %.0f: %d terrain pixels, %d on the sphere; cracks %d, bare ground %d, "
        "silhouette disagreements %d, %zu triangles\n",
        view.altitude_km, view.pitch_deg, terrain, sphere, cracks, bare, silhouette_disagreements,
        renderer.info().terrain_triangles);
    EXPECT_GT(terrain, kW * kH / 8) << view.altitude_km;
    EXPECT_EQ(cracks, 0) << view.altitude_km;
    EXPECT_EQ(bare, 0) << view.altitude_km;
    EXPECT_LE(silhouette_disagreements, kW / 4) << view.altitude_km;
  }
}

double Distance(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b); }

// Aerial perspective: a low terrain (0.3 km high) seen from 1 km. The near terrain at
// the bottom of the image (~3 km away) is much farther in colour from the sky just above the horizon
// than the far terrain ~150 km away, which the air in front has turned toward the horizon's colour.
TEST_F(GlTest, FarTerrainFadesTowardTheHorizonSky) {
  constexpr int kW = 64;
  constexpr int kH = 96;
  core::Scene scene = DefaultScene();
  scene.terrain.max_height_km = 0.3;
  scene.camera.position_km = {0.0, 1.0, 0.0};
  scene.camera.pitch_deg = -8.0;
  scene.camera.fov_y_deg = 30.0;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  ASSERT_TRUE(AllFinite(image));

  // Distances to the sphere along the centre column, from the reference geometry (the terrain is at
  // most 0.3 km above it, which moves the far hits by a few km only).
  const core::ReferenceIntegrator reference(scene.atmosphere);
  const int i = kW / 2;
  int near_row = kH - 1;
  int far_row = -1;
  int sky_row = -1;
  for (int j = kH - 1; j >= 0; --j) {
    const glm::dvec3 direction = PerspectiveDirection(scene.camera, i, j, kW, kH);
    core::ReferenceIntegrator::Segment segment{};
    const bool hits =
        reference.ViewSegment(scene.camera.position_km, direction, &segment) && segment.hits_ground;
    if (hits && segment.t_end <= 150.0) far_row = j;
    const double elevation_deg = std::asin(direction.y) * 180.0 / core::kPi;
    if (!hits && elevation_deg >= 1.0 && sky_row < 0) sky_row = j;
  }
  ASSERT_GE(far_row, 0);
  ASSERT_GE(sky_row, 0);
  ASSERT_LT(far_row, near_row);
  const glm::dvec3 sky = Pixel(image, kW, i, sky_row);
  const glm::dvec3 near = Pixel(image, kW, i, near_row);
  const glm::dvec3 far = Pixel(image, kW, i, far_row);
  const double near_distance = Distance(near, sky) / glm::length(sky);
  const double far_distance = Distance(far, sky) / glm::length(sky);
  std::printf("rows near %d far %d sky %d; |C - sky| / |sky|: near %.3f, far %.3f\n", near_row, far_row,
              sky_row, near_distance, far_distance);
  EXPECT_LT(far_distance, 0.5 * near_distance);
  // Both rows are terrain: they differ from the same view without it.
  scene.terrain.enabled = false;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  const std::vector<float> bare = renderer.ReadLinearRgba();
  EXPECT_NE(Pixel(bare, kW, i, near_row), near);
  EXPECT_NE(Pixel(bare, kW, i, far_row), far);
}

// With terrain, every pixel is finite and >= 0 over day, sunset and night suns, with and without the
// light march, and from a camera placed inside a hill (below the heightfield, above the sphere), which
// the renderer lifts just above the surface.
TEST_F(GlTest, TerrainPixelsAreFinite) {
  core::Scene scene = DefaultScene();
  SkyRenderer renderer;
  for (const double sun_deg : {30.0, 2.0, -3.0}) {
    for (const int light_samples : {0, 8}) {
      scene.sun.elevation_deg = sun_deg;
      scene.render.light_samples = light_samples;
      renderer.Render(scene, 48, 27, Projection::kPerspective);
      EXPECT_TRUE(AllFinite(renderer.ReadLinearRgba())) << "sun " << sun_deg << ", light " << light_samples;
    }
  }
  // A point of the terrain at least 0.5 km high; the camera halfway up inside it.
  glm::dvec3 inside{0.0};
  double best = 0.0;
  for (double x = -40.0; x <= 40.0; x += 0.5) {
    for (double z = -40.0; z <= 40.0; z += 0.5) {
      const double height = core::TerrainHeight(scene.terrain, x, z);
      if (height > best) {
        best = height;
        const glm::dvec3 top = core::TerrainPoint(scene.terrain, scene.atmosphere.planet.radius_km, x, z);
        inside = top - glm::dvec3(0.0, 0.5 * height, 0.0);
      }
    }
  }
  ASSERT_GT(best, 0.5);
  scene.camera.position_km = inside;
  scene.sun.elevation_deg = 30.0;
  // The camera is lifted along its radius to kCameraAboveTerrainKm above the surface (its x and z are
  // those of the radially displaced top, a few metres from the grid point, hence the 1 m tolerance).
  const SkyParams params = MakeSkyParams(scene, 48, 27, Projection::kPerspective);
  EXPECT_NEAR(params.planet.w, best + kCameraAboveTerrainKm, 1e-3);
  EXPECT_GT(params.planet.w, 0.5 * best + kCameraAboveTerrainKm);
  for (const double pitch : {-60.0, 0.0, 60.0}) {
    scene.camera.pitch_deg = pitch;
    renderer.Render(scene, 48, 27, Projection::kPerspective);
    const std::vector<float> image = renderer.ReadLinearRgba();
    EXPECT_TRUE(AllFinite(image)) << "inside a hill, pitch " << pitch;
    if (pitch > 0.0) {
      // Looking up from the hilltop: the top row is the blue sky, not the hill's inside.
      const glm::dvec3 top = Pixel(image, 48, 24, 0);
      EXPECT_GT(top.b, top.r) << "pitch " << pitch;
    }
  }
}

// The level-of-detail mesh is built for a camera, a terrain and a planet radius: a sun change reuses it
// (without terrain shadows, whose casters follow the sun), a camera change (position or orientation: the
// nodes are culled to the view) rebuilds it; terrain off and equirect images build nothing.
TEST_F(GlTest, TerrainMeshIsRebuiltOnlyWhenItChanges) {
  core::Scene scene = DefaultScene();
  scene.render.terrain_shadows = false;  // the shadow's casters: below
  scene.render.light_shafts = false;
  SkyRenderer renderer;
  scene.terrain.enabled = false;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 0);
  scene.terrain.enabled = true;
  renderer.Render(scene, 16, 8, Projection::kEquirect);  // equirect images draw no terrain
  EXPECT_FALSE(renderer.info().terrain);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 0);
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_TRUE(renderer.info().terrain);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 1);
  EXPECT_GT(renderer.info().terrain_triangles, 0u);
  EXPECT_EQ(renderer.info().terrain_triangles, renderer.terrain_mesh().mesh().triangle_count());
  scene.sun.elevation_deg = 10.0;
  scene.camera.exposure_ev = 1.0;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 1);
  scene.camera.yaw_deg = 45.0;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 2);
  scene.camera.position_km.x += 0.01;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 3);
  scene.terrain.seed = 7;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 4);
  scene.atmosphere.planet.radius_km = 3390.0;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 5);
  // With terrain shadows the mesh holds their casters out of view, which follow the sun: a moved sun
  // rebuilds it, an exposure does not; the terrain pass draws only the part in view.
  scene.render.terrain_shadows = true;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 6);
  EXPECT_LE(renderer.info().terrain_triangles, renderer.terrain_mesh().mesh().triangle_count());
  scene.camera.exposure_ev = 2.0;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 6);
  scene.sun.elevation_deg = 11.0;
  renderer.Render(scene, 16, 9, Projection::kPerspective);
  EXPECT_EQ(renderer.terrain_mesh().builds(), 7);
  renderer.timer().Wait();
  EXPECT_TRUE(renderer.timer().LatestMs("terrain").has_value());
}

// Both depth paths draw the same terrain: reversed-Z (float depth through glClipControl, where the context
// offers it; the gl33 run removes it) and the log-depth fallback (forced here). Measured on llvmpipe:
// every pixel equal, the distances too. The camera is 10 m above the terrain so the near ground counts.
TEST_F(GlTest, ReversedZAndLogDepthDrawTheSameTerrain) {
  core::Scene scene = DefaultScene();
  scene.render.method = core::Method::kRaymarch;
  scene.camera.position_km = {0.0, 0.01, 0.0};  // 10 m above the plains at the origin
  scene.camera.pitch_deg = -20.0;
  SkyRenderer reversed;
  reversed.Render(scene, 64, 36, Projection::kPerspective);
  EXPECT_EQ(reversed.info().reversed_z, gl::HasClipControl());
  EXPECT_NE(reversed.report().variant_key.find(gl::HasClipControl() ? "REVERSED_Z" : "LOG_DEPTH"),
            std::string::npos)
      << reversed.report().variant_key;
  SkyRenderer log_depth;
  log_depth.set_overrides({.log_depth = true});
  log_depth.Render(scene, 64, 36, Projection::kPerspective);
  EXPECT_FALSE(log_depth.info().reversed_z);
  EXPECT_NE(log_depth.report().variant_key.find("LOG_DEPTH"), std::string::npos);
  const std::vector<float> a = reversed.ReadLinearRgba();
  const std::vector<float> b = log_depth.ReadLinearRgba();
  const std::vector<float> da = reversed.ReadTerrainDistanceKm();
  const std::vector<float> db = log_depth.ReadTerrainDistanceKm();
  int differing = 0;
  int terrain = 0;
  for (std::size_t p = 0; p < da.size(); ++p) {
    if (std::isfinite(da[p])) ++terrain;
    if (da[p] != db[p]) ++differing;
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::abs(a[p * 4 + c] - b[p * 4 + c]) > 1e-6f * std::abs(b[p * 4 + c])) ++differing;
    }
  }
  std::printf("terrain pixels %d, differing values %d\n", terrain, differing);
  EXPECT_GT(terrain, 64 * 36 / 2);
  EXPECT_EQ(differing, 0);
}

// The terrain's nodes outside the view or below the horizon are left out, and the image is what selecting
// by distance alone gives: the default view (60 degree field, looking 40 degrees off the sun) draws 15 %
// of the triangles (measured: 54 272 of 364 032), looking straight up none.
TEST_F(GlTest, TerrainNodesOutsideTheViewAreNotDrawn) {
  core::Scene scene = DefaultScene();
  SkyRenderer culled;
  culled.Render(scene, 64, 36, Projection::kPerspective);
  SkyRenderer all;
  all.set_overrides({.no_terrain_culling = true});
  all.Render(scene, 64, 36, Projection::kPerspective);
  const std::size_t total = all.terrain_mesh().mesh().triangle_count();
  std::printf("terrain triangles drawn: %zu of %zu (%.1f %%)\n", culled.info().terrain_triangles, total,
              100.0 * static_cast<double>(culled.info().terrain_triangles) / static_cast<double>(total));
  EXPECT_EQ(all.info().terrain_triangles, total);
  EXPECT_LT(culled.info().terrain_triangles, total / 2);
  EXPECT_GT(culled.info().terrain_triangles, 0u);
  EXPECT_EQ(culled.ReadLinearRgba(), all.ReadLinearRgba());
  EXPECT_EQ(culled.ReadTerrainDistanceKm(), all.ReadTerrainDistanceKm());
  scene.camera.pitch_deg = 90.0;
  culled.Render(scene, 64, 36, Projection::kPerspective);
  EXPECT_EQ(culled.info().terrain_triangles, 0u);
}

// Looking straight down from 10 km (terrain off): the ground is lit by day and dark with the sun
// 10 degrees below the horizon (the ground and the air below 10 km are then in the planet's shadow).
TEST_F(GlTest, GroundIsLitByDayAndDarkAtNight) {
  core::Scene scene = DefaultScene();
  scene.terrain.enabled = false;
  scene.camera.position_km = {0.0, 10.0, 0.0};
  scene.camera.pitch_deg = -90.0;
  scene.camera.fov_y_deg = 20.0;
  SkyRenderer renderer;
  renderer.Render(scene, 16, 16, Projection::kPerspective);
  const glm::dvec3 day = Pixel(renderer.ReadLinearRgba(), 16, 8, 8);
  scene.sun.elevation_deg = -10.0;
  renderer.Render(scene, 16, 16, Projection::kPerspective);
  const glm::dvec3 night = Pixel(renderer.ReadLinearRgba(), 16, 8, 8);
  std::printf("ground from 10 km: day (%.4g, %.4g, %.4g), night (%.4g, %.4g, %.4g)\n", day.r, day.g, day.b,
              night.r, night.g, night.b);
  // albedo 0.3 / pi x (sin 30 + 0.1) x T ~ 0.04 in each channel, plus the air's in-scattering.
  EXPECT_GT(std::min({day.r, day.g, day.b}), 0.01);
  EXPECT_LT(glm::length(night), 0.01 * glm::length(day));
}

// From orbit (400 km, looking straight down, sun at 30 degrees) every pixel sees the lit planet.
TEST_F(GlTest, PlanetFromOrbitIsNotBlack) {
  core::Scene scene = DefaultScene();
  scene.camera.position_km = {0.0, 400.0, 0.0};
  scene.camera.pitch_deg = -90.0;
  SkyRenderer renderer;
  renderer.Render(scene, 32, 32, Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  ASSERT_TRUE(AllFinite(image));
  double darkest = 1e30;
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) darkest = std::min(darkest, glm::length(Pixel(image, 32, i, j)));
  }
  std::printf("darkest pixel from orbit: %.4g\n", darkest);
  EXPECT_GT(darkest, 0.01);
}

// Terrain pixels against the CPU oracle. The oracle finds the surface itself: the pixel's ray from the
// rendered camera intersected with the CPU's copy of the same mesh (core::IntersectTerrainMesh), so a
// misplaced or missing terrain fails; ExpectedRadiance integrates the in-scattering up to that point in
// double and adds the surface's shading through the air, with the normal interpolated across the mesh.
// The distance the terrain pass wrote (depth buffer, log encoded) is compared with the CPU's too, and
// every probe must agree on whether it sees terrain at all (a silhouette pixel may flip: at most 2). Probes
// on the silhouette (a 4-neighbour on the other side of the coverage) are skipped: the silhouette filter
// (render.antialias) mixes them with their neighbour by design (tests/renderer/antialias_test.cpp).
// The terrain's albedo is the GPU's TerrainAlbedo (terrain_albedo.glsl) against core::TerrainAlbedo at the
// same altitude and interpolated normal; the oracle scene puts every layer in view (lowland, rock, snow,
// blends: each counted). Measured on the level-of-detail mesh (raymarch 128 x 32 samples, 147 terrain
// probes): radiance median 0.054 %, p95 0.060 % (the sky light from the sky irradiance LUT, issue 12, whose
// texels are a median 0.4 % off the CPU table's; 0.0046 % / 0.0076 % with the constant ambient); with the
// smooth surface's normals instead p95 about 5 % — the mesh's facets, not the air. The LUT method (single
// scattering; the terrain through the aerial-perspective volume, sunlight from the transmittance LUT):
// median 0.051 %, p95 0.077 %. Distances:
// median 8.6e-8, max 5.4e-5 relative. Each held at 3x.
struct TerrainOracleFigures {
  test::MeasuredError radiance;
  double distance_median;
  double distance_max;
};

// The probes, by the LUT method's two composite draws: nearer than the aerial-perspective volume's depth
// (read from the volume) and beyond it (marched).
struct TerrainOracleProbes {
  int near = 0;
  int far = 0;
  // The terrain albedo's layers at the probes: no rock and no snow, some rock (a weight in (0, 1]), some
  // snow, and a weight strictly between 0 and 1.
  int lowland = 0;
  int rock = 0;
  int snow = 0;
  int blends = 0;
};

// True when a 4-neighbour of pixel (i, j) lies on the other side of the terrain's coverage (finite
// distance): the pixels the silhouette filter (render.antialias) may mix with their neighbour.
bool OnSilhouette(const std::vector<float>& distance, int width, int height, int i, int j) {
  const auto covered = [&](int x, int y) {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return std::isfinite(distance[static_cast<std::size_t>(y) * width + x]);
  };
  const bool own = covered(i, j);
  return covered(i + 1, j) != own || covered(i - 1, j) != own || covered(i, j + 1) != own ||
         covered(i, j - 1) != own;
}

void ExpectTerrainPixelsMatchTheCpuOracle(core::Method method, const TerrainOracleFigures& measured,
                                          const core::Scene& base, TerrainOracleProbes* counted = nullptr) {
  constexpr int kW = 64;
  constexpr int kH = 36;
  core::Scene scene = base;
  scene.render.method = method;
  scene.render.multiple_scattering = false;
  scene.render.view_samples = 128;
  scene.render.light_samples = 32;
  scene.render.light_shafts = false;  // the surface's shadows are in the oracle; the air's: terrain_shadow_test.cpp
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  const std::vector<float> gpu_distance = renderer.ReadTerrainDistanceKm();
  ASSERT_EQ(gpu_distance.size(), static_cast<std::size_t>(kW * kH));
  const core::ReferenceIntegrator reference(scene.atmosphere);
  const core::TerrainMesh& mesh = renderer.terrain_mesh().mesh();
  const glm::dvec3 camera = RenderedCameraKm(scene);
  std::vector<double> errors;
  std::vector<double> smooth_errors;
  std::vector<double> distance_errors;
  int sky = 0;
  int disagreements = 0;
  int on_silhouette = 0;
  TerrainOracleProbes probes;
  for (int j = 1; j < kH; j += 3) {
    for (int i = 1; i < kW; i += 3) {
      const std::size_t p = static_cast<std::size_t>(j) * kW + static_cast<std::size_t>(i);
      if (scene.render.antialias && OnSilhouette(gpu_distance, kW, kH, i, j)) {
        ++on_silhouette;  // mixed with the sky by the silhouette filter (antialias_test.cpp tests those)
        continue;
      }
      const glm::dvec3 direction = PerspectiveDirection(scene.camera, i, j, kW, kH);
      const std::optional<core::TerrainHit> hit = core::IntersectTerrainMesh(mesh, camera, direction);
      if (hit.has_value() != std::isfinite(gpu_distance[p])) {
        ++disagreements;
        continue;
      }
      if (!hit) {
        ++sky;
        continue;
      }
      distance_errors.push_back(std::abs(gpu_distance[p] - hit->distance_km) / hit->distance_km);
      ++(hit->distance_km < kAerialPerspectiveDepthKm ? probes.near : probes.far);
      const glm::dvec3 point = camera + hit->distance_km * direction;
      const glm::dvec3 up = glm::normalize(point - core::PlanetCenter(scene.atmosphere.planet.radius_km));
      const core::TerrainAlbedoWeights w = core::TerrainAlbedoWeightsAt(
          scene.terrain, glm::length(point - core::PlanetCenter(scene.atmosphere.planet.radius_km)) -
                             scene.atmosphere.planet.radius_km,
          glm::dot(hit->normal, up));
      probes.lowland += w.rock == 0.0 && w.snow == 0.0 ? 1 : 0;
      probes.rock += w.rock > 0.0 ? 1 : 0;
      probes.snow += w.snow > 0.0 ? 1 : 0;
      probes.blends += (w.rock > 0.0 && w.rock < 1.0) || (w.snow > 0.0 && w.snow < 1.0) ? 1 : 0;
      const glm::dvec3 expected =
          ExpectedRadiance(reference, scene, direction, hit->distance_km, hit->normal, &mesh);
      const glm::dvec3 smooth = ExpectedRadiance(reference, scene, direction, hit->distance_km);
      const glm::dvec3 actual = Pixel(image, kW, i, j);
      errors.push_back(glm::length(actual - expected) / glm::length(expected));
      smooth_errors.push_back(glm::length(actual - smooth) / glm::length(smooth));
    }
  }
  ASSERT_GT(errors.size(), 100u);
  std::printf("terrain albedo at the probes: lowland %d, rock %d, snow %d, blends %d\n", probes.lowland,
              probes.rock, probes.snow, probes.blends);
  EXPECT_GT(sky, 20);
  EXPECT_LE(disagreements, 2);
  const test::ErrorStats stats{test::Percentile(errors, 0.5), test::Percentile(errors, 0.95),
                               static_cast<int>(errors.size())};
  const double distance_median = test::Percentile(distance_errors, 0.5);
  const double distance_max = test::Percentile(distance_errors, 1.0);
  std::printf(
      "%s terrain probes %zu (%d beyond the volume's depth; sky %d, disagreeing %d, on the silhouette %d): "
      "median %.4f%%, "
      "p95 %.4f%%, max %.4f%% (smooth-surface normals: median %.3f%%, p95 %.3f%%); distance to the CPU "
      "mesh: median %.2g, max %.2g relative\n",
      MethodName(method), errors.size(), probes.far, sky, disagreements, on_silhouette, 100.0 * stats.median,
      100.0 * stats.p95, 100.0 * test::Percentile(errors, 1.0), 100.0 * test::Percentile(smooth_errors, 0.5),
      100.0 * test::Percentile(smooth_errors, 0.95), distance_median, distance_max);
  test::ExpectWithinMeasured(stats, measured.radiance, MethodName(method));
  EXPECT_LE(distance_median, test::Bound(measured.distance_median));
  EXPECT_LE(distance_max, test::Bound(measured.distance_max));
  if (counted != nullptr) *counted = probes;
}

// Every layer of the terrain's albedo in view (the defaults' rock and snow are rare at this view): rock
// from 4 deg, snow from 0.05 km, full at 0.15 km and fading out above 14 deg, each with its own colour.
core::Scene OracleScene() {
  core::Scene scene = DefaultScene();
  scene.camera.pitch_deg = -8.0;
  scene.terrain.rock_slope_deg = 4.0;
  scene.terrain.rock_albedo = {0.45, 0.3, 0.2};
  scene.terrain.snow_line_km = 0.05;
  scene.terrain.snow_band_km = 0.1;
  scene.terrain.snow_max_slope_deg = 14.0;
  return scene;
}

void ExpectEveryAlbedoLayer(const TerrainOracleProbes& probes) {
  EXPECT_GT(probes.lowland, 10);
  EXPECT_GT(probes.rock, 10);
  EXPECT_GT(probes.snow, 10);
  EXPECT_GT(probes.blends, 10);
}

TEST_F(GlTest, TerrainPixelsMatchTheCpuOracle) {
  TerrainOracleProbes probes;
  ExpectTerrainPixelsMatchTheCpuOracle(core::Method::kRaymarch, {{5.40e-4, 5.95e-4}, 8.6e-8, 5.4e-5},
                                       OracleScene(), &probes);
  ExpectEveryAlbedoLayer(probes);
}

TEST_F(GlTest, LutTerrainPixelsMatchTheCpuOracle) {
  TerrainOracleProbes probes;
  ExpectTerrainPixelsMatchTheCpuOracle(core::Method::kLut, {{5.10e-4, 7.74e-4}, 8.6e-8, 5.4e-5},
                                       OracleScene(), &probes);
  ExpectEveryAlbedoLayer(probes);
}

// The LUT method's terrain beyond the aerial-perspective volume's depth is marched, nearer terrain read
// from the volume, in two draws the stencil separates (renderer/sky_renderer.cpp): a view toward the
// horizon from 20 km up holds both, and both match the oracle (a draw that missed its pixels would leave
// them without air). Measured (147 probes, 102 beyond the volume): median 0.0101 %, p95 0.085 % (0.0042 %,
// 0.076 % before the ground's sky light came from the sky irradiance LUT).
TEST_F(GlTest, LutTerrainBeyondTheVolumeMatchesTheCpuOracle) {
  core::Scene scene = DefaultScene();
  scene.camera.position_km.y = 20.0;
  scene.camera.pitch_deg = -6.0;
  scene.camera.fov_y_deg = 12.0;
  TerrainOracleProbes probes;
  ExpectTerrainPixelsMatchTheCpuOracle(core::Method::kLut, {{1.01e-4, 8.46e-4}, 6.6e-8, 2.4e-5}, scene,
                                       &probes);
  EXPECT_GE(probes.near, 20);
  EXPECT_GE(probes.far, 20);
}

}  // namespace
}  // namespace sky::render
