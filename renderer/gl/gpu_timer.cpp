// GpuTimer: query rings per pass, read oldest first.
#include "renderer/gl/gpu_timer.h"

#include "renderer/gl/gl.h"

#include <stdexcept>

namespace sky::gl {

GpuTimer::GpuTimer(int queries_per_pass) : queries_per_pass_(queries_per_pass) {
  if (queries_per_pass < 1) throw std::invalid_argument("GpuTimer needs at least one query per pass");
}

void GpuTimer::Begin(std::string_view pass) {
  if (running_ != nullptr) {
    throw std::logic_error("GpuTimer::Begin(\"" + std::string(pass) +
                           "\") while another pass is being timed");
  }
  auto it = rings_.find(pass);
  if (it == rings_.end()) {
    Ring ring;
    for (int i = 0; i < queries_per_pass_; ++i) {
      ring.queries.push_back(Query::Create("timer " + std::string(pass), GL_TIME_ELAPSED));
    }
    it = rings_.emplace(std::string(pass), std::move(ring)).first;
  }
  Ring& ring = it->second;
  running_ = &ring;
  if (clock_ == Clock::kWallBetweenFinishes) {
    glFinish();
    wall_begin_ = std::chrono::steady_clock::now();
    return;
  }
  if (ring.pending == ring.queries.size()) ReadOldest(ring);  // the slot is still in flight: wait for it
  ring.queries[ring.next].Begin();
}

void GpuTimer::End() {
  if (running_ == nullptr) throw std::logic_error("GpuTimer::End without Begin");
  Ring& ring = *running_;
  if (clock_ == Clock::kWallBetweenFinishes) {
    glFinish();
    ring.latest_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_begin_).count();
    running_ = nullptr;
    return;
  }
  ring.queries[ring.next].End();
  ring.next = (ring.next + 1) % ring.queries.size();
  ++ring.pending;
  running_ = nullptr;
}

GpuTimer::Scope GpuTimer::Measure(std::string_view pass) {
  Begin(pass);
  return Scope(*this);
}

void GpuTimer::Poll() {
  for (auto& [name, ring] : rings_) {
    while (ring.pending > 0) {
      const std::size_t oldest = (ring.next + ring.queries.size() - ring.pending) % ring.queries.size();
      if (!ring.queries[oldest].ResultAvailable()) break;
      ReadOldest(ring);
    }
  }
}

void GpuTimer::Wait() {
  for (auto& [name, ring] : rings_) {
    while (ring.pending > 0) ReadOldest(ring);
  }
}

std::optional<double> GpuTimer::LatestMs(std::string_view pass) const {
  const auto it = rings_.find(pass);
  return it == rings_.end() ? std::nullopt : it->second.latest_ms;
}

std::map<std::string, double> GpuTimer::LatestMsByPass() const {
  std::map<std::string, double> latest;
  for (const auto& [name, ring] : rings_) {
    if (ring.latest_ms) latest.emplace(name, *ring.latest_ms);
  }
  return latest;
}

void GpuTimer::ReadOldest(Ring& ring) {
  const std::size_t oldest = (ring.next + ring.queries.size() - ring.pending) % ring.queries.size();
  constexpr double kMsPerNs = 1e-6;
  ring.latest_ms = static_cast<double>(ring.queries[oldest].Result()) * kMsPerNs;
  --ring.pending;
}

}  // namespace sky::gl
