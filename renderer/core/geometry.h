// Numerically robust geometry for planet-scale rays: direction conventions, ray–sphere and
// shadow-cylinder intersections, clamped altitudes. GL-free; double precision.
#pragma once

#include <glm/vec3.hpp>
#include <optional>

namespace sky::core {

inline constexpr double kPi = 3.14159265358979323846;

double Radians(double degrees);
double Degrees(double radians);

// Unit direction with elevation e and azimuth a (degrees): (cos e sin a, sin e, -cos e cos a).
// Azimuth 0 looks along -Z, 90 along +X; elevation 90 is +Y (up at the origin).
glm::dvec3 DirectionFromAngles(double elevation_deg, double azimuth_deg);

struct Angles {
  double elevation_deg;
  double azimuth_deg;  // in (-180, 180]
};
Angles AnglesFromDirection(const glm::dvec3& direction);

// Planet centre in scene coordinates: the origin is at sea level on top of the planet.
glm::dvec3 PlanetCenter(double radius_km);

// Distances t0 <= t1 along origin + t * direction (unit) to a sphere, or nullopt on a miss.
// Stable form (shared/design/references.md): b = dot(o - c, d), c' = (|o - c| - R)(|o - c| + R),
// q = -b - sign(b) sqrt(b^2 - c'), roots q and c'/q; no r^2 - R^2 cancellation at planet scale.
struct Interval {
  double t0;
  double t1;
};
std::optional<Interval> IntersectSphere(const glm::dvec3& origin, const glm::dvec3& direction,
                                        const glm::dvec3& center, double radius);

// Distance along a unit direction from a point to where the ray first enters the ground, or
// nullopt when it does not. A ray starting on the sphere counts as hitting it only when it points
// inward; a ray tangent to the surface grazes it.
std::optional<double> DistanceToGround(const glm::dvec3& origin, const glm::dvec3& direction,
                                       const glm::dvec3& center, double radius);

// True when the ray from point toward the unit sun direction hits the planet (the point is in
// the planet's shadow). Points on or below the surface count as shadowed only if the sun is below
// their local horizon.
bool InPlanetShadow(const glm::dvec3& point, const glm::dvec3& sun_direction, const glm::dvec3& center,
                    double radius);

// The values t along origin + t * direction where the ray crosses the boundary of the planet's
// shadow (the half cylinder of radius R behind the planet along -sun). Up to two values.
int ShadowBoundaryCrossings(const glm::dvec3& origin, const glm::dvec3& direction,
                            const glm::dvec3& sun_direction, const glm::dvec3& center, double radius,
                            double out_t[2]);

// Clamp helpers (references.md: clamp cosines to [-1, 1], square roots of negatives to 0).
double ClampCos(double c);
double SafeSqrt(double x);

}  // namespace sky::core
