// The terrain: a seeded fractal heightfield on the planet's surface around the origin, and the grid
// mesh the renderer draws. GL-free; the same height function serves CPU tests and references.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::core {

// Height in km above the planet's surface at horizontal position (x, z) km: fractal gradient noise
// (6 octaves, lacunarity 2, gain 0.5) scaled into [0, max_height_km], faded to 0 over the outer
// 30% of the square of side extent_km so the terrain meets the ground without a step. 0 outside.
double TerrainHeight(const Terrain& terrain, double x_km, double z_km);

// The point of the terrain surface above (x, z): the planet's curvature is included, so the
// terrain's edge lies exactly on the sphere of radius `planet_radius_km` around (0, -R, 0).
glm::dvec3 TerrainPoint(const Terrain& terrain, double planet_radius_km, double x_km, double z_km);

// The unit surface normal at (x, z): central differences of TerrainPoint over +-step_km (the mesh uses
// a quarter of its grid step, so its vertex normals are these).
glm::dvec3 TerrainNormal(const Terrain& terrain, double planet_radius_km, double x_km, double z_km, double step_km);

// The grid step (km) of a mesh of `resolution` vertices per side, and the resolution the renderer uses.
inline constexpr int kTerrainMeshResolution = 256;
double TerrainGridStepKm(const Terrain& terrain, int resolution);

struct TerrainMesh {
  std::vector<glm::dvec3> positions;  // km, scene coordinates
  std::vector<glm::dvec3> normals;    // unit
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from above
  int resolution = 0;                  // vertices per side
};

// A (resolution x resolution) grid over the terrain square, resolution >= 2.
TerrainMesh BuildTerrainMesh(const Terrain& terrain, double planet_radius_km, int resolution);

// The normal a rasterizer interpolates across `mesh` (built from `terrain`) at grid position (x, z):
// the barycentric blend of the vertex normals of the triangle holding (x, z), normalized. Outside the
// square, the nearest edge cell's.
glm::dvec3 InterpolatedMeshNormal(const TerrainMesh& mesh, const Terrain& terrain, double x_km, double z_km);

// The nearest intersection of the ray origin + t * direction (t > 0, unit direction) with the triangles
// of `mesh`, as the rasterizer would find it: the distance t in km, or nothing. Independent of the GPU's
// depth buffer (the terrain oracle's hit points come from here). Each grid cell's box is tested before its
// two triangles (Moller and Trumbore 1997's ray-triangle test, in double).
std::optional<double> IntersectTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin,
                                           const glm::dvec3& direction);

}  // namespace sky::core
