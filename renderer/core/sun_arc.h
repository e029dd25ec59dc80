// Time of day: the sun's simple daily arc (sunrise in the east at 6:00, noon due south at the noon
// elevation, sunset in the west at 18:00), turned in the scene by the azimuth of north. Pure math.
#pragma once

#include <string_view>

#include "renderer/core/scene.h"

namespace sky::core {

// Not a preset field: the time of day in hours, as sweeps (`skyeditor render --sweep`) name it. Setting
// it moves the sun's elevation and azimuth along the arc.
inline constexpr std::string_view kTimeOfDayPointer = "/sun/time_of_day_h";

struct SunAngles {
  double elevation_deg;
  double azimuth_deg;  // scene azimuth (docs/conventions.md), in [0, 360)
};

// Hours in [0, 24) (others wrap): the compass azimuth (from north, clockwise seen from above) turns 15°
// per hour, 90° (east) at 6:00, 180° (south) at 12:00, 270° (west) at 18:00; the elevation is
// asin(sin(noon) * sin(pi (h - 6) / 12)): 0 at 6:00 and 18:00, the noon elevation at 12:00, its
// negative at midnight. The scene azimuth is north_azimuth_deg + the compass azimuth.
SunAngles SunFromTimeOfDay(double hours, double noon_elevation_deg, double north_azimuth_deg);

// The time on that arc whose elevation is the given one, on the morning (compass azimuth in
// [0, 180]) or afternoon side of the given azimuth; elevations beyond the arc clamp to noon or midnight.
double TimeOfDayFromSun(double elevation_deg, double azimuth_deg, double noon_elevation_deg,
                        double north_azimuth_deg);

// The same with the sun's own fields (sun.noon_elevation_deg, sun.north_azimuth_deg).
double TimeOfDay(const Sun& sun);
// Puts the sun at `hours` on its arc (elevation and azimuth; the arc stays).
void SetTimeOfDay(Sun& sun, double hours);
// True when the sun lies on its arc: its time of day gives back its elevation and azimuth.
bool OnArc(const Sun& sun, double tolerance_deg = 1e-6);

// Turns the arc (north_azimuth_deg) so that it passes through the sun's elevation and azimuth, on the
// afternoon side or the morning one; a sun higher than the noon elevation (or lower than midnight's)
// raises the noon elevation to |elevation| (at most 90°). The sun itself does not move.
void FitArcToSun(Sun& sun, bool afternoon);

// Keeps an edited sun on its arc: when `after` changed the arc (noon elevation or north), the sun
// moves to `before`'s time of day on the new arc; when it moved the sun (elevation or azimuth), the
// arc turns through it on `before`'s side of noon. Anything else is left as it is.
void KeepSunOnArc(const Sun& before, Sun& after);

// `hours` advanced by dt_s seconds at `hours_per_second`, wrapped to [0, 24).
double AdvanceTimeOfDay(double hours, double dt_s, double hours_per_second);

}  // namespace sky::core
