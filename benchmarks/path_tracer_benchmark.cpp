// The path tracer's cost (Google Benchmark, not a test): default Earth, all orders with the ground
// (albedo 0.3), one thread, four view directions; reported per 1000 paths of three channels.
// Run: build/benchmarks/path_tracer_benchmark (docs/performance.md).
#include <benchmark/benchmark.h>

#include <vector>

#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"

namespace sky::core {
namespace {

void BM_DefaultEarthAllOrders(benchmark::State& state) {
  const long paths = state.range(0);
  const PathTracer tracer(Atmosphere{}, {.seed = 9, .paths = paths});
  const std::vector<glm::dvec3> views = {DirectionFromAngles(90, 0), DirectionFromAngles(10, 90),
                                         DirectionFromAngles(1, 180), DirectionFromAngles(-20, 0)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracer.RadianceBatch({0, 1.5, 0}, views, DirectionFromAngles(30, 0), Rgb(1.0)));
  }
  // Items are thousands of paths (each traced for three channels), so the rate reads as 1000 paths / s.
  state.SetItemsProcessed(state.iterations() * static_cast<long>(views.size()) * paths / 1000);
}
BENCHMARK(BM_DefaultEarthAllOrders)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sky::core

BENCHMARK_MAIN();
