// Seeded fractal gradient noise (Perlin 2002's quintic fade over a hashed lattice) with its analytic
// derivatives, the planet-wide height field built from it, and the meshes; see terrain.h.
#include "renderer/core/terrain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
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

// The 256 gradient directions: unit vectors at angles 2 pi k / 256.
const std::array<glm::dvec2, 256>& Gradients() {
  static const std::array<glm::dvec2, 256> table = [] {
    std::array<glm::dvec2, 256> t{};
    for (int k = 0; k < 256; ++k)
      t[k] = {std::cos(k * (2.0 * kPi / 256.0)), std::sin(k * (2.0 * kPi / 256.0))};
    return t;
  }();
  return table;
}

double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double FadeDerivative(double t) { return 30.0 * t * t * (t - 1.0) * (t - 1.0); }

// Gradient noise in about [-0.7, 0.7] (2D Perlin's range is +-sqrt(0.5)) and its derivatives.
struct NoiseValue {
  double value;
  double d_dx;
  double d_dz;
};

NoiseValue GradientNoise(double x, double z, std::uint32_t seed) {
  const double fx = std::floor(x);
  const double fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iz = static_cast<std::int64_t>(fz);
  const double tx = x - fx;
  const double tz = z - fz;
  const auto& table = Gradients();
  const glm::dvec2 g00 = table[Hash(ix, iz, seed) & 255u];
  const glm::dvec2 g10 = table[Hash(ix + 1, iz, seed) & 255u];
  const glm::dvec2 g01 = table[Hash(ix, iz + 1, seed) & 255u];
  const glm::dvec2 g11 = table[Hash(ix + 1, iz + 1, seed) & 255u];
  const double c00 = glm::dot(g00, glm::dvec2(tx, tz));
  const double c10 = glm::dot(g10, glm::dvec2(tx - 1.0, tz));
  const double c01 = glm::dot(g01, glm::dvec2(tx, tz - 1.0));
  const double c11 = glm::dot(g11, glm::dvec2(tx - 1.0, tz - 1.0));
  const double u = Fade(tx);
  const double v = Fade(tz);
  const double k = c00 - c10 - c01 + c11;
  // n = c00 + u (c10 - c00) + v (c01 - c00) + u v k, each c linear in (tx, tz).
  const glm::dvec2 gradient = g00 + u * (g10 - g00) + v * (g01 - g00) + u * v * (g00 - g10 - g01 + g11);
  return {c00 + u * (c10 - c00) + v * (c01 - c00) + u * v * k,
          gradient.x + FadeDerivative(tx) * ((c10 - c00) + v * k),
          gradient.y + FadeDerivative(tz) * ((c01 - c00) + u * k)};
}

constexpr int kOctaves = 6;
constexpr double kNoiseRange = 0.7;     // the octave sum divided by its amplitudes and this is about [-1, 1]
constexpr double kRampHalfWidth = 0.1;  // the plains' soft edge, in units of n

