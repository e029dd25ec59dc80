// Colour × scale <-> coefficients and the logarithmic slider.
#include "ui/coefficient_color.h"

#include <gtest/gtest.h>

namespace sky::ui {
namespace {

TEST(ColorScale, LargestChannelIsOneAndRoundTrips) {
  const core::Rgb rayleigh{5.802e-3, 13.558e-3, 33.100e-3};
  const ColorScale cs = ToColorScale(rayleigh);
  EXPECT_DOUBLE_EQ(cs.scale, 33.100e-3);
  EXPECT_DOUBLE_EQ(cs.color.b, 1.0);
  EXPECT_NEAR(cs.color.r, 5.802 / 33.1, 1e-15);
  const core::Rgb back = ToCoefficients(cs);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], rayleigh[c], 1e-18);
}

TEST(ColorScale, ZeroKeepsAWhiteColour) {
  const ColorScale cs = ToColorScale(core::Rgb(0.0));
  EXPECT_EQ(cs.scale, 0.0);
  EXPECT_EQ(cs.color, core::Rgb(1.0));
  EXPECT_EQ(ToCoefficients({cs.color, 0.01}), core::Rgb(0.01));
}

TEST(ColorScale, NegativeChannelsAndOutOfRangeColoursAreClamped) {
  const ColorScale cs = ToColorScale({-1.0, 0.5, 0.25});
  EXPECT_EQ(cs.color, core::Rgb(0.0, 1.0, 0.5));
  EXPECT_EQ(ToCoefficients({core::Rgb(2.0, -1.0, 0.5), 2.0}), core::Rgb(2.0, 0.0, 1.0));
  EXPECT_EQ(ToCoefficients({core::Rgb(1.0), -3.0}), core::Rgb(0.0));
}

TEST(LogSlider, EndsAndMiddle) {
  EXPECT_DOUBLE_EQ(LogSliderValue(0.0, 1e-4, 1.0), 1e-4);
  EXPECT_DOUBLE_EQ(LogSliderValue(1.0, 1e-4, 1.0), 1.0);
  EXPECT_NEAR(LogSliderValue(0.5, 1e-4, 1.0), 1e-2, 1e-15);
  EXPECT_DOUBLE_EQ(LogSliderValue(7.0, 1e-4, 1.0), 1.0);  // clamped
}

TEST(LogSlider, PositionInvertsValue) {
  for (double p : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0}) {
    EXPECT_NEAR(LogSliderPosition(LogSliderValue(p, 1e-5, 100.0), 1e-5, 100.0), p, 1e-12);
  }
  EXPECT_EQ(LogSliderPosition(0.0, 1e-5, 100.0), 0.0);
  EXPECT_EQ(LogSliderPosition(1e9, 1e-5, 100.0), 1.0);
}

}  // namespace
}  // namespace sky::ui
