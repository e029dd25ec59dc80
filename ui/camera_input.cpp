// The viewport's input as a pure function; see camera_input.h.
#include "ui/camera_input.h"

#include <algorithm>
#include <cmath>

#include "ui/camera_control.h"

namespace sky::ui {

CameraInputChange StepCameraInput(CameraInputState& state, const ViewportInput& input,
                                  const core::Scene& scene) {
  CameraInputChange change;
  const double dt = std::clamp(std::isfinite(input.dt_s) ? input.dt_s : 0.0, 0.0, kMaxInputDtS);

  if (input.mouse_free && input.right_clicked) state.looking = true;
  if (!input.right_down) state.looking = false;
  if (input.mouse_free && input.ctrl && input.left_clicked) state.dragging_sun = true;
  if (!input.left_down) {
    change.drag_ended = state.dragging_sun;
    state.dragging_sun = false;
  }
  if (input.mouse_free && input.wheel != 0.0 && std::isfinite(input.wheel)) {
    state.fly_speed_scale = std::clamp(state.fly_speed_scale * std::pow(kWheelSpeedFactor, input.wheel),
                                       kMinFlySpeedScale, kMaxFlySpeedScale);
    change.speed_scale = state.fly_speed_scale;
  }

  core::Sun sun = scene.sun;
  if (state.dragging_sun) {
    // The viewport in window points (the mouse's coordinates).
    const double scale = input.pixels_per_point > 0.0 ? input.pixels_per_point : 1.0;
    const PixelRect& rect = input.viewport;
    sun = SunThroughPixel(scene.sun, scene.camera, input.mouse_x - rect.x / scale,
                          input.mouse_y - rect.y / scale, std::max(1, static_cast<int>(rect.width / scale)),
                          std::max(1, static_cast<int>(rect.height / scale)));
    change.sun = sun;
  }

  FlyInput fly;
  if (input.keys_free && !input.ctrl) {
    const auto held = [](bool key) { return key ? 1.0 : 0.0; };
    fly.forward = held(input.w) - held(input.s);
    fly.right = held(input.d) - held(input.a);
    fly.up = held(input.e) - held(input.q);
  }
  if (state.looking) {
    fly.look_dx_px = input.mouse_dx;
    fly.look_dy_px = input.mouse_dy;
  }
  fly.dt_s = dt;
  fly.speed_scale = state.fly_speed_scale;
  const bool moving = fly.forward != 0.0 || fly.right != 0.0 || fly.up != 0.0 ||
                      (state.looking && (fly.look_dx_px != 0.0 || fly.look_dy_px != 0.0));
  if (moving) {
    change.camera = FlyCamera(scene.camera, fly, scene.atmosphere.planet.radius_km);
    state.flying = true;
  } else if (state.flying && !state.looking) {
    change.flight_ended = true;
    state.flying = false;
  }
  return change;
}

}  // namespace sky::ui
