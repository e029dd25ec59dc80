// The terrain: a seeded fractal heightfield over the whole planet, and the triangle meshes drawn and
// ray-traced from it. GL-free; the same height function serves the renderer, the CPU tests and the
// references. The level-of-detail mesh that follows the camera is in renderer/core/terrain_lod.h.
//
// Terrain coordinates (x, z), km, are arc lengths on the planet's sphere around the scene origin (the
// azimuthal equidistant map centred on the origin): the ground point at distance s from the origin, along
// the great circle that leaves the origin in the horizontal unit direction (e_x, e_z), has (x, z) = s e.
// Near the origin they are the scene's x and z (they differ by s^3 / 6R^2: 3 cm at 20 km on Earth); the
// disk |(x, z)| <= pi R covers the planet, its rim the antipode.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::core {

// The unit direction from the planet's centre to the ground point at terrain coordinates (x, z).
glm::dvec3 SurfaceDirection(double planet_radius_km, double x_km, double z_km);
// The terrain coordinates of the ground point below `point` (scene coordinates, km): SurfaceDirection's
// inverse, (0, 0) at the antipode's direction too.
glm::dvec2 SurfaceCoordinates(double planet_radius_km, const glm::dvec3& point);

// Height above the sphere and its derivatives along x and z (km per km).
struct TerrainSample {
  double height_km = 0.0;
  double d_dx = 0.0;
  double d_dz = 0.0;
};

// The height field: fractal gradient noise (6 octaves, the coarsest of wavelength terrain.feature_km,
// lacunarity 2, gain 0.5) normalised into n in [-1, 1], and h = max_height x ramp(n - 0.1) / 0.9, where
// ramp is 0 below -0.1, the line beyond +0.1 and the parabola joining them (C1): where the noise is
// negative (about half of the planet) the terrain is the planet's ground itself, hills rise from there.
// `cell_km` band-limits it for a grid of that cell size: octave o (wavelength feature / 2^o) is weighted by
// smoothstep(1, 2, wavelength / cell), so a grid keeps what its samples can hold (two per wavelength) and
// drops what they would alias; with every octave gone (cell >= feature) the terrain is the bare sphere.
// cell 0: all detail.
TerrainSample SampleTerrain(const Terrain& terrain, double x_km, double z_km, double cell_km = 0.0);
double TerrainHeight(const Terrain& terrain, double x_km, double z_km);  // all detail

// The surface point (scene coordinates, km) and unit normal at terrain coordinates (x, z), band-limited
// for `cell_km` as SampleTerrain is; the normal is the cross product of the surface's exact derivatives.
glm::dvec3 TerrainPoint(const Terrain& terrain, double planet_radius_km, double x_km, double z_km,
                        double cell_km = 0.0);
glm::dvec3 TerrainNormal(const Terrain& terrain, double planet_radius_km, double x_km, double z_km,
                         double cell_km = 0.0);

// A triangle mesh of the terrain (scene coordinates, km), its triangles in groups with bounding boxes.
struct TerrainMesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;     // unit, one per vertex; the rasterizer interpolates them
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from above
  struct Group {
    std::size_t first_index = 0;
    std::size_t index_count = 0;
    glm::dvec3 lo{0.0};  // box of the group's vertices
    glm::dvec3 hi{0.0};
  };
  std::vector<Group> groups;
  std::size_t triangle_count() const noexcept { return indices.size() / 3; }
};

// Appends grid cell (a, b, c, d) — a at (i, j), b at (i + 1, j), c at (i, j + 1), d at (i + 1, j + 1) — as
// its two triangles a-c-b and b-c-d (counter-clockwise seen from above; the diagonal b-c, which the level-of-
// detail morph relies on: every grid here is split the same way) to `mesh` and grows `group`'s box by them.
void AppendTerrainCell(TerrainMesh& mesh, TerrainMesh::Group& group, std::uint32_t a, std::uint32_t b,
                       std::uint32_t c, std::uint32_t d);

// A (resolution x resolution) vertex grid over the square of side `side_km` centred on terrain coordinates
// (x0, z0), with all the terrain's detail (cell 0), in groups of 16 x 16 cells. The reference grids of the
// level-of-detail tests. resolution >= 2. Without `normals`, every normal is the sphere's (cheaper, for tests
// that need only where the surface is).
TerrainMesh BuildTerrainGrid(const Terrain& terrain, double planet_radius_km, double x0_km, double z0_km,
                             double side_km, int resolution, bool normals = true);

// Where a ray meets a mesh: the distance and the normal the rasterizer interpolates there (the barycentric
// blend of the hit triangle's vertex normals, normalised).
struct TerrainHit {
  double distance_km = 0.0;
  glm::dvec3 normal{0.0, 1.0, 0.0};
};

// The nearest intersection of origin + t * direction (t > 0, unit direction) with the triangles of `mesh`,
// as the rasterizer finds it, or nothing. Each group's box is tested before its triangles (Moller and
// Trumbore 1997's ray-triangle test, in double). The terrain oracle's hit points come from here.
std::optional<TerrainHit> IntersectTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin,
                                               const glm::dvec3& direction);
// Whether origin + t * direction meets a triangle of `mesh` at some t > 0 (the first hit found ends the
// search: the sun-visibility rays of the shadow oracle, renderer/core/terrain_shadow.h).
bool RayMeetsTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction);

}  // namespace sky::core
