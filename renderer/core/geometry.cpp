// Robust ray geometry at planet scale; see geometry.h.
#include "renderer/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace sky::core {

double Radians(double degrees) { return degrees * (kPi / 180.0); }
double Degrees(double radians) { return radians * (180.0 / kPi); }

glm::dvec3 DirectionFromAngles(double elevation_deg, double azimuth_deg) {
  const double e = Radians(elevation_deg);
  const double a = Radians(azimuth_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

Angles AnglesFromDirection(const glm::dvec3& direction) {
  const glm::dvec3 d = glm::normalize(direction);
  const double horizontal = std::hypot(d.x, d.z);
  return {Degrees(std::atan2(d.y, horizontal)), Degrees(std::atan2(d.x, -d.z))};
}

glm::dvec3 PlanetCenter(double radius_km) { return {0.0, -radius_km, 0.0}; }

double ClampCos(double c) { return std::clamp(c, -1.0, 1.0); }
double SafeSqrt(double x) { return std::sqrt(std::max(x, 0.0)); }

namespace {

// Roots of t^2 + 2 b t + c = 0 in the stable form; false when there are none.
bool StableQuadratic(double b, double c, double* t0, double* t1) {
  const double disc = b * b - c;
  if (disc < 0.0) return false;
  const double q = -b - std::copysign(std::sqrt(disc), b);
  if (q == 0.0) {  // b == 0 and c == 0: a double root at 0
    *t0 = *t1 = 0.0;
    return true;
  }
  double r0 = q;
  double r1 = c / q;
  if (r0 > r1) std::swap(r0, r1);
  *t0 = r0;
  *t1 = r1;
  return true;
}

}  // namespace

std::optional<Interval> IntersectSphere(const glm::dvec3& origin, const glm::dvec3& direction,
                                        const glm::dvec3& center, double radius) {
  const glm::dvec3 oc = origin - center;
  const double r = glm::length(oc);
  const double b = glm::dot(oc, direction);
  const double c = (r - radius) * (r + radius);
  double t0 = 0.0;
  double t1 = 0.0;
  if (!StableQuadratic(b, c, &t0, &t1)) return std::nullopt;
  return Interval{t0, t1};
}

std::optional<double> DistanceToGround(const glm::dvec3& origin, const glm::dvec3& direction,
                                       const glm::dvec3& center, double radius) {
  const glm::dvec3 oc = origin - center;
  const double r = glm::length(oc);
  const double b = glm::dot(oc, direction);
  if (r <= radius) {
    // On (or, after clamping error, inside) the surface: the ground is hit at once when looking down.
    return b < 0.0 ? std::optional<double>(0.0) : std::nullopt;
  }
  const auto hit = IntersectSphere(origin, direction, center, radius);
  if (!hit || hit->t1 < 0.0 || b >= 0.0) return std::nullopt;
  if (hit->t0 == hit->t1) return std::nullopt;  // tangent: grazes
  return std::max(hit->t0, 0.0);
}

bool InPlanetShadow(const glm::dvec3& point, const glm::dvec3& sun_direction, const glm::dvec3& center,
                    double radius) {
  return DistanceToGround(point, sun_direction, center, radius).has_value();
}

int ShadowBoundaryCrossings(const glm::dvec3& origin, const glm::dvec3& direction,
                            const glm::dvec3& sun_direction, const glm::dvec3& center, double radius,
                            double out_t[2]) {
  // Infinite cylinder of radius R around the axis through the centre along the sun direction:
  // |p_perp|^2 = R^2 with p_perp = (o - c + t d) minus its component along s.
  const glm::dvec3 oc = origin - center;
  const glm::dvec3 o_perp = oc - glm::dot(oc, sun_direction) * sun_direction;
  const glm::dvec3 d_perp = direction - glm::dot(direction, sun_direction) * sun_direction;
  const double a = glm::dot(d_perp, d_perp);
  int count = 0;
  if (a < 1e-300) return 0;  // the ray runs along the axis
  const double r_perp = glm::length(o_perp);
  const double b = glm::dot(o_perp, d_perp) / a;
  const double c = (r_perp - radius) * (r_perp + radius) / a;
  double t0 = 0.0;
  double t1 = 0.0;
  if (!StableQuadratic(b, c, &t0, &t1)) return 0;
  for (double t : {t0, t1}) {
    // Only the half of the cylinder behind the planet bounds the shadow.
    if (glm::dot(oc + t * direction, sun_direction) < 0.0) out_t[count++] = t;
  }
  return count;
}

}  // namespace sky::core
