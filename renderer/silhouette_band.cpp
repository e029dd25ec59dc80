#include "renderer/silhouette_band.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/core/sky_regions.h"

namespace sky::render {

namespace {

// sin of the elevation of the horizon of the sphere of radius `sphere` seen from radius r > sphere.
double Horizon(double r, double sphere) { return -std::sqrt(std::max(0.0, 1.0 - (sphere / r) * (sphere / r))); }

// sin of the elevation of the ray from radius r that meets the sphere of radius `sphere` at distance t.
double ElevationMeeting(double r, double sphere, double t) {
  return std::clamp((sphere * sphere - r * r - t * t) / (2.0 * r * t), -1.0, 1.0);
}

}  // namespace

RowBand RowsMeetingElevations(const SkyParams& params, int height, double sin_low, double sin_high) {
  const glm::dvec3 from_center(params.camera_from_center_km);
  const double r = glm::length(from_center);
  const glm::dvec3 up = from_center / r;
  const glm::dvec3 forward(params.camera_forward);
  const glm::dvec3 right(params.camera_right);
  const glm::dvec3 camera_up(params.camera_up);
  const double b = glm::dot(right, up);
  const double right2 = glm::dot(right, right);
  RowBand band{height, -1};
  // The range of sin(elevation) along the image line at screen y: the directions forward + x right + y up,
  // x in [-1, 1]; right is orthogonal to the rest, so sin(elevation) = (a + x b) / sqrt(|A|^2 + x^2
  // |right|^2), A = forward + y up, a = A . up: its ends and the extremum between them.
  const auto range = [&](double y, double& low, double& high) {
    const glm::dvec3 a_vector = forward + y * camera_up;
    const double a = glm::dot(a_vector, up);
    const double a2 = glm::dot(a_vector, a_vector);
    const auto sin_elevation = [&](double x) { return (a + x * b) / std::sqrt(a2 + x * x * right2); };
    low = std::min({low, sin_elevation(-1.0), sin_elevation(1.0)});
    high = std::max({high, sin_elevation(-1.0), sin_elevation(1.0)});
    if (a != 0.0) {
      const double x = b * a2 / (a * right2);  // where the derivative vanishes
      if (std::abs(x) < 1.0) {
        low = std::min(low, sin_elevation(x));
        high = std::max(high, sin_elevation(x));
      }
    }
  };
  if (!(sin_low <= sin_high)) return band;
  for (int row = 0; row < height; ++row) {
    // The pixel row's whole height, its bottom and top lines (the elevation is monotone in y along a
    // column): an interval narrower than a row, between two pixel centres, still selects the row.
    double low = 2.0;
    double high = -2.0;
    range(2.0 * row / height - 1.0, low, high);
    range(2.0 * (row + 1) / height - 1.0, low, high);
    if (high >= sin_low && low <= sin_high) {
      band.lo = std::min(band.lo, row);
      band.hi = std::max(band.hi, row);
    }
  }
  if (band.empty()) return band;
  band.lo = std::max(band.lo - 2, 0);
  band.hi = std::min(band.hi + 2, height - 1);
  return band;
}

RowBand SilhouetteRows(const core::Scene& scene, const SkyParams& params, int height) {
  const double r = glm::length(glm::dvec3(params.camera_from_center_km));
  const double radius = scene.atmosphere.planet.radius_km;
  const double top = radius + std::max(scene.terrain.max_height_km, 0.0);
  // The sphere's horizon (lowest sky) and the terrain ball's (highest terrain).
  const double sky_lowest = r > radius ? Horizon(r, radius) : 0.0;
  const double terrain_highest = r > top ? Horizon(r, top) : 1.0;
  return RowsMeetingElevations(params, height, sky_lowest, terrain_highest);
}

RowBand TerrainRows(const core::Scene& scene, const SkyParams& params, int height) {
  const double r = glm::length(glm::dvec3(params.camera_from_center_km));
  const double top = scene.atmosphere.planet.radius_km + std::max(scene.terrain.max_height_km, 0.0);
  return RowsMeetingElevations(params, height, -1.0, r > top ? Horizon(r, top) : 1.0);
}

RowBand SkyRows(const core::Scene& scene, const SkyParams& params, int height) {
  const double r = glm::length(glm::dvec3(params.camera_from_center_km));
  const double radius = scene.atmosphere.planet.radius_km;
  return RowsMeetingElevations(params, height, r > radius ? Horizon(r, radius) : 0.0, 1.0);
}

int VolumeFirstRowAboveHills(const core::Scene& scene, const SkyParams& params, int rows) {
  const glm::dvec3 from_center(params.camera_from_center_km);
  const glm::dvec3 camera_up(params.camera_up);
  const glm::dvec3 up = glm::normalize(from_center);
  const double cos_pitch = glm::dot(glm::normalize(camera_up), up);
  const double sin_pitch = glm::dot(glm::normalize(glm::dvec3(params.camera_forward)), up);
  if (!(cos_pitch > 1.05 * std::abs(sin_pitch) * glm::dot(camera_up, camera_up))) return rows;
  constexpr double kTopMarginKm = 0.01;
  return core::FirstRowAboveSphere(
      from_center, glm::dvec3(params.camera_forward), glm::dvec3(params.camera_right), camera_up,
      scene.atmosphere.planet.radius_km + std::max(scene.terrain.max_height_km, 0.0) + kTopMarginKm, rows);
}

RowBand FarTerrainRows(const core::Scene& scene, const SkyParams& params, int height, double depth_km) {
  const double r = glm::length(glm::dvec3(params.camera_from_center_km));
  const double radius = scene.atmosphere.planet.radius_km;
  const double top = radius + std::max(scene.terrain.max_height_km, 0.0);
  // Below the ray that meets the sphere at depth_km, every ray meets the sphere nearer, and the terrain,
  // which covers it, nearer still. Above the terrain ball's horizon no ray meets the terrain (a camera above
  // it); nor does one that is outside the ball at depth_km and rising (a camera inside it).
  const double lowest = ElevationMeeting(r, radius, depth_km);
  const double inside = ElevationMeeting(r, top, depth_km);
  const double highest = r > top ? std::max(Horizon(r, top), inside) : inside;
  return RowsMeetingElevations(params, height, lowest, highest);
}

}  // namespace sky::render
