// TerrainMeshBuffers: interleaved float position + normal vertices, 32-bit indices, two attributes.
#include "renderer/terrain_mesh_buffers.h"

#include <algorithm>
#include <span>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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
  // The mesh's triangles regrouped chunk by chunk (the same triangles, wound as core::BuildTerrainMesh
  // winds them: two per cell, six indices a cell in row order).
  const int n = mesh.resolution;
  const int cells = n - 1;
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.indices.size());
  chunks_.clear();
  for (int cj = 0; cj < cells; cj += kChunkCells) {
    for (int ci = 0; ci < cells; ci += kChunkCells) {
      Chunk chunk{indices.size(), 0, glm::dvec3(1e300), glm::dvec3(-1e300)};
      for (int j = cj; j < std::min(cj + kChunkCells, cells); ++j) {
        for (int i = ci; i < std::min(ci + kChunkCells, cells); ++i) {
          const std::size_t cell = (static_cast<std::size_t>(j) * cells + static_cast<std::size_t>(i)) * 6;
          for (std::size_t k = 0; k < 6; ++k) {
            const std::uint32_t index = mesh.indices[cell + k];
            indices.push_back(index);
            chunk.lo = glm::min(chunk.lo, mesh.positions[index]);
            chunk.hi = glm::max(chunk.hi, mesh.positions[index]);
          }
        }
      }
      chunk.index_count = indices.size() - chunk.first_index;
      chunks_.push_back(chunk);
    }
  }
  indices_.Bind(GL_ELEMENT_ARRAY_BUFFER);  // recorded in the vertex array
  indices_.SetData(std::as_bytes(std::span<const std::uint32_t>(indices)), GL_STATIC_DRAW);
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

namespace {

// Whether the box [lo, hi] lies wholly outside one plane of the view frustum of `params`: behind the near
// plane, or beyond the left, right, bottom or top side. A point p at relative position q = p - camera is
// inside when w = q.f >= near and |q.r| <= w |r|^2, |q.u| <= w |u|^2 (r, u the scaled right and up), as the
// terrain's vertex stage projects it.
bool OutsideFrustum(const SkyParams& params, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 camera(params.camera_position_km);
  const glm::dvec3 forward(params.camera_forward);
  const glm::dvec3 right(params.camera_right);
  const glm::dvec3 up(params.camera_up);
  const glm::dvec3 r = right / glm::dot(right, right);
  const glm::dvec3 u = up / glm::dot(up, up);
  // Each plane as (normal, offset): inside where dot(normal, q) - offset >= 0.
  const std::pair<glm::dvec3, double> planes[] = {
      {forward, kNearDepthKm}, {forward + r, 0.0}, {forward - r, 0.0}, {forward + u, 0.0}, {forward - u, 0.0}};
  for (const auto& [normal, offset] : planes) {
    // The box corner farthest along the normal: if even it is outside, the whole box is.
    const glm::dvec3 corner(normal.x >= 0.0 ? hi.x : lo.x, normal.y >= 0.0 ? hi.y : lo.y,
                            normal.z >= 0.0 ? hi.z : lo.z);
    if (glm::dot(normal, corner - camera) - offset < 0.0) return true;
  }
  return false;
}

}  // namespace

std::size_t TerrainMeshBuffers::Draw(const SkyParams& params, bool cull) const {
  if (index_count_ == 0) return 0;
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  std::size_t drawn = 0;
  for (const Chunk& chunk : chunks_) {
    if (cull && OutsideFrustum(params, chunk.lo, chunk.hi)) continue;
    counts.push_back(static_cast<GLsizei>(chunk.index_count));
    offsets.push_back(reinterpret_cast<const void*>(chunk.first_index * sizeof(std::uint32_t)));
    drawn += chunk.index_count / 3;
  }
  if (counts.empty()) return 0;
  vertex_array_.Bind();
  glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                      static_cast<GLsizei>(counts.size()));
  glBindVertexArray(0);
  return drawn;
}

}  // namespace sky::render
