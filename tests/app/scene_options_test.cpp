// The rendering commands' shared options (app/cli/scene_options.h) on a CLI11 app of their own: what parses,
// what is a usage error, the image-size check, and loading a preset with its --set overrides.
#include "app/cli/scene_options.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "renderer/image_limits.h"

namespace sky::app {
namespace {

// A root app with one subcommand carrying the scene options, as the commands register them.
struct Parser {
  explicit Parser(bool with_cube = false) {
    command = root.add_subcommand("render");
    AddSceneOptions(command, &options, with_cube);
  }
  void Parse(const std::string& arguments) { root.parse("render " + arguments, false); }
  CLI::App root{"test"};
  CLI::App* command = nullptr;
  SceneOptions options;
};

struct Streams {
  std::ostringstream out;
  std::ostringstream err;
  CommandContext context{out, err};
};

TEST(SceneOptions, ParsesSizeProjectionAndEverySetInOrder) {
  Parser parser;
  parser.Parse("--set /mie/g=0.5 --width 64 --height 32 --projection equirect --set /sun/elevation_deg=5");
  EXPECT_EQ(parser.options.width, 64);
  EXPECT_EQ(parser.options.height, 32);
  EXPECT_EQ(parser.options.projection, "equirect");
  EXPECT_EQ(ProjectionOf(parser.options), render::Projection::kEquirect);
  EXPECT_FALSE(IsCube(parser.options));
  ASSERT_EQ(parser.options.overrides.size(), 2u);
  EXPECT_EQ(parser.options.overrides[0], "/mie/g=0.5");
  EXPECT_EQ(parser.options.overrides[1], "/sun/elevation_deg=5");
}

TEST(SceneOptions, WithoutOptionsThePresetsCameraAtTheDefaultSize) {
  Parser parser;
  parser.Parse("");
  EXPECT_EQ(ProjectionOf(parser.options), render::Projection::kPerspective);  // docs/cli.md: the default
  EXPECT_TRUE(parser.options.overrides.empty());
  EXPECT_GE(parser.options.width, 1);
  EXPECT_GE(parser.options.height, 1);
}

TEST(SceneOptions, SizesAreDecimalIntegersWithinTheImageLimit) {
  for (const std::string bad : {"0x40", "1e3", "+5", "0", "-1", "abc", "64.0"}) {
    Parser parser;
    EXPECT_THROW(parser.Parse("--width " + bad), CLI::ParseError) << bad;
  }
  Parser too_tall;
  EXPECT_THROW(too_tall.Parse("--height " + std::to_string(render::kMaxImageDimension + 1)), CLI::ParseError);
  Parser largest;
  EXPECT_NO_THROW(largest.Parse("--height " + std::to_string(render::kMaxImageDimension)));
  EXPECT_EQ(largest.options.height, render::kMaxImageDimension);
}

TEST(SceneOptions, CubeOnlyWhereTheCommandOffersIt) {
  Parser plain;
  EXPECT_THROW(plain.Parse("--projection cube"), CLI::ParseError);
  Parser with_cube(true);
  with_cube.Parse("--projection cube");
  EXPECT_TRUE(IsCube(with_cube.options));
  Parser unknown(true);
  EXPECT_THROW(unknown.Parse("--projection fisheye"), CLI::ParseError);
}

TEST(SceneOptions, SetTakesOneValuePerUse) {
  Parser parser;
  EXPECT_THROW(parser.Parse("--set /mie/g=0.5 /sun/elevation_deg=5"), CLI::ParseError);
}

TEST(DecimalInteger, DigitsWithAnOptionalMinusOnly) {
  const CLI::Validator check = DecimalInteger();
  for (std::string good : {"0", "12", "-3", "007"}) EXPECT_EQ(check(good), "") << good;
  for (std::string bad : {"", "-", "0x40", "0b11", "1e3", "+5", " 5", "5 ", "--5", "1.5"}) {
    EXPECT_NE(check(bad), "") << bad;
  }
}

TEST(CheckSceneSize, ThePixelLimitNamesTheCommandAndTheSize) {
  Streams streams;
  SceneOptions options;
  options.width = render::kMaxImageDimension;
  options.height = static_cast<int>(render::kMaxImagePixels / render::kMaxImageDimension);
  EXPECT_TRUE(CheckSceneSize("render", options, streams.context));
  EXPECT_EQ(streams.err.str(), "");
  options.height += 1;  // one row past the pixel limit
  EXPECT_FALSE(CheckSceneSize("render", options, streams.context));
  EXPECT_EQ(streams.err.str().rfind("skyeditor render: --width " + std::to_string(options.width) +
                                        " --height " + std::to_string(options.height) + ": ",
                                    0),
            0u)
      << streams.err.str();
}

TEST(LoadScene, OverridesChangeOnlyTheirFieldsInOrder) {
  Streams streams;
  int code = -1;
  const std::optional<core::Scene> plain =
      LoadScene("render", "builtin:earth-clear", SceneOptions{}, streams.context, &code);
  ASSERT_TRUE(plain.has_value()) << streams.err.str();
  EXPECT_EQ(code, kExitOk);

  SceneOptions options;
  options.overrides = {"/sun/elevation_deg=5", "/mie/g=0.5", "/mie/g=0.7"};
  const std::optional<core::Scene> changed =
      LoadScene("render", "builtin:earth-clear", options, streams.context, &code);
  ASSERT_TRUE(changed.has_value()) << streams.err.str();
  EXPECT_EQ(code, kExitOk);
  core::Scene expected = *plain;
  expected.sun.elevation_deg = 5.0;
  expected.atmosphere.mie.g = 0.7;  // the last use wins
  EXPECT_EQ(*changed, expected);
  EXPECT_EQ(streams.err.str(), "");
}

TEST(LoadScene, AMalformedSetIsAUsageError) {
  Streams streams;
  SceneOptions options;
  options.overrides = {"/mie/g"};
  int code = -1;
  EXPECT_FALSE(LoadScene("bench", "builtin:earth-clear", options, streams.context, &code).has_value());
  EXPECT_EQ(code, kExitUsage);
  EXPECT_NE(streams.err.str().find("skyeditor bench: --set /mie/g: "), std::string::npos)
      << streams.err.str();
}

TEST(LoadScene, AnInvalidValueOrPresetIsAFailureNamingThePreset) {
  Streams streams;
  SceneOptions options;
  options.overrides = {"/mie/g=2"};
  int code = -1;
  EXPECT_FALSE(LoadScene("render", "builtin:earth-clear", options, streams.context, &code).has_value());
  EXPECT_EQ(code, kExitFailure);
  EXPECT_NE(streams.err.str().find("builtin:earth-clear: error: /mie/g"), std::string::npos)
      << streams.err.str();

  Streams missing;
  code = -1;
  EXPECT_FALSE(LoadScene("render", "builtin:venus", SceneOptions{}, missing.context, &code).has_value());
  EXPECT_EQ(code, kExitFailure);
  EXPECT_NE(missing.err.str().find("builtin:venus: error: "), std::string::npos) << missing.err.str();
}

}  // namespace
}  // namespace sky::app
