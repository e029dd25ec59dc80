// GpuTimer: GPU time per named pass from GL_TIME_ELAPSED queries (core since GL 3.3, ARB_timer_query).
// Each pass has a ring of queries, so a frame's result is read a few frames later, once it is available,
// without stalling the pipeline; Wait() trades that for exact per-frame values (benchmarks).
// Clock::kWallBetweenFinishes times each pass instead by the wall clock between a glFinish before and one
// after it: a software rasterizer (Mesa's llvmpipe) runs a pass's draws when it flushes, often inside a
// later pass, so its GL_TIME_ELAPSED values say little of what each pass costs (docs/performance.md).
#pragma once

#include <chrono>

#include "renderer/gl/query.h"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sky::gl {

class GpuTimer {
 public:
  // Ends the measurement it began when it goes out of scope (unless End() was called already).
  class Scope {
   public:
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    ~Scope() {
      if (timer_->running_ != nullptr) timer_->End();
    }

   private:
    friend class GpuTimer;
    explicit Scope(GpuTimer& timer) : timer_(&timer) {}
    GpuTimer* timer_;
  };

  enum class Clock {
    kGpuQueries,          // GL_TIME_ELAPSED queries, read without stalling
    kWallBetweenFinishes  // glFinish, wall clock, the pass, glFinish: the pipeline serialised (benchmarks)
  };

  // queries_per_pass: measurements of one pass that may be in flight before Begin waits for the oldest.
  explicit GpuTimer(int queries_per_pass = 4);

  void set_clock(Clock clock) noexcept { clock_ = clock; }
  Clock clock() const noexcept { return clock_; }

  // Starts timing `pass` until End(). Timings do not nest: throws std::logic_error while one is running.
  void Begin(std::string_view pass);
  // Ends the running timing; throws std::logic_error when none is running.
  void End();
  // Begin(pass) now, End() when the returned scope ends.
  [[nodiscard]] Scope Measure(std::string_view pass);

  // Reads every finished measurement without waiting. Call once a frame.
  void Poll();
  // Waits for every measurement issued so far and reads it, so LatestMs is this frame's value. Stalls.
  void Wait();

  // The latest read measurement of `pass` in milliseconds; nullopt before the first one is read.
  std::optional<double> LatestMs(std::string_view pass) const;
  // Every pass with a read measurement, by name.
  std::map<std::string, double> LatestMsByPass() const;

 private:
  struct Ring {
    std::vector<Query> queries;
    std::size_t next = 0;     // the slot the next Begin uses
    std::size_t pending = 0;  // issued measurements not yet read; the oldest is `pending` slots before next
    std::optional<double> latest_ms;
  };

  static void ReadOldest(Ring& ring);

  int queries_per_pass_;
  Clock clock_ = Clock::kGpuQueries;
  std::chrono::steady_clock::time_point wall_begin_;
  std::map<std::string, Ring, std::less<>> rings_;
  Ring* running_ = nullptr;
};

}  // namespace sky::gl
