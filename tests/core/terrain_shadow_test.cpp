// Terrain shadows on the CPU: the shadow map's frame (when there is one, its axes, cascades that hold their
// receivers with the stated margins, snapping to a fixed grid, sizes that survive small moves), the sun's
// visibility through a mesh, and the caster nodes the level of detail keeps out of view.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "renderer/core/geometry.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_lod.h"
#include "renderer/core/terrain_shadow.h"

namespace sky::core {
namespace {

constexpr double kEarthKm = 6360.0;

std::optional<TerrainShadowFrame> Fit(const glm::dvec3& camera, double sun_elevation_deg,
                                      const Terrain& terrain = Terrain{}) {
  return FitTerrainShadow(terrain, kEarthKm, camera, DirectionFromAngles(sun_elevation_deg, 30.0));
}

// No map where no terrain shadow can be seen; one from the ground up to well above the hills.
TEST(TerrainShadowFrame, OnlyWhereATerrainShadowCanBeSeen) {
  EXPECT_TRUE(Fit({0.0, 0.01, 0.0}, 10.0));
  EXPECT_TRUE(Fit({0.0, 30.0, 0.0}, 10.0));
  EXPECT_TRUE(Fit({0.0, 1.5, 0.0}, -2.0));  // far hills toward the sun still see it
  EXPECT_FALSE(Fit({0.0, 1.5, 0.0}, -20.0));  // the planet's shadow covers everything within reach
  EXPECT_FALSE(Fit({0.0, 500.0, 0.0}, 10.0));  // no hill within kShadowMaxDistanceKm
  Terrain flat;
  flat.max_height_km = 0.0;
  EXPECT_FALSE(Fit({0.0, 1.5, 0.0}, 10.0, flat));
  Terrain off;
  off.enabled = false;
  EXPECT_FALSE(Fit({0.0, 1.5, 0.0}, 10.0, off));
}

// u, v, sun orthonormal with u x v = sun (sun-facing triangles are counter-clockwise in the map); radii
// growing to the reach; every receiver within a cascade's radius inside its square with the margins for
// the filter, the normal offset and the camera's travel; the centres on a texel grid fixed in the scene.
TEST(TerrainShadowFrame, CascadesHoldTheirReceivers) {
  for (const glm::dvec3& camera : {glm::dvec3(3.0, 0.01, -2.0), glm::dvec3(0.0, 1.5, 0.0), glm::dvec3(7.0, 6.0, 1.0),
                                   glm::dvec3(0.0, 30.0, 0.0)}) {
    for (double elevation : {1.0, 10.0, 45.0, 89.0}) {
      const std::optional<TerrainShadowFrame> frame = Fit(camera, elevation);
      ASSERT_TRUE(frame);
      EXPECT_NEAR(glm::length(frame->u), 1.0, 1e-12);
      EXPECT_NEAR(glm::length(frame->v), 1.0, 1e-12);
      EXPECT_NEAR(glm::dot(frame->u, frame->sun), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(glm::cross(frame->u, frame->v) - frame->sun), 0.0, 1e-12);
      EXPECT_GT(frame->shadow_length_km, 0.0);
      EXPECT_LE(frame->shadow_length_km, 2.0 * frame->depth_half_km);
      EXPECT_GE(frame->depth_half_km, frame->distance_km());
      double previous = 0.0;
      for (const ShadowCascade& cascade : frame->cascades) {
        EXPECT_GE(cascade.radius_km, previous);
        previous = cascade.radius_km;
        // The 3 texels of margin hold the snap (|centre| <= half a texel) and 2.5 for the filter and lift.
        const double margin = (2.5 + kShadowTravelTexels) * cascade.texel_km();
        EXPECT_LE(std::max(std::abs(cascade.center_uv_km.x), std::abs(cascade.center_uv_km.y)) + cascade.radius_km +
                      margin,
                  cascade.half_size_km * (1.0 + 1e-9));
        const glm::dvec2 world(glm::dot(camera, frame->u) + cascade.center_uv_km.x,
                               glm::dot(camera, frame->v) + cascade.center_uv_km.y);
        const glm::dvec2 texels = world / cascade.texel_km();
        EXPECT_NEAR(texels.x, std::round(texels.x), 1e-6);
        EXPECT_NEAR(texels.y, std::round(texels.y), 1e-6);
      }
      EXPECT_GE(frame->cascades.front().radius_km, kShadowNearestKm);
      EXPECT_LE(frame->distance_km(), kShadowMaxDistanceKm * std::exp2(0.25));
    }
  }
}

// A camera that moves a little (10 m up, 10 m sideways) keeps the cascades' sizes and the light's depth
// range and shadow length (rounded to powers of 2^(1/4)): only the snapped centres move.
TEST(TerrainShadowFrame, SizesSurviveSmallMoves) {
  const std::optional<TerrainShadowFrame> a = Fit({0.0, 1.5, 0.0}, 5.0);
  const std::optional<TerrainShadowFrame> b = Fit({0.01, 1.51, 0.0}, 5.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->depth_half_km, b->depth_half_km);
  EXPECT_EQ(a->shadow_length_km, b->shadow_length_km);
  for (int c = 0; c < kShadowCascades; ++c) {
    EXPECT_EQ(a->cascades[c].radius_km, b->cascades[c].radius_km) << c;
    EXPECT_EQ(a->cascades[c].half_size_km, b->cascades[c].half_size_km) << c;
  }
}

// The shadow reaches farther under a lower sun: the hills' height over the sine of the lowest sun.
TEST(TerrainShadowFrame, ShadowLengthGrowsAsTheSunSets) {
  double previous = 0.0;
  for (double elevation : {60.0, 20.0, 8.0, 3.0}) {
    const std::optional<TerrainShadowFrame> frame = Fit({0.0, 1.5, 0.0}, elevation);
    ASSERT_TRUE(frame);
    EXPECT_GT(frame->shadow_length_km, previous) << elevation;
    EXPECT_GE(frame->shadow_length_km, Terrain{}.max_height_km / std::sin(Radians(elevation)));
    previous = frame->shadow_length_km;
  }
}

// A box overlapping the largest square casts into the map; one beside it across the sun, or wholly behind
// the depth range (on the side away from the sun), does not.
TEST(TerrainShadowFrame, BoxesCastIntoTheFrameWhereTheyOverlapIt) {
  const glm::dvec3 camera(0.0, 1.5, 0.0);
  const std::optional<TerrainShadowFrame> frame = Fit(camera, 10.0);
  ASSERT_TRUE(frame);
  const glm::dvec3 half(0.5);
  EXPECT_TRUE(BoxCastsIntoShadowFrame(*frame, camera, camera - half, camera + half));
  const double far = frame->cascades.back().half_size_km + 10.0;
  const glm::dvec3 beside = camera + frame->u * far;
  EXPECT_FALSE(BoxCastsIntoShadowFrame(*frame, camera, beside - half, beside + half));
  const glm::dvec3 behind = camera - frame->sun * (frame->depth_half_km + 10.0);
  EXPECT_FALSE(BoxCastsIntoShadowFrame(*frame, camera, behind - half, behind + half));
  // The first cascade's square is smaller: a box 2 of its radii away across the sun misses it only.
  const glm::dvec3 near = camera + frame->u * (2.0 * frame->cascades.front().half_size_km + 1.0);
  EXPECT_FALSE(BoxCastsIntoShadowFrame(*frame, camera, near - half, near + half, 0));
  EXPECT_TRUE(BoxCastsIntoShadowFrame(*frame, camera, near - half, near + half));
}

// One triangle 1 km above the origin, facing down: it hides a sun overhead from the origin, not a sun in
// another direction, not a point beside it, and not a point above it.
TEST(TerrainHidesSun, ARoofHidesTheSunBehindIt) {
  TerrainMesh mesh;
  mesh.positions = {{-1.0, 1.0, -1.0}, {1.0, 1.0, -1.0}, {0.0, 1.0, 1.0}};
  mesh.normals = {{0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}};
  mesh.indices = {0, 1, 2};
  mesh.groups.push_back({0, 3, {-1.0, 1.0, -1.0}, {1.0, 1.0, 1.0}});
  const glm::dvec3 up(0.0, 1.0, 0.0);
  EXPECT_TRUE(TerrainHidesSun(mesh, {0.0, 0.0, 0.0}, up, up));
  EXPECT_FALSE(TerrainHidesSun(mesh, {0.0, 0.0, 0.0}, up, glm::normalize(glm::dvec3(1.0, 0.2, 0.0))));
  EXPECT_FALSE(TerrainHidesSun(mesh, {5.0, 0.0, 0.0}, up, up));
  EXPECT_FALSE(TerrainHidesSun(mesh, {0.0, 2.0, 0.0}, up, up));
  // A point on the roof itself is lifted off it: not hidden by its own triangle.
  EXPECT_FALSE(TerrainHidesSun(mesh, {0.0, 1.0, 0.0}, up, up));
}

// A point on a terrain grid is hidden from a low sun exactly when a march toward the sun over the same
// grid's surface (10 m steps to the grid's edge) finds the surface above the ray: 400 points of a tall
// terrain at a sun of 4 deg.
TEST(TerrainHidesSun, AgreesWithAMarchOverTheHeightfield) {
  Terrain terrain;
  terrain.max_height_km = 3.0;
  terrain.feature_km = 8.0;
  const int resolution = 161;
  const double side = 16.0;
  const TerrainMesh mesh = BuildTerrainGrid(terrain, kEarthKm, 0.0, 0.0, side, resolution);
  const glm::dvec3 sun = DirectionFromAngles(4.0, 20.0);
  int hidden = 0;
  int agree = 0;
  int tested = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i) {
      const double x = -3.0 + 6.0 * i / 19.0;
      const double z = -3.0 + 6.0 * j / 19.0;
      const glm::dvec3 point = TerrainPoint(terrain, kEarthKm, x, z);
      // The mesh's own surface point above (x, z): cast straight down onto it.
      const std::optional<TerrainHit> on_mesh = IntersectTerrainMesh(mesh, point + glm::dvec3(0.0, 5.0, 0.0),
                                                                     glm::dvec3(0.0, -1.0, 0.0));
      ASSERT_TRUE(on_mesh);
      const glm::dvec3 p = point + glm::dvec3(0.0, 5.0 - on_mesh->distance_km, 0.0);
      bool marched = false;
      for (double t = 0.02; !marched; t += 0.01) {
        const glm::dvec3 q = p + t * sun;
        if (std::abs(q.x) > 0.49 * side || std::abs(q.z) > 0.49 * side) break;  // the grid's edge
        const std::optional<TerrainHit> below =
            IntersectTerrainMesh(mesh, glm::dvec3(q.x, 10.0, q.z), glm::dvec3(0.0, -1.0, 0.0));
        if (below && 10.0 - below->distance_km > q.y) marched = true;
      }
      const bool cast = TerrainHidesSun(mesh, p, on_mesh->normal, sun);
      hidden += cast ? 1 : 0;
      agree += cast == marched ? 1 : 0;
      ++tested;
    }
  }
  std::printf("sun at 4 deg: %d of %d points hidden; the march agrees on %d\n", hidden, tested, agree);
  EXPECT_GT(hidden, tested / 10);
  EXPECT_LT(hidden, tested * 9 / 10);
  EXPECT_GE(agree, tested - 4);  // the march's 10 m steps can miss the thinnest grazing shadows
}

