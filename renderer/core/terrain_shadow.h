// Terrain shadows: where the sun's shadow map lies around the camera (its cascades, fitted in double), which
// terrain nodes can cast into it, and the CPU's sun visibility through the terrain mesh (the oracle of the
// shadow map and of the light shafts). GL-free. The design and its measurements: docs/conventions.md,
// "Terrain shadows".
#pragma once

#include <array>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"

namespace sky::core {

// Cascades of the shadow map, each a square of kShadowMapSize^2 texels in the plane across the sun.
inline constexpr int kShadowCascades = 4;
inline constexpr int kShadowMapSize = 1024;
// Terrain farther from the camera than this casts and receives no terrain shadow (the planet's shadow
// still applies); nearer, the horizon of the terrain's highest hills bounds it.
inline constexpr double kShadowMaxDistanceKm = 400.0;
// The first cascade covers at least this much around the camera (km).
inline constexpr double kShadowNearestKm = 0.4;
// Each cascade hands over to the next over this last fraction of its radius (a blend, no visible seam).
inline constexpr double kShadowBlendFraction = 0.1;
// A cascade's map stays in use while the camera moves (its mapping follows the camera exactly) and is
// redrawn once the camera is this many of its texels from where it was drawn; its square has the margin.
inline constexpr double kShadowTravelTexels = 4.0;

// One cascade: receivers nearer the camera than radius_km use it (blending into the next over the last
// kShadowBlendFraction); its square, of half side half_size_km (the radius, 3 texels for the filter and the
// normal offset, and kShadowTravelTexels), is centred at center_uv_km in the light's plane relative to the
// camera, snapped to whole texels of a grid fixed in the scene, so that a redrawn map does not make the
// shadow's edges crawl.
struct ShadowCascade {
  double radius_km = 0.0;
  double half_size_km = 0.0;
  glm::dvec2 center_uv_km{0.0};
  double texel_km() const { return 2.0 * half_size_km / kShadowMapSize; }
  bool operator==(const ShadowCascade&) const = default;
};

// The light's frame: the unit direction toward the sun and two unit axes u, v across it with u x v = sun
// (so a triangle facing the sun is counter-clockwise in the map), the depth range +-depth_half_km along the
// sun around the camera, and the cascades, nearest first.
struct TerrainShadowFrame {
  glm::dvec3 sun{0.0, 1.0, 0.0};
  glm::dvec3 u{1.0, 0.0, 0.0};
  glm::dvec3 v{0.0, 0.0, -1.0};
  double depth_half_km = 0.0;
  // How far along -sun a hill's shadow can reach (km): the hills' height over the sine of the lowest sun
  // any receiver within reach sees (at least 0.5 deg), within the depth range.
  double shadow_length_km = 0.0;
  std::array<ShadowCascade, kShadowCascades> cascades{};
  double distance_km() const { return cascades.back().radius_km; }
  bool operator==(const TerrainShadowFrame&) const = default;
};

// The shadow map's frame for a camera at `camera_km` (scene coordinates) and the unit direction `sun`, or
// nothing when no terrain shadow can be seen: the terrain is flat (max_height 0), no terrain lies within
// reach (a camera higher above the hills than kShadowMaxDistanceKm), or the sun is below the horizon of
// every hill within reach. Radii grow geometrically from max(kShadowNearestKm, 1.2 x the camera's height
// above the hills) to the reach, min(kShadowMaxDistanceKm, the hills' horizon seen from the camera), each
// rounded up to a power of 2^(1/4) km, so that a camera changing altitude keeps its cascades' sizes.
std::optional<TerrainShadowFrame> FitTerrainShadow(const Terrain& terrain, double planet_radius_km,
                                                   const glm::dvec3& camera_km, const glm::dvec3& sun);

// Whether a box (scene coordinates, km) can cast a shadow into the frame's largest cascade: its extent
// across the sun overlaps that square, and it is not wholly behind the depth range.
bool BoxCastsIntoShadowFrame(const TerrainShadowFrame& frame, const glm::dvec3& camera_km, const glm::dvec3& lo,
                             const glm::dvec3& hi, int cascade = kShadowCascades - 1);

// A surface point's lift along its normal before its ray toward the sun is cast (km): clear of its own
// triangle in double.
inline constexpr double kShadowRayOffsetKm = 1e-6;

// Whether the mesh hides the sun's centre from `point` (scene coordinates, km): the ray toward the sun
// from the point lifted by kShadowRayOffsetKm along `normal` meets a triangle (either side).
bool TerrainHidesSun(const TerrainMesh& mesh, const glm::dvec3& point, const glm::dvec3& normal,
                     const glm::dvec3& sun);

}  // namespace sky::core
