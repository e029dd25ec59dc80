// Phase functions integrate to 1 over the sphere (references.md), for both Mie phases and extreme g.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "renderer/core/atmosphere.h"
#include "renderer/core/geometry.h"

namespace sky::core {
namespace {

// 2 pi * integral over cos(theta) in [-1, 1]; split near +-1 where a strong forward peak lives.
template <class F>
double IntegrateOverSphere(F phase) {
  using Gk = boost::math::quadrature::gauss_kronrod<double, 61>;
  std::vector<double> points = {0.0};
  for (int k = 1; k <= 8; ++k) {
    points.push_back(1.0 - std::pow(10.0, -k));
    points.push_back(-(1.0 - std::pow(10.0, -k)));
  }
  points.push_back(1.0);
  points.push_back(-1.0);
  std::sort(points.begin(), points.end());
  double sum = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) sum += Gk::integrate(phase, points[i], points[i + 1], 15, 1e-10);
  return 2.0 * kPi * sum;
}

TEST(Phase, RayleighIntegratesToOne) {
  EXPECT_NEAR(IntegrateOverSphere([](double c) { return RayleighPhase(c); }), 1.0, 1e-10);
  EXPECT_NEAR(RayleighPhase(0.0), 3.0 / (16.0 * kPi), 1e-15);
  EXPECT_NEAR(RayleighPhase(1.0), 2.0 * RayleighPhase(0.0), 1e-15);
}

class MiePhaseTest : public ::testing::TestWithParam<double> {};

TEST_P(MiePhaseTest, CornetteShanksIntegratesToOne) {
  const double g = GetParam();
  EXPECT_NEAR(IntegrateOverSphere([g](double c) { return CornetteShanksPhase(c, g); }), 1.0, 1e-8) << "g=" << g;
}

TEST_P(MiePhaseTest, HenyeyGreensteinIntegratesToOne) {
  const double g = GetParam();
  EXPECT_NEAR(IntegrateOverSphere([g](double c) { return HenyeyGreensteinPhase(c, g); }), 1.0, 1e-8) << "g=" << g;
}

TEST_P(MiePhaseTest, MirroredAsymmetryMirrorsThePhase) {
  const double g = GetParam();
  for (double c : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
    EXPECT_NEAR(HenyeyGreensteinPhase(c, g), HenyeyGreensteinPhase(-c, -g), 1e-12 * HenyeyGreensteinPhase(c, g));
    EXPECT_NEAR(CornetteShanksPhase(c, g), CornetteShanksPhase(-c, -g), 1e-12 * CornetteShanksPhase(c, g));
  }
}

INSTANTIATE_TEST_SUITE_P(AsymmetryValues, MiePhaseTest,
                         ::testing::Values(-0.999, -0.99, -0.8, -0.3, 0.0, 0.3, 0.76, 0.8, 0.99, 0.999));

TEST(Phase, IsotropicAtZeroAsymmetry) {
  EXPECT_NEAR(HenyeyGreensteinPhase(0.7, 0.0), 1.0 / (4.0 * kPi), 1e-15);
  // Cornette-Shanks at g = 0 is the Rayleigh shape.
  EXPECT_NEAR(CornetteShanksPhase(0.7, 0.0), RayleighPhase(0.7), 1e-15);
}

TEST(Phase, ForwardPeakGrowsWithG) {
  EXPECT_GT(CornetteShanksPhase(1.0, 0.9), CornetteShanksPhase(1.0, 0.8));
  EXPECT_GT(CornetteShanksPhase(-1.0, 0.8), CornetteShanksPhase(-1.0, 0.9));
}

TEST(Phase, ClampsOutOfRangeInputs) {
  Mie mie;
  mie.g = 1.0;  // would divide by zero at cos = 1
  EXPECT_TRUE(std::isfinite(MiePhaseValue(mie, 1.0)));
  EXPECT_TRUE(std::isfinite(RayleighPhase(1.0000001)));
  EXPECT_EQ(CornetteShanksPhase(1.0000001, 0.5), CornetteShanksPhase(1.0, 0.5));
}

}  // namespace
}  // namespace sky::core
