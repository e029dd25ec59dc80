// The terrain height field: seeded and deterministic, bounded, plains that are the planet's ground, exact
// derivatives, band-limited so that coarse grids lose detail down to the bare sphere; the planet-wide
// coordinates; the grid mesh and the ray intersection the oracle uses.
#include "renderer/core/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <random>
#include <utility>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// Heights of the default terrain (seed 1, feature 14 km, 1.2 km high) pinned where terrain.cpp's
// definition gives them in closed form. The coarsest octave's lattice is 14 km; finer octaves halve it, so
// where x / 14 and z / 14 are integers every octave sits on a lattice point, where gradient noise is 0: n =
// 0, below the ramp, so the height is 0 (the plains). At (7, 0) the coarsest octave is halfway between two
// lattice points and every finer one on a lattice point: the noise is 0.25 (g(0,0).x - g(1,0).x), the
// gradients' angles 2 pi k / 256 with k the low byte of the lattice hash (71 at (0,0), 150 at (1,0) and 247
// at (0,1) for seed 1), normalised by the octaves' amplitude sum 63/32 and the range 0.7 into n; then h =
// 1.2 ramp(n - 0.1) / 0.9. Likewise (0, 7) with the y components of g(0,0) and g(0,1): n = 0.1249 falls on
// the ramp's parabola, n = 0.2185 on its line. The values, computed so outside the code, are
// 0.051736854982874 and 0.157975239920378 km.
TEST(Terrain, PinnedHeightsOfTheDefaultSeed) {
  const Terrain t;
  ASSERT_EQ(t.seed, 1u);
  ASSERT_EQ(t.feature_km, 14.0);
  ASSERT_EQ(t.max_height_km, 1.2);
  for (const auto& [x, z] : {std::pair{0.0, 0.0}, {14.0, 0.0}, {0.0, -14.0}, {14.0, 14.0}, {-14.0, 14.0}}) {
    EXPECT_EQ(TerrainHeight(t, x, z), 0.0) << x << ", " << z;
  }
  const auto angle = [](int k) { return 2.0 * kPi * k / 256.0; };
  const auto ramp = [](double y) { return y >= 0.1 ? y : (y > -0.1 ? (y + 0.1) * (y + 0.1) / 0.4 : 0.0); };
  const double n_7_0 = 0.25 * (std::cos(angle(71)) - std::cos(angle(150))) / (63.0 / 32.0) / 0.7;
  const double n_0_7 = 0.25 * (std::sin(angle(71)) - std::sin(angle(247))) / (63.0 / 32.0) / 0.7;
  const double at_7_0 = 1.2 * ramp(n_7_0 - 0.1) / 0.9;
  const double at_0_7 = 1.2 * ramp(n_0_7 - 0.1) / 0.9;
  EXPECT_NEAR(at_7_0, 0.051736854982874, 1e-12);
  EXPECT_NEAR(at_0_7, 0.157975239920378, 1e-12);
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
  EXPECT_GT(differing, 60);  // of 169 points (where both are plains, both are 0)
}

// Everywhere on the planet, not only near the origin: within [0, max], with plains (height exactly 0) on a
// good part of it and hills above half the maximum.
TEST(Terrain, HeightsStayInRangeWithPlainsAndHills) {
  Terrain t;
  int plains = 0;
  int samples = 0;
  double hi = -1e9;
  for (double x = -3000; x <= 3000; x += 1.7) {
    for (const double z : {-2000.3, -40.0, 0.0, 13.1, 777.7}) {
      const double h = TerrainHeight(t, x, z);
      ASSERT_TRUE(std::isfinite(h));
      ASSERT_GE(h, 0.0);
      ASSERT_LE(h, t.max_height_km);
      plains += h == 0.0;
      ++samples;
      hi = std::max(hi, h);
    }
  }
  EXPECT_GT(plains, samples / 4);
  EXPECT_LT(plains, samples * 3 / 4);
  EXPECT_GT(hi, 0.5 * t.max_height_km);
  t.max_height_km = 0.0;
  EXPECT_EQ(TerrainHeight(t, 3.1, 0.2), 0.0);
}

