// The sky pass's regions (renderer/core/sky_regions.h): the triangles of a cone cover every direction in
// it (the sky pass draws the ground's and the sun's code only there, so a direction left out would lose
// its ground or its sun), and not much more (the covered band outside is what the full program costs in
// excess); the ground cone holds exactly the rays that hit the sphere.
#include "renderer/core/sky_regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

bool Covered(const std::vector<glm::dvec3>& triangles, const glm::dvec3& d) {
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    if (InSphericalTriangle(triangles[i], triangles[i + 1], triangles[i + 2], d)) return true;
  }
  return false;
}

glm::dvec3 RandomDirection(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  return glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
}

// A direction at `polar` from the unit `axis`, at azimuth `azimuth` about it.
glm::dvec3 AtAngle(const glm::dvec3& axis, double polar, double azimuth) {
  const glm::dvec3 helper = std::abs(axis.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, axis));
  const glm::dvec3 y = glm::cross(axis, x);
  return std::cos(polar) * axis + std::sin(polar) * (std::cos(azimuth) * x + std::sin(azimuth) * y);
}

TEST(SkyRegions, ConeTrianglesCoverTheConeAndLittleMore) {
  std::mt19937_64 random(7);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.9, 0.2));
  for (const double half_deg : {0.3, 10.0, 45.0, 89.0, 89.97, 90.0, 90.2, 120.0, 179.0, 180.0}) {
    const double half = Radians(half_deg);
    const std::vector<glm::dvec3> triangles = ConeTriangles(axis, half);
    ASSERT_FALSE(triangles.empty());
    int inside = 0;
    // Random directions, and a dense ring just inside the edge, where a chord would cut the cone.
    for (int i = 0; i < 4000; ++i) {
      const glm::dvec3 d = RandomDirection(random);
      if (glm::dot(d, axis) < std::cos(half)) continue;
      ++inside;
      EXPECT_TRUE(Covered(triangles, d)) << half_deg << " deg, random direction " << i;
    }
    for (int k = 0; k < 2048; ++k) {
      const double azimuth = 2.0 * kPi * (k + 0.37) / 2048;
      EXPECT_TRUE(Covered(triangles, AtAngle(axis, half * (1.0 - 1e-9), azimuth))) << half_deg << " deg, edge " << k;
      // Not much more: nothing 1 degree (or a fifth of a small cone) beyond its edge.
      const double beyond = half + std::min(Radians(1.0), 0.2 * half);
      if (beyond < kPi) {
        EXPECT_FALSE(Covered(triangles, AtAngle(axis, beyond, azimuth))) << half_deg << " deg, " << k;
      }
    }
    if (half_deg >= 10.0) {
      EXPECT_GT(inside, 0) << half_deg;
    }
  }
}

// The split cover: the disc and the band together cover the cone as ConeTriangles does, and the disc lies
// inside its own cone (its edges are chords inside the ring), so every direction it covers is within it.
TEST(SkyRegions, SplitConeTrianglesCoverTheConeWithTheirCoreInside) {
  std::mt19937_64 random(13);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(-0.2, -0.95, 0.1));
  for (const double half_deg : {10.0, 45.0, 89.0, 90.0, 90.2, 120.0}) {
    const double half = Radians(half_deg);
    for (const double inner_deg : {-1.0, 0.5 * half_deg, half_deg - 0.05}) {
      std::size_t inner_vertices = 99;
      const std::vector<glm::dvec3> all = SplitConeTriangles(axis, Radians(inner_deg), half, &inner_vertices);
      ASSERT_FALSE(all.empty());
      ASSERT_EQ(inner_vertices % 3, 0u);
      ASSERT_LE(inner_vertices, all.size());
      if (inner_deg <= 0.0) {
        EXPECT_EQ(inner_vertices, 0u);
      }
      const std::vector<glm::dvec3> core(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(inner_vertices));
      for (int k = 0; k < 2048; ++k) {
        const double azimuth = 2.0 * kPi * (k + 0.37) / 2048;
        EXPECT_TRUE(Covered(all, AtAngle(axis, half * (1.0 - 1e-9), azimuth))) << half_deg << " deg, edge " << k;
        if (inner_deg > 0.0 && inner_deg < 90.0) {
          // Just outside the core's cone: not in the core.
          EXPECT_FALSE(Covered(core, AtAngle(axis, Radians(inner_deg) * (1.0 + 1e-9), azimuth))) << inner_deg;
        }
      }
      for (int i = 0; i < 4000; ++i) {
        const glm::dvec3 d = RandomDirection(random);
        if (glm::dot(d, axis) >= std::cos(half)) {
          EXPECT_TRUE(Covered(all, d)) << half_deg << " deg, " << i;
        }
        if (inner_deg > 0.0 && inner_deg < 90.0 && Covered(core, d)) {
          EXPECT_GE(glm::dot(d, axis), std::cos(Radians(inner_deg)) - 1e-12) << inner_deg << " deg, " << i;
        }
      }
    }
  }
}

