// CDLOD selection, node grids and the morph; see terrain_lod.h.
#include "renderer/core/terrain_lod.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>
#include <utility>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

constexpr int kVerticesPerSide = kTerrainNodeCells + 1;
constexpr std::size_t kNodeVertices = static_cast<std::size_t>(kVerticesPerSide) * kVerticesPerSide;
// Nodes kept between builds: about 32 KB each. Past this, the nodes the last build did not use are dropped.
constexpr std::size_t kMaxCachedNodes = 1024;
constexpr std::size_t kMaxCachedBoxes = 65536;  // node boxes (the selection visits several per drawn node)

std::uint64_t NodeKey(int level, std::int64_t i, std::int64_t j) {
  return (static_cast<std::uint64_t>(level) << 58) | (static_cast<std::uint64_t>(i) << 29) |
         static_cast<std::uint64_t>(j);
}

std::size_t VertexIndex(int a, int b) { return static_cast<std::size_t>(b) * kVerticesPerSide + a; }

double NearestDistance(const glm::dvec3& point, const glm::dvec3& lo, const glm::dvec3& hi) {
  return glm::length(glm::clamp(point, lo, hi) - point);
}

}  // namespace

// Whether the box [lo, hi] lies wholly outside one plane of the view frustum: behind the near plane, or
// beyond the left, right, bottom or top side. A point at q = p - camera is inside when w = q.f >= near and
// |q.r| <= w |r|^2, |q.u| <= w |u|^2.
bool TerrainBoxOutsideFrustum(const TerrainView& view, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 r = view.right / glm::dot(view.right, view.right);
  const glm::dvec3 u = view.up / glm::dot(view.up, view.up);
  const std::pair<glm::dvec3, double> planes[] = {{view.forward, view.near_km},
                                                  {view.forward + r, 0.0},
                                                  {view.forward - r, 0.0},
                                                  {view.forward + u, 0.0},
                                                  {view.forward - u, 0.0}};
  for (const auto& [normal, offset] : planes) {
    // The box corner farthest along the normal: if even it is outside, the whole box is.
    const glm::dvec3 corner(normal.x >= 0.0 ? hi.x : lo.x, normal.y >= 0.0 ? hi.y : lo.y,
                            normal.z >= 0.0 ? hi.z : lo.z);
    if (glm::dot(normal, corner - view.position_km) - offset < 0.0) return true;
  }
  return false;
}

namespace {

// Whether a box's shadow can fall into the view: the box swept along -sun by the frame's shadow length
// (the bounding box of both ends) is not wholly outside the frustum.
bool ShadowMayReachView(const TerrainView& view, const TerrainShadowFrame& frame, const glm::dvec3& lo,
                        const glm::dvec3& hi) {
  const glm::dvec3 sweep = -frame.sun * frame.shadow_length_km;
  return !TerrainBoxOutsideFrustum(view, glm::min(lo, lo + sweep), glm::max(hi, hi + sweep));
}

}  // namespace

double TerrainFinestCellKm(const Terrain& terrain) {
  return std::max(terrain.feature_km / 256.0, terrain.max_height_km / 48.0);
}

double TerrainLod::range_km(int level) const {
  if (level >= top_level_ || level < 0) return std::numeric_limits<double>::infinity();
  return ranges_[static_cast<std::size_t>(level)];
}

void TerrainLod::ComputeRanges() {
  // kTerrainLodRange node sides, and far enough beyond the finer level's range that a coarser node's
  // vertices on a seam with the finer level are not morphing yet: a seam point lies within range(l-1) plus
  // the diagonal of a level l-1 node's box (its side twice horizontally, the hills and the sphere's drop
  // across it vertically, with a 20 % margin for boxes tilted around the planet), and the morph of level l
  // starts at kTerrainMorphStart x range(l).
  ranges_.assign(static_cast<std::size_t>(top_level_) + 1, std::numeric_limits<double>::infinity());
  double previous_reach = 0.0;
  for (int level = 0; level < top_level_; ++level) {
    const double side = kTerrainNodeCells * finest_cell_km_ * std::exp2(level);
    const double height = terrain_.max_height_km + side * side / (4.0 * radius_km_);
    const double diagonal = 1.2 * std::sqrt(2.0 * side * side + height * height);
    const double range = std::max(kTerrainLodRange * side, previous_reach / kTerrainMorphStart);
    ranges_[static_cast<std::size_t>(level)] = range;
    previous_reach = range + diagonal;
  }
}

