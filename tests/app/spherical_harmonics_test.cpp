// Order-2 SH (app/io/spherical_harmonics.h) against analytic projections: a constant sky, clamped-cosine
// lobes about several axes (Funk-Hecke: their coefficients are A_l Y_lm(axis)), the basis' orthonormality,
// and the equirect texel directions against the renderer's own mapping.
#include "app/io/spherical_harmonics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "app/io/sh_export.h"

#include "renderer/sky_params.h"

namespace sky::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kWidth = 512;
constexpr int kHeight = 256;

template <typename Radiance>
std::vector<float> Equirect(Radiance radiance) {
  std::vector<float> rgba;
  rgba.reserve(std::size_t(kWidth) * kHeight * 4);
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      const glm::dvec3 value = radiance(EquirectTexelDirection(i, j, kWidth, kHeight));
      for (const double v : {value.r, value.g, value.b, 1.0}) rgba.push_back(static_cast<float>(v));
    }
  }
  return rgba;
}

TEST(EquirectTexelDirection, IsTheRenderersMapping) {
  for (int j : {0, 7, 63, 127}) {
    for (int i : {0, 5, 100, 255}) {
      const glm::dvec3 a = EquirectTexelDirection(i, j, 256, 128);
      const glm::dvec3 b = render::EquirectDirection(i, j, 256, 128);
      EXPECT_NEAR(glm::length(a - b), 0.0, 1e-15) << i << "," << j;
    }
  }
}

// A white sky of radiance L: L_00 = L sqrt(4 pi), nothing else; irradiance pi L in every direction.
TEST(ProjectEquirect, ConstantSky) {
  const glm::dvec3 sky(0.5, 1.0, 2.0);
  const ShRgb radiance = ProjectEquirect(Equirect([&](const glm::dvec3&) { return sky; }), kWidth, kHeight);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(radiance[0][c], sky[c] * std::sqrt(4.0 * kPi), 1e-6 * sky[c]);
  // Texel-centre sampling of the x^2, y^2, z^2 terms within a row: ~1e-5 at 512 x 256.
  for (int k = 1; k < kShCount; ++k) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(radiance[k][c], 0.0, 5e-5 * sky[c]) << k;
  }
  const ShRgb irradiance = IrradianceFromRadiance(radiance);
  for (const glm::dvec3 n :
       {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, -3))}) {
    const glm::dvec3 e = EvaluateSh(irradiance, n);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e[c], kPi * sky[c], 1e-4 * sky[c]);
  }
}

// L(w) = max(0, w . a): by the Funk-Hecke theorem L_lm = A_l Y_lm(a) with A = (pi, 2 pi / 3, pi / 4), and
// the irradiance coefficients are A_l^2 Y_lm(a).
class CosineLobe : public ::testing::TestWithParam<glm::dvec3> {};

TEST_P(CosineLobe, MatchesFunkHecke) {
  const glm::dvec3 axis = glm::normalize(GetParam());
  const ShRgb radiance = ProjectEquirect(
      Equirect([&](const glm::dvec3& w) { return glm::dvec3(std::max(0.0, glm::dot(w, axis))); }), kWidth,
      kHeight);
  const ShRgb irradiance = IrradianceFromRadiance(radiance);
  const ShBasis y = EvaluateShBasis(axis);
  for (int k = 0; k < kShCount; ++k) {
    const double a = kCosineLobe[ShBand(k)];
    // The clamp's kink sits between texel centres: quadrature error ~1e-4 at 512 x 256.
    EXPECT_NEAR(radiance[k].g, a * y[k], 2e-4) << "k " << k;
    EXPECT_NEAR(irradiance[k].g, a * a * y[k], 2e-4) << "k " << k;
  }
  // The irradiance facing the lobe: 2 pi / 3 for the true integral; order 2 gives, by the addition theorem,
  // sum_l A_l^2 (2l + 1) / (4 pi) = pi / 4 + pi / 3 + 5 pi / 64.
  const double expected = kPi * kPi / (4.0 * kPi) + (4.0 * kPi * kPi / 9.0) * 3.0 / (4.0 * kPi) +
                          (kPi * kPi / 16.0) * 5.0 / (4.0 * kPi);
  EXPECT_NEAR(EvaluateSh(irradiance, axis).g, expected, 5e-4);
  EXPECT_NEAR(expected, 2.0 * kPi / 3.0, 0.04);  // order 2 is within 2 % of the true irradiance
}

INSTANTIATE_TEST_SUITE_P(Axes, CosineLobe,
                         ::testing::Values(glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1),
                                           glm::dvec3(1, 2, -3), glm::dvec3(-0.3, -1, 0.4)),
                         [](const auto& info) { return "axis" + std::to_string(info.index); });

// Orthonormality of the basis: the projection of Y_k itself gives the unit vector e_k.
TEST(EvaluateShBasis, IsOrthonormal) {
  for (int k = 0; k < kShCount; ++k) {
    const ShRgb sh = ProjectEquirect(
        Equirect([&](const glm::dvec3& w) { return glm::dvec3(EvaluateShBasis(w)[k]); }), kWidth, kHeight);
    for (int q = 0; q < kShCount; ++q) EXPECT_NEAR(sh[q].r, q == k ? 1.0 : 0.0, 1e-4) << k << " " << q;
  }
}

}  // namespace
}  // namespace sky::app

namespace sky::app {
namespace {

// The export-sh document parses as JSON, names its conventions, and holds the coefficients it was given
// (radiance) and A_l times them (irradiance).
TEST(ShIrradianceJson, HoldsBothSetsOfCoefficients) {
  ShRgb radiance{};
  for (int k = 0; k < kShCount; ++k) radiance[k] = glm::dvec3(0.1 * (k + 1), -0.01 * k, 1e-3);
  const nlohmann::json json = nlohmann::json::parse(ShIrradianceJson("a \"b\".json", radiance, 64, 32));
  EXPECT_EQ(json.at("format"), "skyeditor-sh-irradiance");
  EXPECT_EQ(json.at("preset"), "a \"b\".json");
  EXPECT_EQ(json.at("order").size(), 9u);
  EXPECT_EQ(json.at("map").at("width"), 64);
  ASSERT_EQ(json.at("irradiance").size(), 9u);
  ASSERT_EQ(json.at("radiance").size(), 9u);
  for (int k = 0; k < kShCount; ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(json["radiance"][k][c].get<double>(), radiance[k][c], 1e-9);
      EXPECT_NEAR(json["irradiance"][k][c].get<double>(), kCosineLobe[ShBand(k)] * radiance[k][c], 1e-8);
    }
  }
  EXPECT_NE(json.at("irradiance_is").get<std::string>().find("pi/4"), std::string::npos);
}

}  // namespace
}  // namespace sky::app
