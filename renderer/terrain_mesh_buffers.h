// TerrainMeshBuffers: the terrain's level-of-detail mesh (core::TerrainLod) for the current camera in a
// vertex and an index buffer with its vertex array, rebuilt when the camera, the terrain or the planet
// radius change (an unchanged frame reuses it).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "renderer/core/scene.h"
#include "renderer/core/terrain_lod.h"
#include "renderer/gl/buffer.h"
#include "renderer/gl/vertex_array.h"
#include "renderer/sky_params.h"

namespace sky::render {

// The view the terrain is built for: the camera RenderedCameraKm places (in double), with the forward and
// the scaled right and up of `params` (made from `scene`) that the shaders project with, the near plane at
// kNearDepthKm; `cull` false keeps every node; `casters`: also every node that can shadow that frame's map.
core::TerrainView TerrainViewOf(const core::Scene& scene, const SkyParams& params, bool cull,
                                const std::optional<core::TerrainShadowFrame>& casters = std::nullopt);

class TerrainMeshBuffers {
 public:
  // Rebuilds the mesh when `terrain`, `planet_radius_km` or `view` differ from the last build; true when it
  // did. Positions are uploaded as float km relative to the camera (exact to float's precision at every
  // distance: a vertex shared by two nodes or levels is the same double, so the same float).
  bool Update(const core::Terrain& terrain, double planet_radius_km, const core::TerrainView& view);

  // Draws the mesh with the caller's program and targets bound; returns the number of triangles drawn.
  std::size_t Draw() const;
  // Draws only the mesh's groups (core::TerrainMesh::Group, one per level-of-detail region) that `keep`
  // accepts, consecutive ones in one call; returns the number of triangles drawn.
  std::size_t DrawGroups(const std::function<bool(const core::TerrainMesh::Group&)>& keep) const;
  // The same, nearest group first (by the distance from the camera the mesh was built for to the group's
  // box, ordered once per build): the depth test then rejects most hidden fragments before they are shaded.
  std::size_t DrawGroupsNearestFirst(const std::function<bool(const core::TerrainMesh::Group&)>& keep) const;

  // The mesh as last built (scene coordinates, double): what the oracle ray-traces.
  const core::TerrainMesh& mesh() const noexcept { return lod_.mesh(); }
  const core::TerrainLod& lod() const noexcept { return lod_; }
  int builds() const noexcept { return builds_; }

 private:
  core::TerrainLod lod_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  std::size_t index_count_ = 0;
  std::vector<float> interleaved_;           // the upload's staging: position, normal (float)
  std::vector<std::size_t> nearest_first_;  // indices into mesh().groups
  int builds_ = 0;
  bool built_ = false;
  core::Terrain last_terrain_;
  double last_radius_km_ = 0.0;
  core::TerrainView last_view_;
};

}  // namespace sky::render
