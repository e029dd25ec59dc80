// Frame timing with GL_TIMESTAMP brackets (app/analysis/frame_timing.h).
#include "app/analysis/frame_timing.h"

#include <chrono>
#include <cstdint>
#include <vector>

#include "app/analysis/report.h"
#include "renderer/gl/gl.h"
#include "renderer/gl/query.h"

namespace sky::app {

double TimestampSpanMs(std::uint64_t begin_ns, std::uint64_t end_ns) {
  constexpr double kMsPerNs = 1e-6;
  return end_ns > begin_ns ? static_cast<double>(end_ns - begin_ns) * kMsPerNs : 0.0;
}

FrameTimes SummarizeFrames(std::vector<FrameSample> samples) {
  std::vector<double> frame_ms;
  std::vector<double> wall_ms;
  std::map<std::string, std::vector<double>> passes_ms;
  FrameTimes result;
  for (FrameSample& sample : samples) {
    frame_ms.push_back(sample.frame_ms);
    wall_ms.push_back(sample.wall_ms);
    if (sample.report) {
      for (const std::string& pass : sample.report->ran) {
        if (const auto it = sample.passes_ms.find(pass); it != sample.passes_ms.end()) {
          passes_ms[pass].push_back(it->second);
        }
      }
      result.reports.push_back(std::move(*sample.report));
    } else {
      for (const auto& [pass, ms] : sample.passes_ms) passes_ms[pass].push_back(ms);
    }
  }
  result.frame_ms = Median(frame_ms);
  result.wall_ms = Median(wall_ms);
  for (const auto& [pass, values] : passes_ms) result.passes_ms[pass] = Median(values);
  return result;
}

FrameTimes RunFrames(int warmup, int frames, gl::GpuTimer& pass_timer, const std::function<void(int)>& draw,
                     const std::function<render::FrameReport()>& report) {
  const gl::Query frame_begin = gl::Query::Create("frame begin", GL_TIMESTAMP);
  const gl::Query frame_end = gl::Query::Create("frame end", GL_TIMESTAMP);
  std::vector<FrameSample> samples;
  for (int frame = 0; frame < warmup + frames; ++frame) {
    glFinish();
    const auto wall_begin = std::chrono::steady_clock::now();
    glQueryCounter(frame_begin.id(), GL_TIMESTAMP);
    glFlush();  // llvmpipe: runs the timestamp now, not when the frame's first scene is rasterized
    draw(frame);
    glFinish();
    glQueryCounter(frame_end.id(), GL_TIMESTAMP);
    const auto wall_end = std::chrono::steady_clock::now();
    pass_timer.Wait();
    const std::uint64_t begin_ns = frame_begin.Result();
    const std::uint64_t end_ns = frame_end.Result();
    gl::CheckErrors("frame timing");
    if (frame < warmup) continue;
    FrameSample sample;
    sample.frame_ms = TimestampSpanMs(begin_ns, end_ns);
    sample.wall_ms = std::chrono::duration<double, std::milli>(wall_end - wall_begin).count();
    sample.passes_ms = pass_timer.LatestMsByPass();
    if (report) sample.report = report();
    samples.push_back(std::move(sample));
  }
  return SummarizeFrames(std::move(samples));
}

}  // namespace sky::app
