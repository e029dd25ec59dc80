// The time-of-day arc: sunrise east, noon south at its height, sunset west, night below, turned by
// the azimuth of north; fitting the arc through a sun and keeping an edited sun on it.
#include "renderer/core/sun_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sky::core {
namespace {

TEST(SunArc, KeyTimesWithNorthAtZero) {
  const double noon = 60.0;
  EXPECT_NEAR(SunFromTimeOfDay(6.0, noon, 0.0).elevation_deg, 0.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(6.0, noon, 0.0).azimuth_deg, 90.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(12.0, noon, 0.0).elevation_deg, 60.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(12.0, noon, 0.0).azimuth_deg, 180.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(18.0, noon, 0.0).elevation_deg, 0.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(18.0, noon, 0.0).azimuth_deg, 270.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(0.0, noon, 0.0).elevation_deg, -60.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(24.0, noon, 0.0).elevation_deg, -60.0, 1e-12);  // wraps
}

TEST(SunArc, NorthTurnsTheArc) {
  EXPECT_NEAR(SunFromTimeOfDay(12.0, 40.0, 180.0).azimuth_deg, 0.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(6.0, 40.0, 180.0).azimuth_deg, 270.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(6.0, 40.0, -45.0).azimuth_deg, 45.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(9.0, 40.0, 123.0).elevation_deg,
              SunFromTimeOfDay(9.0, 40.0, 0.0).elevation_deg, 1e-12);
}

TEST(SunArc, RisesInTheMorningAndSetsInTheEvening) {
  double previous = -90.0;
  for (double h = 6.0; h <= 12.0; h += 0.5) {
    const double e = SunFromTimeOfDay(h, 45.0, 0.0).elevation_deg;
    EXPECT_GT(e, previous);
    previous = e;
  }
  EXPECT_NEAR(SunFromTimeOfDay(9.0, 45.0, 0.0).elevation_deg, SunFromTimeOfDay(15.0, 45.0, 0.0).elevation_deg,
              1e-12);
}

TEST(SunArc, TimeFromSunInvertsTheArc) {
  for (const double north : {0.0, 180.0, -75.0, 300.0}) {
    for (double h : {0.5, 5.0, 6.0, 8.25, 11.0, 13.0, 17.5, 18.0, 21.0, 23.5}) {
      const SunAngles s = SunFromTimeOfDay(h, 50.0, north);
      EXPECT_NEAR(TimeOfDayFromSun(s.elevation_deg, s.azimuth_deg, 50.0, north), h, 1e-9)
          << h << " " << north;
    }
  }
  // Elevations above the arc's noon clamp to noon.
  EXPECT_NEAR(TimeOfDayFromSun(80.0, 170.0, 50.0, 0.0), 12.0, 1e-9);
}

TEST(SunArc, DefaultSunIsNoonOnItsArc) {
  const Sun sun;
  EXPECT_TRUE(OnArc(sun));
  EXPECT_NEAR(TimeOfDay(sun), 12.0, 1e-9);
}

// The bug this fixes: a sun at azimuth 0 read as 08:21 on a fixed arc, and nudging the time swung its
// azimuth to 131 deg. A fitted arc passes through the sun, so a nudge moves it a little.
TEST(SunArc, FittedArcPassesThroughTheSunAndANudgeMovesItALittle) {
  for (const bool afternoon : {false, true}) {
    for (const double elevation : {-20.0, -3.0, 0.0, 3.0, 12.0, 35.0, 70.0}) {
      for (const double azimuth : {0.0, 30.0, 200.0, -90.0}) {
        Sun sun;
        sun.noon_elevation_deg = 60.0;
        sun.elevation_deg = elevation;
        sun.azimuth_deg = azimuth;
        FitArcToSun(sun, afternoon);
        EXPECT_EQ(sun.elevation_deg, elevation);
        EXPECT_EQ(sun.azimuth_deg, azimuth);
        EXPECT_GE(sun.noon_elevation_deg, std::abs(elevation));
        ASSERT_TRUE(OnArc(sun)) << elevation << " " << azimuth << " " << afternoon;
        EXPECT_EQ(TimeOfDay(sun) > 12.0, afternoon && elevation < 70.0) << elevation;
        Sun nudged = sun;
        SetTimeOfDay(nudged, TimeOfDay(sun) + 1.0 / 60.0);  // one minute later
        const double turn = std::remainder(nudged.azimuth_deg - azimuth, 360.0);
        EXPECT_NEAR(turn, 0.25, 1e-6);  // 15 deg per hour
        EXPECT_NEAR(nudged.elevation_deg, elevation, 0.3);
      }
    }
  }
}

TEST(SunArc, SunAboveTheNoonElevationRaisesIt) {
  Sun sun;
  sun.noon_elevation_deg = 20.0;
  sun.elevation_deg = 45.0;
  FitArcToSun(sun, false);
  EXPECT_EQ(sun.noon_elevation_deg, 45.0);
  EXPECT_TRUE(OnArc(sun));
  EXPECT_NEAR(TimeOfDay(sun), 12.0, 1e-9);
}

TEST(SunArc, KeepSunOnArcMovesTheArcWithTheSunAndTheSunWithTheArc) {
  Sun before;
  SetTimeOfDay(before, 15.0);
  ASSERT_TRUE(OnArc(before));
  // The sun moved by hand: the arc turns through it; the afternoon stays the afternoon.
  Sun after = before;
  after.elevation_deg = 10.0;
  after.azimuth_deg = 42.0;
  KeepSunOnArc(before, after);
  EXPECT_EQ(after.elevation_deg, 10.0);
  EXPECT_EQ(after.azimuth_deg, 42.0);
  EXPECT_TRUE(OnArc(after));
  EXPECT_GT(TimeOfDay(after), 12.0);
  // The arc changed: the sun keeps its time on the new arc.
  Sun raised = before;
  raised.noon_elevation_deg = 70.0;
  KeepSunOnArc(before, raised);
  EXPECT_TRUE(OnArc(raised));
  EXPECT_NEAR(TimeOfDay(raised), 15.0, 1e-9);
  EXPECT_GT(raised.elevation_deg, before.elevation_deg);
  // Nothing of the sun's position changed: nothing moves.
  Sun disk = before;
  disk.show_disk = false;
  KeepSunOnArc(before, disk);
  EXPECT_EQ(disk.elevation_deg, before.elevation_deg);
  EXPECT_EQ(disk.north_azimuth_deg, before.north_azimuth_deg);
}

TEST(SunArc, AdvanceWraps) {
  EXPECT_NEAR(AdvanceTimeOfDay(23.5, 1.0, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(AdvanceTimeOfDay(6.0, 0.5, 2.0), 7.0, 1e-12);
  EXPECT_NEAR(AdvanceTimeOfDay(1.0, 1.0, -2.0), 23.0, 1e-12);
}

}  // namespace
}  // namespace sky::core
