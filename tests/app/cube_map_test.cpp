// Cube-map faces (app/io/cube_map.h): texel directions follow OpenGL's table, the renderer's perspective
// camera for each face, mirrored, looks exactly along them, and the cross layout's adjacent edges meet.
#include "app/io/cube_map.h"

#include <gtest/gtest.h>

#include <vector>

#include <glm/geometric.hpp>

#include "renderer/sky_params.h"

namespace sky::app {
namespace {

constexpr int kSize = 8;

TEST(CubeFaceDirection, FaceCentresAreTheAxes) {
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::size_t f = 0; f < 6; ++f) {
    // With an odd size the centre texel looks exactly along the axis.
    EXPECT_NEAR(glm::length(CubeFaceDirection(kCubeFaces[f], 2, 2, 5) - axes[f]), 0.0, 1e-15) << f;
  }
}

// OpenGL 4.6 core, table 8.19, spot checks: +X's first texel row looks up (+Y) and its first column
// toward +Z; +Y's first row toward -Z; -Z's first column toward +X.
TEST(CubeFaceDirection, FollowsTheOpenGlTable) {
  EXPECT_GT(CubeFaceDirection(CubeFace::kPositiveX, 0, 0, kSize).y, 0.5);
  EXPECT_GT(CubeFaceDirection(CubeFace::kPositiveX, 0, 0, kSize).z, 0.5);
  EXPECT_LT(CubeFaceDirection(CubeFace::kPositiveY, 3, 0, kSize).z, -0.5);
  EXPECT_GT(CubeFaceDirection(CubeFace::kNegativeZ, 0, 3, kSize).x, 0.5);
  EXPECT_GT(CubeFaceDirection(CubeFace::kNegativeY, 3, 0, kSize).z, 0.5);  // -Y: first row toward +Z
}

// What the renderer draws at (column i, row j) of each face's camera is the face's texel (W - 1 - i, j).
TEST(CubeFaceCamera, MirroredPerspectiveRenderIsTheFace) {
  for (const CubeFace face : kCubeFaces) {
    const CubeFaceView view = CubeFaceCamera(face);
    core::Camera camera;
    camera.yaw_deg = view.yaw_deg;
    camera.pitch_deg = view.pitch_deg;
    camera.fov_y_deg = kCubeFaceFovDeg;
    for (int j = 0; j < kSize; ++j) {
      for (int i = 0; i < kSize; ++i) {
        const glm::dvec3 rendered = render::PerspectiveDirection(camera, i, j, kSize, kSize);
        const glm::dvec3 texel = CubeFaceDirection(face, kSize - 1 - i, j, kSize);
        EXPECT_NEAR(glm::length(rendered - texel), 0.0, 1e-12)
            << CubeFaceSuffix(face) << " " << i << "," << j;
      }
    }
  }
}

TEST(MirrorRows, ReversesEachRow) {
  std::vector<int> rgba = {1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6};
  MirrorRows<int>(rgba, 3, 2);
  EXPECT_EQ(rgba, (std::vector<int>{3, 3, 3, 3, 2, 2, 2, 2, 1, 1, 1, 1, 6, 6, 6, 6, 5, 5, 5, 5, 4, 4, 4, 4}));
}

// Each face filled with its index: the cells land where the layout says; the texels on either side of a
// shared edge of the cross look (nearly) the same way.
TEST(AssembleCross, PlacesFacesSoEdgesMeet) {
  std::array<std::vector<float>, 6> faces;
  for (std::size_t f = 0; f < 6; ++f) faces[f].assign(kSize * kSize * 4, float(f));
  const std::vector<float> cross = AssembleCross(faces, kSize, -1.0f);
  ASSERT_EQ(cross.size(), std::size_t(4 * kSize) * 3 * kSize * 4);
  const auto at = [&](int x, int y) { return cross[(std::size_t(y) * 4 * kSize + x) * 4]; };
  EXPECT_EQ(at(0, 0), -1.0f);
  EXPECT_EQ(at(kSize + 1, 1), 2.0f);              // +Y top middle
  EXPECT_EQ(at(1, kSize + 1), 1.0f);              // -X
  EXPECT_EQ(at(kSize + 1, kSize + 1), 4.0f);      // +Z
  EXPECT_EQ(at(2 * kSize + 1, kSize + 1), 0.0f);  // +X
  EXPECT_EQ(at(3 * kSize + 1, kSize + 1), 5.0f);  // -Z
  EXPECT_EQ(at(kSize + 1, 2 * kSize + 1), 3.0f);  // -Y

  // Directions across each shared edge of the cross, one texel apart: at most about two texels' angle.
  const auto direction = [&](int x, int y) {
    for (std::size_t f = 0; f < 6; ++f) {
      const CrossCell cell = CrossCellOf(kCubeFaces[f]);
      if (x / kSize == cell.column && y / kSize == cell.row) {
        return CubeFaceDirection(kCubeFaces[f], x % kSize, y % kSize, kSize);
      }
    }
    return glm::dvec3(0.0);
  };
  const double limit = 2.5 * (2.0 / kSize);  // radians, ~ two texels near a face's edge
  for (int k = 0; k < kSize; ++k) {
    const int row = kSize + k;
    for (int edge = 1; edge < 4; ++edge) {  // -X|+Z, +Z|+X, +X|-Z
      const int x = edge * kSize;
      EXPECT_LT(std::acos(glm::dot(direction(x - 1, row), direction(x, row))), limit) << edge << " " << k;
    }
    const int column = kSize + k;
    EXPECT_LT(std::acos(glm::dot(direction(column, kSize - 1), direction(column, kSize))), limit);  // +Y|+Z
    EXPECT_LT(std::acos(glm::dot(direction(column, 2 * kSize - 1), direction(column, 2 * kSize))),
              limit);  // +Z|-Y
  }
}

}  // namespace
}  // namespace sky::app
