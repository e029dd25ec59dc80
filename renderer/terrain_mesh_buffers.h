// TerrainMeshBuffers: the terrain grid (core::BuildTerrainMesh) in a vertex and an index buffer with
// its vertex array, rebuilt only when the terrain or the planet radius change, its triangles grouped in
// square chunks with bounding boxes so a draw skips the chunks outside the camera's view.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"
#include "renderer/gl/buffer.h"
#include "renderer/gl/vertex_array.h"
#include "renderer/sky_params.h"

namespace sky::render {

class TerrainMeshBuffers {
 public:
  // Vertices per side of the grid: 256 x 256 over the terrain square (156 m cells at the default 40 km).
  static constexpr int kResolution = core::kTerrainMeshResolution;

  // Rebuilds the mesh when `terrain` or `planet_radius_km` differ from the last build; true when it did.
  // Positions are stored as float km relative to the scene origin (the terrain spans at most 1000 km, so
  // float keeps about 0.03 m at 500 km); the vertex stage makes them camera-relative.
  bool Update(const core::Terrain& terrain, double planet_radius_km);
  // Cells per chunk side: 255 x 255 cells in 16 x 16 chunks (the last row and column of chunks 15 cells).
  static constexpr int kChunkCells = 16;

  // Draws the triangles of every chunk whose bounding box is not wholly outside the view of `params`
  // (a perspective camera: its position, forward and scaled right and up, the near plane at
  // kNearDepthKm), or of every chunk with cull false, with the caller's program and targets bound.
  // Returns the number of triangles drawn.
  std::size_t Draw(const SkyParams& params, bool cull = true) const;

  std::size_t index_count() const noexcept { return index_count_; }
  std::size_t chunk_count() const noexcept { return chunks_.size(); }
  int builds() const noexcept { return builds_; }

 private:
  gl::Buffer vertices_;
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  struct Chunk {
    std::size_t first_index;  // into the index buffer
    std::size_t index_count;
    glm::dvec3 lo;  // bounding box, km, scene coordinates
    glm::dvec3 hi;
  };
  std::vector<Chunk> chunks_;
  std::size_t index_count_ = 0;
  int builds_ = 0;
  bool built_ = false;
  core::Terrain last_terrain_;
  double last_radius_km_ = 0.0;
};

}  // namespace sky::render
