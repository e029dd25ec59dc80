// Fly camera, mouse look and sun pointing (ui/camera_control.h).
#include "ui/camera_control.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"

namespace sky::ui {
namespace {

double WrapDegrees(double degrees) {
  double wrapped = std::fmod(degrees + 180.0, 360.0);
  if (wrapped <= 0.0) wrapped += 360.0;
  return wrapped - 180.0;  // (-180, 180]
}

double Finite(double value, double fallback) { return std::isfinite(value) ? value : fallback; }

}  // namespace

CameraBasis CameraBasisOf(const core::Camera& camera) {
  const glm::dvec3 forward = core::DirectionFromAngles(camera.pitch_deg, camera.yaw_deg);
  const glm::dvec3 right = core::DirectionFromAngles(0.0, camera.yaw_deg + 90.0);
  return {forward, right, glm::cross(right, forward)};
}

double FlySpeedKmPerS(double altitude_km) {
  return std::max(kMinFlySpeedKmPerS, std::isfinite(altitude_km) ? altitude_km : 0.0);
}

core::Camera FlyCamera(const core::Camera& camera, const FlyInput& input, double planet_radius_km) {
  core::Camera result = camera;
  result.yaw_deg = WrapDegrees(camera.yaw_deg + kLookDegPerPixel * Finite(input.look_dx_px, 0.0));
  result.pitch_deg =
      std::clamp(camera.pitch_deg - kLookDegPerPixel * Finite(input.look_dy_px, 0.0), -kMaxPitchDeg, kMaxPitchDeg);

  const double dt = std::clamp(Finite(input.dt_s, 0.0), 0.0, 0.25);
  const glm::dvec3 center = core::PlanetCenter(planet_radius_km);
  const glm::dvec3 from_center = camera.position_km - center;
  const double radius = glm::length(from_center);
  const double altitude = radius - planet_radius_km;
  const glm::dvec3 vertical = radius > 0.0 ? from_center / radius : glm::dvec3(0.0, 1.0, 0.0);
  const CameraBasis basis = CameraBasisOf(result);
  const double speed = FlySpeedKmPerS(altitude) * std::clamp(Finite(input.speed_scale, 1.0), 1e-3, 1e3);
  const glm::dvec3 move = std::clamp(Finite(input.forward, 0.0), -1.0, 1.0) * basis.forward +
                          std::clamp(Finite(input.right, 0.0), -1.0, 1.0) * basis.right +
                          std::clamp(Finite(input.up, 0.0), -1.0, 1.0) * vertical;
  glm::dvec3 position = camera.position_km + move * (speed * dt);
  // Keep the camera at least 1 m above the ground, along its radius.
  const glm::dvec3 new_from_center = position - center;
  const double new_radius = glm::length(new_from_center);
  const double min_radius = planet_radius_km + 1e-3;
  if (new_radius < min_radius) {
    const glm::dvec3 up = new_radius > 0.0 ? new_from_center / new_radius : vertical;
    position = center + up * min_radius;
  }
  if (std::isfinite(position.x) && std::isfinite(position.y) && std::isfinite(position.z)) {
    result.position_km = position;
  }
  return result;
}

glm::dvec3 ViewDirectionAt(const core::Camera& camera, double x_px, double y_px, int width, int height) {
  const CameraBasis basis = CameraBasisOf(camera);
  const double w = std::max(width, 1);
  const double h = std::max(height, 1);
  const double tan_half = std::tan(core::Radians(camera.fov_y_deg) * 0.5);
  const double x = 2.0 * x_px / w - 1.0;
  const double y = 1.0 - 2.0 * y_px / h;
  return glm::normalize(basis.forward + x * tan_half * (w / h) * basis.right + y * tan_half * basis.up);
}

core::Sun SunThroughPixel(const core::Sun& sun, const core::Camera& camera, double x_px, double y_px, int width,
                          int height) {
  const core::Angles angles = core::AnglesFromDirection(ViewDirectionAt(camera, x_px, y_px, width, height));
  core::Sun result = sun;
  if (!std::isfinite(angles.elevation_deg) || !std::isfinite(angles.azimuth_deg)) return result;
  result.elevation_deg = std::clamp(angles.elevation_deg, -90.0, 90.0);
  result.azimuth_deg = angles.azimuth_deg < 0.0 ? angles.azimuth_deg + 360.0 : angles.azimuth_deg;
  return result;
}

}  // namespace sky::ui
