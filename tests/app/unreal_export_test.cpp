// The Unreal SkyAtmosphere export (app/io/unreal_export.h): the default Earth gives the component's own
// defaults, every built-in survives scene -> T3D text -> parse -> atmosphere, the units and colour splits,
// the warnings for what does not map, and the Python script's property names.
#include "app/io/unreal_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "presets/builtin_presets.h"

namespace sky::app {
namespace {

void ExpectNearRgb(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << "channel " << c;
}

// Unreal's defaults (USkyAtmosphereComponent's constructor) are Hillaire 2020's Earth, as ours.
TEST(ToUnreal, DefaultEarthGivesTheComponentsDefaults) {
  const UnrealSkyAtmosphere u = ToUnreal(core::Scene{}).component;
  const UnrealSkyAtmosphere defaults;
  EXPECT_DOUBLE_EQ(u.bottom_radius_km, 6360.0);
  EXPECT_DOUBLE_EQ(u.atmosphere_height_km, 100.0);  // ours; Unreal's default is 60
  EXPECT_NEAR(u.rayleigh_scattering_scale, defaults.rayleigh_scattering_scale, 1e-9);
  ExpectNearRgb(u.rayleigh_scattering, defaults.rayleigh_scattering, 1e-6);
  EXPECT_DOUBLE_EQ(u.rayleigh_exponential_distribution_km, 8.0);
  EXPECT_NEAR(u.mie_scattering_scale, defaults.mie_scattering_scale, 1e-9);
  ExpectNearRgb(u.mie_scattering, defaults.mie_scattering, 1e-12);
  EXPECT_NEAR(u.mie_absorption_scale, defaults.mie_absorption_scale, 1e-9);
  EXPECT_DOUBLE_EQ(u.mie_anisotropy, 0.8);
  EXPECT_DOUBLE_EQ(u.mie_exponential_distribution_km, 1.2);
  EXPECT_NEAR(u.other_absorption_scale, defaults.other_absorption_scale, 1e-9);
  ExpectNearRgb(u.other_absorption, defaults.other_absorption, 1e-6);
  EXPECT_DOUBLE_EQ(u.tent_tip_altitude_km, 25.0);
  EXPECT_DOUBLE_EQ(u.tent_width_km, 15.0);
  EXPECT_DOUBLE_EQ(u.tent_tip_value, 1.0);
  EXPECT_DOUBLE_EQ(u.multi_scattering_factor, 1.0);
}

TEST(SplitCoefficient, ColourTimesScaleLargestChannelOne) {
  glm::dvec3 colour;
  double scale = 0.0;
  SplitCoefficient({0.002, 0.004, 0.001}, &colour, &scale);
  EXPECT_DOUBLE_EQ(scale, 0.004);
  ExpectNearRgb(colour, {0.5, 1.0, 0.25}, 1e-15);
  SplitCoefficient({0.0, 0.0, 0.0}, &colour, &scale);
  EXPECT_EQ(scale, 0.0);
  ExpectNearRgb(colour, {1.0, 1.0, 1.0}, 0.0);
}

TEST(Srgb8, KnownValuesAndRoundTrip) {
  EXPECT_EQ(LinearToSrgb8(0.0), 0);
  EXPECT_EQ(LinearToSrgb8(1.0), 255);
  EXPECT_EQ(LinearToSrgb8(0.5), 188);  // 0.7354 x 255
  EXPECT_EQ(LinearToSrgb8(0.3), 149);
  for (int v = 0; v <= 255; ++v) EXPECT_EQ(LinearToSrgb8(Srgb8ToLinear(v)), v);
}

// scene -> T3D text -> parse -> atmosphere gives the preset's atmosphere back, for every built-in: exactly
// up to the text's ten decimals, the ground albedo up to its 8-bit sRGB step.
class UnrealRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(UnrealRoundTrip, AtmosphereSurvives) {
  const presets::LoadResult loaded = presets::LoadBuiltinPreset(GetParam());
  ASSERT_TRUE(loaded.Ok());
  const core::Scene& scene = loaded.preset->scene;
  const core::Atmosphere& a = scene.atmosphere;
  std::string error;
  const std::optional<UnrealSkyAtmosphere> parsed =
      ParseUnrealT3d(FormatUnrealT3d(ToUnreal(scene).component), &error);
  ASSERT_TRUE(parsed.has_value()) << error;
  const core::Atmosphere b = AtmosphereFromUnreal(*parsed, core::Atmosphere{});
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-6 * std::abs(y) + 2e-10; };
  EXPECT_TRUE(near(b.planet.radius_km, a.planet.radius_km));
  EXPECT_TRUE(near(b.planet.atmosphere_height_km, a.planet.atmosphere_height_km));
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(near(b.rayleigh.scattering_per_km[c], a.rayleigh.scattering_per_km[c])) << c;
    EXPECT_TRUE(near(b.mie.scattering_per_km[c], a.mie.scattering_per_km[c])) << c;
    EXPECT_TRUE(near(b.mie.absorption_per_km[c], a.mie.absorption_per_km[c])) << c;
    EXPECT_TRUE(near(b.ozone.absorption_per_km[c], a.ozone.absorption_per_km[c])) << c;
    // Half an 8-bit sRGB step, at most ~0.0025 in linear near 1.
    EXPECT_NEAR(b.planet.ground_albedo[c], a.planet.ground_albedo[c], 0.003) << c;
  }
  EXPECT_TRUE(near(b.rayleigh.scale_height_km, a.rayleigh.scale_height_km));
  EXPECT_TRUE(near(b.mie.scale_height_km, a.mie.scale_height_km));
  EXPECT_TRUE(near(b.mie.g, a.mie.g));
  EXPECT_TRUE(near(b.ozone.peak_altitude_km, a.ozone.peak_altitude_km));
  EXPECT_TRUE(near(b.ozone.half_width_km, a.ozone.half_width_km));
  EXPECT_DOUBLE_EQ(parsed->multi_scattering_factor, scene.render.multiple_scattering ? 1.0 : 0.0);
}

