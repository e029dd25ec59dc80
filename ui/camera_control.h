// The viewport's camera and sun controls as pure functions: fly with keys (speed scaled with the
// altitude, so ground to space takes seconds), look by dragging, and point the sun through a pixel.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/core/scene.h"

namespace sky::ui {

// The camera's orthonormal basis from its yaw and pitch (docs/conventions.md): right is horizontal.
struct CameraBasis {
  glm::dvec3 forward;
  glm::dvec3 right;
  glm::dvec3 up;
};
CameraBasis CameraBasisOf(const core::Camera& camera);

struct FlyInput {
  double forward = 0.0;  // W - S, in [-1, 1]
  double right = 0.0;    // D - A
  double up = 0.0;       // E - Q (along the local vertical)
  double look_dx_px = 0.0;  // mouse motion while looking (pixels, + right)
  double look_dy_px = 0.0;  // (pixels, + down)
  double dt_s = 0.0;        // frame time (seconds), clamped to [0, 0.25]
  double speed_scale = 1.0;  // the scroll wheel's factor, > 0
};

inline constexpr double kLookDegPerPixel = 0.15;
inline constexpr double kMaxPitchDeg = 89.9;
inline constexpr double kMinFlySpeedKmPerS = 0.05;

// Flying speed (km/s) at an altitude (km): the altitude itself per second, at least
// kMinFlySpeedKmPerS, so each second covers about the current height (10 km up in a few seconds, 1000 km
// a few seconds later).
double FlySpeedKmPerS(double altitude_km);

// The camera after one frame of input: yaw and pitch turn with the mouse (pitch within
// ±kMaxPitchDeg, yaw wrapped to (-180, 180]); the position moves along the view direction, the right
// vector and the local vertical (radial from the planet's centre) at FlySpeedKmPerS(altitude) *
// speed_scale. The altitude never goes below 1 m above the ground, and the result is always finite.
core::Camera FlyCamera(const core::Camera& camera, const FlyInput& input, double planet_radius_km);

// The unit view direction through a viewport point (x right, y down, in pixels, of a width x height
// viewport) for the perspective camera: the same mapping as the renderer's pixel centres.
glm::dvec3 ViewDirectionAt(const core::Camera& camera, double x_px, double y_px, int width, int height);

// The sun placed in the direction through a viewport point (Ctrl + left-drag): elevation and azimuth
// in degrees, the azimuth wrapped to [0, 360) like the time-of-day arc's.
core::Sun SunThroughPixel(const core::Sun& sun, const core::Camera& camera, double x_px, double y_px, int width,
                          int height);

}  // namespace sky::ui
