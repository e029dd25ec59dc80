// Seeded fractal gradient noise (Perlin 2002's quintic fade over a hashed lattice) and the terrain
// grid built from it; see terrain.h.
#include "renderer/core/terrain.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <limits>

#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// A 32-bit integer hash of a lattice point and the seed (the PCG output permutation, O'Neill 2014).
std::uint32_t Hash(std::int64_t ix, std::int64_t iz, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(ix) * 0x8da6b343u ^ static_cast<std::uint32_t>(iz) * 0xd8163841u ^
                    seed * 0xcb1ab31fu;
  h = h * 747796405u + 2891336453u;
  const std::uint32_t word = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
  return (word >> 22u) ^ word;
}

// Gradient at a lattice point: a unit vector at one of 256 angles.
glm::dvec2 Gradient(std::int64_t ix, std::int64_t iz, std::uint32_t seed) {
  const double angle = (Hash(ix, iz, seed) & 255u) * (2.0 * kPi / 256.0);
  return {std::cos(angle), std::sin(angle)};
}

double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Gradient noise in about [-0.7, 0.7] (2D Perlin's range is ±sqrt(0.5)).
double GradientNoise(double x, double z, std::uint32_t seed) {
  const double fx = std::floor(x);
  const double fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iz = static_cast<std::int64_t>(fz);
  const double tx = x - fx;
  const double tz = z - fz;
  const auto corner = [&](int dx, int dz) {
    return glm::dot(Gradient(ix + dx, iz + dz, seed), glm::dvec2(tx - dx, tz - dz));
  };
  const double u = Fade(tx);
  const double v = Fade(tz);
  const double a = corner(0, 0) + u * (corner(1, 0) - corner(0, 0));
  const double b = corner(0, 1) + u * (corner(1, 1) - corner(0, 1));
  return a + v * (b - a);
}

constexpr int kOctaves = 6;
constexpr double kFeatureSizeFraction = 0.35;  // the largest hills span about a third of the extent

}  // namespace

double TerrainHeight(const Terrain& terrain, double x_km, double z_km) {
  const double half = 0.5 * terrain.extent_km;
  if (!(half > 0.0) || !(terrain.max_height_km > 0.0)) return 0.0;
  const double edge = std::max(std::abs(x_km), std::abs(z_km)) / half;
  if (!(edge < 1.0)) return 0.0;
  double frequency = 1.0 / (kFeatureSizeFraction * terrain.extent_km);
  double amplitude = 1.0;
  double sum = 0.0;
  double norm = 0.0;
  for (int octave = 0; octave < kOctaves; ++octave) {
    sum += amplitude * GradientNoise(x_km * frequency, z_km * frequency, terrain.seed + 977u * octave);
    norm += amplitude;
    frequency *= 2.0;
    amplitude *= 0.5;
  }
  const double unit = std::clamp(0.5 + sum / norm / 1.4, 0.0, 1.0);  // ~[0, 1]
  const double s = std::clamp((edge - 0.7) / 0.3, 0.0, 1.0);
  const double window = 1.0 - s * s * (3.0 - 2.0 * s);
  return terrain.max_height_km * unit * window;
}

glm::dvec3 TerrainPoint(const Terrain& terrain, double planet_radius_km, double x_km, double z_km) {
  // Radial displacement of the point on the sphere below (x, z): keeps heights exact at any radius.
  const double r = planet_radius_km;
  const glm::dvec3 center = PlanetCenter(r);
  const double y_on_sphere = SafeSqrt(r * r - x_km * x_km - z_km * z_km) - r;
  const glm::dvec3 ground{x_km, y_on_sphere, z_km};
  const glm::dvec3 up = glm::normalize(ground - center);
  return ground + up * TerrainHeight(terrain, x_km, z_km);
}

glm::dvec3 TerrainNormal(const Terrain& terrain, double planet_radius_km, double x_km, double z_km, double step_km) {
  const double h = step_km;
  const glm::dvec3 dx = TerrainPoint(terrain, planet_radius_km, x_km + h, z_km) -
                        TerrainPoint(terrain, planet_radius_km, x_km - h, z_km);
  const glm::dvec3 dz = TerrainPoint(terrain, planet_radius_km, x_km, z_km + h) -
                        TerrainPoint(terrain, planet_radius_km, x_km, z_km - h);
  return glm::normalize(glm::cross(dz, dx));
}

double TerrainGridStepKm(const Terrain& terrain, int resolution) {
  return terrain.extent_km / (std::max(resolution, 2) - 1);
}

