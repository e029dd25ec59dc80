// The editor's viewport: the scene drawn into its rectangle of the window, at the preview scale while
// it changes and at full size once still (ui/frame_pacing.h), the A/B split view (A left, B right, each
// on its own renderer), the GPU time of each frame, and the renderer captures and exports use. What is
// due each frame is ui::NeedsRedraw's (tested without a window in tests/ui); this class holds the GL side.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "renderer/core/result.h"
#include "renderer/core/scene.h"
#include "renderer/gl/query.h"
#include "renderer/sky_renderer.h"
#include "ui/frame_pacing.h"
#include "ui/viewport_layout.h"

namespace sky::app {

// GPU time of each rendered scene frame from a GL_TIMESTAMP pair (the same bracket as `bench`, which
// also counts llvmpipe's deferred rasterization), read a few frames later without stalling.
class FrameTimestamps {
 public:
  void Begin();
  void End();
  void Poll();
  double latest_ms() const { return latest_ms_; }

 private:
  struct Slot {
    gl::Query begin;
    gl::Query end;
    bool pending = false;
  };
  void Read(Slot& slot, bool wait);
  std::array<Slot, 4> slots_;
  std::size_t next_ = 0;
  double latest_ms_ = 0.0;
};

class Viewport {
 public:
  Viewport();  // with the window's GL context current

  // What to show this frame.
  struct Request {
    const core::Scene* a = nullptr;  // the scene the viewport shows (A, or the snapshot in B's place)
    const core::Scene* b = nullptr;  // the split view's right half; nullptr: one scene
    render::DisplayOptions display;
    bool preview = false;  // render at render_scale() while the scene changes (interactive runs)
    double now_s = 0.0;    // a monotonic clock
    int framebuffer_width = 0;
    int framebuffer_height = 0;
    ui::PixelRect rect;  // where the scene shows (ui/viewport_layout.h)
  };
  // Renders what is due (or shows the last image again) into `rect` of the default framebuffer, the rest
  // of the window cleared. A render that throws is an error ("rendering failed: ..."); the GL state is
  // reset and the next change tries again.
  core::Result Draw(const Request& request);

  render::SkyRenderer& renderer() { return *renderer_; }  // A's
  const render::SkyRenderer& renderer() const { return *renderer_; }
  // Captures render on their own renderer, so the viewport's targets and LUTs stay as they are; each use
  // starts from the headless display options and sets its own.
  render::SkyRenderer& CaptureRenderer();
  // The EV the last image used (auto exposure as adapted there); none before the first image.
  std::optional<double> ExposureEv() const;
  std::optional<double> last_render_s() const { return last_render_s_; }
  bool idle() const { return idle_; }  // the last frame showed the last image again
  const ui::ProgressiveRender& pacing() const { return pacing_; }
  float* render_scale() { return &render_scale_; }  // View > Render scale: the preview's factor
  FrameTimestamps& frame_time() { return frame_time_; }

 private:
  void Blit(const ui::PixelRect& rect, int framebuffer_height, bool split) const;

  std::unique_ptr<render::SkyRenderer> renderer_;
  std::unique_ptr<render::SkyRenderer> renderer_b_;
  std::unique_ptr<render::SkyRenderer> capture_renderer_;
  FrameTimestamps frame_time_;
  std::optional<ui::ViewportImage> image_;  // what the last image was drawn for
  bool b_full_size_ = false;                // B's last image was not a preview
  ui::ProgressiveRender pacing_;            // preview while changing, full size once still for 0.2 s
  std::optional<double> last_render_s_;
  bool idle_ = false;
  float render_scale_ = 0.5f;
};

}  // namespace sky::app
