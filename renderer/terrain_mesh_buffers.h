// TerrainMeshBuffers: the terrain grid (core::BuildTerrainMesh) in a vertex and an index buffer with
// its vertex array, rebuilt only when the terrain or the planet radius change.
#pragma once

#include <cstddef>

#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"
#include "renderer/gl/buffer.h"
#include "renderer/gl/vertex_array.h"

namespace sky::render {

class TerrainMeshBuffers {
 public:
  // Vertices per side of the grid: 256 x 256 over the terrain square (156 m cells at the default 40 km).
  static constexpr int kResolution = core::kTerrainMeshResolution;

  // Rebuilds the mesh when `terrain` or `planet_radius_km` differ from the last build; true when it did.
  // Positions are stored as float km relative to the scene origin (the terrain spans at most 1000 km, so
  // float keeps about 0.03 m at 500 km); the vertex stage makes them camera-relative.
  bool Update(const core::Terrain& terrain, double planet_radius_km);
  // Draws the triangles with the caller's program and targets bound.
  void Draw() const;

  std::size_t index_count() const noexcept { return index_count_; }
  int builds() const noexcept { return builds_; }

 private:
  gl::Buffer vertices_;
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  std::size_t index_count_ = 0;
  int builds_ = 0;
  bool built_ = false;
  core::Terrain last_terrain_;
  double last_radius_km_ = 0.0;
};

}  // namespace sky::render
