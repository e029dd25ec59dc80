// The terrain heightfield: seeded and deterministic, bounded, faded at its edge onto the sphere.
#include "renderer/core/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

TEST(Terrain, DeterministicForASeedAndDifferentAcrossSeeds) {
  Terrain a;
  Terrain b = a;
  b.seed = a.seed + 1;
  int differing = 0;
  for (double x = -15; x <= 15; x += 2.5) {
    for (double z = -15; z <= 15; z += 2.5) {
      EXPECT_EQ(TerrainHeight(a, x, z), TerrainHeight(a, x, z));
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

}  // namespace
}  // namespace sky::core
