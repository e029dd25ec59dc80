// Terrain shadows and light shafts on the GPU: terrain pixels under a low sun against the CPU oracle, which
// casts each lit point's ray toward the sun at the renderer's own mesh (no acne on lit slopes, no light
// leaking into shadows); the air's shadow (light shafts) against the reference integrator with the same
// mesh as its occluder; the shadow pass skipped where no scene needs it and cascades redrawn only when
// what they show moved; the cascades' mapping following the camera exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_shadow.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_params.h"
#include "renderer/sky_renderer.h"
#include "tests/gl/gl_test_context.h"
#include "tests/renderer/reference_support.h"

namespace sky::render {
namespace {

using gl::test::GlTest;

using test::Pixel;
using test::Ran;

bool Contains(const std::vector<std::string>& list, const char* name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// Tall hills (3 km, 8 km features) under a sun 3 degrees high, seen from 1.5 km across the sun's path:
// long shadows over lit slopes. Single scattering and the oracle's sample counts.
core::Scene ShadowScene(core::Method method) {
  core::Scene scene;
  scene.sun.show_disk = false;
  scene.sun.elevation_deg = 3.0;
  scene.sun.azimuth_deg = 0.0;
  scene.camera.position_km = {0.0, 1.5, 0.0};
  scene.camera.yaw_deg = 90.0;
  scene.camera.pitch_deg = -12.0;
  scene.terrain.max_height_km = 3.0;
  scene.terrain.feature_km = 8.0;
  scene.render.method = method;
  scene.render.multiple_scattering = false;
  scene.render.view_samples = 128;
  scene.render.light_samples = 32;
  return scene;
}

// Terrain pixels against the oracle with the sun's visibility through the mesh the renderer drew
// (ExpectedRadiance with `casters`), shafts off (the surface alone). Every probe counts toward the median
// and p95; lit probes (the CPU's ray toward the sun meets no triangle, N.L > 0.1) must match the lit
// surface (no acne) and hidden ones the shadowed surface (no light leak or peter-panning) to 5 %, but for
// the probes within the filter's footprint (and the normal offset: 2.5 texels of the point's cascade) of a
// shadow's edge. Measured (llvmpipe, 64 x 36, every 2nd pixel: 384 terrain probes): median 0.26 %
// (raymarch), 0.33 % (lut), p95 20 % (the edges); lit 56 of 56 and hidden 39 of 40 within 5 %, 44 at an
// edge. Held at issue 12's goal (median 0.5 %) and at 97 % and 90 % of the lit and hidden probes.
void ExpectShadowsMatchTheOracle(core::Method method) {
  constexpr int kW = 64;
  constexpr int kH = 36;
  core::Scene scene = ShadowScene(method);
  scene.render.light_shafts = false;
  SkyRenderer renderer;
  renderer.Render(scene, kW, kH, Projection::kPerspective);
  ASSERT_TRUE(renderer.info().terrain_shadow);
  ASSERT_TRUE(Ran(renderer, kTerrainShadowPass));
  const std::vector<float> image = renderer.ReadLinearRgba();
  const core::ReferenceIntegrator reference(scene.atmosphere);
  const core::TerrainMesh& mesh = renderer.terrain_mesh().mesh();
  const glm::dvec3 camera = RenderedCameraKm(scene);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  std::vector<double> errors;
  int lit = 0;
  int lit_ok = 0;
  int hidden = 0;
  int hidden_ok = 0;
  int edges = 0;
  for (int j = 0; j < kH; j += 2) {
    for (int i = 0; i < kW; i += 2) {
      const glm::dvec3 direction = PerspectiveDirection(scene.camera, i, j, kW, kH);
      const std::optional<core::TerrainHit> hit = core::IntersectTerrainMesh(mesh, camera, direction);
      if (!hit) continue;
      const glm::dvec3 expected = ExpectedRadiance(reference, scene, direction, hit->distance_km, hit->normal, &mesh);
      const glm::dvec3 actual = Pixel(image, kW, i, j);
      const double error = glm::length(actual - expected) / glm::length(expected);
      errors.push_back(error);
      const glm::dvec3 point = camera + hit->distance_km * direction;
      if (glm::dot(hit->normal, sun) < 0.1) continue;
      // Near an edge: the visibility differs within the filter's footprint and the normal offset (2.5
      // texels of the point's cascade) across the sun.
      const bool hides = core::TerrainHidesSun(mesh, point, hit->normal, sun);
      const double d = hit->distance_km;
      const core::TerrainShadowFrame& frame = *renderer.shadow_frame();
      std::size_t c = 0;
      while (c + 1 < frame.cascades.size() && d >= frame.cascades[c].radius_km) ++c;
      const double reach = 2.5 * frame.cascades[c].texel_km();
      bool edge = false;
      for (const glm::dvec3& offset : {frame.u, -frame.u, frame.v, -frame.v}) {
        const glm::dvec3 beside = point + reach * offset;
        const std::optional<core::TerrainHit> below = core::IntersectTerrainMesh(mesh, beside + 2.0 * reach * frame.sun, -frame.sun);
        if (below && core::TerrainHidesSun(mesh, beside + (2.0 * reach - below->distance_km) * frame.sun, below->normal, sun) != hides) edge = true;
      }
      if (edge) {
        ++edges;
        continue;
      }
      if (hides) {
        ++hidden;
        hidden_ok += error < 0.05 ? 1 : 0;
      } else {
        ++lit;
        lit_ok += error < 0.05 ? 1 : 0;
      }
    }
  }
  ASSERT_GT(errors.size(), 300u);
  const double median = test::Percentile(errors, 0.5);
  const double p95 = test::Percentile(errors, 0.95);
  std::printf("%s shadows: %zu terrain probes, median %.3f%%, p95 %.3f%%; sunward probes lit %d (%d within 5%%), "
              "hidden %d (%d within 5%%), at an edge %d\n",
              MethodName(method), errors.size(), 100.0 * median, 100.0 * p95, lit, lit_ok, hidden, hidden_ok, edges);
  EXPECT_GT(hidden, lit / 4) << "the scene must show shadows on slopes facing the sun";
  EXPECT_LE(median, 0.005);
  EXPECT_GE(lit_ok, lit * 97 / 100);
  EXPECT_GE(hidden_ok, hidden * 90 / 100);
}

TEST_F(GlTest, RaymarchTerrainShadowsMatchTheCpuOracle) { ExpectShadowsMatchTheOracle(core::Method::kRaymarch); }
TEST_F(GlTest, LutTerrainShadowsMatchTheCpuOracle) { ExpectShadowsMatchTheOracle(core::Method::kLut); }

// The shadow pass runs only where a scene needs it: not without terrain, with both settings off, with a sun
// far below the horizon, or for an equirect image; and once drawn, not again for an unchanged frame or a
// camera that moved less than its cascades' travel (a metre), but for a rotated view or a moved sun.
TEST_F(GlTest, TerrainShadowPassRunsOnlyWhenNeeded) {
  core::Scene scene = ShadowScene(core::Method::kLut);
  SkyRenderer renderer;
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_TRUE(Ran(renderer, kTerrainShadowPass));
  EXPECT_TRUE(renderer.info().terrain_shadow && renderer.info().light_shafts);
  EXPECT_NE(renderer.report().variant_key.find("TERRAIN_SHADOW"), std::string::npos);
  renderer.Render(scene, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTerrainShadowPass)) << "an unchanged frame";
  core::Scene moved = scene;
  moved.camera.position_km.x += 0.001;
  renderer.Render(moved, 32, 18, Projection::kPerspective);
  EXPECT_FALSE(Ran(renderer, kTerrainShadowPass)) << "a camera 1 m away";
  moved.camera.yaw_deg += 1.0;
  renderer.Render(moved, 32, 18, Projection::kPerspective);
  EXPECT_TRUE(Ran(renderer, kTerrainShadowPass)) << "a rotated view";
  moved.sun.azimuth_deg += 1.0;
  renderer.Render(moved, 32, 18, Projection::kPerspective);
  EXPECT_TRUE(Ran(renderer, kTerrainShadowPass)) << "a moved sun";

  const auto skipped = [&](const core::Scene& s, Projection projection, const char* why) {
    SkyRenderer fresh;
    fresh.Render(s, 32, 18, projection);
    EXPECT_FALSE(Ran(fresh, kTerrainShadowPass)) << why;
    EXPECT_TRUE(Contains(fresh.report().skipped, kTerrainShadowPass)) << why;
    EXPECT_FALSE(fresh.info().terrain_shadow) << why;
    EXPECT_EQ(fresh.report().variant_key.find("TERRAIN_SHA"), std::string::npos) << why;
  };
  core::Scene off = scene;
  off.terrain.enabled = false;
  skipped(off, Projection::kPerspective, "no terrain");
  off = scene;
  off.render.terrain_shadows = false;
  off.render.light_shafts = false;
  skipped(off, Projection::kPerspective, "both settings off");
  off = scene;
  off.sun.elevation_deg = -20.0;
  skipped(off, Projection::kPerspective, "the sun far below the horizon");
  skipped(scene, Projection::kEquirect, "an equirect image (no terrain)");
  off = scene;
  off.render.light_shafts = false;
  SkyRenderer surface_only;
  surface_only.Render(off, 32, 18, Projection::kPerspective);
  EXPECT_TRUE(Ran(surface_only, kTerrainShadowPass));
  EXPECT_EQ(surface_only.report().variant_key.find("TERRAIN_SHAFTS"), std::string::npos);
}

// A cascade drawn from one camera position and read from another (the camera moved 1 m, less than the
// travel that redraws it) maps every point where a map drawn from the new position would, up to the
// snapping of its centre to whole texels: the same point lands on the same texel of the scene-fixed grid.
TEST(ShadowParams, FollowTheCameraExactly) {
  const core::Scene scene = ShadowScene(core::Method::kLut);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const glm::dvec3 a(0.0, 1.5, 0.0);
  const glm::dvec3 b(0.0007, 1.5003, -0.0004);
  const std::optional<core::TerrainShadowFrame> frame_a =
      core::FitTerrainShadow(scene.terrain, scene.atmosphere.planet.radius_km, a, sun);
  const std::optional<core::TerrainShadowFrame> frame_b =
      core::FitTerrainShadow(scene.terrain, scene.atmosphere.planet.radius_km, b, sun);
  ASSERT_TRUE(frame_a && frame_b);
  std::array<ShadowCascadeMap, core::kShadowCascades> drawn_at_a{};
  std::array<ShadowCascadeMap, core::kShadowCascades> drawn_at_b{};
  for (int c = 0; c < core::kShadowCascades; ++c) {
    drawn_at_a[c] = {frame_a->cascades[c], a};
    drawn_at_b[c] = {frame_b->cascades[c], b};
  }
  const ShadowParams stale = MakeShadowParams(frame_a, drawn_at_a, b, scene.terrain.max_height_km);
  const ShadowParams fresh = MakeShadowParams(frame_b, drawn_at_b, b, scene.terrain.max_height_km);
  for (const glm::dvec3& point : {glm::dvec3(0.3, 0.8, 0.1), glm::dvec3(-2.0, 0.2, 3.0), glm::dvec3(20.0, 1.0, -9.0)}) {
    const glm::dvec3 q = point - b;
    for (int c = 0; c < core::kShadowCascades; ++c) {
      const auto coord = [&](const ShadowParams& p) {
        return glm::dvec3(glm::dot(q, glm::dvec3(p.shadow_u[c])) + p.shadow_u[c].w,
                          glm::dot(q, glm::dvec3(p.shadow_v[c])) + p.shadow_v[c].w,
                          glm::dot(q, glm::dvec3(p.shadow_depth[c])) + p.shadow_depth[c].w);
      };
      const glm::dvec3 s = coord(stale);
      const glm::dvec3 f = coord(fresh);
      // Texture coordinates: each map's texel grid is the same in the scene, so they differ by whole texels.
      const double texels_x = (s.x - f.x) * core::kShadowMapSize;
      const double texels_y = (s.y - f.y) * core::kShadowMapSize;
      EXPECT_NEAR(texels_x, std::round(texels_x), 1e-3) << c;
      EXPECT_NEAR(texels_y, std::round(texels_y), 1e-3) << c;
      // Depth: the stale map's is relative to a, moved by the travel: the same depth in the scene.
      const double depth_a = glm::dot(point - a, -sun) / (2.0 * frame_a->depth_half_km) + 0.5;
      EXPECT_NEAR(s.z, depth_a, 1e-6) << c;
    }
  }
}

}  // namespace
}  // namespace sky::render

