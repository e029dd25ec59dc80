// The scene value type: atmosphere, sun, camera, terrain and render settings, with Earth defaults.
// Units: km and 1/km, angles in degrees, exposure in EV. Conventions: docs/conventions.md.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

namespace sky::core {

using Rgb = glm::dvec3;  // per-channel value for the R, G, B wavelengths (680, 550, 440 nm)

enum class MiePhase { kCornetteShanks, kHenyeyGreenstein };
enum class Method { kRaymarch, kLut };
enum class Tonemap { kAces, kReinhard, kNone };
enum class ExposureMode { kManual, kAuto };

// Defaults: shared/design/references.md (Hillaire 2020 and Bruneton 2017 demos).
struct Planet {
  double radius_km = 6360.0;
  double atmosphere_height_km = 100.0;
  Rgb ground_albedo{0.3, 0.3, 0.3};
  bool operator==(const Planet&) const = default;
};

struct Rayleigh {
  Rgb scattering_per_km{5.802e-3, 13.558e-3, 33.100e-3};
  double scale_height_km = 8.0;
  bool operator==(const Rayleigh&) const = default;
};

struct Mie {
  Rgb scattering_per_km{3.996e-3, 3.996e-3, 3.996e-3};
  Rgb absorption_per_km{0.444e-3, 0.444e-3, 0.444e-3};
  double scale_height_km = 1.2;
  double g = 0.8;
  MiePhase phase = MiePhase::kCornetteShanks;
  bool operator==(const Mie&) const = default;
};

// Ozone density is a tent: 0 below peak - half_width, 1 at the peak, 0 above peak + half_width.
struct Ozone {
  Rgb absorption_per_km{0.650e-3, 1.881e-3, 0.085e-3};
  double peak_altitude_km = 25.0;
  double half_width_km = 15.0;
  bool operator==(const Ozone&) const = default;
};

struct Sun {
  double elevation_deg = 30.0;
  double azimuth_deg = 0.0;
  Rgb irradiance{1.0, 1.0, 1.0};  // spectral irradiance at the top of the atmosphere, per channel
  double angular_radius_deg = 0.2678;
  bool show_disk = true;
  // The time-of-day arc (renderer/core/sun_arc.h); the renderer does not read them. By default north
  // is at azimuth 180 and the noon sun at 30 deg: the default sun (30 deg, azimuth 0) is at 12:00.
  double noon_elevation_deg = 30.0;
  double north_azimuth_deg = 180.0;
  bool operator==(const Sun&) const = default;
};

struct Camera {
  glm::dvec3 position_km{0.0, 1.5, 0.0};  // relative to the origin at sea level on top of the planet
  double yaw_deg = 40.0;                   // azimuth of the view direction (the default sun is 40 deg to the left)
  double pitch_deg = 5.0;                  // elevation of the view direction
  double fov_y_deg = 60.0;
  double exposure_ev = 3.5;  // image = radiance * 2^exposure_ev before tone mapping (sky radiance ~0.05 at irradiance 1)
  // kAuto: the exposure that maps the image's average luminance to middle grey, plus the compensation
  // (renderer/core/exposure.h); exposure_ev is then unused. The editor's viewport moves toward it at the
  // adaptation speed; headless renders use it at once.
  ExposureMode exposure_mode = ExposureMode::kManual;
  double exposure_compensation_ev = 0.0;
  double adaptation_speed_per_s = 3.0;  // the viewport closes 1 - e^(-speed x seconds) of the gap
  bool operator==(const Camera&) const = default;
};

struct Terrain {
  bool enabled = true;
  std::uint32_t seed = 1;
  double feature_km = 14.0;  // wavelength of the largest hills (the noise's coarsest octave)
  double max_height_km = 1.2;
  // The terrain covers the planet (renderer/core/terrain.h). Its albedo is the planet's ground albedo
  // (Planet::ground_albedo, the lowland) with rock on steep slopes and snow above the snow line blended in
  // (renderer/core/terrain_albedo.h): the bare sphere far away keeps the ground's albedo, with no seam.
  // The defaults suit the default terrain, whose slopes are gentle (p90 10 deg, p99 15 deg at the finest
  // level of detail) and whose hills rarely pass 0.4 km (p99 of the area): docs/presets.md.
  Rgb rock_albedo{0.2, 0.19, 0.18};       // grey rock
  double rock_slope_deg = 6.0;            // rock from this slope, full kTerrainSlopeBlendDeg steeper
  Rgb snow_albedo{0.8, 0.8, 0.82};        // old snow (fresh snow is 0.8-0.9)
  double snow_line_km = 0.38;             // snow from this altitude above the sphere ...
  double snow_band_km = 0.12;             // ... full this much higher
  double snow_max_slope_deg = 16.0;       // no snow steeper than this (fading over kTerrainSlopeBlendDeg)
  bool operator==(const Terrain&) const = default;
};

struct RenderSettings {
  Method method = Method::kLut;  // Hillaire 2020's LUT pipeline; "raymarch" the per-pixel reference march
  int view_samples = 32;
  int light_samples = 8;  // 0: no light march (approximation: sun transmittance not sampled)
  bool multiple_scattering = true;
  Tonemap tonemap = Tonemap::kAces;
  double lut_scale = 1.0;  // lut: every LUT's resolution times this (1: Hillaire 2020's sizes)
  bool terrain_shadows = true;  // the terrain shadows itself (the sun's shadow map, renderer/core/terrain_shadow.h)
  bool light_shafts = true;     // ... and the air in front of the camera (volumetric shadows)
  bool antialias = true;   // smooth the terrain's silhouette against the sky (an edge filter)
  bool operator==(const RenderSettings&) const = default;
};

// The atmosphere alone: what the transmittance and multiple-scattering LUTs depend on.
struct Atmosphere {
  Planet planet;
  Rayleigh rayleigh;
  Mie mie;
  Ozone ozone;
  bool operator==(const Atmosphere&) const = default;
};

struct Scene {
  Atmosphere atmosphere;
  Sun sun;
  Camera camera;
  Terrain terrain;
  RenderSettings render;
  bool operator==(const Scene&) const = default;
};

}  // namespace sky::core
