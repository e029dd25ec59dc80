// The terrain's level-of-detail mesh around a camera: continuous distance-dependent level of detail
// (CDLOD, Strugar 2009) over a quadtree of the planet's terrain coordinates (renderer/core/terrain.h),
// so the terrain reaches the horizon from 1 m above the ground to orbit. GL-free: the renderer draws the
// mesh this builds, and the terrain oracle ray-traces the very same triangles. Why CDLOD rather than
// geometry clipmaps, the ranges and the morph: docs/conventions.md, "Terrain".
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <unordered_map>
#include <vector>

#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"
#include "renderer/core/terrain_shadow.h"

namespace sky::core {

// What the mesh is built for: a perspective camera as the renderer projects it. A point at q = p - position
// lands at ndc (dot(q, right) / |right|^2, dot(q, up) / |up|^2) / dot(q, forward) (right and up scaled by
// the field of view, as in SkyParams).
struct TerrainView {
  glm::dvec3 position_km{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};
  glm::dvec3 right{1.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double near_km = 0.001;
  bool cull = true;  // leave out the nodes wholly outside the view or below the horizon
  // With cull: keep too the nodes out of view that can cast a shadow into this frame's map
  // (BoxCastsIntoShadowFrame) and into the view (the node's box swept away from the sun by the frame's
  // shadow length meets the frustum), so that the mesh holds every caster of the shadows seen.
  std::optional<TerrainShadowFrame> casters;
  bool operator==(const TerrainView&) const = default;
};

// Whether the box [lo, hi] (scene coordinates, km) lies wholly outside the view's frustum (behind its near
// plane or beyond a side): the terrain pass skips such groups of a mesh built with casters.
bool TerrainBoxOutsideFrustum(const TerrainView& view, const glm::dvec3& lo, const glm::dvec3& hi);

// Each node is a grid of 16 x 16 cells; level l's nodes have side 16 L0 2^l (L0 the finest cell).
inline constexpr int kTerrainNodeCells = 16;
// A node of level l is drawn where its box comes within kTerrainLodRange node sides of the camera (more at
// the finest levels of tall terrain, where the seams need it: TerrainLod::range_km), and its vertices
// morph into level l + 1's grid over the last (1 - kTerrainMorphStart) of that range.
inline constexpr double kTerrainLodRange = 4.0;
inline constexpr double kTerrainMorphStart = 0.8;

// The finest cell (km): 1/256 of the feature size (8 cells per wavelength of the finest octave: near hills'
// silhouettes within 0.7 pixel of the full-detail surface at 1280 x 720), and no less than 1/48 of the
// highest hill (which would otherwise stretch the finest levels' ranges).
double TerrainFinestCellKm(const Terrain& terrain);

// A drawn piece of the quadtree: a node and which of its quadrants (bit 0: low x low z, 1: high x low z,
// 2: low x high z, 3: high x high z) are drawn at its level.
struct TerrainLodRegion {
  int level = 0;
  glm::dvec2 lo{0.0};  // the node's low corner, terrain coordinates (km)
  double side_km = 0.0;
  unsigned quadrants = 0xF;
};

class TerrainLod {
 public:
  // Selects the nodes for `view` and assembles their morphed triangles (scene coordinates, km, double):
  // one mesh group per region, in the order of regions(). Nodes' vertices are cached between calls.
  const TerrainMesh& Build(const Terrain& terrain, double planet_radius_km, const TerrainView& view);

  const TerrainMesh& mesh() const noexcept { return mesh_; }
  const std::vector<TerrainLodRegion>& regions() const noexcept { return regions_; }
  // The terrain coordinates of each vertex of mesh().
  const std::vector<glm::dvec2>& coordinates() const noexcept { return coordinates_; }
  int top_level() const noexcept { return top_level_; }
  double range_km(int level) const;  // where level `level` ends (infinite for the top level)
  std::size_t nodes_built() const noexcept { return nodes_built_; }  // cache misses since construction

 private:
  struct Node {
    std::vector<glm::dvec3> fine;  // the node's grid at its own level's band limit
    std::vector<glm::dvec3> fine_normal;
    std::vector<glm::dvec3> coarse;  // where the parent level's grid puts each vertex
    std::vector<glm::dvec3> coarse_normal;
    std::vector<glm::dvec2> coordinates;
    std::uint64_t used = 0;
  };
  struct Box {
    glm::dvec3 lo;
    glm::dvec3 hi;
  };
  bool Select(int level, std::int64_t i, std::int64_t j, const TerrainView& view);
  const Box& NodeBox(int level, std::int64_t i, std::int64_t j);  // cached ComputeNodeBox
  Box ComputeNodeBox(int level, std::int64_t i, std::int64_t j) const;
  const Node& GetNode(int level, std::int64_t i, std::int64_t j);
  void Append(int level, std::int64_t i, std::int64_t j, unsigned quadrants, const TerrainView& view);
  double Coordinate(std::int64_t finest_index) const;
  void ComputeRanges();

  Terrain terrain_;
  double radius_km_ = 0.0;
  double finest_cell_km_ = 0.0;
  int top_level_ = 0;
  std::vector<double> ranges_;  // per level below the top
  bool configured_ = false;
  std::unordered_map<std::uint64_t, Node> cache_;
  std::unordered_map<std::uint64_t, Box> boxes_;
  std::uint64_t build_ = 0;
  std::size_t nodes_built_ = 0;
  TerrainMesh mesh_;
  std::vector<TerrainLodRegion> regions_;
  std::vector<glm::dvec2> coordinates_;
};

}  // namespace sky::core
