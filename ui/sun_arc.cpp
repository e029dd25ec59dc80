// The sun's simple daily arc for the time-of-day slider; see sun_arc.h.
#include "ui/sun_arc.h"

#include <algorithm>
#include <cmath>

namespace sky::ui {
namespace {
constexpr double kPi = 3.14159265358979323846;
double Wrap(double x, double period) {
  const double r = std::fmod(x, period);
  return r < 0.0 ? r + period : r;
}
}  // namespace

SunAngles SunFromTimeOfDay(double hours, double noon_elevation_deg) {
  const double h = Wrap(hours, 24.0);
  const double noon = noon_elevation_deg * kPi / 180.0;
  const double elevation = std::asin(std::clamp(std::sin(noon) * std::sin(kPi * (h - 6.0) / 12.0), -1.0, 1.0));
  return {elevation * 180.0 / kPi, Wrap(90.0 + 15.0 * (h - 6.0), 360.0)};
}

double TimeOfDayFromSun(double elevation_deg, double azimuth_deg, double noon_elevation_deg) {
  const double noon = std::sin(noon_elevation_deg * kPi / 180.0);
  const double s = noon > 0.0 ? std::clamp(std::sin(elevation_deg * kPi / 180.0) / noon, -1.0, 1.0) : 0.0;
  const double offset = std::asin(s) * 12.0 / kPi;  // hours from sunrise, in [-6, 6]
  // Before noon the arc's azimuth runs 0..180 (6 + offset in 0..12 h), after noon 180..360
  // (18 - offset in 12..24 h).
  const bool afternoon = Wrap(azimuth_deg, 360.0) > 180.0;
  return Wrap(afternoon ? 18.0 - offset : 6.0 + offset, 24.0);
}

}  // namespace sky::ui
