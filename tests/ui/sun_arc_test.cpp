// The time-of-day arc: sunrise east, noon south at its height, sunset west, night below.
#include "ui/sun_arc.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

TEST(SunArc, KeyTimes) {
  const double noon = 60.0;
  EXPECT_NEAR(SunFromTimeOfDay(6.0, noon).elevation_deg, 0.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(6.0, noon).azimuth_deg, 90.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(12.0, noon).elevation_deg, 60.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(12.0, noon).azimuth_deg, 180.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(18.0, noon).elevation_deg, 0.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(18.0, noon).azimuth_deg, 270.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(0.0, noon).elevation_deg, -60.0, 1e-12);
  EXPECT_NEAR(SunFromTimeOfDay(24.0, noon).elevation_deg, -60.0, 1e-12);  // wraps
}

TEST(SunArc, RisesInTheMorningAndSetsInTheEvening) {
  double previous = -90.0;
  for (double h = 6.0; h <= 12.0; h += 0.5) {
    const double e = SunFromTimeOfDay(h, 45.0).elevation_deg;
    EXPECT_GT(e, previous);
    previous = e;
  }
  EXPECT_NEAR(SunFromTimeOfDay(9.0, 45.0).elevation_deg, SunFromTimeOfDay(15.0, 45.0).elevation_deg, 1e-12);
}

TEST(SunArc, TimeFromSunInvertsTheArc) {
  for (double h : {0.5, 5.0, 6.0, 8.25, 11.0, 13.0, 17.5, 18.0, 21.0, 23.5}) {
    const SunAngles s = SunFromTimeOfDay(h, 50.0);
    EXPECT_NEAR(TimeOfDayFromSun(s.elevation_deg, s.azimuth_deg, 50.0), h, 1e-9) << h;
  }
  // Elevations above the arc's noon clamp to noon.
  EXPECT_NEAR(TimeOfDayFromSun(80.0, 170.0, 50.0), 12.0, 1e-9);
}

}  // namespace
}  // namespace sky::ui
