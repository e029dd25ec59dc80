// How the editor paces its frames, as pure logic testable without a window: the viewport renders at the
// preview scale while the scene keeps changing and at full size once it has been still for a moment; an
// idle editor waits for input instead of spinning; presented frames per second from the wall clock.
#pragma once

#include <deque>
#include <optional>

namespace sky::ui {

// What to do with the viewport this frame.
enum class ViewportAction {
  kRenderPreview,  // the scene changed: render at the preview scale
  kRenderFull,     // still long enough since the last change: render the full-size image
  kShowLast,       // nothing to do: show the last image again
};

class ProgressiveRender {
 public:
  // The scene must stay unchanged this long (seconds) before the full-size image is drawn: a slider drag
  // or a camera move that pauses for a frame keeps its preview.
  static constexpr double kSettleS = 0.2;

  // `changed`: the scene (or the viewport's size) differs from the last image's; `now_s`: a monotonic clock.
  // `preview`: false when there is no preview scale (unattended runs, or a scale of 1): every change then
  // renders full size at once.
  ViewportAction Next(bool changed, double now_s, bool preview);

  // True while a preview is on screen and the full-size image is still to come.
  bool full_size_pending() const noexcept { return pending_; }
  // Seconds from `now_s` until the full-size image is due (0 when due or none is pending).
  double SecondsUntilFull(double now_s) const;

 private:
  bool pending_ = false;
  double last_change_s_ = 0.0;
};

// How long the main loop may sleep waiting for input this frame (seconds): 0 (poll, do not wait) while
// something is moving — the scene changed this frame, a key or button is held, a measurement runs, the
// run is unattended — until the full-size image is due while a preview is pending, and otherwise up to
// kIdleWaitS (an event wakes the loop at once; the timeout keeps the overlay's clock alive).
struct WaitInputs {
  bool busy = false;  // any of the reasons above to keep going
  bool full_size_pending = false;
  double seconds_until_full = 0.0;
};
inline constexpr double kIdleWaitS = 0.5;
double WaitTimeoutS(const WaitInputs& inputs);

// Presented frames per second over the last second of wall-clock time (a sliding window of present times).
class PresentedRate {
 public:
  void Presented(double now_s);
  // Frames presented in the second before `now_s`; 0 before the first.
  double PerSecond(double now_s) const;

 private:
  std::deque<double> times_;
};

}  // namespace sky::ui