namespace sky::render {
namespace {

// A ridge in front of a sun 2 degrees high: the camera 0.3 km up in a valley of the tall terrain, looking
// at the sun over the hills, where their shadows cross the air in front of it (light shafts).
core::Scene ShaftScene(core::Method method) {
  core::Scene scene = ShadowScene(method);
  scene.sun.elevation_deg = 2.0;
  scene.sun.azimuth_deg = 25.0;  // just behind the ridge on the right of the view
  scene.camera.position_km = {0.0, 0.3, 0.0};
  scene.camera.yaw_deg = 10.0;
  scene.camera.pitch_deg = 4.0;
  return scene;
}

// Sky pixels above the ridges with light shafts on and off against the reference integrator with the
// renderer's mesh as the sun's occluder (core::SunOccluder; single scattering, as the renderer's with
// multiple scattering off). The shafts must show (a share of the probes darkened by more than 3 % by the
// terrain's shadow, in the image and in the reference), and the light they take out must match the
// reference's: per probe, (off - on) / off of the image against the reference's. Probes within 4 degrees of
// the sun are left out (the Mie peak). The terrain's pixels (seen through the shadowed air) against the
// oracle as well. Measured figures are printed; bounds below.
void ExpectShaftsMatchTheReference(core::Method method, double bound) {
  constexpr int kW = 64;
  constexpr int kH = 36;
  core::Scene on = ShaftScene(method);
  core::Scene off = on;
  off.render.light_shafts = false;
  SkyRenderer renderer;
  renderer.Render(off, kW, kH, Projection::kPerspective);
  const std::vector<float> image_off = renderer.ReadLinearRgba();
  renderer.Render(on, kW, kH, Projection::kPerspective);
  ASSERT_TRUE(renderer.info().light_shafts);
  const std::vector<float> image_on = renderer.ReadLinearRgba();
  const core::ReferenceIntegrator reference(on.atmosphere);
  const core::TerrainMesh& mesh = renderer.terrain_mesh().mesh();
  const glm::dvec3 camera = RenderedCameraKm(on);
  const glm::dvec3 sun = core::DirectionFromAngles(on.sun.elevation_deg, on.sun.azimuth_deg);
  std::vector<double> loss_errors;
  std::vector<double> on_errors;
  std::vector<double> terrain_errors;
  int shafts_gpu = 0;
  int shafts_ref = 0;
  int probes = 0;
  for (int j = 2; j < kH; j += 4) {
    for (int i = 1; i < kW; i += 4) {
      const glm::dvec3 direction = PerspectiveDirection(on.camera, i, j, kW, kH);
      if (const std::optional<core::TerrainHit> hit = core::IntersectTerrainMesh(mesh, camera, direction)) {
        // The terrain seen through the shadowed air (the aerial-perspective volume's shafts, or the march's).
        const glm::dvec3 ref =
            ExpectedRadiance(reference, on, direction, hit->distance_km, hit->normal, &mesh);
        terrain_errors.push_back(glm::length(Pixel(image_on, kW, i, j) - ref) / glm::length(ref));
        continue;
      }
      if (glm::dot(direction, sun) > std::cos(core::Radians(4.0))) continue;
      const glm::dvec3 ref_on = ExpectedRadiance(reference, on, direction, std::nullopt, std::nullopt, &mesh);
      const glm::dvec3 ref_off = ExpectedRadiance(reference, off, direction);
      const glm::dvec3 gpu_on = Pixel(image_on, kW, i, j);
      const glm::dvec3 gpu_off = Pixel(image_off, kW, i, j);
      const double loss_ref = glm::length(ref_off - ref_on) / glm::length(ref_off);
      const double loss_gpu = glm::length(gpu_off - gpu_on) / glm::length(gpu_off);
      shafts_ref += loss_ref > 0.03 ? 1 : 0;
      shafts_gpu += loss_gpu > 0.03 ? 1 : 0;
      loss_errors.push_back(std::abs(loss_gpu - loss_ref));
      on_errors.push_back(glm::length(gpu_on - ref_on) / glm::length(ref_on));
      ++probes;
    }
  }
  ASSERT_GT(probes, 40);
  ASSERT_GT(terrain_errors.size(), 40u);
  const double loss_median = test::Percentile(loss_errors, 0.5);
  const double on_median = test::Percentile(on_errors, 0.5);
  const double terrain_median = test::Percentile(terrain_errors, 0.5);
  std::printf("%s terrain behind the shafts: %zu probes, median %.2f%%, p90 %.2f%%\n", MethodName(method),
              terrain_errors.size(), 100.0 * terrain_median, 100.0 * test::Percentile(terrain_errors, 0.9));
  EXPECT_LE(terrain_median, 0.015);
  std::printf("%s light shafts: %d sky probes, darkened > 3%%: image %d, reference %d; |loss - reference's| "
              "median %.2f%%, p90 %.2f%% of the unshadowed sky; shafts on vs reference median %.2f%%, p90 %.2f%%\n",
              MethodName(method), probes, shafts_gpu, shafts_ref, 100.0 * loss_median,
              100.0 * test::Percentile(loss_errors, 0.9), 100.0 * on_median, 100.0 * test::Percentile(on_errors, 0.9));
  EXPECT_GT(shafts_ref, probes / 5) << "the scene must show shafts";
  EXPECT_GT(shafts_gpu, shafts_ref * 2 / 3);
  EXPECT_LE(loss_median, bound);
  EXPECT_LE(on_median, bound);
  EXPECT_LE(test::Percentile(loss_errors, 0.9), 2.0 * bound);
}

// Measured (llvmpipe): |loss - reference's| median 0.13 % (raymarch), 0.07 % (lut), p90 0.28 % both; the
// sky with shafts against the reference 0.13 % / 0.07 %; held at 0.5 % (p90 at 1 %). The terrain behind
// them (mostly in shadow, lit by the sky alone: the sky irradiance LUT's error, up to 1.45 % at low suns,
// is its floor) median 0.53 % / 0.58 %, held at 1.5 %.
TEST_F(GlTest, RaymarchLightShaftsMatchTheReference) { ExpectShaftsMatchTheReference(core::Method::kRaymarch, 0.005); }
TEST_F(GlTest, LutLightShaftsMatchTheReference) { ExpectShaftsMatchTheReference(core::Method::kLut, 0.005); }

}  // namespace
}  // namespace sky::render
