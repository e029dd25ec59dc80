// TerrainMeshBuffers: interleaved float position + normal vertices, 32-bit indices, two attributes.
#include "renderer/terrain_mesh_buffers.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <span>
#include <vector>

namespace sky::render {

core::TerrainView TerrainViewOf(const core::Scene& scene, const SkyParams& params, bool cull,
                                const std::optional<core::TerrainShadowFrame>& casters) {
  core::TerrainView view;
  view.position_km = RenderedCameraKm(scene);  // the block holds it in float
  view.forward = glm::dvec3(params.camera_forward);
  view.right = glm::dvec3(params.camera_right);
  view.up = glm::dvec3(params.camera_up);
  view.near_km = kNearDepthKm;
  view.cull = cull;
  view.casters = casters;
  return view;
}

bool TerrainMeshBuffers::Update(const core::Terrain& terrain, double planet_radius_km,
                                const core::TerrainView& view) {
  if (built_ && terrain == last_terrain_ && planet_radius_km == last_radius_km_ && view == last_view_)
    return false;
  const core::TerrainMesh& mesh = lod_.Build(terrain, planet_radius_km, view);
  std::vector<float>& interleaved = interleaved_;  // keeps its capacity between builds
  interleaved.clear();
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3 relative = mesh.positions[i] - view.position_km;
    for (int c = 0; c < 3; ++c) interleaved.push_back(static_cast<float>(relative[c]));
    for (int c = 0; c < 3; ++c) interleaved.push_back(static_cast<float>(mesh.normals[i][c]));
  }
  if (!vertex_array_) {
    vertex_array_ = gl::VertexArray::Create("terrain");
    vertices_ = gl::Buffer::Create("terrain vertices");
    indices_ = gl::Buffer::Create("terrain indices");
  }
  vertex_array_.Bind();
  vertices_.Bind(GL_ARRAY_BUFFER);
  vertices_.SetData(std::as_bytes(std::span<const float>(interleaved)), GL_STREAM_DRAW);
  indices_.Bind(GL_ELEMENT_ARRAY_BUFFER);  // recorded in the vertex array
  indices_.SetData(std::as_bytes(std::span<const std::uint32_t>(mesh.indices)), GL_STREAM_DRAW);
  constexpr GLsizei kStride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  index_count_ = mesh.indices.size();
  std::vector<double> distance(mesh.groups.size());
  nearest_first_.resize(mesh.groups.size());
  for (std::size_t g = 0; g < mesh.groups.size(); ++g) {
    const core::TerrainMesh::Group& group = mesh.groups[g];
    distance[g] = glm::length(glm::clamp(view.position_km, group.lo, group.hi) - view.position_km);
    nearest_first_[g] = g;
  }
  std::sort(nearest_first_.begin(), nearest_first_.end(),
            [&distance](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  last_terrain_ = terrain;
  last_radius_km_ = planet_radius_km;
  last_view_ = view;
  built_ = true;
  ++builds_;
  return true;
}

std::size_t TerrainMeshBuffers::Draw() const {
  if (index_count_ == 0) return 0;
  vertex_array_.Bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  return index_count_ / 3;
}

std::size_t TerrainMeshBuffers::DrawGroups(const std::function<bool(const core::TerrainMesh::Group&)>& keep) const {
  if (index_count_ == 0) return 0;
  vertex_array_.Bind();
  std::size_t drawn = 0;
  std::size_t run_first = 0;
  std::size_t run_count = 0;
  const auto flush = [&] {
    if (run_count == 0) return;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(run_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(run_first * sizeof(std::uint32_t)));
    drawn += run_count / 3;
    run_count = 0;
  };
  for (const core::TerrainMesh::Group& group : lod_.mesh().groups) {
    if (!keep(group)) {
      flush();
      continue;
    }
    if (run_count > 0 && run_first + run_count != group.first_index) flush();
    if (run_count == 0) run_first = group.first_index;
    run_count += group.index_count;
  }
  flush();
  glBindVertexArray(0);
  return drawn;
}

std::size_t TerrainMeshBuffers::DrawGroupsNearestFirst(
    const std::function<bool(const core::TerrainMesh::Group&)>& keep) const {
  if (index_count_ == 0) return 0;
  vertex_array_.Bind();
  std::size_t drawn = 0;
  for (const std::size_t g : nearest_first_) {
    const core::TerrainMesh::Group& group = lod_.mesh().groups[g];
    if (!keep(group)) continue;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(group.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(group.first_index * sizeof(std::uint32_t)));
    drawn += group.index_count / 3;
  }
  glBindVertexArray(0);
  return drawn;
}

}  // namespace sky::render
