// The sky's irradiance on the ground: what lights a surface besides the sun's beam. The renderer shades its
// ground and terrain with sun + sky irradiance E_sky(h, mu_s), tabulated by altitude and the sun's cos
// zenith (Bruneton 2017, section 4: the irradiance texture; docs/conventions.md, "Light on the ground").
// Here, in double: the single-scattered sky's irradiance by a deterministic quadrature (the CPU oracle's),
// the same directions with the adaptive reference's radiance (its check), and the table with the
// renderer's nodes and interpolation.
#pragma once

#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "renderer/core/reference_integrator.h"
#include "renderer/core/scene.h"

namespace sky::core {

// The table's nodes: columns at mu_s = -1 + 2 i / (columns - 1), rows at h = H (j / (rows - 1))^2 with H the
// lower of the atmosphere's height and kSkyIrradianceTopKm (the terrain's highest, renderer/core/
// scene_fields.cpp: no lit surface is higher), so the rows crowd near the ground where the irradiance
// changes fastest with altitude (the haze's scale height is about a kilometre). The shader's texture has its texel centres at the nodes
// (resources/shaders/atmosphere_common.glsl, SkyIrradianceLut), so its bilinear filter is this table's.
inline constexpr int kSkyIrradianceColumns = 64;
inline constexpr int kSkyIrradianceRows = 16;
inline constexpr double kSkyIrradianceTopKm = 20.0;

// The table's altitude range H (km): min(atmosphere height, kSkyIrradianceTopKm).
double SkyIrradianceTop(double atmosphere_height_km);

// How many of a LUT's `rows` rows (from the ground up) its lookups read when no lit surface is higher than
// `highest_km` (the terrain's highest point; 0 without terrain): the row at or above that altitude and one
// more (rows - 1 times SkyIrradianceUnit's y, rounded up, plus 2), at most `rows`. The renderer builds only
// those (SkyRenderer::UpdateLuts): the ground (the planet's, the multiple-scattering LUT's) reads row 0.
int SkyIrradianceRowsRead(double highest_km, double atmosphere_height_km, int rows);

// The columns of a LUT of `columns` columns that lookups on the terrain in view read (the rows above the
// ground's): a surface point a camera at `camera_from_center` (km) can see is within acos(R / r) +
// acos(R / (R + highest)) of the camera's nadir (the sphere's horizon, and a hill top beyond it), so its
// cos sun zenith lies within that angle of the camera's sun zenith; those columns, the bilinear filter's
// next, and one to spare each side.
struct SkyIrradianceColumns {
  int first = 0;
  int count = 0;
};
SkyIrradianceColumns SkyIrradianceColumnsRead(const glm::dvec3& camera_from_center, const glm::dvec3& sun,
                                              double radius_km, double highest_km, int columns);

// The unit-range coordinates (x: cos sun zenith, y: altitude) of a point, each in [0, 1] (altitudes above
// the range clamp to its top).
glm::dvec2 SkyIrradianceUnit(double altitude_km, double mu_s, double atmosphere_height_km);

// Points of the direction quadrature (Gauss–Legendre per piece) and of each ray's integrals.
struct SkyIrradianceQuadrature {
  int angle_points = 8;  // per piece of the angle from the sun, and over the azimuth around it
  int ray_points = 8;    // per piece of a view ray and of the sun's path (fast integrator only)
};

// The integral of radiance(d) cos(theta) over the upper hemisphere (theta from the zenith +y), for a sun at
// (sqrt(1 - mu_s^2), mu_s, 0): the direction quadrature below, exposed for its tests.
Rgb HemisphereIrradiance(double mu_s, int points, const std::function<Rgb(const glm::dvec3&)>& radiance);

// Irradiance (per unit of sun irradiance, per channel) on a horizontal surface at altitude h from the
// single-scattered sky over the upper hemisphere: Rayleigh + Mie with ozone, the planet's shadow, a black
// ground (no light from below the horizon), the sun at cos zenith mu_s. Directions in a frame around the
// sun (angle gamma from it, azimuth psi about it), so the Mie peak is one smooth variable, split where the
// visible part of a circle around the sun changes form; each ray by Gauss–Legendre pieces between the
// altitudes where the densities change (scale-height multiples, the ozone tent's corners) and the planet's
// shadow. Tens of milliseconds.
Rgb SkySingleScatteringIrradiance(const Atmosphere& atmosphere, double altitude_km, double mu_s,
                                  SkyIrradianceQuadrature quadrature = {});
// The same directions, each ray's radiance from the adaptive reference (ReferenceIntegrator::
// SingleScattering): the check of the ray integrals above (seconds).
Rgb SkySingleScatteringIrradiance(const ReferenceIntegrator& reference, double altitude_km, double mu_s,
                                  SkyIrradianceQuadrature quadrature = {});

// The renderer's sky irradiance without multiple scattering: SkySingleScatteringIrradiance at the table's
// nodes, bilinear in the unit coordinates between them. Nodes are computed when first needed; At may be
// called from several threads.
class SkyIrradianceTable {
 public:
  explicit SkyIrradianceTable(const Atmosphere& atmosphere, int columns = kSkyIrradianceColumns,
                              int rows = kSkyIrradianceRows);
  Rgb At(double altitude_km, double mu_s) const;
  Rgb Node(int column, int row) const;
  const Atmosphere& atmosphere() const { return atmosphere_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  // The altitude and cos sun zenith of node (column, row).
  double NodeAltitude(int row) const;
  double NodeMu(int column) const;

 private:
  Atmosphere atmosphere_;
  int columns_;
  int rows_;
  mutable std::mutex mutex_;
  mutable std::vector<std::optional<Rgb>> nodes_;
};

// A process-wide table per atmosphere (the last few used), so that every oracle call for the same scene
// shares its nodes.
std::shared_ptr<const SkyIrradianceTable> SharedSkyIrradianceTable(const Atmosphere& atmosphere);

}  // namespace sky::core