double Smoothstep(double edge0, double edge1, double x) {
  const double s = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace

glm::dvec3 SurfaceDirection(double planet_radius_km, double x_km, double z_km) {
  const double r = planet_radius_km;
  const double s = std::min(std::sqrt(x_km * x_km + z_km * z_km), kPi * r);
  const double theta = s / r;
  // sin(theta) / s without 0 / 0 at the origin (sin(theta) / theta is 1 - theta^2 / 6 there).
  const double sin_over_s = theta > 1e-6 ? std::sin(theta) / s : (1.0 - theta * theta / 6.0) / r;
  return {x_km * sin_over_s, std::cos(theta), z_km * sin_over_s};
}

glm::dvec2 SurfaceCoordinates(double planet_radius_km, const glm::dvec3& point) {
  const glm::dvec3 d = point - PlanetCenter(planet_radius_km);
  const double horizontal = std::sqrt(d.x * d.x + d.z * d.z);
  if (!(horizontal > 0.0)) return {0.0, 0.0};
  const double s = planet_radius_km * std::atan2(horizontal, d.y);
  return {d.x * (s / horizontal), d.z * (s / horizontal)};
}

TerrainSample SampleTerrain(const Terrain& terrain, double x_km, double z_km, double cell_km) {
  if (!(terrain.feature_km > 0.0) || !(terrain.max_height_km > 0.0)) return {};
  double frequency = 1.0 / terrain.feature_km;
  double amplitude = 1.0;
  double sum = 0.0;
  double sum_dx = 0.0;
  double sum_dz = 0.0;
  double norm = 0.0;
  for (int octave = 0; octave < kOctaves; ++octave) {
    const double weight = cell_km > 0.0 ? Smoothstep(1.0, 2.0, 1.0 / (frequency * cell_km)) : 1.0;
    if (weight > 0.0) {
      const NoiseValue n = GradientNoise(x_km * frequency, z_km * frequency, terrain.seed + 977u * octave);
      sum += weight * amplitude * n.value;
      sum_dx += weight * amplitude * n.d_dx * frequency;
      sum_dz += weight * amplitude * n.d_dz * frequency;
    }
    norm += amplitude;
    frequency *= 2.0;
    amplitude *= 0.5;
  }
  double n = sum / (norm * kNoiseRange);
  double dn = 1.0 / (norm * kNoiseRange);
  if (n > 1.0 || n < -1.0) {
    n = std::clamp(n, -1.0, 1.0);
    dn = 0.0;
  }
  // ramp(y): 0 for y <= -w, (y + w)^2 / 4w for |y| < w, y for y >= w; at y = n - w.
  const double w = kRampHalfWidth;
  const double y = n - w;
  double ramp = 0.0;
  double ramp_slope = 0.0;
  if (y >= w) {
    ramp = y;
    ramp_slope = 1.0;
  } else if (y > -w) {
    ramp = (y + w) * (y + w) / (4.0 * w);
    ramp_slope = (y + w) / (2.0 * w);
  }
  const double scale = terrain.max_height_km / (1.0 - w);
  return {scale * ramp, scale * ramp_slope * dn * sum_dx, scale * ramp_slope * dn * sum_dz};
}

double TerrainHeight(const Terrain& terrain, double x_km, double z_km) {
  return SampleTerrain(terrain, x_km, z_km).height_km;
}

glm::dvec3 TerrainPoint(const Terrain& terrain, double planet_radius_km, double x_km, double z_km,
                        double cell_km) {
  const double height = SampleTerrain(terrain, x_km, z_km, cell_km).height_km;
  return PlanetCenter(planet_radius_km) +
         (planet_radius_km + height) * SurfaceDirection(planet_radius_km, x_km, z_km);
}

glm::dvec3 TerrainNormal(const Terrain& terrain, double planet_radius_km, double x_km, double z_km,
                         double cell_km) {
  // P = c + (R + h) D(x, z): dP/dx = h_x D + (R + h) D_x. D's derivatives by central differences of the
  // closed form (no noise in them; a step of 1 m is far below its curvature scale R).
  const double r = planet_radius_km;
  const TerrainSample sample = SampleTerrain(terrain, x_km, z_km, cell_km);
  constexpr double kStep = 1e-3;
  const glm::dvec3 d = SurfaceDirection(r, x_km, z_km);
  const glm::dvec3 d_dx =
      (SurfaceDirection(r, x_km + kStep, z_km) - SurfaceDirection(r, x_km - kStep, z_km)) / (2.0 * kStep);
  const glm::dvec3 d_dz =
      (SurfaceDirection(r, x_km, z_km + kStep) - SurfaceDirection(r, x_km, z_km - kStep)) / (2.0 * kStep);
  const double radius = r + sample.height_km;
  const glm::dvec3 p_dx = sample.d_dx * d + radius * d_dx;
  const glm::dvec3 p_dz = sample.d_dz * d + radius * d_dz;
  return glm::normalize(glm::cross(p_dz, p_dx));
}

void AppendTerrainCell(TerrainMesh& mesh, TerrainMesh::Group& group, std::uint32_t a, std::uint32_t b,
                       std::uint32_t c, std::uint32_t d) {
  // Seen from above (+Y), x to the right and z toward the viewer: a-c-b and b-c-d wind CCW.
  mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
  for (const std::uint32_t v : {a, b, c, d}) {
    group.lo = glm::min(group.lo, mesh.positions[v]);
    group.hi = glm::max(group.hi, mesh.positions[v]);
  }
}

TerrainMesh BuildTerrainGrid(const Terrain& terrain, double planet_radius_km, double x0_km, double z0_km,
                             double side_km, int resolution, bool normals) {
  TerrainMesh mesh;
  const int n = std::max(resolution, 2);
  const double step = side_km / (n - 1);
  mesh.positions.reserve(static_cast<std::size_t>(n) * n);
  mesh.normals.reserve(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = x0_km - 0.5 * side_km + step * i;
      const double z = z0_km - 0.5 * side_km + step * j;
      mesh.positions.push_back(TerrainPoint(terrain, planet_radius_km, x, z));
      mesh.normals.push_back(normals ? TerrainNormal(terrain, planet_radius_km, x, z)
                                     : SurfaceDirection(planet_radius_km, x, z));
    }
  }
  constexpr int kGroupCells = 16;
  for (int gj = 0; gj + 1 < n; gj += kGroupCells) {
    for (int gi = 0; gi + 1 < n; gi += kGroupCells) {
      TerrainMesh::Group group{mesh.indices.size(), 0, glm::dvec3(1e300), glm::dvec3(-1e300)};
      for (int j = gj; j < std::min(gj + kGroupCells, n - 1); ++j) {
        for (int i = gi; i < std::min(gi + kGroupCells, n - 1); ++i) {
          const std::uint32_t a = j * n + i;
          AppendTerrainCell(mesh, group, a, a + 1, a + n, a + n + 1);
        }
      }
      group.index_count = mesh.indices.size() - group.first_index;
      mesh.groups.push_back(group);
    }
  }
  return mesh;
}

