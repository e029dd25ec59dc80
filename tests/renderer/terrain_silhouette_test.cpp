// No loss of detail near the camera: the level-of-detail mesh's silhouette against a 1024 x 1024 reference
// grid of the same noise with all its detail, from every built-in's camera at 1280 x 720. The reference
// covers a square around the camera's ground point of side the feature size (14 km: 13.7 m cells, half the
// LOD's finest); the silhouettes compared are those of the terrain inside it, away from its edges. Per
// column (every 32nd), the silhouette's height on screen is found by bisection on the ray's screen y to
// 1e-3 pixel, for the LOD mesh (hits outside the square ignored) and for the reference; every other column
// also against the exact surface (a march of the height function itself). CPU only. Measured: near hills
// (red-dwarf's, the one built-in with hills within 7 km in view) median 0.15 px, max 0.99 px; the skyline
// median 0.10-0.52 px, max 0.19 px (orbit) to 2.3 px (red-dwarf), 1.1-1.4 px for the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "presets/builtin_presets.h"
#include "renderer/core/geometry.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_lod.h"
#include "renderer/sky_params.h"
#include "renderer/terrain_mesh_buffers.h"

namespace sky::render {
namespace {

constexpr int kW = 1280;
constexpr int kH = 720;

// The fraction-th value of `values` (0: the smallest, 1: the largest).
double Percentile(std::vector<double> values, double fraction) {
  const auto k = static_cast<std::size_t>(std::lround(fraction * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

struct Square {
  glm::dvec2 center;
  double half;
};

bool Inside(const Square& square, const glm::dvec2& p) {
  return std::abs(p.x - square.center.x) <= square.half && std::abs(p.y - square.center.y) <= square.half;
}

// Whether the ray through screen position (x, y) in [-1, 1] hits `mesh` inside `square`.
bool Hits(const core::TerrainMesh& mesh, const core::TerrainView& view, double radius, const Square& square,
          double x, double y) {
  const glm::dvec3 direction = glm::normalize(view.forward + x * view.right + y * view.up);
  const std::optional<core::TerrainHit> hit = core::IntersectTerrainMesh(mesh, view.position_km, direction);
  if (!hit) return false;
  return Inside(square, core::SurfaceCoordinates(radius, view.position_km + hit->distance_km * direction));
}

// The screen row (pixels from the top, fractional) of the column's silhouette, or nothing when the column
// is all terrain or has none.
std::optional<double> SilhouetteRow(const core::TerrainMesh& mesh, const core::TerrainView& view,
                                    double radius, const Square& square, double x) {
  double lo = -1.0;  // hits
  double hi = 1.0;   // misses
  if (!Hits(mesh, view, radius, square, x, lo) || Hits(mesh, view, radius, square, x, hi))
    return std::nullopt;
  while ((hi - lo) * 0.5 * kH > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (Hits(mesh, view, radius, square, x, mid) ? lo : hi) = mid;
  }
  // A silhouette made by the square's own edge (the reference ends there) is no silhouette of the land.
  const glm::dvec3 direction = glm::normalize(view.forward + x * view.right + lo * view.up);
  const std::optional<core::TerrainHit> hit = core::IntersectTerrainMesh(mesh, view.position_km, direction);
  const glm::dvec2 at = core::SurfaceCoordinates(radius, view.position_km + hit->distance_km * direction);
  if (!Inside(Square{square.center, 0.95 * square.half}, at)) return std::nullopt;
  return (1.0 - 0.5 * (lo + hi)) * 0.5 * kH;
}

// Whether the ray through (x, y) meets the terrain's exact surface (all detail) within `square`: a march in
// steps of max(10 m, 0.2 % of the distance), stopped once above the highest hill and climbing.
bool HitsSurface(const core::Terrain& terrain, const core::TerrainView& view, double radius,
                 const Square& square, double x, double y) {
  const glm::dvec3 direction = glm::normalize(view.forward + x * view.right + y * view.up);
  const glm::dvec3 center = core::PlanetCenter(radius);
  for (double t = 0.0; t < 4.0 * square.half + 10.0;) {
    const glm::dvec3 p = view.position_km + t * direction;
    const double altitude = glm::length(p - center) - radius;
    if (altitude > terrain.max_height_km && glm::dot(p - center, direction) > 0.0) return false;
    const glm::dvec2 at = core::SurfaceCoordinates(radius, p);
    if (!Inside(square, at)) return false;
    if (altitude <= core::TerrainHeight(terrain, at.x, at.y)) return true;
    t += std::max(0.01, 0.002 * t);
  }
  return false;
}

std::optional<double> SurfaceSilhouetteRow(const core::Terrain& terrain, const core::TerrainView& view,
                                           double radius, const Square& square, double x) {
  double lo = -1.0;
  double hi = 1.0;
  if (!HitsSurface(terrain, view, radius, square, x, lo) ||
      HitsSurface(terrain, view, radius, square, x, hi)) {
    return std::nullopt;
  }
  while ((hi - lo) * 0.5 * kH > 1e-2) {
    const double mid = 0.5 * (lo + hi);
    (HitsSurface(terrain, view, radius, square, x, mid) ? lo : hi) = mid;
  }
  return (1.0 - 0.5 * (lo + hi)) * 0.5 * kH;
}

// Per built-in and square: the columns with a silhouette inside it, their median and largest difference.
struct Measured {
  std::size_t columns;
  double median_px;
  double max_px;
  double surface_median_px;  // against the exact surface instead
  double surface_max_px;
};

Measured MeasureSilhouettes(const core::Scene& scene, bool near) {
  const double radius = scene.atmosphere.planet.radius_km;
  const core::TerrainView view =
      TerrainViewOf(scene, MakeSkyParams(scene, kW, kH, Projection::kPerspective), true);
  core::TerrainLod lod;
  const core::TerrainMesh& mesh = lod.Build(scene.terrain, radius, view);
  // The skyline: a square out to the farthest terrain the camera can see over the horizon; near: one of
  // the feature's side around the camera, where the reference is finer than the LOD's finest level.
  const double camera_radius = glm::length(view.position_km - core::PlanetCenter(radius));
  const double top = radius + scene.terrain.max_height_km;
  const double reach =
      std::sqrt(camera_radius * camera_radius - radius * radius) + std::sqrt(top * top - radius * radius);
  const Square square{core::SurfaceCoordinates(radius, view.position_km),
                      near ? 0.5 * scene.terrain.feature_km : std::min(reach, 0.5 * core::kPi * radius)};
  const core::TerrainMesh reference = core::BuildTerrainGrid(scene.terrain, radius, square.center.x,
                                                             square.center.y, 2.0 * square.half, 1024, false);
  std::vector<double> differences;
  std::vector<double> surface_differences;
  for (int i = 8; i < kW; i += 32) {
    const double x = 2.0 * (i + 0.5) / kW - 1.0;
    const std::optional<double> lod_row = SilhouetteRow(mesh, view, radius, square, x);
    const std::optional<double> reference_row = SilhouetteRow(reference, view, radius, square, x);
    if (lod_row && reference_row) differences.push_back(std::abs(*lod_row - *reference_row));
    if (i % 64 != 8 || !lod_row) continue;
    if (const auto surface_row = SurfaceSilhouetteRow(scene.terrain, view, radius, square, x)) {
      surface_differences.push_back(std::abs(*lod_row - *surface_row));
    }
  }
  if (differences.empty()) return {0, 0.0, 0.0, 0.0, 0.0};
  return {differences.size(), Percentile(differences, 0.5), Percentile(differences, 1.0),
          surface_differences.empty() ? 0.0 : Percentile(surface_differences, 0.5),
          surface_differences.empty() ? 0.0 : Percentile(surface_differences, 1.0)};
}

TEST(TerrainSilhouette, LodMatchesAReferenceGridFromTheBuiltinsCameras) {
  for (const presets::BuiltinPresetInfo& info : presets::ListBuiltinPresets()) {
    const presets::LoadResult loaded = presets::LoadBuiltinPreset(info.name);
    ASSERT_TRUE(loaded.preset.has_value()) << info.name;
    if (!loaded.preset->scene.terrain.enabled) continue;
    for (const bool near : {false, true}) {
      const Measured m = MeasureSilhouettes(loaded.preset->scene, near);
      std::printf(
          "%s, %s: %zu columns, |LOD - reference| median %.3f px, max %.3f px; |LOD - exact surface| "
          "median %.3f px, max %.3f px\n",
          info.name.c_str(), near ? "near hills" : "skyline", m.columns, m.median_px, m.max_px,
          m.surface_median_px, m.surface_max_px);
      // Held at 1.25x the largest measured (the goal, 1 px, holds near the camera but not at the skyline,
      // where the far levels' band limit rounds the hills: docs/performance.md, "Terrain").
      if (near) {
        EXPECT_LE(m.max_px, 1.25) << info.name << " near";
      } else {
        EXPECT_LE(m.median_px, 0.7) << info.name << " skyline";
        EXPECT_LE(m.max_px, 2.9) << info.name << " skyline";
        EXPECT_LE(m.surface_max_px, 2.9) << info.name << " skyline";
      }
    }
  }
}

}  // namespace
}  // namespace sky::render
