// Order-2 (9-coefficient) real spherical harmonics of an environment map: projection of an equirect image
// with exact texel solid angles, and the cosine convolution that turns radiance into irradiance
// (Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance Environment Maps"). Pure.
#pragma once

#include <array>
#include <span>

#include <glm/vec3.hpp>

namespace sky::app {

inline constexpr int kShCount = 9;
using ShBasis = std::array<double, kShCount>;
using ShRgb = std::array<glm::dvec3, kShCount>;

// The real basis of Ramamoorthi & Hanrahan 2001 (section 2, eq. 3) evaluated at the unit direction
// (x, y, z), in the order (l, m) = (0,0), (1,-1), (1,0), (1,1), (2,-2), (2,-1), (2,0), (2,1), (2,2):
//   0.282095; 0.488603 y, 0.488603 z, 0.488603 x; 1.092548 xy, 1.092548 yz, 0.315392 (3z^2 - 1),
//   1.092548 xz, 0.546274 (x^2 - y^2)
// (orthonormal over the sphere). x, y, z are the world axes of docs/conventions.md: +Y is up, so the
// zonal l = 2 term is about the horizontal Z axis, as the formulas say; no axis is swapped.
ShBasis EvaluateShBasis(const glm::dvec3& direction);

// L_lm = integral of L(w) Y_lm(w) dw over the sphere, from an equirect image (`rgba`, width * height * 4,
// row 0 at the top; column i at azimuth -180 + 360 (i + 0.5) / W, row j at elevation 90 - 180 (j + 0.5) / H,
// docs/cli.md). Each texel is weighted by its exact solid angle (2 pi / W) (sin e_top - sin e_bottom) and
// its radiance taken at its centre direction.
ShRgb ProjectEquirect(std::span<const float> rgba, int width, int height);

// The direction of the centre of equirect texel (i, j), as the renderer maps it.
glm::dvec3 EquirectTexelDirection(int i, int j, int width, int height);

// Irradiance coefficients E_lm = A_l L_lm with the clamped-cosine kernel A_0 = pi, A_1 = 2 pi / 3,
// A_2 = pi / 4 (Ramamoorthi & Hanrahan 2001, eq. 8 and 9): E(n) = sum E_lm Y_lm(n) is the irradiance on a
// surface with normal n (no 1/pi: divide by pi for the outgoing radiance of a white Lambertian surface).
ShRgb IrradianceFromRadiance(const ShRgb& radiance);
inline constexpr std::array<double, 3> kCosineLobe = {
    3.14159265358979323846, 2.0 * 3.14159265358979323846 / 3.0, 3.14159265358979323846 / 4.0};
// The band l of coefficient index k (0, 1, 1, 1, 2, 2, 2, 2, 2).
int ShBand(int index);

// sum_k coefficients[k] Y_k(direction).
glm::dvec3 EvaluateSh(const ShRgb& coefficients, const glm::dvec3& direction);

}  // namespace sky::app
