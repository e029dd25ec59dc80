// The editor's frame pacing (ui/frame_pacing.h).
#include "ui/frame_pacing.h"

#include <algorithm>

namespace sky::ui {

ViewportAction ProgressiveRender::Next(bool changed, double now_s, bool preview) {
  if (changed) {
    last_change_s_ = now_s;
    pending_ = preview;
    return preview ? ViewportAction::kRenderPreview : ViewportAction::kRenderFull;
  }
  if (pending_ && now_s - last_change_s_ >= kSettleS) {
    pending_ = false;
    return ViewportAction::kRenderFull;
  }
  return ViewportAction::kShowLast;
}

double ProgressiveRender::SecondsUntilFull(double now_s) const {
  return pending_ ? std::max(0.0, kSettleS - (now_s - last_change_s_)) : 0.0;
}

double WaitTimeoutS(const WaitInputs& inputs) {
  if (inputs.busy) return 0.0;
  if (inputs.full_size_pending) return std::clamp(inputs.seconds_until_full, 0.0, kIdleWaitS);
  return kIdleWaitS;
}

void PresentedRate::Presented(double now_s) {
  times_.push_back(now_s);
  while (!times_.empty() && times_.front() <= now_s - 1.0) times_.pop_front();
}

double PresentedRate::PerSecond(double now_s) const {
  return static_cast<double>(std::count_if(times_.begin(), times_.end(), [now_s](double t) {
    return t > now_s - 1.0 && t <= now_s;
  }));
}

ViewportRedraw NeedsRedraw(const std::optional<ViewportImage>& last, const ViewportImage& now, bool a_settled,
                           bool b_settled, bool b_full_size) {
  const bool split = now.b.has_value();
  const bool display_changed =
      !last || last->false_colour != now.false_colour || last->measure != now.measure;
  const bool b_changed = split ? !last || last->b != now.b || !b_settled : last && last->b.has_value();
  const bool size_changed = !last || last->framebuffer_width != now.framebuffer_width ||
                            last->framebuffer_height != now.framebuffer_height || last->rect != now.rect;
  ViewportRedraw redraw;
  redraw.changed = !last || last->a != now.a || size_changed || display_changed || !a_settled || b_changed;
  redraw.b_due = split && (b_changed || display_changed || size_changed || !b_full_size);
  return redraw;
}

}  // namespace sky::ui
