// CPU cost of the terrain's level-of-detail mesh (renderer/core/terrain_lod.h): a build for a new camera
// position with the node cache warm (what a moving frame pays) and one with it cold (a new terrain).
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/core/terrain_lod.h"

namespace {

sky::core::TerrainView View(double x_km, double altitude_km) {
  sky::core::TerrainView view;
  view.position_km = {x_km, altitude_km, 0.0};
  view.forward = sky::core::DirectionFromAngles(-10.0, 40.0);
  const glm::dvec3 right = sky::core::DirectionFromAngles(0.0, 130.0);
  const double tan_half = std::tan(sky::core::Radians(30.0));
  view.right = right * (tan_half * 16.0 / 9.0);
  view.up = glm::cross(right, view.forward) * tan_half;
  return view;
}

void BM_MovingCamera(benchmark::State& state) {
  const sky::core::Terrain terrain;
  sky::core::TerrainLod lod;
  const double altitude = static_cast<double>(state.range(0)) * 0.001;
  double x = 0.0;
  lod.Build(terrain, 6360.0, View(x, altitude));
  for (auto _ : state) {
    x += 1e-3;  // a metre per frame
    benchmark::DoNotOptimize(lod.Build(terrain, 6360.0, View(x, altitude)).positions.data());
  }
  state.counters["triangles"] = static_cast<double>(lod.mesh().triangle_count());
}
BENCHMARK(BM_MovingCamera)->Arg(10)->Arg(1500)->Arg(30000)->Arg(400000)->Unit(benchmark::kMillisecond);

void BM_NewTerrain(benchmark::State& state) {
  sky::core::Terrain terrain;
  sky::core::TerrainLod lod;
  for (auto _ : state) {
    ++terrain.seed;
    benchmark::DoNotOptimize(lod.Build(terrain, 6360.0, View(0.0, 1.5)).positions.data());
  }
}
BENCHMARK(BM_NewTerrain)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
