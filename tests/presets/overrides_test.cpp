// ParseOverride and ApplyOverrides: JSON values and bare words, vector elements, validation like a
// file, unknown pointers, and the untouched fields.
#include "presets/overrides.h"

#include <gtest/gtest.h>

#include <vector>

namespace sky::presets {
namespace {

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const auto parsed = ParseOverride("/name=a=b");
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->pointer, "/name");
  EXPECT_EQ(parsed->value, "a=b");
  EXPECT_FALSE(ParseOverride("/mie/g").has_value());
  EXPECT_FALSE(ParseOverride("mie/g=1").has_value());
}

TEST(ApplyOverrides, SetsNumbersWordsAndVectorElements) {
  const std::vector<Override> overrides = {{"/sun/elevation_deg", "5"},
                                           {"/render/tonemap", "reinhard"},
                                           {"/sun/irradiance/1", "2.5"},
                                           {"/camera/position_km", "[1, 2, 3]"},
                                           {"/name", "Test sky"}};
  const LoadResult result = ApplyOverrides(Preset{}, overrides);
  ASSERT_TRUE(result.Ok());
  core::Scene expected;
  expected.sun.elevation_deg = 5.0;
  expected.render.tonemap = core::Tonemap::kReinhard;
  expected.sun.irradiance = {1.0, 2.5, 1.0};
  expected.camera.position_km = {1.0, 2.0, 3.0};
  EXPECT_EQ(result.preset->scene, expected);
  EXPECT_EQ(result.preset->name, "Test sky");
}

TEST(ApplyOverrides, ValidatesLikeAFile) {
  const std::vector<Override> overrides = {{"/mie/g", "2"}};
  const LoadResult result = ApplyOverrides(Preset{}, overrides);
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].ToString(), "/mie/g: must be in [-0.999, 0.999], got 2");
}

TEST(ApplyOverrides, RefusesPointersThatNameNoField) {
  for (const char* pointer : {"/mie/gg", "/sun/irradiance/3", "/sun", "/format", "/"}) {
    const std::vector<Override> overrides = {{pointer, "1"}};
    const LoadResult result = ApplyOverrides(Preset{}, overrides);
    EXPECT_FALSE(result.Ok()) << pointer;
    ASSERT_FALSE(result.diagnostics.empty()) << pointer;
    EXPECT_EQ(result.diagnostics[0].pointer, pointer);
  }
}

}  // namespace
}  // namespace sky::presets
