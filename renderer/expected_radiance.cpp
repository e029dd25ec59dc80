// The CPU oracle of the renderer's output (renderer/expected_radiance.h).
#include "renderer/expected_radiance.h"

#include <algorithm>
#include <limits>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/sky_irradiance.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_albedo.h"
#include "renderer/core/terrain_shadow.h"
#include "renderer/sky_params.h"

namespace sky::render {

core::Rgb TerrainAlbedoAt(const core::Scene& scene, const glm::dvec3& point, const glm::dvec3& normal) {
  const glm::dvec3 from_center = point - core::PlanetCenter(scene.atmosphere.planet.radius_km);
  const double radius = glm::length(from_center);
  // As the terrain pass: the altitude clamped at the sphere, N.up with the radial up at the point.
  const double altitude = std::max(radius - scene.atmosphere.planet.radius_km, 0.0);
  return core::TerrainAlbedo(scene.terrain, scene.atmosphere.planet.ground_albedo, altitude,
                             glm::dot(normal, from_center / radius));
}

glm::dvec3 SurfaceRadiance(const core::ReferenceIntegrator& reference, const core::Scene& scene,
                           const glm::dvec3& point, const glm::dvec3& normal, const core::Rgb& albedo,
                           bool sun_visible) {
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  const glm::dvec3 up = glm::normalize(point - core::PlanetCenter(scene.atmosphere.planet.radius_km));
  const glm::dvec3 sun_transmittance = sun_visible ? reference.TransmittanceToSpace(point, sun) : glm::dvec3(0.0);
  const double direct = std::max(glm::dot(normal, sun), 0.0);
  const double sky_fraction = 0.5 * (1.0 + std::clamp(glm::dot(normal, up), -1.0, 1.0));
  const core::Atmosphere& atmosphere = reference.atmosphere();
  const double altitude =
      std::max(glm::length(point - core::PlanetCenter(atmosphere.planet.radius_km)) - atmosphere.planet.radius_km, 0.0);
  const glm::dvec3 sky =
      core::SharedSkyIrradianceTable(atmosphere)->At(altitude, std::clamp(glm::dot(up, sun), -1.0, 1.0));
  return albedo / core::kPi * scene.sun.irradiance * (sun_transmittance * direct + sky * sky_fraction);
}

glm::dvec3 ExpectedRadiance(const core::ReferenceIntegrator& reference, const core::Scene& scene,
                            const glm::dvec3& direction, std::optional<double> terrain_distance_km,
                            std::optional<glm::dvec3> terrain_normal, const core::TerrainMesh* casters) {
  const glm::dvec3 camera = RenderedCameraKm(scene);
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  // The terrain's shadow, where the renderer's map reaches (a sphere of its last cascade's radius).
  std::optional<core::TerrainShadowFrame> frame;
  if (casters != nullptr && (scene.render.terrain_shadows || scene.render.light_shafts)) {
    frame = core::FitTerrainShadow(scene.terrain, scene.atmosphere.planet.radius_km, camera, sun);
  }
  const double reach = frame ? frame->distance_km() : 0.0;
  core::SunOccluder occluder;
  if (frame && scene.render.light_shafts) {
    occluder.top_altitude_km = scene.terrain.max_height_km;
    occluder.hides_sun = [casters, camera, sun, reach](const glm::dvec3& x) {
      return glm::length(x - camera) < reach && core::RayMeetsTerrainMesh(*casters, x, sun);
    };
  }
  const core::SunOccluder* air = occluder.hides_sun ? &occluder : nullptr;
  core::ReferenceIntegrator::Segment segment{};
  const bool in_atmosphere = reference.ViewSegment(camera, direction, &segment);
  const double radius = scene.atmosphere.planet.radius_km;
  // A terrain hit stands even a little beyond the sphere's: where the terrain is the plains, its triangles
  // are chords just below the sphere, which a grazing ray meets first.
  if (terrain_distance_km && (!in_atmosphere || segment.hits_ground || *terrain_distance_km <= segment.t_end)) {
    const double t = *terrain_distance_km;
    const glm::dvec3 point = camera + t * direction;
    glm::dvec3 normal;
    if (terrain_normal) {
      normal = *terrain_normal;
    } else {
      const glm::dvec2 below = core::SurfaceCoordinates(radius, point);
      normal = core::TerrainNormal(scene.terrain, radius, below.x, below.y);
    }
    glm::dvec3 radiance = reference.SingleScattering(camera, direction, sun, scene.sun.irradiance, t, air);
    const bool sun_visible = !(frame && scene.render.terrain_shadows && t < reach &&
                               core::TerrainHidesSun(*casters, point, normal, sun));
    const glm::dvec3 surface =
        SurfaceRadiance(reference, scene, point, normal, TerrainAlbedoAt(scene, point, normal), sun_visible);
    const glm::dvec3 begin = in_atmosphere ? segment.origin + std::min(segment.t_begin, t) * direction : point;
    return radiance + surface * reference.Transmittance(begin, point);
  }
  if (!in_atmosphere) {
    // A camera on the ground looking down sees the ground at its feet: no air in between.
    const glm::dvec3 center = core::PlanetCenter(radius);
    const glm::dvec3 origin = reference.ClampAboveGround(camera);
    if (core::DistanceToGround(origin, direction, center, radius)) {
      return SurfaceRadiance(reference, scene, origin, glm::normalize(origin - center), scene.atmosphere.planet.ground_albedo);
    }
    return glm::dvec3(0.0);
  }
  glm::dvec3 radiance = reference.SingleScattering(camera, direction, sun, scene.sun.irradiance,
                                                   std::numeric_limits<double>::infinity(), air);
  if (!segment.hits_ground) return radiance;
  const glm::dvec3 begin = segment.origin + segment.t_begin * direction;
  const glm::dvec3 ground = segment.origin + segment.t_end * direction;
  const glm::dvec3 up = glm::normalize(ground - core::PlanetCenter(radius));
  return radiance + SurfaceRadiance(reference, scene, ground, up, scene.atmosphere.planet.ground_albedo) *
                        reference.Transmittance(begin, ground);
}

}  // namespace sky::render
