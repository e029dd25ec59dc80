// The time-of-day slider: a simple daily arc of the sun, east to west through the south at noon.
#pragma once

namespace sky::ui {

struct SunAngles {
  double elevation_deg;
  double azimuth_deg;  // in [0, 360)
};

// Hours in [0, 24): sunrise at 6:00 in the east (azimuth 90°), noon at 12:00 in the south (azimuth
// 180°) at `noon_elevation_deg`, sunset at 18:00 in the west (270°); at night the sun continues
// below the horizon, lowest (-noon_elevation_deg) at midnight. Azimuth turns 15° per hour.
// elevation = asin(sin(noon) * sin(pi (h - 6) / 12)).
SunAngles SunFromTimeOfDay(double hours, double noon_elevation_deg);

// The time of day on that arc closest to the given sun elevation, on the morning (azimuth east of
// south) or afternoon side; elevations beyond the arc are clamped to it.
double TimeOfDayFromSun(double elevation_deg, double azimuth_deg, double noon_elevation_deg);

}  // namespace sky::ui
