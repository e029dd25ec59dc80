// The terrain's level-of-detail mesh (renderer/core/terrain_lod.h): neighbouring pieces meet without
// cracks at every level step, the pieces tile the planet once, the finest level is under the camera and
// the mesh stays bounded from 10 m to orbit, and the surface moves continuously as the camera does (the
// morph: no popping where a level hands over to the next).
#include "renderer/core/terrain_lod.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <random>
#include <vector>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

constexpr double kEarthKm = 6360.0;

// A 60-degree, 16:9 perspective view from `position` (as the renderer builds it from a camera).
TerrainView View(const glm::dvec3& position, double yaw_deg, double pitch_deg, bool cull = true) {
  TerrainView view;
  view.position_km = position;
  view.forward = DirectionFromAngles(pitch_deg, yaw_deg);
  const glm::dvec3 right = DirectionFromAngles(0.0, yaw_deg + 90.0);
  const double tan_half = std::tan(Radians(30.0));
  view.right = right * (tan_half * 16.0 / 9.0);
  view.up = glm::cross(right, view.forward) * tan_half;
  view.cull = cull;
  return view;
}

// A drawn quadrant: its level, its square (terrain coordinates) and where its 9 x 9 vertices are.
struct Piece {
  int level;
  double x0, z0, side;
  std::size_t node_first_vertex;
  int a0, b0;  // the quadrant's first vertex in the node's 17 x 17 grid
};

std::vector<Piece> Pieces(const TerrainLod& lod) {
  std::vector<Piece> pieces;
  for (std::size_t r = 0; r < lod.regions().size(); ++r) {
    const TerrainLodRegion& region = lod.regions()[r];
    const double half = 0.5 * region.side_km;
    for (unsigned q = 0; q < 4; ++q) {
      if ((region.quadrants & (1u << q)) == 0) continue;
      const int a0 = (q & 1u) ? 8 : 0;
      const int b0 = (q >> 1u) ? 8 : 0;
      pieces.push_back({region.level, region.lo.x + (a0 ? half : 0.0), region.lo.y + (b0 ? half : 0.0), half,
                        r * 17 * 17, a0, b0});
    }
  }
  return pieces;
}

// The 9 vertices of one side of a piece (0: low x, 1: high x, 2: low z, 3: high z), in order along it.
std::vector<std::size_t> SideVertices(const Piece& p, int side) {
  std::vector<std::size_t> out;
  for (int k = 0; k <= 8; ++k) {
    const int a = side == 0 ? p.a0 : side == 1 ? p.a0 + 8 : p.a0 + k;
    const int b = side == 2 ? p.b0 : side == 3 ? p.b0 + 8 : p.b0 + k;
    out.push_back(p.node_first_vertex + static_cast<std::size_t>(b) * 17 + static_cast<std::size_t>(a));
  }
  return out;
}

double DistanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

struct SeamCheck {
  int same_level_pairs = 0;
  int level_step_pairs = 0;
  int max_level_step = 0;
  double worst_gap_km = 0.0;
};

