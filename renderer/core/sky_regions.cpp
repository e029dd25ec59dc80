// Cones of directions as triangles (renderer/core/sky_regions.h).
#include "renderer/core/sky_regions.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"

namespace sky::core {

namespace {

// Rings of `around` directions about an axis, and the triangles between consecutive rings.
class Rings {
 public:
  Rings(const glm::dvec3& axis, int around) : around_(around), step_(2.0 * kPi / around) {
    z_ = glm::normalize(axis);
    const glm::dvec3 helper = std::abs(z_.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    x_ = glm::normalize(glm::cross(helper, z_));
    y_ = glm::cross(z_, x_);
  }
  // The polar angle of an outer ring whose great-circle edges stay outside the cone of `half_angle`: an edge
  // between neighbours at angle o from the axis comes within atan(tan(o) cos(pi / around)) of it when
  // o < pi / 2; beyond a hemisphere the edges lie outside the ring.
  double PushedOut(double half_angle) const {
    double outer = half_angle;
    if (half_angle < 0.5 * kPi) outer = std::atan(std::tan(half_angle) / std::cos(0.5 * step_));
    return std::min(outer, kPi);
  }
  // The triangles between the rings at polar angles from < to (from == 0: a fan about the axis), split into
  // steps of at most 30 degrees so that no triangle nears a hemisphere.
  void Append(double from, double to, std::vector<glm::dvec3>& triangles) const {
    const int rings = std::max(1, static_cast<int>(std::ceil((to - from) / Radians(30.0))));
    for (int ring = 0; ring < rings; ++ring) {
      const double inner_polar = ring == 0 ? from : from + (to - from) * ring / rings;
      const double outer_polar = ring + 1 == rings ? to : from + (to - from) * (ring + 1) / rings;
      for (int k = 0; k < around_; ++k) {
        const glm::dvec3 a = Point(outer_polar, k);
        const glm::dvec3 b = Point(outer_polar, k + 1);
        if (inner_polar == 0.0) {
          triangles.insert(triangles.end(), {z_, a, b});
          continue;
        }
        const glm::dvec3 c = Point(inner_polar, k);
        const glm::dvec3 d = Point(inner_polar, k + 1);
        triangles.insert(triangles.end(), {c, a, b, c, b, d});
      }
    }
    // A last ring at pi is the antipode repeated: its triangles are degenerate and add nothing.
  }

 private:
  glm::dvec3 Point(double polar, int k) const {
    const double azimuth = step_ * k;
    return std::cos(polar) * z_ + std::sin(polar) * (std::cos(azimuth) * x_ + std::sin(azimuth) * y_);
  }
  int around_;
  double step_;
  glm::dvec3 x_{0.0};
  glm::dvec3 y_{0.0};
  glm::dvec3 z_{0.0};
};

}  // namespace

std::vector<glm::dvec3> ConeTriangles(const glm::dvec3& axis, double half_angle_rad, int around) {
  std::vector<glm::dvec3> triangles;
  if (!(half_angle_rad > 0.0) || around < 3) return triangles;
  const Rings rings(axis, around);
  rings.Append(0.0, rings.PushedOut(std::min(half_angle_rad, kPi)), triangles);
  return triangles;
}

std::vector<glm::dvec3> SplitConeTriangles(const glm::dvec3& axis, double inner_half_angle_rad, double half_angle_rad,
                                           std::size_t* inner_vertices, int around) {
  std::vector<glm::dvec3> triangles;
  *inner_vertices = 0;
  if (!(half_angle_rad > 0.0) || around < 3) return triangles;
  const Rings rings(axis, around);
  const double outer = rings.PushedOut(std::min(half_angle_rad, kPi));
  const double inner = std::min(inner_half_angle_rad, outer);
  if (!(inner > 0.0)) {
    rings.Append(0.0, outer, triangles);
    return triangles;
  }
  rings.Append(0.0, inner, triangles);
  *inner_vertices = triangles.size();
  if (outer > inner) rings.Append(inner, outer, triangles);
  return triangles;
}

int FirstRowAboveSphere(const glm::dvec3& camera_from_center, const glm::dvec3& forward, const glm::dvec3& right,
                        const glm::dvec3& up, double floor_radius_km, int n) {
  const double r2 = glm::dot(camera_from_center, camera_from_center);
  if (n < 2 || !(r2 > floor_radius_km * floor_radius_km)) return std::max(n, 0);
  const auto stays_above = [&](double i, int j) {
    const glm::dvec3 d = glm::normalize(forward + (2.0 * i / (n - 1) - 1.0) * right + (2.0 * j / (n - 1) - 1.0) * up);
    const double along = glm::dot(camera_from_center, d);  // < 0: the ray nears the centre, closest at -along
    return along >= 0.0 || r2 - along * along > floor_radius_km * floor_radius_km;
  };
  constexpr int kBetween = 4;  // the columns and three points between each two
  for (int j = n - 1; j >= 0; --j) {
    for (int k = 0; k <= kBetween * (n - 1); ++k) {
      if (!stays_above(static_cast<double>(k) / kBetween, j)) return j + 1;
    }
  }
  return 0;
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
