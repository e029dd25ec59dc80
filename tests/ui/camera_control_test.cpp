// The fly camera, mouse look and sun pointing: speed grows with altitude, the camera stays above the
// ground and finite, the pixel mapping agrees with the renderer's convention, the sun lands under the cursor.
#include "ui/camera_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"

namespace sky::ui {
namespace {

constexpr double kRadius = 6360.0;

double Altitude(const core::Camera& camera) {
  return glm::length(camera.position_km - core::PlanetCenter(kRadius)) - kRadius;
}

TEST(CameraControl, ForwardMovesAlongTheViewAtAltitudeSpeed) {
  core::Camera camera;
  camera.position_km = {0.0, 2.0, 0.0};
  camera.yaw_deg = 90.0;  // +X
  camera.pitch_deg = 0.0;
  FlyInput input;
  input.forward = 1.0;
  input.dt_s = 0.1;
  const core::Camera moved = FlyCamera(camera, input, kRadius);
  EXPECT_NEAR(moved.position_km.x, 2.0 * 0.1, 1e-9);  // 2 km/s at 2 km
  EXPECT_NEAR(moved.position_km.y, 2.0, 1e-9);
  EXPECT_NEAR(moved.position_km.z, 0.0, 1e-9);
}

TEST(CameraControl, GroundToSpaceTakesSecondsNotMinutes) {
  core::Camera camera;
  camera.position_km = {0.0, 0.01, 0.0};
  FlyInput input;
  input.up = 1.0;
  input.dt_s = 1.0 / 60.0;
  int frames = 0;
  while (Altitude(camera) < 100.0 && frames < 100000) {
    camera = FlyCamera(camera, input, kRadius);
    ++frames;
  }
  // Exponential climb: about ln(100 / 0.05) s from the minimum speed, plus the slow start.
  EXPECT_LT(frames / 60.0, 15.0);
  EXPECT_GT(frames / 60.0, 3.0);
  EXPECT_DOUBLE_EQ(FlySpeedKmPerS(0.0), kMinFlySpeedKmPerS);
  EXPECT_DOUBLE_EQ(FlySpeedKmPerS(500.0), 500.0);
}

TEST(CameraControl, StaysAboveTheGroundAndFinite) {
  core::Camera camera;
  camera.position_km = {0.0, 0.002, 0.0};
  FlyInput input;
  input.up = -1.0;
  input.dt_s = 0.25;
  input.speed_scale = 1000.0;
  for (int i = 0; i < 10; ++i) camera = FlyCamera(camera, input, kRadius);
  EXPECT_GE(Altitude(camera), 1e-3 - 1e-9);
  input.forward = std::numeric_limits<double>::quiet_NaN();
  input.look_dx_px = std::numeric_limits<double>::infinity();
  input.dt_s = std::numeric_limits<double>::quiet_NaN();
  const core::Camera same = FlyCamera(camera, input, kRadius);
  EXPECT_TRUE(std::isfinite(same.position_km.x) && std::isfinite(same.position_km.y));
  EXPECT_TRUE(std::isfinite(same.yaw_deg) && std::isfinite(same.pitch_deg));
}

TEST(CameraControl, LookTurnsAndClampsPitchAndWrapsYaw) {
  core::Camera camera;
  camera.yaw_deg = 170.0;
  camera.pitch_deg = 80.0;
  FlyInput input;
  input.look_dx_px = 100.0;   // +15 degrees
  input.look_dy_px = -200.0;  // up 30 degrees, clamped
  const core::Camera turned = FlyCamera(camera, input, kRadius);
  EXPECT_NEAR(turned.yaw_deg, -175.0, 1e-9);
  EXPECT_DOUBLE_EQ(turned.pitch_deg, kMaxPitchDeg);
}

TEST(CameraControl, CentrePixelLooksForwardAndRightIsRight) {
  core::Camera camera;
  camera.yaw_deg = 30.0;
  camera.pitch_deg = 10.0;
  const glm::dvec3 centre = ViewDirectionAt(camera, 320.0, 180.0, 640, 360);
  const glm::dvec3 forward = core::DirectionFromAngles(10.0, 30.0);
  EXPECT_NEAR(glm::dot(centre, forward), 1.0, 1e-12);
  const glm::dvec3 right_edge = ViewDirectionAt(camera, 640.0, 180.0, 640, 360);
  const core::Angles angles = core::AnglesFromDirection(right_edge);
  EXPECT_GT(angles.azimuth_deg, 30.0);  // azimuth grows to the right (docs/conventions.md)
  const glm::dvec3 top = ViewDirectionAt(camera, 320.0, 0.0, 640, 360);
  EXPECT_NEAR(core::AnglesFromDirection(top).elevation_deg, 10.0 + camera.fov_y_deg / 2.0, 1e-9);
}

TEST(CameraControl, SunGoesWhereThePointerIs) {
  core::Camera camera;
  camera.yaw_deg = -120.0;
  camera.pitch_deg = 20.0;
  core::Sun sun;
  const core::Sun moved = SunThroughPixel(sun, camera, 500.0, 100.0, 800, 600);
  const glm::dvec3 expected = ViewDirectionAt(camera, 500.0, 100.0, 800, 600);
  const glm::dvec3 actual = core::DirectionFromAngles(moved.elevation_deg, moved.azimuth_deg);
  EXPECT_NEAR(glm::dot(actual, expected), 1.0, 1e-12);
  EXPECT_GE(moved.azimuth_deg, 0.0);
  EXPECT_LT(moved.azimuth_deg, 360.0);
  EXPECT_EQ(moved.irradiance, sun.irradiance);  // only the direction changes
}

}  // namespace
}  // namespace sky::ui
