// SkyParams from a scene: double-precision camera geometry reduced to float, clamps on g and
// samples, and the pixel -> direction mappings shared with the tests.
#include "renderer/sky_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"
#include "renderer/core/sky_irradiance.h"
#include "renderer/core/sun_disk.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_albedo.h"

namespace sky::render {
namespace {

struct CameraBasis {
  glm::dvec3 forward;
  glm::dvec3 right;  // horizontal, to the right of forward
  glm::dvec3 up;
};

CameraBasis BasisOf(const core::Camera& camera) {
  const glm::dvec3 forward = core::DirectionFromAngles(camera.pitch_deg, camera.yaw_deg);
  const glm::dvec3 right = core::DirectionFromAngles(0.0, camera.yaw_deg + 90.0);
  return {forward, right, glm::cross(right, forward)};
}

glm::vec4 Vec4(const glm::dvec3& v, double w) {
  return glm::vec4(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
                   static_cast<float>(w));
}

}  // namespace

glm::dvec3 RenderedCameraKm(const core::Scene& scene) {
  const double radius = scene.atmosphere.planet.radius_km;
  glm::dvec3 from_center = scene.camera.position_km - core::PlanetCenter(radius);
  const double r0 = glm::length(from_center);
  // The lowest radius the camera may have: the ground, or with terrain a margin above the terrain's
  // surface below the camera (the mesh between vertices differs from the exact height by metres).
  double floor_radius = radius;
  if (scene.terrain.enabled) {
    const glm::dvec2 below = core::SurfaceCoordinates(radius, scene.camera.position_km);
    const double height = core::TerrainHeight(scene.terrain, below.x, below.y);
    // The margin grows with the height from 0 on the plains (where the mesh is the sphere) to its full size.
    if (height > 0.0) floor_radius = radius + height + std::min(height, kCameraAboveTerrainKm);
  }
  if (r0 < floor_radius) {
    from_center = r0 > 0.0 ? from_center * (floor_radius / r0) : glm::dvec3(0.0, floor_radius, 0.0);
  }
  return from_center + core::PlanetCenter(radius);
}

SkyParams MakeSkyParams(const core::Scene& scene, int width, int height, Projection projection) {
  const core::Atmosphere& atmosphere = scene.atmosphere;
  const double radius = atmosphere.planet.radius_km;
  const double top = atmosphere.planet.atmosphere_height_km;

  const glm::dvec3 from_center = RenderedCameraKm(scene) - core::PlanetCenter(radius);
  const double r0 = glm::length(from_center);
  const double altitude = std::max(r0 - radius, 0.0);

  const double tan_half = std::tan(core::Radians(scene.camera.fov_y_deg) * 0.5);
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const CameraBasis basis = BasisOf(scene.camera);

  const double angular_radius = core::Radians(scene.sun.angular_radius_deg);
  const bool disk = scene.sun.show_disk && angular_radius > 0.0;
  // The limb-darkened disk's normalisation (renderer/core/sun_disk.h): its radiance integrates to E.
  const double disk_factor =
      disk ? 1.0 / ((1.0 - core::kLimbDarkeningU / 3.0) * core::ConeSolidAngle(angular_radius)) : 0.0;
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const double g = std::clamp(atmosphere.mie.g, -core::kMaxAbsG, core::kMaxAbsG);

  SkyParams params{};
  params.camera_from_center_km = Vec4(from_center, r0);
  params.camera_forward = Vec4(basis.forward, 0.0);
  params.camera_right = Vec4(basis.right * (tan_half * aspect), 0.0);
  params.camera_up = Vec4(basis.up * tan_half, 0.0);
  params.sun_direction = Vec4(sun, std::cos(angular_radius));
  params.sun_irradiance = Vec4(scene.sun.irradiance, disk_factor);
  params.rayleigh_scattering =
      Vec4(atmosphere.rayleigh.scattering_per_km, atmosphere.rayleigh.scale_height_km);
  params.mie_scattering = Vec4(atmosphere.mie.scattering_per_km, atmosphere.mie.scale_height_km);
  params.mie_extinction = Vec4(atmosphere.mie.scattering_per_km + atmosphere.mie.absorption_per_km, g);
  params.ozone_absorption = Vec4(atmosphere.ozone.absorption_per_km, atmosphere.ozone.peak_altitude_km);
  params.planet = glm::vec4(static_cast<float>(radius), static_cast<float>(top),
                            static_cast<float>(atmosphere.ozone.half_width_km), static_cast<float>(altitude));
  params.samples = glm::ivec4(std::max(scene.render.view_samples, 1), std::max(scene.render.light_samples, 0),
                              projection == Projection::kEquirect ? 1 : 0, disk ? 1 : 0);
  params.viewport = glm::vec4(static_cast<float>(width), static_cast<float>(height), 0.0f, 0.0f);
  params.camera_position_km = Vec4(RenderedCameraKm(scene), 0.0);
  params.ground_albedo = Vec4(atmosphere.planet.ground_albedo, 0.0);
  params.lut_params = glm::vec4(static_cast<float>(kAerialPerspectiveDepthKm), 0.0f, 0.0f, 0.0f);
  return params;
}

glm::dvec3 EquirectDirection(int i, int j, int width, int height) {
  const double azimuth = -180.0 + 360.0 * (i + 0.5) / width;
  const double elevation = 90.0 - 180.0 * (j + 0.5) / height;
  return core::DirectionFromAngles(elevation, azimuth);
}

glm::dvec3 PerspectiveDirection(const core::Camera& camera, int i, int j, int width, int height) {
  const CameraBasis basis = BasisOf(camera);
  const double tan_half = std::tan(core::Radians(camera.fov_y_deg) * 0.5);
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double x = 2.0 * (i + 0.5) / width - 1.0;
  const double y = 1.0 - 2.0 * (j + 0.5) / height;
  return glm::normalize(basis.forward + x * tan_half * aspect * basis.right + y * tan_half * basis.up);
}

std::string SharedConstantsGlsl() {
  const auto constant = [](const char* name, double value) {
    char line[128];
    std::snprintf(line, sizeof line, "const float %s = %.9g;\n", name, value);
    return std::string(line);
  };
  return "// Generated by renderer/sky_params.cpp (SharedConstantsGlsl) from renderer/sky_params.h.\n" +
         constant("kNearDepthKm", kNearDepthKm) + constant("kFarDepthKm", kFarDepthKm) +
         constant("kTerrainSlopeBlendDeg", core::kTerrainSlopeBlendDeg) +
         constant("kLimbDarkeningU", core::kLimbDarkeningU) +
         constant("kSunDiskMinRadiusPixels", core::kSunDiskMinRadiusPixels) +
         constant("kSkyIrradianceTopKm", core::kSkyIrradianceTopKm);
}

ShadowParams MakeShadowParams(const std::optional<core::TerrainShadowFrame>& frame,
                              const std::array<ShadowCascadeMap, core::kShadowCascades>& maps,
                              const glm::dvec3& camera_km, double hills_km) {
  ShadowParams params{};
  if (!frame) return params;
  const auto f = [](double value) { return static_cast<float>(value); };
  const double depth_scale = 1.0 / (2.0 * frame->depth_half_km);
  const glm::dvec3 depth = -frame->sun * depth_scale;
  for (int c = 0; c < core::kShadowCascades; ++c) {
    const ShadowCascadeMap& map = maps[static_cast<std::size_t>(c)];
    const core::ShadowCascade& cascade = map.cascade;
    // A point at q from the camera is at q + travel from where the map was drawn.
    const glm::dvec3 travel = camera_km - map.origin_km;
    const double scale = 1.0 / (2.0 * cascade.half_size_km);
    const glm::dvec3 u = frame->u * scale;
    const glm::dvec3 v = frame->v * scale;
    params.shadow_u[c] =
        glm::vec4(f(u.x), f(u.y), f(u.z), f(0.5 - cascade.center_uv_km.x * scale + glm::dot(travel, u)));
    params.shadow_v[c] =
        glm::vec4(f(v.x), f(v.y), f(v.z), f(0.5 - cascade.center_uv_km.y * scale + glm::dot(travel, v)));
    params.shadow_depth[c] = glm::vec4(f(depth.x), f(depth.y), f(depth.z), f(0.5 + glm::dot(travel, depth)));
    params.shadow_radius[c] = f(cascade.radius_km);
    params.shadow_texel[c] = f(cascade.texel_km());
  }
  params.shadow_options =
      glm::vec4(static_cast<float>(core::kShadowCascades), f(core::kShadowBlendFraction), f(hills_km), 0.0f);
  return params;
}

}  // namespace sky::render