namespace {

// Moller and Trumbore 1997: the ray parameter t of the hit with triangle (a, b, c) and the barycentric
// weights (u, v) of b and c, or t < 0.
struct TriangleHit {
  double t = -1.0;
  double u = 0.0;
  double v = 0.0;
};

TriangleHit IntersectTriangle(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& a,
                              const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a;
  const glm::dvec3 e2 = c - a;
  const glm::dvec3 p = glm::cross(direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-300) return {};
  const double inv = 1.0 / det;
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return {};
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(direction, q) * inv;
  if (v < 0.0 || u + v > 1.0) return {};
  return {glm::dot(e2, q) * inv, u, v};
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

namespace {

// Every triangle of `mesh` the ray meets at 0 < t < bound(), group boxes first: on_hit(first index, hit)
// returns false to stop.
template <typename Bound, typename OnHit>
void ForEachTriangleHit(const TerrainMesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction,
                        const Bound& bound, const OnHit& on_hit) {
  const glm::dvec3 inverse_direction = 1.0 / direction;
  for (const TerrainMesh::Group& group : mesh.groups) {
    if (!HitsBox(origin, inverse_direction, group.lo, group.hi, bound())) continue;
    for (std::size_t i = group.first_index; i < group.first_index + group.index_count; i += 3) {
      const TriangleHit hit =
          IntersectTriangle(origin, direction, mesh.positions[mesh.indices[i]],
                            mesh.positions[mesh.indices[i + 1]], mesh.positions[mesh.indices[i + 2]]);
      if (hit.t > 0.0 && hit.t < bound() && !on_hit(i, hit)) return;
    }
  }
}

}  // namespace

std::optional<TerrainHit> IntersectTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin,
                                               const glm::dvec3& direction) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_first = 0;
  double best_u = 0.0;
  double best_v = 0.0;
  ForEachTriangleHit(mesh, origin, direction, [&] { return best; }, [&](std::size_t first, const TriangleHit& hit) {
    best = hit.t;
    best_first = first;
    best_u = hit.u;
    best_v = hit.v;
    return true;
  });
  if (!std::isfinite(best)) return std::nullopt;
  const glm::dvec3 normal = mesh.normals[mesh.indices[best_first]] * (1.0 - best_u - best_v) +
                            mesh.normals[mesh.indices[best_first + 1]] * best_u +
                            mesh.normals[mesh.indices[best_first + 2]] * best_v;
  return TerrainHit{best, glm::normalize(normal)};
}

bool RayMeetsTerrainMesh(const TerrainMesh& mesh, const glm::dvec3& origin, const glm::dvec3& direction) {
  bool met = false;
  ForEachTriangleHit(
      mesh, origin, direction, [] { return std::numeric_limits<double>::infinity(); },
      [&](std::size_t, const TriangleHit&) {
        met = true;
        return false;
      });
  return met;
}

}  // namespace sky::core
