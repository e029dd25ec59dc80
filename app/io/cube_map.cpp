// Cube-map face directions, cameras and the cross layout; see cube_map.h.
#include "app/io/cube_map.h"

#include <glm/geometric.hpp>

namespace sky::app {

const char* CubeFaceSuffix(CubeFace face) {
  switch (face) {
    case CubeFace::kPositiveX:
      return "px";
    case CubeFace::kNegativeX:
      return "nx";
    case CubeFace::kPositiveY:
      return "py";
    case CubeFace::kNegativeY:
      return "ny";
    case CubeFace::kPositiveZ:
      return "pz";
    case CubeFace::kNegativeZ:
      return "nz";
  }
  return "?";
}

glm::dvec3 CubeFaceDirection(CubeFace face, int i, int j, int size) {
  const double s = 2.0 * (i + 0.5) / size - 1.0;
  const double t = 2.0 * (j + 0.5) / size - 1.0;
  glm::dvec3 direction(0.0);
  switch (face) {
    case CubeFace::kPositiveX:
      direction = {1.0, -t, -s};
      break;
    case CubeFace::kNegativeX:
      direction = {-1.0, -t, s};
      break;
    case CubeFace::kPositiveY:
      direction = {s, 1.0, t};
      break;
    case CubeFace::kNegativeY:
      direction = {s, -1.0, -t};
      break;
    case CubeFace::kPositiveZ:
      direction = {s, -t, 1.0};
      break;
    case CubeFace::kNegativeZ:
      direction = {-s, -t, -1.0};
      break;
  }
  return glm::normalize(direction);
}

// The renderer's camera has right = the horizontal direction at azimuth yaw + 90 and up = right x forward
// (renderer/sky_params.cpp). For each face these choices give right = -(the face's +s direction) and
// up = -(its +t direction), so mirroring each row yields the face.
CubeFaceView CubeFaceCamera(CubeFace face) {
  switch (face) {
    case CubeFace::kPositiveX:
      return {90.0, 0.0};
    case CubeFace::kNegativeX:
      return {-90.0, 0.0};
    case CubeFace::kPositiveY:
      return {180.0, 90.0};
    case CubeFace::kNegativeY:
      return {180.0, -90.0};
    case CubeFace::kPositiveZ:
      return {180.0, 0.0};
    case CubeFace::kNegativeZ:
      return {0.0, 0.0};
  }
  return {};
}

CrossCell CrossCellOf(CubeFace face) {
  switch (face) {
    case CubeFace::kPositiveX:
      return {2, 1};
    case CubeFace::kNegativeX:
      return {0, 1};
    case CubeFace::kPositiveY:
      return {1, 0};
    case CubeFace::kNegativeY:
      return {1, 2};
    case CubeFace::kPositiveZ:
      return {1, 1};
    case CubeFace::kNegativeZ:
      return {3, 1};
  }
  return {};
}

}  // namespace sky::app
