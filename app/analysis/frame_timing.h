// Timing frames headless for `bench` and `report`: GL_TIMESTAMP queries around each frame ending in
// glFinish (the GPU time including what llvmpipe defers), the wall clock over the same span, and the
// per-pass GL_TIME_ELAPSED medians (docs/performance.md says what each is worth on llvmpipe).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "renderer/gl/gpu_timer.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

// Medians over the timed frames (a pass's over the frames that ran it, when a report is given), and the
// renderer's report of each timed frame.
struct FrameTimes {
  double frame_ms = 0.0;
  double wall_ms = 0.0;
  std::map<std::string, double> passes_ms;
  std::vector<render::FrameReport> reports;
};

// One timed frame's readings.
struct FrameSample {
  double frame_ms = 0.0;                      // GPU time: GL_TIMESTAMP before the frame to after its glFinish
  double wall_ms = 0.0;                       // the steady clock over the same span
  std::map<std::string, double> passes_ms;    // the pass timer's latest reading of each pass it knows
  std::optional<render::FrameReport> report;  // which passes the frame ran, when known
};

// The GPU time between two GL_TIMESTAMP readings in ms; 0 when the end is not after the begin.
double TimestampSpanMs(std::uint64_t begin_ns, std::uint64_t end_ns);

// The medians of `samples` (report.h's Median: the mean of the middle two for an even count): frame and wall
// time over every sample, and each pass's time over the samples that ran it. A sample with a report counts
// only the passes its report ran (the timer still holds a skipped pass's older reading); one without counts
// every reading. The reports are kept in order.
FrameTimes SummarizeFrames(std::vector<FrameSample> samples);

// Runs `draw(frame_index)` warmup + frames times and returns the medians of the timed frames. Each frame:
// a GL_TIMESTAMP and a flush, the draw, glFinish, a GL_TIMESTAMP. Without the flush llvmpipe stamps the
// first timestamp when its threads reach it among the frame's tiles, late. The per-pass queries of
// `pass_timer` are waited for every frame, so each frame's values are exact. (A TIME_ELAPSED query
// cannot enclose the per-pass ones: GL allows one active query per target, hence the timestamps.)
// `report`, when given, says which passes a frame ran: only theirs are read from the timer (a LUT pass that
// ran in a warm-up frame keeps its old reading), and each timed frame's report is kept.
FrameTimes RunFrames(int warmup, int frames, gl::GpuTimer& pass_timer, const std::function<void(int)>& draw,
                     const std::function<render::FrameReport()>& report = {});

}  // namespace sky::app