// The analytic derivatives against central differences of the height, with all detail and band-limited.
TEST(Terrain, DerivativesMatchFiniteDifferences) {
  const Terrain t;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-60.0, 60.0);
  int hills = 0;
  for (int k = 0; k < 400; ++k) {
    const double x = coordinate(rng);
    const double z = coordinate(rng);
    for (const double cell : {0.0, 0.3}) {
      const TerrainSample s = SampleTerrain(t, x, z, cell);
      if (s.height_km <= 0.0) continue;
      ++hills;
      constexpr double kStep = 1e-5;
      const double dx =
          (SampleTerrain(t, x + kStep, z, cell).height_km - SampleTerrain(t, x - kStep, z, cell).height_km) /
          (2 * kStep);
      const double dz =
          (SampleTerrain(t, x, z + kStep, cell).height_km - SampleTerrain(t, x, z - kStep, cell).height_km) /
          (2 * kStep);
      EXPECT_NEAR(s.d_dx, dx, 1e-6 + 1e-5 * std::abs(dx)) << x << ", " << z << " cell " << cell;
      EXPECT_NEAR(s.d_dz, dz, 1e-6 + 1e-5 * std::abs(dz)) << x << ", " << z << " cell " << cell;
    }
  }
  EXPECT_GT(hills, 200);
}

// A grid keeps the octaves whose wavelength spans 4 of its cells or more and none under 2: a cell of
// 1/128 of the feature keeps them all (the finest wavelength is 1/32), one of half the feature keeps
// none, and the terrain is the bare sphere there; in between, detail is lost, not added.
TEST(Terrain, BandLimitKeepsWhatAGridCanHold) {
  const Terrain t;
  double lost = 0.0;
  for (double x = -30; x <= 30; x += 0.37) {
    for (const double z : {-11.0, 2.5, 19.0}) {
      EXPECT_EQ(SampleTerrain(t, x, z, t.feature_km / 128.0).height_km, TerrainHeight(t, x, z));
      EXPECT_EQ(SampleTerrain(t, x, z, t.feature_km / 2.0).height_km, 0.0);
      lost += std::abs(SampleTerrain(t, x, z, t.feature_km / 16.0).height_km - TerrainHeight(t, x, z));
    }
  }
  EXPECT_GT(lost, 0.0);
}

// The planet-wide coordinates: distance along the ground equals |(x, z)|, the map inverts, and near the
// origin (x, z) are the scene's x and z.
TEST(Terrain, CoordinatesAreArcLengthsAroundTheOrigin) {
  const double r = 6360.0;
  const glm::dvec3 center = PlanetCenter(r);
  for (const auto& [x, z] :
       {std::pair{0.0, 0.0}, {3.0, -4.0}, {-1500.0, 800.0}, {9000.0, 9000.0}, {0.0, -19000.0}}) {
    const glm::dvec3 d = SurfaceDirection(r, x, z);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-14);
    EXPECT_NEAR(r * std::acos(std::clamp(d.y, -1.0, 1.0)), std::hypot(x, z), 1e-6 * (1.0 + std::hypot(x, z)));
    const glm::dvec2 back = SurfaceCoordinates(r, center + (r + 0.7) * d);
    EXPECT_NEAR(back.x, x, 1e-7 * (1.0 + std::abs(x)));
    EXPECT_NEAR(back.y, z, 1e-7 * (1.0 + std::abs(z)));
  }
  // 20 km from the origin the map and the scene's axes differ by s^3 / 6 R^2 = 3.3 cm.
  const glm::dvec3 p = center + r * SurfaceDirection(r, 20.0, 0.0);
  EXPECT_NEAR(20.0 - p.x, 20.0 * 20.0 * 20.0 / (6.0 * r * r), 1e-7);
}

TEST(Terrain, PointsSitOnTheCurvedPlanet) {
  const Terrain t;
  const double r = 6360.0;
  const glm::dvec3 center = PlanetCenter(r);
  for (double x : {-20.0, -7.3, 0.0, 11.0, 2000.0}) {
    for (double z : {-20.0, 3.0, 20.0}) {
      const glm::dvec3 p = TerrainPoint(t, r, x, z);
      EXPECT_NEAR(glm::length(p - center) - r, TerrainHeight(t, x, z), 1e-9);
    }
  }
}