INSTANTIATE_TEST_SUITE_P(Builtins, UnrealRoundTrip,
                         ::testing::Values("earth-clear", "earth-sunset", "earth-hazy", "earth-orbit", "mars",
                                           "red-dwarf"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

TEST(ToUnreal, WarnsAboutWhatDoesNotMap) {
  core::Scene scene;
  scene.atmosphere.mie.phase = core::MiePhase::kCornetteShanks;
  scene.atmosphere.planet.ground_albedo = {0.1234, 0.1234, 0.1234};
  const UnrealExport cs = ToUnreal(scene);
  const auto mentions = [](const UnrealExport& e, const std::string& what) {
    for (const std::string& w : e.warnings) {
      if (w.find(what) != std::string::npos) return true;
    }
    for (const std::string& n : e.notes) {
      if (n.find(what) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(mentions(cs, "Cornette-Shanks"));
  EXPECT_TRUE(mentions(cs, "GroundAlbedo is an 8-bit sRGB FColor"));
  EXPECT_TRUE(mentions(cs, "SourceAngle"));
  scene.atmosphere.mie.phase = core::MiePhase::kHenyeyGreenstein;
  scene.atmosphere.planet.ground_albedo = {Srgb8ToLinear(100), Srgb8ToLinear(100), Srgb8ToLinear(100)};
  const UnrealExport hg = ToUnreal(scene);
  EXPECT_FALSE(mentions(hg, "Cornette-Shanks"));
  EXPECT_FALSE(mentions(hg, "GroundAlbedo"));
  EXPECT_FALSE(mentions(hg, "mie.g"));
  scene.atmosphere.mie.g = -0.3;
  EXPECT_TRUE(mentions(ToUnreal(scene), "mie.g: -0.3000 is negative"));
  scene.render.multiple_scattering = false;
  EXPECT_EQ(ToUnreal(scene).component.multi_scattering_factor, 0.0);
}

TEST(FormatUnrealT3d, ObjectBlockWithUnrealsTextSyntax) {
  const std::string t3d = FormatUnrealT3d(ToUnreal(core::Scene{}).component);
  EXPECT_EQ(t3d.rfind("Begin Object Class=/Script/Engine.SkyAtmosphereComponent ", 0), 0u) << t3d;
  EXPECT_NE(t3d.find("\n   RayleighScatteringScale=0.0331000000\n"), std::string::npos) << t3d;
  EXPECT_NE(t3d.find("\n   GroundAlbedo=(B=149,G=149,R=149,A=255)\n"), std::string::npos) << t3d;
  EXPECT_NE(t3d.find("\n   OtherTentDistribution=(TipAltitude=25.0000000000,TipValue=1.0000000000,"
                     "Width=15.0000000000)\n"),
            std::string::npos)
      << t3d;
  EXPECT_TRUE(t3d.ends_with("End Object\n"));
}

TEST(ParseUnrealT3d, NamesTheLineOfABadValue) {
  std::string error;
  EXPECT_FALSE(
      ParseUnrealT3d("Begin Object\n   MieAnisotropy=0.8\n   MieScattering=(R=1,G=x,B=1)\n", &error));
  EXPECT_EQ(error, "line 3: MieScattering: cannot read \"(R=1,G=x,B=1)\"");
}

TEST(FormatUnrealPython, SetsEveryProperty) {
  const std::string py = FormatUnrealPython(ToUnreal(core::Scene{}).component);
  for (const char* name :
       {"bottom_radius", "ground_albedo", "atmosphere_height", "multi_scattering_factor",
        "rayleigh_scattering_scale", "rayleigh_scattering", "rayleigh_exponential_distribution",
        "mie_scattering_scale", "mie_scattering", "mie_absorption_scale", "mie_absorption", "mie_anisotropy",
        "mie_exponential_distribution", "other_absorption_scale", "other_absorption",
        "other_tent_distribution"}) {
    EXPECT_NE(py.find(std::string("\"") + name + "\""), std::string::npos) << name;
  }
  EXPECT_NE(py.find("set_editor_property(name, value)"), std::string::npos);
  EXPECT_NE(py.find("unreal.SkyAtmosphereComponent"), std::string::npos);
}

}  // namespace
}  // namespace sky::app