// Every pair of pieces sharing a stretch of side: each vertex of the finer one on that stretch lies on the
// coarser one's side (the segment between its two vertices around it), in 3D.
SeamCheck CheckSeams(const TerrainLod& lod) {
  const std::vector<Piece> pieces = Pieces(lod);
  const TerrainMesh& mesh = lod.mesh();
  const std::vector<glm::dvec2>& coords = lod.coordinates();
  SeamCheck check;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = 0; j < pieces.size(); ++j) {
      if (i == j) continue;
      const Piece& fine = pieces[i];
      const Piece& coarse = pieces[j];
      if (fine.side > coarse.side) continue;
      if (fine.side == coarse.side && i > j) continue;
      for (int axis = 0; axis < 2; ++axis) {  // 0: sides at constant x, 1: at constant z
        const double f0 = axis == 0 ? fine.x0 : fine.z0, c0 = axis == 0 ? coarse.x0 : coarse.z0;
        const double fa = axis == 0 ? fine.z0 : fine.x0, ca = axis == 0 ? coarse.z0 : coarse.x0;
        int fine_side = -1, coarse_side = -1;
        if (f0 + fine.side == c0) fine_side = 2 * axis + 1, coarse_side = 2 * axis;
        if (c0 + coarse.side == f0) fine_side = 2 * axis, coarse_side = 2 * axis + 1;
        if (fine_side < 0) continue;
        const double lo = std::max(fa, ca), hi = std::min(fa + fine.side, ca + coarse.side);
        if (!(hi > lo)) continue;
        if (fine.level == coarse.level)
          ++check.same_level_pairs;
        else
          ++check.level_step_pairs;
        check.max_level_step = std::max(check.max_level_step, coarse.level - fine.level);
        const std::vector<std::size_t> along_coarse = SideVertices(coarse, coarse_side);
        const auto coordinate = [&](std::size_t v) { return axis == 0 ? coords[v].y : coords[v].x; };
        for (const std::size_t v : SideVertices(fine, fine_side)) {
          const double u = coordinate(v);
          if (u < lo || u > hi) continue;
          for (std::size_t k = 0; k + 1 < along_coarse.size(); ++k) {
            if (u < coordinate(along_coarse[k]) || u > coordinate(along_coarse[k + 1])) continue;
            const double gap = DistanceToSegment(mesh.positions[v], mesh.positions[along_coarse[k]],
                                                 mesh.positions[along_coarse[k + 1]]);
            check.worst_gap_km = std::max(check.worst_gap_km, gap);
            break;
          }
        }
      }
    }
  }
  return check;
}

struct Camera {
  glm::dvec3 position;
  double yaw, pitch;
};

const Camera kCameras[] = {{{0.0, 0.01, 0.0}, 40.0, -5.0},  {{3.7, 2.0, -1.1}, 10.0, -20.0},
                           {{0.0, 6.0, 0.0}, 40.0, -20.0},  {{-250.0, 30.0, 90.0}, 200.0, -20.0},
                           {{0.0, 400.0, 0.0}, 0.0, -18.0}, {{1234.5, 0.8, -777.0}, 300.0, 0.0}};

TEST(TerrainLod, NeighboursMeetWithoutCracks) {
  for (const bool cull : {true, false}) {
    for (const Camera& camera : kCameras) {
      Terrain terrain;
      terrain.max_height_km = 2.0;
      TerrainLod lod;
      lod.Build(terrain, kEarthKm, View(camera.position, camera.yaw, camera.pitch, cull));
      const SeamCheck check = CheckSeams(lod);
      std::printf(
          "camera %.2f km up%s: %zu regions, %zu triangles; seams: %d same-level, %d level steps "
          "(largest %d), worst gap %.2g km\n",
          camera.position.y, cull ? "" : " (no culling)", lod.regions().size(), lod.mesh().triangle_count(),
          check.same_level_pairs, check.level_step_pairs, check.max_level_step, check.worst_gap_km);
      EXPECT_GT(check.level_step_pairs, 0);
      EXPECT_LE(check.max_level_step, 1);
      EXPECT_LT(check.worst_gap_km, 1e-7);  // 0.1 mm: rounding of ~6000 km coordinates
    }
  }
}

// Without culling, every point of the planet's coordinate disk lies in exactly one piece.
TEST(TerrainLod, PiecesTileThePlanetOnce) {
  const Terrain terrain;
  TerrainLod lod;
  lod.Build(terrain, kEarthKm, View({0.0, 1.5, 0.0}, 40.0, 5.0, false));
  const std::vector<Piece> pieces = Pieces(lod);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int tested = 0;
  for (int k = 0; k < 20000 && tested < 4000; ++k) {
    // Points near the camera and far, over the whole disk.
    const double scale = k % 2 == 0 ? 10.0 : 0.99 * kPi * kEarthKm;
    const double x = scale * unit(rng), z = scale * unit(rng);
    if (std::hypot(x, z) > 0.99 * kPi * kEarthKm) continue;
    ++tested;
    int containing = 0;
    for (const Piece& p : pieces)
      containing += x >= p.x0 && x < p.x0 + p.side && z >= p.z0 && z < p.z0 + p.side;
    ASSERT_EQ(containing, 1) << x << ", " << z;
  }
  EXPECT_EQ(tested, 4000);
}