// The analytic normal against the cross product of the surface's central differences.
TEST(Terrain, NormalIsTheSurfacesNormal) {
  const Terrain t;
  const double r = 3390.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-900.0, 900.0);
  for (int k = 0; k < 100; ++k) {
    const double x = coordinate(rng);
    const double z = coordinate(rng);
    constexpr double kStep = 1e-4;
    const glm::dvec3 dx = TerrainPoint(t, r, x + kStep, z) - TerrainPoint(t, r, x - kStep, z);
    const glm::dvec3 dz = TerrainPoint(t, r, x, z + kStep) - TerrainPoint(t, r, x, z - kStep);
    const glm::dvec3 expected = glm::normalize(glm::cross(dz, dx));
    EXPECT_GT(glm::dot(TerrainNormal(t, r, x, z), expected), 1.0 - 1e-8) << x << ", " << z;
  }
}

TEST(Terrain, GridHasUpwardUnitNormalsAndCounterClockwiseTriangles) {
  const Terrain t;
  const TerrainMesh mesh = BuildTerrainGrid(t, 6360.0, 5.0, -3.0, 40.0, 65);
  ASSERT_EQ(mesh.positions.size(), 65u * 65u);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  ASSERT_EQ(mesh.indices.size(), 64u * 64u * 6u);
  ASSERT_EQ(mesh.groups.size(), 16u);
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.positions.size());
  for (const glm::dvec3& n : mesh.normals) {
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_GT(n.y, 0.0);
  }
  for (size_t k = 0; k < mesh.indices.size(); k += 3) {
    const glm::dvec3 a = mesh.positions[mesh.indices[k]], b = mesh.positions[mesh.indices[k + 1]],
                     c = mesh.positions[mesh.indices[k + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).y, 0.0);
  }
}

// The CPU mesh intersection (the terrain oracle's hit points): a vertical ray onto a grid vertex hits at
// the vertex with its normal, a ray onto a cell edge hits the edge's midpoint, rays above or away from the
// mesh miss, and a ray from below finds the surface above it.
TEST(Terrain, RaysHitTheMeshWhereItsTrianglesAre) {
  Terrain t;
  t.max_height_km = 3.0;
  const double r = 6360.0;
  const TerrainMesh mesh = BuildTerrainGrid(t, r, 0.0, 0.0, 40.0, 65);
  const std::size_t v = static_cast<std::size_t>(40) * 65 + 23;
  const glm::dvec3 vertex = mesh.positions[v];
  const std::optional<TerrainHit> down =
      IntersectTerrainMesh(mesh, vertex + glm::dvec3(0.0, 5.0, 0.0), {0.0, -1.0, 0.0});
  ASSERT_TRUE(down.has_value());
  EXPECT_NEAR(down->distance_km, 5.0, 1e-9);
  EXPECT_GT(glm::dot(down->normal, mesh.normals[v]), 1.0 - 1e-9);
  const glm::dvec3 middle = 0.5 * (vertex + mesh.positions[v + 1]);
  const std::optional<TerrainHit> edge =
      IntersectTerrainMesh(mesh, middle + glm::dvec3(0.0, 3.0, 0.0), {0.0, -1.0, 0.0});
  ASSERT_TRUE(edge.has_value());
  EXPECT_NEAR(edge->distance_km, 3.0, 1e-9);
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {0.0, 4.0, 0.0}, {0.0, 1.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {0.0, 4.0, 0.0}, {1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(IntersectTerrainMesh(mesh, {30.0, 4.0, 0.0}, {0.0, -1.0, 0.0}).has_value());
  const std::optional<TerrainHit> up =
      IntersectTerrainMesh(mesh, vertex - glm::dvec3(0.0, 0.1, 0.0), {0.0, 1.0, 0.0});
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->distance_km, 0.1, 1e-9);
}

}  // namespace
}  // namespace sky::core
