// Direction conventions (docs/conventions.md) and the robust intersections at planet scale.
#include "renderer/core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

namespace sky::core {
namespace {

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Conventions, DirectionFromAngles) {
  ExpectNear(DirectionFromAngles(0, 0), {0, 0, -1}, 1e-15);
  ExpectNear(DirectionFromAngles(0, 90), {1, 0, 0}, 1e-15);
  ExpectNear(DirectionFromAngles(0, 180), {0, 0, 1}, 1e-15);
  ExpectNear(DirectionFromAngles(0, -90), {-1, 0, 0}, 1e-15);
  ExpectNear(DirectionFromAngles(90, 37), {0, 1, 0}, 1e-15);
  const double e = Radians(30), a = Radians(40);
  ExpectNear(DirectionFromAngles(30, 40), {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)}, 1e-15);
}

TEST(Conventions, AnglesRoundTrip) {
  for (double elevation : {-89.0, -30.0, 0.0, 12.5, 60.0}) {
    for (double azimuth : {-179.0, -90.0, 0.0, 45.0, 135.0, 180.0}) {
      const Angles angles = AnglesFromDirection(DirectionFromAngles(elevation, azimuth));
      EXPECT_NEAR(angles.elevation_deg, elevation, 1e-12);
      EXPECT_NEAR(angles.azimuth_deg, azimuth, 1e-12);
    }
  }
}

TEST(Conventions, PlanetCentreIsBelowTheOrigin) {
  ExpectNear(PlanetCenter(6360.0), {0, -6360.0, 0}, 0.0);
}

TEST(IntersectSphere, HorizontalRayFromGroundReachesTopAtChordLength) {
  // At planet scale float32 r^2 - R^2 cancels; the stable form keeps full double accuracy.
  const double r = 6360.0, top = 6460.0;
  const auto hit = IntersectSphere({0, 0, 0}, {1, 0, 0}, PlanetCenter(r), top);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t1, std::sqrt(top * top - r * r), 1e-9);
  EXPECT_NEAR(hit->t0, -std::sqrt(top * top - r * r), 1e-9);
}

TEST(IntersectSphere, RespectsRayDirection) {
  // A sphere behind the ray gives negative distances: callers must not treat it as a hit ahead.
  const auto behind = IntersectSphere({0, 0, 10}, {0, 0, 1}, {0, 0, 0}, 1.0);
  ASSERT_TRUE(behind);
  EXPECT_LT(behind->t1, 0.0);
  EXPECT_FALSE(DistanceToGround({0, 0, 10}, {0, 0, 1}, {0, 0, 0}, 1.0));
  const auto ahead = DistanceToGround({0, 0, 10}, {0, 0, -1}, {0, 0, 0}, 1.0);
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(*ahead, 9.0, 1e-12);
  EXPECT_FALSE(IntersectSphere({0, 5, 10}, {0, 0, -1}, {0, 0, 0}, 1.0));
}

TEST(IntersectSphere, SmallDistancesStayAccurateFarFromTheCentre) {
  // 1 mm above a 10^6 km planet, looking straight down: 1e-6 km to the ground.
  const double r = 1e6;
  const auto ground = DistanceToGround({0, 1e-6, 0}, {0, -1, 0}, PlanetCenter(r), r);
  ASSERT_TRUE(ground);
  EXPECT_NEAR(*ground, 1e-6, 1e-9);  // the double ulp of 1e6 km is 1e-10 km
}

TEST(DistanceToGround, GroundLevelRays) {
  const double r = 6360.0;
  const glm::dvec3 c = PlanetCenter(r);
  EXPECT_FALSE(DistanceToGround({0, 0, 0}, {1, 0, 0}, c, r));  // tangent: grazes
  EXPECT_FALSE(DistanceToGround({0, 0, 0}, glm::normalize(glm::dvec3(1, 0.01, 0)), c, r));
  const auto down = DistanceToGround({0, 0, 0}, glm::normalize(glm::dvec3(1, -0.01, 0)), c, r);
  ASSERT_TRUE(down);
  EXPECT_EQ(*down, 0.0);
  // From 1 km up, the horizon dips by acos(R / (R + 1)); rays just below it hit, just above miss.
  const double dip = std::acos(r / (r + 1.0));
  EXPECT_TRUE(DistanceToGround({0, 1, 0}, {std::cos(dip + 1e-6), -std::sin(dip + 1e-6), 0}, c, r));
  EXPECT_FALSE(DistanceToGround({0, 1, 0}, {std::cos(dip - 1e-6), -std::sin(dip - 1e-6), 0}, c, r));
}

TEST(Shadow, PointsBehindThePlanetAreShadowed) {
  const double r = 6360.0;
  const glm::dvec3 c = PlanetCenter(r);
  const glm::dvec3 sun = DirectionFromAngles(-30.0, 0.0);
  EXPECT_TRUE(InPlanetShadow({0, 1, 0}, sun, c, r));
  EXPECT_FALSE(InPlanetShadow({0, 1, 0}, DirectionFromAngles(1.0, 0.0), c, r));
  // 1000 km up the sun at -30 deg clears the horizon: dip = acos(R/(R+1000)) = 31.2 deg.
  EXPECT_FALSE(InPlanetShadow({0, 1000, 0}, sun, c, r));
}

TEST(Shadow, BoundaryCrossingsSeparateLitFromShadowed) {
  const double r = 6360.0;
  const glm::dvec3 c = PlanetCenter(r);
  const glm::dvec3 sun = DirectionFromAngles(-10.0, 0.0);
  const glm::dvec3 up{0, 1, 0};
  double t[2];
  const int n = ShadowBoundaryCrossings({0, 0, 0}, up, sun, c, r, t);
  ASSERT_GE(n, 1);
  // Along the zenith ray the shadow ends where cos(10 deg) (R + z) = R.
  const double expected = r / std::cos(Radians(10.0)) - r;
  EXPECT_NEAR(t[n - 1], expected, 1e-6);
  EXPECT_TRUE(InPlanetShadow(up * (expected - 0.01), sun, c, r));
  EXPECT_FALSE(InPlanetShadow(up * (expected + 0.01), sun, c, r));
}

TEST(Clamp, CosineAndSqrt) {
  EXPECT_EQ(ClampCos(1.0000001), 1.0);
  EXPECT_EQ(ClampCos(-3.0), -1.0);
  EXPECT_EQ(SafeSqrt(-1e-18), 0.0);
  EXPECT_EQ(SafeSqrt(4.0), 2.0);
}

}  // namespace
}  // namespace sky::core
