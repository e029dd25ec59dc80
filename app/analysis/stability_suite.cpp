// The stability suite (app/analysis/stability_suite.h). Every scene starts from the defaults with the terrain
// off (except where the case needs it) and the sun disk off (the reference leaves it out).
#include "app/analysis/stability_suite.h"

#include <cmath>
#include <string>

#include "renderer/core/geometry.h"

namespace sky::app {
namespace {

// The usual level: the raymarch at the report's sample counts stays within a few percent of the
// reference on ordinary skies; a case is flagged when a method goes far above it.
constexpr double kUsualBound = 0.05;

core::Scene Base() {
  core::Scene scene;
  scene.terrain.enabled = false;
  scene.sun.show_disk = false;
  return scene;
}

StabilityCase Case(std::string name, std::string description, core::Scene scene, double limitation = 0.0) {
  return {std::move(name), std::move(description), std::move(scene), kUsualBound, limitation};
}

}  // namespace

std::string StabilityStatus(const StabilityCase& stability_case, double rmse, int non_finite) {
  if (non_finite > 0 || !std::isfinite(rmse)) return "failed";
  if (rmse <= stability_case.max_rmse) return "ok";
  if (rmse <= stability_case.limitation_rmse) return "limitation";
  return "failed";
}

std::vector<StabilityCase> StabilitySuite() {
  std::vector<StabilityCase> suite;
  {
    core::Scene s = Base();
    s.atmosphere.rayleigh.scale_height_km = 0.001;
    s.atmosphere.mie.scale_height_km = 0.001;
    s.camera.position_km = {0.0, 0.0005, 0.0};
    s.camera.pitch_deg = 0.0;
    // Was RMSE 67 % (32 x 8) and 41 % (128 x 32) while the view march spread its samples over the whole
    // ray; since it marches the scattering layer only (30 scale heights): 0.30 %, 0.021 %, lut 0.26 %.
    suite.push_back(Case("scale-height-1m", "Rayleigh and Mie scale heights of 0.001 km, camera at 0.5 m", s));
  }
  {
    core::Scene s = Base();
    s.atmosphere.mie.scattering_per_km = core::Rgb(1.0);  // ~220 km of horizontal path: optical depth > 200
    s.camera.pitch_deg = 0.0;
    // 32 view samples under-resolve the first kilometres where the light comes from: RMSE 15 %; 128
    // samples reach 1 % (docs/limitations.md).
    suite.push_back(Case("dense-haze", "Mie scattering 1/km: optical depth above 100 along horizontal rays", s, 0.3));
  }
  {
    core::Scene s = Base();
    s.atmosphere.mie.g = 0.999;
    s.camera.yaw_deg = s.sun.azimuth_deg;
    s.camera.pitch_deg = s.sun.elevation_deg;
    s.camera.fov_y_deg = 30.0;
    suite.push_back(Case("g-0.999-toward-sun", "Mie g = 0.999 looking at the sun (outside 5 degrees of it)", s));
    s.camera.yaw_deg = s.sun.azimuth_deg + 180.0;
    s.camera.pitch_deg = 10.0;
    suite.push_back(Case("g-0.999-away", "Mie g = 0.999 looking away from the sun", s));
  }
  for (const double elevation : {0.0, -6.0, -18.0}) {
    core::Scene s = Base();
    s.sun.elevation_deg = elevation;
    s.camera.pitch_deg = 5.0;
    const std::string name = elevation == 0.0 ? "sun-horizon" : "sun" + std::to_string(static_cast<int>(elevation)) + "deg";
    suite.push_back(Case(name, "Sun at " + std::to_string(static_cast<int>(elevation)) + " degrees (twilight, night)", s));
  }
  {
    core::Scene s = Base();
    s.camera.position_km = {0.0, 0.0, 0.0};
    suite.push_back(Case("camera-on-ground", "Camera exactly at sea level", s));
  }
  {
    core::Scene s = Base();
    s.terrain.enabled = true;
    s.camera.position_km = {0.0, 0.0, 0.0};  // below the hills: lifted 10 m above them
    s.camera.pitch_deg = -10.0;
    suite.push_back(Case("camera-inside-terrain", "Camera below the terrain's surface (lifted onto it), terrain on", s));
  }
  {
    core::Scene s = Base();
    s.camera.position_km = {0.0, 100.0, 0.0};
    s.camera.pitch_deg = -5.0;
    s.camera.fov_y_deg = 90.0;
    suite.push_back(Case("camera-top-of-atmosphere", "Camera at the top of the atmosphere (100 km)", s));
  }
  {
    core::Scene s = Base();
    s.camera.position_km = {0.0, 100000.0, 0.0};
    s.camera.pitch_deg = -90.0;
    s.camera.fov_y_deg = 10.0;
    suite.push_back(Case("camera-far-in-space", "Camera 1e5 km up looking at the planet", s));
  }
  {
    core::Scene s = Base();
    const double h = 10.0;
    s.camera.position_km = {0.0, h, 0.0};
    // The horizon's depression from 10 km: acos(R / (R + h)).
    s.camera.pitch_deg = -core::Degrees(std::acos(s.atmosphere.planet.radius_km / (s.atmosphere.planet.radius_km + h)));
    s.camera.fov_y_deg = 2.0;
    suite.push_back(Case("grazing-ray", "Rays grazing the planet: the horizon from 10 km in a 2 degree view", s));
  }
  {
    core::Scene s = Base();
    s.atmosphere.planet.radius_km = 1.0;
    s.atmosphere.planet.atmosphere_height_km = 0.1;
    s.atmosphere.rayleigh.scale_height_km = 0.008;
    s.atmosphere.mie.scale_height_km = 0.0012;
    s.atmosphere.ozone.peak_altitude_km = 0.025;
    s.atmosphere.ozone.half_width_km = 0.015;
    s.camera.position_km = {0.0, 0.0015, 0.0};
    suite.push_back(Case("planet-1km", "A 1 km planet with a 0.1 km atmosphere (Earth's profile scaled)", s));
  }
  {
    core::Scene s = Base();
    s.atmosphere.planet.radius_km = 1e6;
    suite.push_back(Case("planet-1e6km", "A 1e6 km planet with Earth's atmosphere", s));
  }
  {
    core::Scene s = Base();
    s.atmosphere.rayleigh.scattering_per_km = core::Rgb(0.0);
    s.atmosphere.mie.scattering_per_km = core::Rgb(0.0);
    s.atmosphere.mie.absorption_per_km = core::Rgb(0.0);
    s.atmosphere.ozone.absorption_per_km = core::Rgb(0.0);
    s.atmosphere.planet.ground_albedo = core::Rgb(0.0);
    suite.push_back(Case("vacuum", "All coefficients 0 (and a black ground): a black image", s));
  }
  {
    core::Scene s = Base();
    s.sun.irradiance = core::Rgb(1e5);
    s.camera.exposure_ev = -10.0;
    suite.push_back(Case("bright-sun", "Sun irradiance 1e5 at -10 EV", s));
    s.sun.irradiance = core::Rgb(1e-4);
    s.camera.exposure_ev = 10.0;
    suite.push_back(Case("dim-sun", "Sun irradiance 1e-4 at +10 EV", s));
  }
  return suite;
}

}  // namespace sky::app