// The finest level is under a camera near the ground, none of it under one in orbit; the mesh stays
// bounded at every altitude.
TEST(TerrainLod, DetailFollowsTheCamerasDistance) {
  const Terrain terrain;
  for (const Camera& camera : kCameras) {
    TerrainLod lod;
    lod.Build(terrain, kEarthKm, View(camera.position, camera.yaw, camera.pitch));
    const glm::dvec2 below = SurfaceCoordinates(kEarthKm, camera.position);
    int level_below = -1;
    int coarsest = 0;
    for (const Piece& p : Pieces(lod)) {
      coarsest = std::max(coarsest, p.level);
      if (below.x >= p.x0 && below.x < p.x0 + p.side && below.y >= p.z0 && below.y < p.z0 + p.side)
        level_below = p.level;
    }
    std::printf("camera %.2f km up: level below %d, coarsest %d of %d, %zu triangles\n", camera.position.y,
                level_below, coarsest, lod.top_level(), lod.mesh().triangle_count());
    EXPECT_LT(lod.mesh().triangle_count(), 150000u);
    EXPECT_GT(lod.mesh().triangle_count(), 0u);
    if (camera.position.y < 3.0 && camera.pitch < 0.0) {
      EXPECT_EQ(level_below, 0);  // (looking down: the ground below is in view)
    }
    if (camera.position.y > 300.0) {
      // The nearest ground is 400 km away: no level in use ends before it.
      int finest = 99;
      for (const Piece& p : Pieces(lod)) finest = std::min(finest, p.level);
      EXPECT_GT(lod.range_km(finest), 400.0 - terrain.max_height_km);
    }
  }
}

// The camera flies 1 km at 0.5 km in 5 m steps; vertical probes 2-6 km ahead, across the ring where the
// finest level hands over to the next, see the surface move by at most 0.3 m per step, though it moves
// by metres over the flight (the morph at work; without it a hand-over jumps by the finer octaves, tens
// of metres).
TEST(TerrainLod, SurfaceMovesContinuouslyWithTheCamera) {
  Terrain terrain;
  terrain.max_height_km = 2.0;
  const double r = kEarthKm;
  std::vector<glm::dvec2> probes;
  for (double x = 2.0; x <= 6.0; x += 0.25) {
    for (const double z : {-0.7, 0.13, 0.9}) probes.push_back({x, z});
  }
  TerrainLod lod;
  std::vector<double> previous(probes.size(), std::nan(""));
  std::vector<double> first(probes.size(), std::nan(""));
  double worst_step = 0.0;
  double largest_total = 0.0;
  for (int step = 0; step <= 200; ++step) {
    const glm::dvec3 camera{0.005 * step, 0.5 + TerrainHeight(terrain, 0.005 * step, 0.0), 0.0};
    lod.Build(terrain, r, View(camera, 90.0, -10.0));
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const glm::dvec3 up = SurfaceDirection(r, probes[k].x, probes[k].y);
      const glm::dvec3 top = PlanetCenter(r) + (r + 3.0) * up;
      const std::optional<TerrainHit> hit = IntersectTerrainMesh(lod.mesh(), top, -up);
      ASSERT_TRUE(hit.has_value()) << "probe " << k << " step " << step;
      const double height = 3.0 - hit->distance_km;
      if (step > 0) worst_step = std::max(worst_step, std::abs(height - previous[k]));
      if (step == 0) first[k] = height;
      largest_total = std::max(largest_total, std::abs(height - first[k]));
      previous[k] = height;
    }
  }
  std::printf("largest change per 5 m step %.3g m, over the flight %.3g m\n", 1e3 * worst_step,
              1e3 * largest_total);
  EXPECT_LT(worst_step, 0.3e-3);
  EXPECT_GT(largest_total, 1e-3);
}

}  // namespace
}  // namespace sky::core
