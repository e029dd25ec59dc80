// Terrain shadows' cascades and the CPU's sun visibility; see terrain_shadow.h.
#include "renderer/core/terrain_shadow.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "renderer/core/geometry.h"

namespace sky::core {

std::optional<TerrainShadowFrame> FitTerrainShadow(const Terrain& terrain, double planet_radius_km,
                                                   const glm::dvec3& camera_km, const glm::dvec3& sun) {
  const double r = planet_radius_km;
  const double hills = terrain.max_height_km;
  if (!terrain.enabled || !(hills > 0.0) || !(r > 0.0)) return std::nullopt;
  const glm::dvec3 from_center = camera_km - PlanetCenter(r);
  const double camera_radius = glm::length(from_center);
  const double top = r + hills;
  // The hills' horizon: the farthest a hilltop can be and still show over the sphere.
  const double reach = std::min(kShadowMaxDistanceKm, SafeSqrt(camera_radius * camera_radius - r * r) +
                                                          SafeSqrt(top * top - r * r));
  const double above_hills = std::max(camera_radius - top, 0.0);
  if (above_hills >= reach) return std::nullopt;
  // A ground point an arc x toward the sun sees it higher by x / R; a hilltop sees it down to -acos(R / top).
  // If even the farthest hilltop within reach has the sun below its horizon, the planet's shadow covers
  // everything the map could hold (a margin of 0.01 rad for the sun's disk and the hills' reach).
  const double sun_elevation = std::asin(ClampCos(glm::dot(from_center / camera_radius, sun)));
  if (sun_elevation + reach / r + std::acos(std::min(r / top, 1.0)) + 0.01 <= 0.0) return std::nullopt;

  TerrainShadowFrame frame;
  frame.sun = sun;
  // u across the sun from a fixed scene axis (the grid the cascades snap to turns only with the sun).
  const glm::dvec3 axis = std::abs(sun.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  frame.u = glm::normalize(axis - sun * glm::dot(axis, sun));
  frame.v = glm::cross(sun, frame.u);  // u x v = sun
  // Rounded up to powers of 2^(1/4) km, as the radii below: a camera changing altitude keeps them.
  const auto round_up = [](double km) { return std::exp2(std::ceil(4.0 * std::log2(km)) / 4.0); };
  frame.depth_half_km = round_up(reach + 1.0);
  const double lowest_sun = std::max(sun_elevation - reach / r, Radians(0.5));
  frame.shadow_length_km = std::min(2.0 * frame.depth_half_km, round_up(hills / std::sin(lowest_sun)));
  const double nearest = std::min(std::max(kShadowNearestKm, 1.2 * above_hills), reach);
  const double ratio = std::pow(reach / nearest, 1.0 / (kShadowCascades - 1));
  const glm::dvec2 camera_uv(glm::dot(camera_km, frame.u), glm::dot(camera_km, frame.v));
  for (int c = 0; c < kShadowCascades; ++c) {
    ShadowCascade& cascade = frame.cascades[static_cast<std::size_t>(c)];
    const double radius = c == kShadowCascades - 1 ? reach : nearest * std::pow(ratio, c);
    cascade.radius_km = round_up(radius);
    // Margins (texels): half a texel of snapping, the filter's footprint and the normal offset (3 in all),
    // and the camera's travel before the map is redrawn.
    cascade.half_size_km = cascade.radius_km / (1.0 - 2.0 * (3.0 + kShadowTravelTexels) / kShadowMapSize);
    const double texel = cascade.texel_km();
    cascade.center_uv_km = glm::round(camera_uv / texel) * texel - camera_uv;
  }
  return frame;
}

bool BoxCastsIntoShadowFrame(const TerrainShadowFrame& frame, const glm::dvec3& camera_km, const glm::dvec3& lo,
                             const glm::dvec3& hi, int cascade) {
  const ShadowCascade& square = frame.cascades[static_cast<std::size_t>(cascade)];
  double u_lo = std::numeric_limits<double>::infinity();
  double u_hi = -u_lo;
  double v_lo = u_lo;
  double v_hi = -u_lo;
  double toward_sun = -u_lo;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 q =
        glm::dvec3((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z) - camera_km;
    const double u = glm::dot(q, frame.u);
    const double v = glm::dot(q, frame.v);
    u_lo = std::min(u_lo, u);
    u_hi = std::max(u_hi, u);
    v_lo = std::min(v_lo, v);
    v_hi = std::max(v_hi, v);
    toward_sun = std::max(toward_sun, glm::dot(q, frame.sun));
  }
  const glm::dvec2 c = square.center_uv_km;
  const double e = square.half_size_km;
  return u_hi >= c.x - e && u_lo <= c.x + e && v_hi >= c.y - e && v_lo <= c.y + e &&
         toward_sun >= -frame.depth_half_km;
}

bool TerrainHidesSun(const TerrainMesh& mesh, const glm::dvec3& point, const glm::dvec3& normal,
                     const glm::dvec3& sun) {
  return RayMeetsTerrainMesh(mesh, point + kShadowRayOffsetKm * normal, sun);
}

}  // namespace sky::core
