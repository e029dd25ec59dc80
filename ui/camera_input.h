// The viewport's camera and sun input as a pure function of the frame's key and mouse state: right-drag
// looks, W/A/S/D/E/Q fly, Ctrl + left-drag moves the sun, the wheel scales the flying speed. The app reads
// the keys and the mouse (app/editor/editor.cpp) and commits what this returns; no window is needed here.
#pragma once

#include <optional>

#include "renderer/core/scene.h"
#include "ui/viewport_layout.h"

namespace sky::ui {

// The longest frame the input moves by (seconds): the first frame after a wait for input does not fly the
// time it waited.
inline constexpr double kMaxInputDtS = 0.1;
// The wheel's factor per notch on the flying speed, and the range of that scale.
inline constexpr double kWheelSpeedFactor = 1.25;
inline constexpr double kMinFlySpeedScale = 1e-3;
inline constexpr double kMaxFlySpeedScale = 1e3;

// One frame of input as the app read it.
struct ViewportInput {
  bool mouse_free = true;  // the UI does not want the mouse (no panel under it)
  bool keys_free = true;   // the UI does not want the keyboard (no text field focused)
  bool ctrl = false;
  bool right_clicked = false;  // pressed this frame
  bool right_down = false;
  bool left_clicked = false;
  bool left_down = false;
  double wheel = 0.0;  // notches, + away from the user
  // Flying keys held.
  bool w = false, a = false, s = false, d = false, e = false, q = false;
  double mouse_dx = 0.0;  // mouse motion this frame, in window points (+ right, + down)
  double mouse_dy = 0.0;
  double mouse_x = 0.0;  // the mouse in window points
  double mouse_y = 0.0;
  PixelRect viewport;             // where the scene shows, in framebuffer pixels
  double pixels_per_point = 1.0;  // framebuffer pixels per window point (HiDPI); <= 0 reads as 1
  double dt_s = 0.0;              // the frame's duration, clamped to [0, kMaxInputDtS]
};

// What persists between frames: which drag is in progress, and the wheel's speed scale.
struct CameraInputState {
  bool looking = false;       // right button held since a click in the viewport
  bool dragging_sun = false;  // Ctrl + left button held since a click in the viewport
  bool flying = false;        // the camera moved and its undo step is still open
  double fly_speed_scale = 1.0;
};

// What one frame of input changes. The app applies it in this order: drag_ended, sun, camera, flight_ended.
struct CameraInputChange {
  bool drag_ended = false;             // the sun drag was released: its undo step is complete
  std::optional<core::Sun> sun;        // the sun under the cursor (an edit merged under "/sun/drag")
  std::optional<core::Camera> camera;  // the camera flown or turned (merged under "/camera/fly")
  bool flight_ended = false;           // the keys and the look were released: the flight's step is complete
  std::optional<double> speed_scale;   // the wheel changed the flying speed scale to this
};

// The merge keys of the input's edits (one undo step per drag or flight).
inline constexpr const char* kSunDragMergeKey = "/sun/drag";
inline constexpr const char* kCameraFlyMergeKey = "/camera/fly";

// Advances `state` by one frame of `input` for `scene` (the document before this frame's input edits).
CameraInputChange StepCameraInput(CameraInputState& state, const ViewportInput& input,
                                  const core::Scene& scene);

}  // namespace sky::ui
