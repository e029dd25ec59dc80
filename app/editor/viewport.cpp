// The editor's viewport (app/editor/viewport.h).
#include "app/editor/viewport.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "renderer/gl/framebuffer.h"
#include "renderer/render_size.h"
#include "ui/snapshots.h"

namespace sky::app {

void FrameTimestamps::Begin() {
  Slot& slot = slots_[next_];
  if (slot.pending) Read(slot, true);
  if (!slot.begin) {
    slot.begin = gl::Query::Create("editor frame begin", GL_TIMESTAMP);
    slot.end = gl::Query::Create("editor frame end", GL_TIMESTAMP);
  }
  glQueryCounter(slot.begin.id(), GL_TIMESTAMP);
  glFlush();  // llvmpipe stamps it now, not when its threads reach the frame (docs/performance.md)
}

void FrameTimestamps::End() {
  Slot& slot = slots_[next_];
  glQueryCounter(slot.end.id(), GL_TIMESTAMP);
  glFlush();
  slot.pending = true;
  next_ = (next_ + 1) % slots_.size();
}

void FrameTimestamps::Poll() {
  for (Slot& slot : slots_) {
    if (slot.pending) Read(slot, false);
  }
}

void FrameTimestamps::Read(Slot& slot, bool wait) {
  if (!wait && !slot.end.ResultAvailable()) return;
  const std::uint64_t begin = slot.begin.Result();
  const std::uint64_t end = slot.end.Result();
  latest_ms_ = end > begin ? static_cast<double>(end - begin) * 1e-6 : 0.0;
  slot.pending = false;
}

Viewport::Viewport() : renderer_(std::make_unique<render::SkyRenderer>()) {}

render::SkyRenderer& Viewport::CaptureRenderer() {
  if (!capture_renderer_) capture_renderer_ = std::make_unique<render::SkyRenderer>();
  capture_renderer_->set_display(render::DisplayOptions{});
  return *capture_renderer_;
}

std::optional<double> Viewport::ExposureEv() const {
  if (!image_) return std::nullopt;
  return renderer_->exposure().ev;
}

// With a B: A on the left half, B on the right, each rendered at the viewport's full size with the same
// camera (so the halves join) and each exposed on its own, as it would be alone.
core::Result Viewport::Draw(const Request& request) {
  const bool split = request.b != nullptr;
  if (split && !renderer_b_) renderer_b_ = std::make_unique<render::SkyRenderer>();
  ui::ViewportImage now;
  now.a = *request.a;
  if (split) now.b = *request.b;
  now.framebuffer_width = request.framebuffer_width;
  now.framebuffer_height = request.framebuffer_height;
  now.rect = request.rect;
  now.false_colour = request.display.view == render::ViewMode::kFalseColour;
  now.measure = request.display.measure;
  const ui::ViewportRedraw redraw =
      ui::NeedsRedraw(image_, now, renderer_->exposure().Settled(),
                      !split || renderer_b_->exposure().Settled(), b_full_size_);
  const ui::PixelRect& rect = request.rect;
  if (rect.width != request.framebuffer_width || rect.height != request.framebuffer_height) {
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  const ui::ViewportAction action = pacing_.Next(redraw.changed, request.now_s, request.preview);
  if (action == ui::ViewportAction::kShowLast) {
    idle_ = true;
    Blit(rect, request.framebuffer_height, split);
    return {};
  }
  idle_ = false;
  const float scale = action == ui::ViewportAction::kRenderPreview ? render_scale_ : 1.0f;
  int width = std::max(1, static_cast<int>(static_cast<float>(rect.width) * scale));
  int height = std::max(1, static_cast<int>(static_cast<float>(rect.height) * scale));
  // A framebuffer beyond the image limits (a huge or HiDPI window) renders smaller and is scaled up.
  while (!render::CheckRenderSize(width, height).empty() && (width > 1 || height > 1)) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
  }
  frame_time_.Begin();
  try {
    renderer_->set_display(request.display);
    last_render_s_ = request.now_s;
    renderer_->Render(*request.a, width, height, render::Projection::kPerspective);
    if (redraw.b_due) {
      renderer_b_->set_display(request.display);
      renderer_b_->Render(*request.b, width, height, render::Projection::kPerspective);
      b_full_size_ = scale == 1.0f;
    }
  } catch (const std::exception& error) {  // keep the editor and the document; say why nothing shows
    while (glGetError() != GL_NO_ERROR) {
    }
    gl::Framebuffer::BindDefault();
    frame_time_.End();
    image_ = std::move(now);
    return core::Result::Error(std::string("rendering failed: ") + error.what());
  }
  frame_time_.End();
  image_ = std::move(now);
  Blit(rect, request.framebuffer_height, split);
  return {};
}

// The image into `rect`; split: A's left half and B's right half (the blits scissored to each part,
// ui::SplitViewport) and the divider between them.
void Viewport::Blit(const ui::PixelRect& rect, int framebuffer_height, bool split) const {
  const int y = rect.bottom_up_y(framebuffer_height);
  if (!split || !renderer_b_) {
    renderer_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
    return;
  }
  const ui::SplitRects parts = ui::SplitViewport(rect);
  const auto scissor = [framebuffer_height](const ui::PixelRect& part) {
    glScissor(part.x, part.bottom_up_y(framebuffer_height), part.width, part.height);
  };
  glEnable(GL_SCISSOR_TEST);
  scissor(parts.left);
  renderer_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
  scissor(parts.right);
  renderer_b_->BlitDisplayToDefault(rect.x, y, rect.width, rect.height);
  scissor(parts.divider);
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace sky::app
