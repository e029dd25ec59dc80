// How the editor paces its frames, as pure logic testable without a window: the viewport renders at the
// preview scale while the scene keeps changing and at full size once it has been still for a moment; an
// idle editor waits for input instead of spinning; presented frames per second from the wall clock.
#pragma once

#include <deque>
#include <optional>

#include "renderer/core/scene.h"
#include "ui/viewport_layout.h"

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

// What the viewport's image was drawn for: the scene (A), the split view's right half (B), the
// framebuffer and the viewport's rectangle in it, and the display's view mode and histogram.
struct ViewportImage {
  core::Scene a;
  std::optional<core::Scene> b;  // the split view's B; none when the viewport shows one scene
  int framebuffer_width = 0;
  int framebuffer_height = 0;
  PixelRect rect;
  bool false_colour = false;
  bool measure = false;  // the exposure pass measures a histogram
};

struct ViewportRedraw {
  bool changed = false;  // the image is out of date: render (ProgressiveRender::Next's `changed`)
  bool b_due = false;    // ... and B with it; an edit of A alone redraws A alone
};

// Whether the image `now` asks for differs from `last` (none before the first image). Auto exposure
// still adapting (`a_settled`, `b_settled` false) draws again as a change does; B renders again only when
// it, the size or the display changed, or its last image was a preview (`b_full_size` false).
ViewportRedraw NeedsRedraw(const std::optional<ViewportImage>& last, const ViewportImage& now, bool a_settled,
                           bool b_settled, bool b_full_size);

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
