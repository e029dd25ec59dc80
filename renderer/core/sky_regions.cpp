// Cones of directions as triangles (renderer/core/sky_regions.h).
#include "renderer/core/sky_regions.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"

namespace sky::core {

std::vector<glm::dvec3> ConeTriangles(const glm::dvec3& axis, double half_angle_rad, int around) {
  std::vector<glm::dvec3> triangles;
  if (!(half_angle_rad > 0.0) || around < 3) return triangles;
  const double half_angle = std::min(half_angle_rad, kPi);
  const glm::dvec3 z = glm::normalize(axis);
  const glm::dvec3 helper = std::abs(z.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  // The outer ring: a great-circle edge between neighbours at angle o from the axis comes within
  // atan(tan(o) cos(pi / around)) of it when o < pi / 2; beyond a hemisphere the edges lie outside the ring.
  const double step = 2.0 * kPi / around;
  double outer = half_angle;
  if (half_angle < 0.5 * kPi) outer = std::atan(std::tan(half_angle) / std::cos(0.5 * step));
  outer = std::min(outer, kPi);
  const int rings = std::max(1, static_cast<int>(std::ceil(outer / Radians(30.0))));
  const auto point = [&](double polar, int k) {
    const double azimuth = step * k;
    return std::cos(polar) * z + std::sin(polar) * (std::cos(azimuth) * x + std::sin(azimuth) * y);
  };
  for (int ring = 0; ring < rings; ++ring) {
    const double inner_polar = outer * ring / rings;
    const double outer_polar = outer * (ring + 1) / rings;
    for (int k = 0; k < around; ++k) {
      const glm::dvec3 a = point(outer_polar, k);
      const glm::dvec3 b = point(outer_polar, k + 1);
      if (ring == 0) {
        triangles.insert(triangles.end(), {z, a, b});
        continue;
      }
      const glm::dvec3 c = point(inner_polar, k);
      const glm::dvec3 d = point(inner_polar, k + 1);
      triangles.insert(triangles.end(), {c, a, b, c, b, d});
    }
  }
  // The last ring at pi is the antipode repeated: its triangles are degenerate and add nothing.
  return triangles;
}

Cone GroundCone(const glm::dvec3& camera_from_center, double radius_km, double margin_rad) {
  const double r = glm::length(camera_from_center);
  Cone cone;
  cone.axis = -camera_from_center / r;
  const double half = r <= radius_km ? 0.5 * kPi : std::asin(radius_km / r);
  cone.half_angle_rad = std::min(half + margin_rad, kPi);
  return cone;
}

bool InCone(const Cone& cone, const glm::dvec3& direction) {
  return glm::dot(cone.axis, direction) >= std::cos(cone.half_angle_rad);
}

bool InSphericalTriangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& direction) {
  // direction = u a + v b + w c with u, v, w >= 0 (Cramer's rule on the 3 x 3 system).
  const double det = glm::dot(a, glm::cross(b, c));
  if (det == 0.0) return false;
  const double u = glm::dot(direction, glm::cross(b, c)) / det;
  const double v = glm::dot(a, glm::cross(direction, c)) / det;
  const double w = glm::dot(a, glm::cross(b, direction)) / det;
  return u >= 0.0 && v >= 0.0 && w >= 0.0;
}

}  // namespace sky::core