TerrainMesh BuildTerrainMesh(const Terrain& terrain, double planet_radius_km, int resolution) {
  TerrainMesh mesh;
  mesh.resolution = std::max(resolution, 2);
  const int n = mesh.resolution;
  const double half = 0.5 * terrain.extent_km;
  const double step = TerrainGridStepKm(terrain, n);
  const auto coord = [&](int i) { return -half + step * i; };
  mesh.positions.reserve(static_cast<std::size_t>(n) * n);
  mesh.normals.reserve(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = coord(i);
      const double z = coord(j);
      mesh.positions.push_back(TerrainPoint(terrain, planet_radius_km, x, z));
      // Central differences of the surface (a quarter step keeps small features in the normal).
      mesh.normals.push_back(TerrainNormal(terrain, planet_radius_km, x, z, 0.25 * step));
    }
  }
  mesh.indices.reserve(static_cast<std::size_t>(n - 1) * (n - 1) * 6);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      // Seen from above (+Y), x to the right and z toward the viewer: a-c-b and b-c-d wind CCW.
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  return mesh;
}

glm::dvec3 InterpolatedMeshNormal(const TerrainMesh& mesh, const Terrain& terrain, double x_km, double z_km) {
  const int n = mesh.resolution;
  const double half = 0.5 * terrain.extent_km;
  const double step = TerrainGridStepKm(terrain, n);
  const double fx = std::clamp((x_km + half) / step, 0.0, static_cast<double>(n - 1));
  const double fz = std::clamp((z_km + half) / step, 0.0, static_cast<double>(n - 1));
  const int i = std::min(static_cast<int>(fx), n - 2);
  const int j = std::min(static_cast<int>(fz), n - 2);
  const double u = fx - i;
  const double v = fz - j;
  const auto normal = [&](int di, int dj) { return mesh.normals[static_cast<std::size_t>((j + dj) * n + i + di)]; };
  // The cell's triangles as BuildTerrainMesh winds them: a-c-b (u + v <= 1) and b-c-d.
  const glm::dvec3 blended = u + v <= 1.0
                                 ? normal(0, 0) * (1.0 - u - v) + normal(1, 0) * u + normal(0, 1) * v
                                 : normal(1, 1) * (u + v - 1.0) + normal(0, 1) * (1.0 - u) + normal(1, 0) * (1.0 - v);
  return glm::normalize(blended);
}

namespace {

// Moller and Trumbore 1997: the ray parameter t of the hit with triangle (a, b, c), or a negative value.
double IntersectTriangle(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& a,
                         const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a;
  const glm::dvec3 e2 = c - a;
  const glm::dvec3 p = glm::cross(direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return -1.0;
  const double inv = 1.0 / det;
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return -1.0;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(direction, q) * inv;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  return glm::dot(e2, q) * inv;
}

// Whether the ray meets the box [lo, hi] at some t in (0, t_max) (the slab test).
bool HitsBox(const glm::dvec3& origin, const glm::dvec3& inverse_direction, const glm::dvec3& lo,
             const glm::dvec3& hi, double t_max) {
  double t0 = 0.0;
  double t1 = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    double near = (lo[axis] - origin[axis]) * inverse_direction[axis];
    double far = (hi[axis] - origin[axis]) * inverse_direction[axis];
    if (near > far) std::swap(near, far);
    // NaN (a zero direction component with the origin on a slab face) keeps the bound.
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

std::optional<double> IntersectTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin,
                                           const glm::dvec3& direction) {
  const int n = mesh.resolution;
  if (n < 2) return std::nullopt;
  const glm::dvec3 inverse_direction = 1.0 / direction;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::size_t a = static_cast<std::size_t>(j) * n + i;
      const glm::dvec3& pa = mesh.positions[a];
      const glm::dvec3& pb = mesh.positions[a + 1];
      const glm::dvec3& pc = mesh.positions[a + n];
      const glm::dvec3& pd = mesh.positions[a + n + 1];
      const glm::dvec3 lo = glm::min(glm::min(pa, pb), glm::min(pc, pd));
      const glm::dvec3 hi = glm::max(glm::max(pa, pb), glm::max(pc, pd));
      if (!HitsBox(origin, inverse_direction, lo, hi, best)) continue;
      // The cell's triangles as BuildTerrainMesh winds them: a-c-b and b-c-d.
      for (const double t : {IntersectTriangle(origin, direction, pa, pc, pb),
                             IntersectTriangle(origin, direction, pb, pc, pd)}) {
        if (t > 0.0 && t < best) best = t;
      }
    }
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

}  // namespace sky::core