double TerrainLod::Coordinate(std::int64_t finest_index) const {
  // Index 0 is the domain's low edge -16 L0 2^top; integer arithmetic first, so that a vertex shared by
  // two nodes or two levels gets the same coordinate to the bit.
  const std::int64_t offset = static_cast<std::int64_t>(kTerrainNodeCells) << top_level_;
  return static_cast<double>(finest_index - offset) * finest_cell_km_;
}

const TerrainLod::Box& TerrainLod::NodeBox(int level, std::int64_t i, std::int64_t j) {
  // A node's box depends on the terrain and the radius only: computed once, kept with the node grids.
  const auto [entry, inserted] = boxes_.try_emplace(NodeKey(level, i, j));
  if (inserted) entry->second = ComputeNodeBox(level, i, j);
  return entry->second;
}

TerrainLod::Box TerrainLod::ComputeNodeBox(int level, std::int64_t i, std::int64_t j) const {
  // The node's patch of the planet between radii R - sag and R + max_height, from a 9 x 9 sample of its
  // directions, widened by how far the sphere bulges between samples (S/8)^2 / 8R; sag covers the mesh's
  // chords below the sphere (a cell's diagonal, 2 L^2 / 8R).
  const std::int64_t cells = static_cast<std::int64_t>(kTerrainNodeCells) << level;
  const double side = static_cast<double>(cells) * finest_cell_km_;
  const double cell = side / kTerrainNodeCells;
  const double x0 = Coordinate(i * cells);
  const double z0 = Coordinate(j * cells);
  const double r = radius_km_;
  const double sag = 2.0 * cell * cell / (8.0 * r);
  const double bulge = (side / 8.0) * (side / 8.0) / (8.0 * r);
  const glm::dvec3 center = PlanetCenter(r);
  Box box{glm::dvec3(std::numeric_limits<double>::infinity()),
          glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (int b = 0; b <= 8; ++b) {
    for (int a = 0; a <= 8; ++a) {
      const glm::dvec3 d = SurfaceDirection(r, x0 + side * a / 8.0, z0 + side * b / 8.0);
      for (const double radius : {r - sag, r + terrain_.max_height_km}) {
        box.lo = glm::min(box.lo, center + radius * d);
        box.hi = glm::max(box.hi, center + radius * d);
      }
    }
  }
  box.lo -= glm::dvec3(bulge);
  box.hi += glm::dvec3(bulge);
  return box;
}

const TerrainLod::Node& TerrainLod::GetNode(int level, std::int64_t i, std::int64_t j) {
  Node& node = cache_[NodeKey(level, i, j)];
  node.used = build_;
  if (!node.fine.empty()) return node;
  ++nodes_built_;
  const std::int64_t step = std::int64_t{1} << level;  // the node's cell in finest cells
  const double cell = finest_cell_km_ * static_cast<double>(step);
  const double r = radius_km_;
  node.fine.resize(kNodeVertices);
  node.fine_normal.resize(kNodeVertices);
  node.coarse.resize(kNodeVertices);
  node.coarse_normal.resize(kNodeVertices);
  node.coordinates.resize(kNodeVertices);
  for (int b = 0; b < kVerticesPerSide; ++b) {
    for (int a = 0; a < kVerticesPerSide; ++a) {
      const std::size_t v = VertexIndex(a, b);
      const double x = Coordinate((i * kTerrainNodeCells + a) * step);
      const double z = Coordinate((j * kTerrainNodeCells + b) * step);
      node.coordinates[v] = {x, z};
      node.fine[v] = TerrainPoint(terrain_, r, x, z, cell);
      node.fine_normal[v] = TerrainNormal(terrain_, r, x, z, cell);
    }
  }
  if (level >= top_level_) {
    node.coarse = node.fine;
    node.coarse_normal = node.fine_normal;
    return node;
  }
  // The parent's grid: its vertices (this grid's even ones) at the parent's band limit; the others on the
  // parent's triangles, i.e. the midpoint of the parent edge they split: along x, along z, or for a
  // cell's centre the diagonal b-c (core::AppendTerrainCell's triangulation, which every level shares).
  for (int b = 0; b < kVerticesPerSide; b += 2) {
    for (int a = 0; a < kVerticesPerSide; a += 2) {
      const std::size_t v = VertexIndex(a, b);
      node.coarse[v] = TerrainPoint(terrain_, r, node.coordinates[v].x, node.coordinates[v].y, 2.0 * cell);
      node.coarse_normal[v] =
          TerrainNormal(terrain_, r, node.coordinates[v].x, node.coordinates[v].y, 2.0 * cell);
    }
  }
  const auto midpoint = [&](std::size_t v, std::size_t p, std::size_t q) {
    node.coarse[v] = 0.5 * (node.coarse[p] + node.coarse[q]);
    node.coarse_normal[v] = glm::normalize(node.coarse_normal[p] + node.coarse_normal[q]);
  };
  for (int b = 0; b < kVerticesPerSide; ++b) {
    for (int a = 0; a < kVerticesPerSide; ++a) {
      const bool odd_a = a % 2 == 1;
      const bool odd_b = b % 2 == 1;
      if (odd_a && !odd_b) midpoint(VertexIndex(a, b), VertexIndex(a - 1, b), VertexIndex(a + 1, b));
      if (!odd_a && odd_b) midpoint(VertexIndex(a, b), VertexIndex(a, b - 1), VertexIndex(a, b + 1));
      if (odd_a && odd_b) midpoint(VertexIndex(a, b), VertexIndex(a + 1, b - 1), VertexIndex(a - 1, b + 1));
    }
  }
  return node;
}

bool TerrainLod::Select(int level, std::int64_t i, std::int64_t j, const TerrainView& view) {
  // The node's square in terrain coordinates: wholly beyond the antipode's rim, it is nowhere.
  const std::int64_t cells = static_cast<std::int64_t>(kTerrainNodeCells) << level;
  const double x0 = Coordinate(i * cells);
  const double z0 = Coordinate(j * cells);
  const double side = static_cast<double>(cells) * finest_cell_km_;
  const double nearest_x = std::clamp(0.0, x0, x0 + side);
  const double nearest_z = std::clamp(0.0, z0, z0 + side);
  if (std::hypot(nearest_x, nearest_z) > kPi * radius_km_) return true;

  const Box& box = NodeBox(level, i, j);
  const double distance = NearestDistance(view.position_km, box.lo, box.hi);
  if (distance > range_km(level)) return false;  // the parent draws this area
  if (view.cull) {
    // Below the horizon: farther than a point at the hills' height can be and still show over the sphere.
    const double r = radius_km_;
    const double camera_radius = glm::length(view.position_km - PlanetCenter(r));
    const double top = r + terrain_.max_height_km;
    const double horizon = SafeSqrt(camera_radius * camera_radius - r * r) + SafeSqrt(top * top - r * r);
    const bool hidden = distance > horizon || TerrainBoxOutsideFrustum(view, box.lo, box.hi);
    const bool caster = hidden && view.casters && ShadowMayReachView(view, *view.casters, box.lo, box.hi) &&
                        BoxCastsIntoShadowFrame(*view.casters, view.position_km, box.lo, box.hi);
    if (hidden && !caster) {
      return true;
    }
  }
  if (level == 0 || distance > range_km(level - 1)) {
    Append(level, i, j, 0xF, view);
    return true;
  }
  unsigned quadrants = 0;
  for (unsigned q = 0; q < 4; ++q) {
    if (!Select(level - 1, 2 * i + (q & 1u), 2 * j + (q >> 1u), view)) quadrants |= 1u << q;
  }
  if (quadrants != 0) Append(level, i, j, quadrants, view);
  return true;
}

void TerrainLod::Append(int level, std::int64_t i, std::int64_t j, unsigned quadrants,
                        const TerrainView& view) {
  const Node& node = GetNode(level, i, j);
  const std::int64_t cells = static_cast<std::int64_t>(kTerrainNodeCells) << level;
  regions_.push_back({level,
                      {Coordinate(i * cells), Coordinate(j * cells)},
                      static_cast<double>(cells) * finest_cell_km_,
                      quadrants});
  // The morph factor of each vertex from its distance to where the parent puts it: 0 inside
  // kTerrainMorphStart of the level's range, 1 at the range's end, where the parent level takes over.
  const double end = range_km(level);
  const double start = kTerrainMorphStart * end;
  const auto first_vertex = static_cast<std::uint32_t>(mesh_.positions.size());
  TerrainMesh::Group group{mesh_.indices.size(), 0, glm::dvec3(std::numeric_limits<double>::infinity()),
                           glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (std::size_t v = 0; v < kNodeVertices; ++v) {
    const double k =
        std::isfinite(end)
            ? std::clamp((glm::length(node.coarse[v] - view.position_km) - start) / (end - start), 0.0, 1.0)
            : 0.0;
    const glm::dvec3 position = (1.0 - k) * node.fine[v] + k * node.coarse[v];
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(glm::normalize((1.0 - k) * node.fine_normal[v] + k * node.coarse_normal[v]));
    coordinates_.push_back(node.coordinates[v]);
  }
  constexpr int kHalf = kTerrainNodeCells / 2;
  for (unsigned q = 0; q < 4; ++q) {
    if ((quadrants & (1u << q)) == 0) continue;
    const int a0 = (q & 1u) ? kHalf : 0;
    const int b0 = (q >> 1u) ? kHalf : 0;
    for (int b = b0; b < b0 + kHalf; ++b) {
      for (int a = a0; a < a0 + kHalf; ++a) {
        const std::uint32_t p = first_vertex + static_cast<std::uint32_t>(VertexIndex(a, b));
        AppendTerrainCell(mesh_, group, p, p + 1, p + kVerticesPerSide, p + kVerticesPerSide + 1);
      }
    }
  }
  group.index_count = mesh_.indices.size() - group.first_index;
  mesh_.groups.push_back(group);
}

const TerrainMesh& TerrainLod::Build(const Terrain& terrain, double planet_radius_km,
                                     const TerrainView& view) {
  if (!configured_ || !(terrain == terrain_) || planet_radius_km != radius_km_) {
    cache_.clear();
    boxes_.clear();
    terrain_ = terrain;
    radius_km_ = planet_radius_km;
    finest_cell_km_ = TerrainFinestCellKm(terrain);
    // The top level's four nodes cover [-S, S]^2 with S >= pi R: the whole planet.
    // (At most 26 levels: node indices stay within NodeKey's 29 bits.)
    top_level_ = 0;
    while (kTerrainNodeCells * finest_cell_km_ * std::exp2(top_level_) < kPi * planet_radius_km &&
           top_level_ < 26) {
      ++top_level_;
    }
    ComputeRanges();
    configured_ = true;
  }
  ++build_;
  // Cleared, not reassigned: the vectors keep their capacity from the last build (a moving camera rebuilds
  // every frame, and growing ~3 MB of vectors from empty each time was most of a build).
  mesh_.positions.clear();
  mesh_.normals.clear();
  mesh_.indices.clear();
  mesh_.groups.clear();
  regions_.clear();
  coordinates_.clear();
  if (!(finest_cell_km_ > 0.0) || !(planet_radius_km > 0.0)) return mesh_;
  for (std::int64_t j = 0; j < 2; ++j) {
    for (std::int64_t i = 0; i < 2; ++i) Select(top_level_, i, j, view);
  }
  if (cache_.size() > kMaxCachedNodes) {
    std::erase_if(cache_, [&](const auto& entry) { return entry.second.used != build_; });
  }
  if (boxes_.size() > kMaxCachedBoxes) boxes_.clear();  // 48 bytes each; rebuilt as nodes are visited
  return mesh_;
}

}  // namespace sky::core
