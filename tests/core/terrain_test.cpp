// The terrain heightfield: seeded and deterministic, bounded, faded at its edge onto the sphere.
#include "renderer/core/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <utility>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// Heights of the default terrain (seed 1, extent 40 km, 1.2 km high) pinned where terrain.cpp's
// definition gives them in closed form. The coarsest octave's lattice is 0.35 x 40 = 14 km; finer octaves
// halve it, so where x / 14 and z / 14 are integers every octave sits on a lattice point, where gradient
// noise is 0: the height is 0.5 of the maximum (inside the untapered 70 % of the square). At (7, 0) the
// coarsest octave is halfway between two lattice points and every finer one on a lattice point: the noise
// is 0.25 (g(0,0).x - g(1,0).x), the gradients' angles 2 pi k / 256 with k the low byte of the lattice hash
// (71 at (0,0), 150 at (1,0) and 247 at (0,1) for seed 1), normalized by the octaves' amplitude sum 63/32
// and the range 1.4: h = 1.2 (0.5 + noise / (63/32) / 1.4). Likewise (0, 7) with the y components of g(0,0)
// and g(0,1). The values, computed so outside the code, are 0.674750119318636 and 0.731088857964170 km.
TEST(Terrain, PinnedHeightsOfTheDefaultSeed) {
  const Terrain t;
  ASSERT_EQ(t.seed, 1u);
  ASSERT_EQ(t.extent_km, 40.0);
  ASSERT_EQ(t.max_height_km, 1.2);
  for (const auto& [x, z] : {std::pair{0.0, 0.0}, {14.0, 0.0}, {0.0, -14.0}, {14.0, 14.0}, {-14.0, 14.0}}) {
    EXPECT_NEAR(TerrainHeight(t, x, z), 0.6, 1e-12) << x << ", " << z;
  }
  const auto angle = [](int k) { return 2.0 * kPi * k / 256.0; };
  const double at_7_0 =
      1.2 * (0.5 + 0.25 * (std::cos(angle(71)) - std::cos(angle(150))) / (63.0 / 32.0) / 1.4);
  const double at_0_7 =
      1.2 * (0.5 + 0.25 * (std::sin(angle(71)) - std::sin(angle(247))) / (63.0 / 32.0) / 1.4);
  EXPECT_NEAR(at_7_0, 0.674750119318636, 1e-12);
  EXPECT_NEAR(at_0_7, 0.731088857964170, 1e-12);
  EXPECT_NEAR(TerrainHeight(t, 7.0, 0.0), at_7_0, 1e-12);
  EXPECT_NEAR(TerrainHeight(t, 0.0, 7.0), at_0_7, 1e-12);
}

TEST(Terrain, DifferentAcrossSeeds) {
  Terrain a;
  Terrain b = a;
  b.seed = a.seed + 1;
  int differing = 0;
  for (double x = -15; x <= 15; x += 2.5) {
    for (double z = -15; z <= 15; z += 2.5) {
      if (std::abs(TerrainHeight(a, x, z) - TerrainHeight(b, x, z)) > 1e-3) ++differing;
    }
  }
  EXPECT_GT(differing, 100);  // of 169 points
}

