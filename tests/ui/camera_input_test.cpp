// The viewport's input as a pure function (ui/camera_input.h): which clicks start a look or a sun drag,
// that the keys fly only when the UI leaves them, the wheel's speed scale, the end of each undo step, and
// the sun under the cursor in a viewport that starts right of the inspector on a HiDPI window.
#include "ui/camera_input.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "ui/camera_control.h"

namespace sky::ui {
namespace {

core::Scene LevelScene() {
  core::Scene scene;
  scene.camera.position_km = {0.0, 2.0, 0.0};
  scene.camera.yaw_deg = 30.0;
  scene.camera.pitch_deg = 5.0;
  return scene;
}

ViewportInput Frame() {
  ViewportInput input;
  input.viewport = {0, 0, 800, 600};
  input.dt_s = 1.0 / 60.0;
  return input;
}

TEST(CameraInput, RightDragInTheViewportLooksAndItsReleaseEndsTheStep) {
  const core::Scene scene = LevelScene();
  CameraInputState state;
  ViewportInput input = Frame();
  input.right_clicked = true;
  input.right_down = true;
  input.mouse_dx = 20.0;
  input.mouse_dy = -10.0;
  const CameraInputChange look = StepCameraInput(state, input, scene);
  ASSERT_TRUE(look.camera);
  EXPECT_NEAR(look.camera->yaw_deg, 30.0 + 20.0 * kLookDegPerPixel, 1e-9);
  EXPECT_NEAR(look.camera->pitch_deg, 5.0 + 10.0 * kLookDegPerPixel, 1e-9);
  EXPECT_EQ(look.camera->position_km, scene.camera.position_km);  // looking does not move
  EXPECT_TRUE(state.looking);
  EXPECT_FALSE(look.flight_ended);

  ViewportInput held = Frame();  // the button held without motion: the step stays open
  held.right_down = true;
  const CameraInputChange still = StepCameraInput(state, held, scene);
  EXPECT_FALSE(still.camera);
  EXPECT_FALSE(still.flight_ended);

  const CameraInputChange released = StepCameraInput(state, Frame(), scene);
  EXPECT_TRUE(released.flight_ended);
  EXPECT_FALSE(state.looking);
  EXPECT_FALSE(StepCameraInput(state, Frame(), scene).flight_ended);  // once
}

TEST(CameraInput, AClickOverAPanelStartsNothing) {
  const core::Scene scene = LevelScene();
  CameraInputState state;
  ViewportInput input = Frame();
  input.mouse_free = false;
  input.right_clicked = input.right_down = true;
  input.ctrl = true;
  input.left_clicked = input.left_down = true;
  input.mouse_dx = 50.0;
  input.wheel = 3.0;
  const CameraInputChange change = StepCameraInput(state, input, scene);
  EXPECT_FALSE(change.camera);
  EXPECT_FALSE(change.sun);
  EXPECT_FALSE(change.speed_scale);
  EXPECT_FALSE(state.looking);
  EXPECT_FALSE(state.dragging_sun);
  EXPECT_EQ(state.fly_speed_scale, 1.0);
}

TEST(CameraInput, KeysFlyOnlyWhenTheUiLeavesThemAndNotWithCtrl) {
  const core::Scene scene = LevelScene();
  ViewportInput input = Frame();
  input.w = true;
  CameraInputState state;
  const CameraInputChange flown = StepCameraInput(state, input, scene);
  ASSERT_TRUE(flown.camera);
  const glm::dvec3 step = flown.camera->position_km - scene.camera.position_km;
  // Along the view at the altitude's speed (ui/camera_control.h): 2 km/s for 1/60 s.
  EXPECT_NEAR(glm::length(step), FlySpeedKmPerS(2.0) / 60.0, 1e-6);
  EXPECT_GT(glm::dot(step, CameraBasisOf(scene.camera).forward), 0.0);

  CameraInputState typing;
  input.keys_free = false;  // a text field has the keyboard
  EXPECT_FALSE(StepCameraInput(typing, input, scene).camera);
  CameraInputState shortcut;
  input.keys_free = true;
  input.ctrl = true;  // Ctrl+S saves, it does not fly back
  EXPECT_FALSE(StepCameraInput(shortcut, input, scene).camera);
}

TEST(CameraInput, ALongFrameFliesAtMostTheLongestInputStep) {
  const core::Scene scene = LevelScene();
  ViewportInput input = Frame();
  input.e = true;
  input.dt_s = 5.0;  // the editor waited for input
  CameraInputState state;
  const CameraInputChange change = StepCameraInput(state, input, scene);
  ASSERT_TRUE(change.camera);
  const double climbed = glm::length(change.camera->position_km - scene.camera.position_km);
  EXPECT_LE(climbed, FlySpeedKmPerS(2.0) * 1.2 * kMaxInputDtS);
  EXPECT_GE(climbed, FlySpeedKmPerS(2.0) * 0.8 * kMaxInputDtS);
}

TEST(CameraInput, TheWheelScalesTheSpeedWithinItsRange) {
  const core::Scene scene = LevelScene();
  CameraInputState state;
  ViewportInput input = Frame();
  input.wheel = 2.0;
  const CameraInputChange change = StepCameraInput(state, input, scene);
  ASSERT_TRUE(change.speed_scale);
  EXPECT_DOUBLE_EQ(*change.speed_scale, kWheelSpeedFactor * kWheelSpeedFactor);
  input.wheel = 1000.0;
  EXPECT_DOUBLE_EQ(*StepCameraInput(state, input, scene).speed_scale, kMaxFlySpeedScale);
  input.wheel = -1e6;
  EXPECT_DOUBLE_EQ(*StepCameraInput(state, input, scene).speed_scale, kMinFlySpeedScale);
}

TEST(CameraInput, CtrlDragPutsTheSunUnderTheCursorInAViewportRightOfTheInspector) {
  const core::Scene scene = LevelScene();
  CameraInputState state;
  ViewportInput input = Frame();
  // A HiDPI window (2 pixels a point) whose viewport starts 860 pixels right and 40 down (the inspector and
  // the menu bar), 1000 x 700 pixels: its centre is at (930, 195) points.
  input.pixels_per_point = 2.0;
  input.viewport = {860, 40, 1000, 700};
  input.mouse_x = 430.0 + 250.0;
  input.mouse_y = 20.0 + 175.0;
  input.ctrl = true;
  input.left_clicked = input.left_down = true;
  const CameraInputChange change = StepCameraInput(state, input, scene);
  ASSERT_TRUE(change.sun);
  EXPECT_TRUE(state.dragging_sun);
  const core::Sun expected = SunThroughPixel(scene.sun, scene.camera, 250.0, 175.0, 500, 350);
  EXPECT_DOUBLE_EQ(change.sun->elevation_deg, expected.elevation_deg);
  EXPECT_DOUBLE_EQ(change.sun->azimuth_deg, expected.azimuth_deg);
  // The viewport's centre looks along the camera: the sun lands there.
  EXPECT_NEAR(change.sun->elevation_deg, scene.camera.pitch_deg, 0.2);
  EXPECT_NEAR(change.sun->azimuth_deg, scene.camera.yaw_deg, 0.2);
  EXPECT_FALSE(change.camera);  // Ctrl holds the flying keys back

  ViewportInput released = Frame();
  const CameraInputChange end = StepCameraInput(state, released, scene);
  EXPECT_TRUE(end.drag_ended);
  EXPECT_FALSE(end.sun);
  EXPECT_FALSE(state.dragging_sun);
}

}  // namespace
}  // namespace sky::ui
