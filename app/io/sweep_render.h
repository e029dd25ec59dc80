// Renders a sweep (app/io/sweep.h) frame by frame on one renderer, so the LUTs that a frame's change
// does not touch are reused (the pass table's RunsWhen, renderer/sky_renderer.cpp): a sun sweep
// rebuilds only the sky-view LUT, an atmosphere sweep every LUT. Shared by `skyeditor render --sweep`
// and the editor's File > Render sequence.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "app/io/sweep.h"
#include "presets/preset.h"
#include "renderer/core/result.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

struct SweepFrame {
  int index = 0;
  double value = 0.0;
  std::string path;
  std::vector<std::string> reused;  // LUT passes built for an earlier frame and kept for this one
  core::Result result;              // ok when the frame was written; else the error, naming the path
};

class SweepRender {
 public:
  // `pattern` must pass CheckFramePattern and name a known image extension.
  SweepRender(presets::Preset preset, Sweep sweep, std::string pattern, int width, int height,
              render::Projection projection);

  bool Done() const { return next_ >= sweep_.count; }
  int count() const { return sweep_.count; }
  int done() const { return next_; }
  const Sweep& sweep() const { return sweep_; }
  // Renders and writes the next frame (atomically, app/capture.h); its folder is created if missing.
  SweepFrame Step(render::SkyRenderer& renderer);
  // "frame 3/67 /sun/elevation_deg=-4 -> frames/sky_0002.png (LUTs reused: transmittance_lut ...)"
  std::string Progress(const SweepFrame& frame) const;

 private:
  presets::Preset preset_;
  Sweep sweep_;
  std::string pattern_;
  int width_;
  int height_;
  render::Projection projection_;
  int next_ = 0;
  std::set<std::string> built_;  // LUT passes run for an earlier frame
};

}  // namespace sky::app