TEST(Terrain, HeightsStayInRangeAndUseIt) {
  Terrain t;
  double lo = 1e9, hi = -1e9;
  for (double x = -20; x <= 20; x += 0.25) {
    for (double z = -20; z <= 20; z += 0.25) {
      const double h = TerrainHeight(t, x, z);
      ASSERT_TRUE(std::isfinite(h));
      ASSERT_GE(h, 0.0);
      ASSERT_LE(h, t.max_height_km);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  EXPECT_EQ(lo, 0.0);                       // the faded edge
  EXPECT_GT(hi, 0.5 * t.max_height_km);     // hills, not a plain
}

TEST(Terrain, FadesToZeroAtTheEdgeAndIsZeroOutside) {
  Terrain t;
  const double half = 0.5 * t.extent_km;
  for (double s = -half; s <= half; s += 1.0) {
    EXPECT_EQ(TerrainHeight(t, half, s), 0.0);
    EXPECT_EQ(TerrainHeight(t, s, -half), 0.0);
    EXPECT_NEAR(TerrainHeight(t, half - 1e-3, s), 0.0, 1e-5);
  }
  EXPECT_EQ(TerrainHeight(t, 1e4, 0), 0.0);
  t.enabled = false;  // the height function itself does not depend on the toggle
  t.max_height_km = 0.0;
  EXPECT_EQ(TerrainHeight(t, 0.1, 0.2), 0.0);
}

TEST(Terrain, PointsSitOnTheCurvedPlanet) {
  Terrain t;
  const double r = 6360.0;
  const glm::dvec3 center = PlanetCenter(r);
  for (double x : {-20.0, -7.3, 0.0, 11.0, 20.0}) {
    for (double z : {-20.0, 3.0, 20.0}) {
      const glm::dvec3 p = TerrainPoint(t, r, x, z);
      EXPECT_NEAR(glm::length(p - center) - r, TerrainHeight(t, x, z), 1e-9);
    }
  }
  // At the corner the planet has dropped by about d^2 / 2R below the tangent plane.
  EXPECT_NEAR(TerrainPoint(t, r, 20, 20).y, -(800.0) / (2 * r), 1e-4);
}

TEST(Terrain, MeshIsAGridWithUpwardUnitNormals) {
  Terrain t;
  const TerrainMesh mesh = BuildTerrainMesh(t, 6360.0, 65);
  ASSERT_EQ(mesh.positions.size(), 65u * 65u);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  ASSERT_EQ(mesh.indices.size(), 64u * 64u * 6u);
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.positions.size());
  for (const glm::dvec3& n : mesh.normals) {
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_GT(n.y, 0.0);
  }
  // Triangles wind counter-clockwise seen from above: their geometric normals point up.
  for (size_t k = 0; k < mesh.indices.size(); k += 6) {
    const glm::dvec3 a = mesh.positions[mesh.indices[k]], b = mesh.positions[mesh.indices[k + 1]],
                     c = mesh.positions[mesh.indices[k + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0);
  }
}

// The CPU mesh intersection (the terrain oracle's hit points): a vertical ray onto a grid vertex hits at
// the vertex, a ray between two cells' triangles hits the plane through them, rays above or away from the
// mesh miss, and a ray from below (inside the hill) finds the surface above it.
TEST(Terrain, RaysHitTheMeshWhereItsTrianglesAre) {
  Terrain t;
  const double r = 6360.0;
  const TerrainMesh mesh = BuildTerrainMesh(t, r, 65);
  const glm::dvec3 vertex = mesh.positions[static_cast<std::size_t>(40) * 65 + 23];
  const glm::dvec3 above = vertex + glm::dvec3(0.0, 5.0, 0.0);
  const std::optional<double> down = IntersectTerrainMesh(mesh, above, {0.0, -1.0, 0.0});
  ASSERT_TRUE(down.has_value());
  EXPECT_NEAR(*down, 5.0, 1e-9);
  // Half-way along a cell edge shared by two triangles: the height there is the edge's midpoint.
  const glm::dvec3 next = mesh.positions[static_cast<std::size_t>(40) * 65 + 24];
  const glm::dvec3 middle = 0.5 * (vertex + next);
  const std::optional<double> edge =
      IntersectTerrainMesh(mesh, middle + glm::dvec3(0.0, 3.0, 0.0), {0.0, -1.0, 0.0});
  ASSERT_TRUE(edge.has_value());
  EXPECT_NEAR(*edge, 3.0, 1e-9);
  // Above every hill looking up or level, and outside the square looking down: no hit.
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {0.0, 2.0, 0.0}, {0.0, 1.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {0.0, 2.0, 0.0}, {1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {30.0, 2.0, 0.0}, {0.0, -1.0, 0.0}).has_value());
  // A slanted ray: the hit point lies on the surface (within the mesh's facet error of the smooth one).
  const glm::dvec3 origin{-5.0, 1.5, 3.0};
  const glm::dvec3 direction = glm::normalize(glm::dvec3(0.3, -0.1, 0.5));
  const std::optional<double> slant = IntersectTerrainMesh(mesh, origin, direction);
  ASSERT_TRUE(slant.has_value());
  const glm::dvec3 hit = origin + *slant * direction;
  EXPECT_NEAR(hit.y, TerrainPoint(t, r, hit.x, hit.z).y, 0.05);
  // From inside the hill below the vertex: the surface above.
  const std::optional<double> up =
      IntersectTerrainMesh(mesh, vertex - glm::dvec3(0.0, 0.1, 0.0), {0.0, 1.0, 0.0});
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(*up, 0.1, 1e-9);
}

}  // namespace
}  // namespace sky::core