// The rows from FirstRowAboveSphere's up: no direction's ray meets the sphere (checked at 16 points a column
// apart, where the function checks 4); in the row below, one of its points does.
TEST(SkyRegions, FirstRowAboveSphereSplitsTheGridWhereARayFirstMeetsTheSphere) {
  constexpr double kRadius = 6360.0;
  constexpr int kN = 32;
  int split_somewhere = 0;
  for (const double altitude : {0.5, 1.5, 6.0, 400.0}) {
    for (const double pitch_deg : {-60.0, -10.0, 0.0, 5.0, 30.0, 89.0}) {
      for (const double floor_km : {0.0, 1.2}) {
        const glm::dvec3 camera(0.0, kRadius + altitude, 0.0);
        const double pitch = Radians(pitch_deg);
        const glm::dvec3 forward(0.0, std::sin(pitch), -std::cos(pitch));
        const glm::dvec3 right = 1.0264 * glm::dvec3(1.0, 0.0, 0.0);  // 60 deg vertical at 16:9
        const glm::dvec3 up = 0.5774 * glm::dvec3(0.0, std::cos(pitch), std::sin(pitch));
        const double floor_radius = kRadius + floor_km;
        const int first = FirstRowAboveSphere(camera, forward, right, up, floor_radius, kN);
        ASSERT_GE(first, 0);
        ASSERT_LE(first, kN);
        const auto meets = [&](double i, int j) {
          const glm::dvec3 d =
              glm::normalize(forward + (2.0 * i / (kN - 1) - 1.0) * right + (2.0 * j / (kN - 1) - 1.0) * up);
          return DistanceToGround(camera, d, glm::dvec3(0.0), floor_radius).has_value();
        };
        for (int j = first; j < kN; ++j) {
          for (int k = 0; k <= 16 * (kN - 1); ++k) {
            EXPECT_FALSE(meets(k / 16.0, j)) << altitude << " " << pitch_deg << " " << j << " " << k;
          }
        }
        if (altitude > floor_km && first > 0) {
          bool any = false;
          for (int k = 0; k <= 4 * (kN - 1); ++k) any = any || meets(k / 4.0, first - 1);
          EXPECT_TRUE(any) << altitude << " " << pitch_deg << " row " << first - 1;
        }
        if (first > 0 && first < kN) ++split_somewhere;
      }
    }
  }
  EXPECT_GT(split_somewhere, 4);
  // A camera below the sphere: no row.
  EXPECT_EQ(FirstRowAboveSphere(glm::dvec3(0.0, kRadius + 1.0, 0.0), glm::dvec3(0.0, 0.0, -1.0),
                                glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), kRadius + 1.2, kN),
            kN);
}

TEST(SkyRegions, GroundConeHoldsTheRaysThatHitTheSphere) {
  constexpr double kRadius = 6360.0;
  std::mt19937_64 random(11);
  for (const double altitude : {0.001, 0.01, 2.0, 60.0, 400.0, 36000.0}) {
    const glm::dvec3 camera(0.0, kRadius + altitude, 0.0);  // from the planet's centre
    const Cone exact = GroundCone(camera, kRadius, 0.0);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      // Directions crowded near the horizon: the tangent cone's edge.
      glm::dvec3 d = RandomDirection(random);
      if (i % 2 == 0) d = AtAngle(exact.axis, exact.half_angle_rad + 0.01 * std::tanh(d.x), 6.0 * d.y);
      const bool hit = DistanceToGround(camera, d, glm::dvec3(0.0), kRadius).has_value();
      if (hit) ++hits;
      // Away from the edge by more than double's rounding the two tests agree.
      const double from_edge = std::acos(std::clamp(glm::dot(exact.axis, d), -1.0, 1.0)) - exact.half_angle_rad;
      if (std::abs(from_edge) > 1e-9) {
        EXPECT_EQ(InCone(exact, d), hit) << altitude << " km, " << i;
      }
    }
    EXPECT_GT(hits, 1000) << altitude;
  }
  // Inside the sphere (a camera never is, but the cone stays defined): a hemisphere plus the margin.
  const Cone below = GroundCone(glm::dvec3(0.0, kRadius - 1.0, 0.0), kRadius, 0.01);
  EXPECT_NEAR(below.half_angle_rad, 0.5 * kPi + 0.01, 1e-12);
}

}  // namespace
}  // namespace sky::core
