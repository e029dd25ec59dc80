// Frame timing with GL_TIMESTAMP brackets (app/analysis/frame_timing.h).
#include "app/analysis/frame_timing.h"

#include <chrono>
#include <cstdint>
#include <vector>

#include "app/analysis/report.h"
#include "renderer/gl/gl.h"
#include "renderer/gl/query.h"

namespace sky::app {

FrameTimes RunFrames(int warmup, int frames, gl::GpuTimer& pass_timer, const std::function<void(int)>& draw,
                     const std::function<render::FrameReport()>& report) {
  const gl::Query frame_begin = gl::Query::Create("frame begin", GL_TIMESTAMP);
  const gl::Query frame_end = gl::Query::Create("frame end", GL_TIMESTAMP);
  std::vector<double> frame_ms;
  std::vector<double> wall_ms;
  std::map<std::string, std::vector<double>> passes_ms;
  std::vector<render::FrameReport> reports;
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
    constexpr double kMsPerNs = 1e-6;
    frame_ms.push_back(end_ns > begin_ns ? static_cast<double>(end_ns - begin_ns) * kMsPerNs : 0.0);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(wall_end - wall_begin).count());
    const std::map<std::string, double> latest = pass_timer.LatestMsByPass();
    if (report) {
      render::FrameReport frame_report = report();
      for (const std::string& pass : frame_report.ran) {
        if (const auto it = latest.find(pass); it != latest.end()) passes_ms[pass].push_back(it->second);
      }
      reports.push_back(std::move(frame_report));
    } else {
      for (const auto& [pass, ms] : latest) passes_ms[pass].push_back(ms);
    }
  }
  FrameTimes result{Median(frame_ms), Median(wall_ms), {}, std::move(reports)};
  for (const auto& [pass, values] : passes_ms) result.passes_ms[pass] = Median(values);
  return result;
}

}  // namespace sky::app
