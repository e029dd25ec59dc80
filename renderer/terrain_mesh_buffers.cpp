// TerrainMeshBuffers: interleaved float position + normal vertices, 32-bit indices, two attributes.
#include "renderer/terrain_mesh_buffers.h"

#include <span>
#include <vector>

#include "renderer/core/terrain.h"

namespace sky::render {

bool TerrainMeshBuffers::Update(const core::Terrain& terrain, double planet_radius_km) {
  if (built_ && terrain == last_terrain_ && planet_radius_km == last_radius_km_) return false;
  const core::TerrainMesh mesh = core::BuildTerrainMesh(terrain, planet_radius_km, kResolution);
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) interleaved.push_back(static_cast<float>(mesh.positions[i][c]));
    for (int c = 0; c < 3; ++c) interleaved.push_back(static_cast<float>(mesh.normals[i][c]));
  }
  if (!vertex_array_) {
    vertex_array_ = gl::VertexArray::Create("terrain");
    vertices_ = gl::Buffer::Create("terrain vertices");
    indices_ = gl::Buffer::Create("terrain indices");
  }
  vertex_array_.Bind();
  vertices_.Bind(GL_ARRAY_BUFFER);
  vertices_.SetData(std::as_bytes(std::span<const float>(interleaved)), GL_STATIC_DRAW);
  indices_.Bind(GL_ELEMENT_ARRAY_BUFFER);  // recorded in the vertex array
  indices_.SetData(std::as_bytes(std::span<const std::uint32_t>(mesh.indices)), GL_STATIC_DRAW);
  constexpr GLsizei kStride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  index_count_ = mesh.indices.size();
  last_terrain_ = terrain;
  last_radius_km_ = planet_radius_km;
  built_ = true;
  ++builds_;
  return true;
}

void TerrainMeshBuffers::Draw() const {
  if (index_count_ == 0) return;
  vertex_array_.Bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace sky::render
