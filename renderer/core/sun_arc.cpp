// The sun's daily arc for time of day; see renderer/core/sun_arc.h.
#include "renderer/core/sun_arc.h"

#include <algorithm>
#include <cmath>

namespace sky::core {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double Wrap(double x, double period) {
  const double r = std::fmod(x, period);
  return r < 0.0 ? r + period : r;
}

// The difference of two angles in degrees, in [-180, 180).
double AngleDifference(double a, double b) { return Wrap(a - b + 180.0, 360.0) - 180.0; }

// Hours from sunrise on the rising side (in [-6, 6]) for an elevation on an arc of that noon elevation.
double HoursFromSunrise(double elevation_deg, double noon_elevation_deg) {
  const double noon = std::sin(noon_elevation_deg * kDeg);
  const double s = noon > 0.0 ? std::clamp(std::sin(elevation_deg * kDeg) / noon, -1.0, 1.0) : 0.0;
  return std::asin(s) * 12.0 / kPi;
}

}  // namespace

SunAngles SunFromTimeOfDay(double hours, double noon_elevation_deg, double north_azimuth_deg) {
  const double h = Wrap(hours, 24.0);
  const double noon = noon_elevation_deg * kDeg;
  const double elevation =
      std::asin(std::clamp(std::sin(noon) * std::sin(kPi * (h - 6.0) / 12.0), -1.0, 1.0));
  return {elevation / kDeg, Wrap(north_azimuth_deg + 90.0 + 15.0 * (h - 6.0), 360.0)};
}

double TimeOfDayFromSun(double elevation_deg, double azimuth_deg, double noon_elevation_deg,
                        double north_azimuth_deg) {
  const double offset = HoursFromSunrise(elevation_deg, noon_elevation_deg);
  // Before noon the arc's compass azimuth runs 0..180 (6 + offset in 0..12 h), after noon 180..360
  // (18 - offset in 12..24 h).
  const bool afternoon = Wrap(azimuth_deg - north_azimuth_deg, 360.0) > 180.0;
  return Wrap(afternoon ? 18.0 - offset : 6.0 + offset, 24.0);
}

double TimeOfDay(const Sun& sun) {
  return TimeOfDayFromSun(sun.elevation_deg, sun.azimuth_deg, sun.noon_elevation_deg, sun.north_azimuth_deg);
}

void SetTimeOfDay(Sun& sun, double hours) {
  const SunAngles angles = SunFromTimeOfDay(hours, sun.noon_elevation_deg, sun.north_azimuth_deg);
  sun.elevation_deg = angles.elevation_deg;
  sun.azimuth_deg = angles.azimuth_deg;
}

bool OnArc(const Sun& sun, double tolerance_deg) {
  const SunAngles angles = SunFromTimeOfDay(TimeOfDay(sun), sun.noon_elevation_deg, sun.north_azimuth_deg);
  const bool vertical = std::abs(std::abs(sun.elevation_deg) - 90.0) <= tolerance_deg;  // any azimuth
  return std::abs(angles.elevation_deg - sun.elevation_deg) <= tolerance_deg &&
         (vertical || std::abs(AngleDifference(angles.azimuth_deg, sun.azimuth_deg)) <= tolerance_deg);
}

void FitArcToSun(Sun& sun, bool afternoon) {
  sun.noon_elevation_deg =
      std::clamp(std::max(sun.noon_elevation_deg, std::abs(sun.elevation_deg)), 1.0, 90.0);
  const double offset = HoursFromSunrise(sun.elevation_deg, sun.noon_elevation_deg);
  const double hours = afternoon ? 18.0 - offset : 6.0 + offset;
  const double compass_deg = 90.0 + 15.0 * (hours - 6.0);
  sun.north_azimuth_deg = Wrap(sun.azimuth_deg - compass_deg, 360.0);
}

void KeepSunOnArc(const Sun& before, Sun& after) {
  if (after.noon_elevation_deg != before.noon_elevation_deg ||
      after.north_azimuth_deg != before.north_azimuth_deg) {
    SetTimeOfDay(after, TimeOfDay(before));
  } else if (after.elevation_deg != before.elevation_deg || after.azimuth_deg != before.azimuth_deg) {
    FitArcToSun(after, TimeOfDay(before) > 12.0);
  }
}

double AdvanceTimeOfDay(double hours, double dt_s, double hours_per_second) {
  return Wrap(hours + dt_s * hours_per_second, 24.0);
}

}  // namespace sky::core
