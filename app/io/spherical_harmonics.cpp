// Order-2 real spherical harmonics; see spherical_harmonics.h.
#include "app/io/spherical_harmonics.h"

#include <cmath>

#include "renderer/core/geometry.h"

namespace sky::app {
namespace {
constexpr double kPi = 3.14159265358979323846;
// The normalisations exactly:
// 1/2 sqrt(1/pi), sqrt(3/(4 pi)), 1/2 sqrt(15/pi), 1/4 sqrt(5/pi), 1/4 sqrt(15/pi).
const double kY0 = 0.5 / std::sqrt(kPi);
const double kY1 = std::sqrt(3.0 / (4.0 * kPi));
const double kY2 = 0.5 * std::sqrt(15.0 / kPi);
const double kY20 = 0.25 * std::sqrt(5.0 / kPi);
const double kY22 = 0.25 * std::sqrt(15.0 / kPi);
}  // namespace

ShBasis EvaluateShBasis(const glm::dvec3& d) {
  return {kY0,
          kY1 * d.y,
          kY1 * d.z,
          kY1 * d.x,
          kY2 * d.x * d.y,
          kY2 * d.y * d.z,
          kY20 * (3.0 * d.z * d.z - 1.0),
          kY2 * d.x * d.z,
          kY22 * (d.x * d.x - d.y * d.y)};
}

glm::dvec3 EquirectTexelDirection(int i, int j, int width, int height) {
  const double azimuth = -180.0 + 360.0 * (i + 0.5) / width;
  const double elevation = 90.0 - 180.0 * (j + 0.5) / height;
  return core::DirectionFromAngles(elevation, azimuth);
}

ShRgb ProjectEquirect(std::span<const float> rgba, int width, int height) {
  ShRgb sh{};
  if (width <= 0 || height <= 0 || rgba.size() < static_cast<std::size_t>(width) * height * 4) return sh;
  for (int j = 0; j < height; ++j) {
    const double top = core::Radians(90.0 - 180.0 * j / height);
    const double bottom = core::Radians(90.0 - 180.0 * (j + 1) / height);
    const double solid_angle = (2.0 * kPi / width) * (std::sin(top) - std::sin(bottom));
    for (int i = 0; i < width; ++i) {
      const float* p = &rgba[(static_cast<std::size_t>(j) * width + i) * 4];
      const glm::dvec3 radiance(p[0], p[1], p[2]);
      const ShBasis basis = EvaluateShBasis(EquirectTexelDirection(i, j, width, height));
      for (int k = 0; k < kShCount; ++k) sh[k] += radiance * (basis[k] * solid_angle);
    }
  }
  return sh;
}

int ShBand(int index) { return index == 0 ? 0 : index < 4 ? 1 : 2; }

ShRgb IrradianceFromRadiance(const ShRgb& radiance) {
  ShRgb irradiance{};
  for (int k = 0; k < kShCount; ++k) irradiance[k] = radiance[k] * kCosineLobe[ShBand(k)];
  return irradiance;
}

glm::dvec3 EvaluateSh(const ShRgb& coefficients, const glm::dvec3& direction) {
  const ShBasis basis = EvaluateShBasis(direction);
  glm::dvec3 value(0.0);
  for (int k = 0; k < kShCount; ++k) value += coefficients[k] * basis[k];
  return value;
}

}  // namespace sky::app
