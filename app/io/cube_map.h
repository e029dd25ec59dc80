// Cube-map faces in OpenGL's order and orientation (+X, -X, +Y, -Y, +Z, -Z; OpenGL 4.6 core spec, table
// 8.19): the direction of each face texel, the camera that renders a face with the perspective projection,
// and the horizontal-cross layout. Pure (no GL): the renders are the caller's.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace sky::app {

enum class CubeFace { kPositiveX, kNegativeX, kPositiveY, kNegativeY, kPositiveZ, kNegativeZ };
inline constexpr std::array<CubeFace, 6> kCubeFaces = {CubeFace::kPositiveX, CubeFace::kNegativeX,
                                                       CubeFace::kPositiveY, CubeFace::kNegativeY,
                                                       CubeFace::kPositiveZ, CubeFace::kNegativeZ};

// "px", "nx", "py", "ny", "pz", "nz": the suffix of a face's file.
const char* CubeFaceSuffix(CubeFace face);

// The unit direction through the centre of texel (column i, row j; row 0 first, as glTexImage2D reads it,
// t = (j + 0.5) / size) of `face`: s_c = 2 (i + 0.5) / size - 1 and t_c = 2 (j + 0.5) / size - 1 map to
// +X (1, -t_c, -s_c), -X (-1, -t_c, s_c), +Y (s_c, 1, t_c), -Y (s_c, -1, -t_c), +Z (s_c, -t_c, 1),
// -Z (-s_c, -t_c, -1), normalised.
glm::dvec3 CubeFaceDirection(CubeFace face, int i, int j, int size);

// The renderer's perspective camera (docs/conventions.md: yaw is the azimuth, pitch the elevation) that,
// with a 90 degree vertical field of view on a square image and each row then mirrored left to right,
// gives `face` in the orientation above.
struct CubeFaceView {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
};
CubeFaceView CubeFaceCamera(CubeFace face);
inline constexpr double kCubeFaceFovDeg = 90.0;

// Mirrors each row of a width x height image of 4-component pixels left to right, in place.
template <typename T>
void MirrorRows(std::span<T> rgba, int width, int height) {
  for (int j = 0; j < height; ++j) {
    T* row = rgba.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(width) * 4;
    for (int a = 0, b = width - 1; a < b; ++a, --b) {
      for (int c = 0; c < 4; ++c) std::swap(row[a * 4 + c], row[b * 4 + c]);
    }
  }
}

// The horizontal cross, 4 size x 3 size, row 0 at the top:
//        [+Y]
//   [-X] [+Z] [+X] [-Z]
//        [-Y]
// each face in the orientation above (adjacent edges meet); the six empty cells are `fill`.
inline constexpr int kCrossColumns = 4;
inline constexpr int kCrossRows = 3;
struct CrossCell {
  int column = 0;
  int row = 0;
};
CrossCell CrossCellOf(CubeFace face);

template <typename T>
std::vector<T> AssembleCross(const std::array<std::vector<T>, 6>& faces, int size, T fill) {
  const std::size_t width = static_cast<std::size_t>(size) * kCrossColumns;
  std::vector<T> cross(width * static_cast<std::size_t>(size) * kCrossRows * 4, fill);
  for (std::size_t f = 0; f < 6; ++f) {
    const CrossCell cell = CrossCellOf(kCubeFaces[f]);
    for (int j = 0; j < size; ++j) {
      const std::size_t row = static_cast<std::size_t>(cell.row * size + j);
      const T* from = faces[f].data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(size) * 4;
      std::copy(from, from + static_cast<std::size_t>(size) * 4,
                cross.begin() + static_cast<std::ptrdiff_t>((row * width + cell.column * size) * 4));
    }
  }
  return cross;
}

}  // namespace sky::app
