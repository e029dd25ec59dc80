// Sweeps (app/io/sweep.h): parsing names the bad part, values are evenly spaced with the ends exact, the
// value reaches the scene through the field table, and frame names take exactly one printf index.
#include "app/io/sweep.h"

#include <gtest/gtest.h>

#include "renderer/core/sun_arc.h"

namespace sky::app {
namespace {

TEST(ParseSweep, ReadsPointerRangeAndCount) {
  const SweepParse parsed = ParseSweep("/sun/elevation_deg=-6:60:67");
  ASSERT_TRUE(parsed.sweep) << parsed.error;
  EXPECT_EQ(parsed.sweep->pointer, "/sun/elevation_deg");
  EXPECT_EQ(parsed.sweep->from, -6.0);
  EXPECT_EQ(parsed.sweep->to, 60.0);
  EXPECT_EQ(parsed.sweep->count, 67);
  EXPECT_FALSE(parsed.sweep->integer);
  EXPECT_TRUE(ParseSweep("/render/view_samples=8:64:3").sweep->integer);
  EXPECT_TRUE(ParseSweep("/sun/irradiance/2=0:2:3").sweep);
  EXPECT_TRUE(ParseSweep("/sun/time_of_day_h=5:19:15").sweep);
}

TEST(ParseSweep, ErrorsNameTheBadPart) {
  const auto error = [](const char* text) { return ParseSweep(text).error; };
  EXPECT_EQ(error("/mie/gg=0:1:2").find("/mie/gg: is not a numeric preset field"), 0u)
      << error("/mie/gg=0:1:2");
  EXPECT_EQ(error("/sun/show_disk=0:1:2"), "/sun/show_disk: is not a number");
  EXPECT_NE(error("/sun/irradiance=0:1:2").find("/sun/irradiance/0"), std::string::npos);
  EXPECT_EQ(error("/sun/irradiance/3=0:1:2").find("/sun/irradiance/3:"), 0u);
  EXPECT_EQ(error("/mie/g=0:2:5"), "/mie/g: TO 2 is outside the field's range [-0.999, 0.999]");
  EXPECT_EQ(error("/mie/g=x:0.5:5"), "/mie/g: FROM must be a number, got \"x\"");
  EXPECT_EQ(error("/mie/g=0:nan:5"), "/mie/g: TO must be a number, got \"nan\"");
  for (const char* count : {"0", "-1", "1.5", "", "100001", "0x10", "+3"}) {
    EXPECT_EQ(error((std::string("/mie/g=0:0.5:") + count).c_str()),
              std::string("/mie/g: COUNT must be a whole number from 1 to 100000, got \"") + count + "\"")
        << count;
  }
  EXPECT_NE(error("/mie/g=0:0.5").find("expected FROM:TO:COUNT"), std::string::npos);
  EXPECT_NE(error("mie/g=0:1:2").find("expected POINTER=FROM:TO:COUNT"), std::string::npos);
  EXPECT_NE(error("/mie/g").find("expected POINTER=FROM:TO:COUNT"), std::string::npos);
  EXPECT_EQ(error("/sun/time_of_day_h=0:25:2"),
            "/sun/time_of_day_h: TO 25 is outside the field's range [0, 24]");
}

TEST(SweepValue, EvenlySpacedWithTheEndsIncluded) {
  const Sweep sweep = *ParseSweep("/sun/elevation_deg=-6:60:67").sweep;
  EXPECT_EQ(SweepValue(sweep, 0), -6.0);
  EXPECT_EQ(SweepValue(sweep, 66), 60.0);
  EXPECT_NEAR(SweepValue(sweep, 6), 0.0, 1e-12);
  for (int i = 1; i < 67; ++i) EXPECT_NEAR(SweepValue(sweep, i) - SweepValue(sweep, i - 1), 1.0, 1e-12);
  const Sweep down = *ParseSweep("/mie/g=0.9:0.1:3").sweep;
  EXPECT_NEAR(SweepValue(down, 1), 0.5, 1e-12);
  EXPECT_EQ(SweepValue(*ParseSweep("/mie/g=0.3:0.9:1").sweep, 0), 0.3);
  const Sweep samples = *ParseSweep("/render/view_samples=1:4:3").sweep;
  EXPECT_EQ(SweepValue(samples, 1), 3.0);  // 2.5 rounded
}

TEST(ApplySweepValue, SetsTheFieldOrMovesTheSunAlongItsArc) {
  const presets::Preset preset;
  const presets::LoadResult g = ApplySweepValue(preset, *ParseSweep("/mie/g=0.1:0.5:2").sweep, 0.5);
  ASSERT_TRUE(g.Ok());
  EXPECT_EQ(g.preset->scene.atmosphere.mie.g, 0.5);
  EXPECT_EQ(g.preset->scene.sun, preset.scene.sun);
  const presets::LoadResult red = ApplySweepValue(preset, *ParseSweep("/sun/irradiance/0=0:2:2").sweep, 2.0);
  ASSERT_TRUE(red.Ok());
  EXPECT_EQ(red.preset->scene.sun.irradiance, glm::dvec3(2.0, 1.0, 1.0));
  const presets::LoadResult evening =
      ApplySweepValue(preset, *ParseSweep("/sun/time_of_day_h=6:18:2").sweep, 18.0);
  ASSERT_TRUE(evening.Ok());
  EXPECT_NEAR(evening.preset->scene.sun.elevation_deg, 0.0, 1e-9);
  EXPECT_NEAR(core::TimeOfDay(evening.preset->scene.sun), 18.0, 1e-9);
  EXPECT_EQ(evening.preset->scene.sun.north_azimuth_deg, preset.scene.sun.north_azimuth_deg);
}

TEST(FramePattern, ExactlyOneIntegerIndex) {
  for (const char* good : {"frames/sky_%04d.png", "%d.png", "a%%b_%5d.exr", "x_%09d.hdr", "%0d.png"}) {
    EXPECT_EQ(CheckFramePattern(good), "") << good;
  }
  EXPECT_EQ(
      CheckFramePattern("sky.png"),
      "\"sky.png\": a sequence needs exactly one frame index (%d, %04d ...) in the output name, found 0");
  EXPECT_NE(CheckFramePattern("%d_%d.png").find("found 2"), std::string::npos);
  for (const char* bad :
       {"%s.png", "%x.png", "%.png", "%4.2d.png", "%123d.png", "%10d.png", "%-4d.png", "%"}) {
    EXPECT_NE(CheckFramePattern(bad).find("the frame index must be %d, %Nd or %0Nd"), std::string::npos)
        << bad;
  }
}

TEST(FramePattern, NamesFrames) {
  EXPECT_EQ(FrameFileName("frames/sky_%04d.png", 7), "frames/sky_0007.png");
  EXPECT_EQ(FrameFileName("frames/sky_%04d.png", 12345), "frames/sky_12345.png");
  EXPECT_EQ(FrameFileName("a%%b_%3d.exr", 5), "a%b_  5.exr");
  EXPECT_EQ(FrameFileName("%d.png", 0), "0.png");
}

}  // namespace
}  // namespace sky::app