// A view away from the sun: the mesh built with the frame's casters holds every node of the plain view and
// more (hills behind the camera whose shadows fall into the view); every extra group is out of the
// frustum and casts into the map.
TEST(TerrainLodCasters, KeepsTheCastersOutOfView) {
  const glm::dvec3 camera(0.0, 1.5, 0.0);
  const glm::dvec3 sun = DirectionFromAngles(4.0, 180.0);
  const std::optional<TerrainShadowFrame> frame = FitTerrainShadow(Terrain{}, kEarthKm, camera, sun);
  ASSERT_TRUE(frame);
  TerrainView view;
  view.position_km = camera;
  view.forward = DirectionFromAngles(-10.0, 0.0);
  const glm::dvec3 right = DirectionFromAngles(0.0, 90.0);
  const double tan_half = std::tan(Radians(30.0));
  view.right = right * (tan_half * 16.0 / 9.0);
  view.up = glm::cross(right, view.forward) * tan_half;
  TerrainLod plain;
  const std::size_t plain_triangles = plain.Build(Terrain{}, kEarthKm, view).triangle_count();
  view.casters = frame;
  TerrainLod with_casters;
  const TerrainMesh& mesh = with_casters.Build(Terrain{}, kEarthKm, view);
  std::printf("triangles: view %zu, with casters %zu\n", plain_triangles, mesh.triangle_count());
  EXPECT_GT(mesh.triangle_count(), plain_triangles);
  int extra = 0;
  for (const TerrainMesh::Group& group : mesh.groups) {
    if (!TerrainBoxOutsideFrustum(view, group.lo, group.hi)) continue;
    ++extra;
    EXPECT_TRUE(BoxCastsIntoShadowFrame(*frame, camera, group.lo, group.hi));
  }
  EXPECT_GT(extra, 0);
  // Every group of the plain view's mesh is in the casters' too (same level of detail, same box).
  for (const TerrainMesh::Group& group : plain.mesh().groups) {
    bool found = false;
    for (const TerrainMesh::Group& other : mesh.groups) {
      found = found || (other.lo == group.lo && other.hi == group.hi && other.index_count == group.index_count);
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace sky::core
