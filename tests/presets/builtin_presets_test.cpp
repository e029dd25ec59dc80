// The built-in presets: the six are embedded, match their files under resources/presets, load
// without any diagnostic, survive load -> save -> load, and earth-clear is exactly the defaults.
#include "presets/builtin_presets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "renderer/core/sun_arc.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
namespace {

using testing::Dump;

const std::filesystem::path kPresetDir = testing::kSourceDir / "resources" / "presets";

std::set<std::string> PresetFileNames() {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kPresetDir)) {
    if (entry.path().extension() == ".json") names.insert(entry.path().stem().string());
  }
  return names;
}

TEST(BuiltinPresets, TheSixShipInTheBinary) {
  std::set<std::string> listed;
  for (const BuiltinPresetInfo& info : ListBuiltinPresets()) {
    listed.insert(info.name);
    EXPECT_FALSE(info.title.empty()) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_EQ(info.description.find('\n'), std::string::npos) << info.name;
  }
  const std::set<std::string> required = {"earth-clear", "earth-sunset", "earth-hazy", "earth-orbit", "mars"};
  for (const std::string& name : required) EXPECT_TRUE(listed.count(name)) << name;
  EXPECT_EQ(listed.size(), 6u);  // the five above and one exotic planet
  EXPECT_EQ(listed, PresetFileNames());
  EXPECT_TRUE(listed.count(std::string(kDefaultBuiltinPreset)));
}

TEST(BuiltinPresets, EmbeddedTextIsTheResourceFile) {
  for (const std::string& name : PresetFileNames()) {
    const std::optional<std::string_view> text = BuiltinPresetText(name);
    ASSERT_TRUE(text.has_value()) << name;
    EXPECT_EQ(*text, testing::ReadFile(kPresetDir / (name + ".json"))) << name;
  }
}

TEST(BuiltinPresets, EachLoadsCleanlyAndRoundTrips) {
  for (const BuiltinPresetInfo& info : ListBuiltinPresets()) {
    const LoadResult loaded = LoadPreset(std::string(kBuiltinPrefix) + info.name);
    ASSERT_TRUE(loaded.Ok()) << info.name << "\n" << Dump(loaded.diagnostics);
    EXPECT_TRUE(loaded.diagnostics.empty()) << info.name << "\n" << Dump(loaded.diagnostics);

    testing::ScratchDir dir;
    const std::filesystem::path path = dir.Path() / (info.name + ".json");
    Preset edited = *loaded.preset;
    // Unknown keys ride along through a save.
    const LoadResult with_unknown =
        ParsePreset(ToJson(edited).insert(1, R"("x-origin": ")" + info.name + R"(", )"));
    ASSERT_TRUE(with_unknown.Ok()) << Dump(with_unknown.diagnostics);
    edited = *with_unknown.preset;
    ASSERT_FALSE(edited.unknown_json.empty());

    const WriteResult saved = SavePresetFile(path, edited);
    ASSERT_TRUE(saved.Ok()) << saved.error;
    const LoadResult reloaded = LoadPresetFile(path);
    ASSERT_TRUE(reloaded.Ok()) << Dump(reloaded.diagnostics);
    EXPECT_EQ(reloaded.preset->scene, loaded.preset->scene) << info.name;
    EXPECT_EQ(reloaded.preset->name, loaded.preset->name) << info.name;
    EXPECT_EQ(reloaded.preset->description, loaded.preset->description) << info.name;
    EXPECT_EQ(reloaded.preset->unknown_json, edited.unknown_json) << info.name;
    EXPECT_EQ(testing::ReadFile(path), ToJson(*reloaded.preset))
        << info.name;  // saving again changes nothing
  }
}

// Field for field the defaults but for the ground's albedo: land (grass and scrub, 0.1/0.12/0.07) where the
// defaults keep the references' grey 0.3 (the terrain and the ground share it since the terrain covers the
// planet, and 0.3 reads as snow).
TEST(BuiltinPresets, EarthClearIsTheSceneDefaultsOnLand) {
  const LoadResult loaded = LoadBuiltinPreset(kDefaultBuiltinPreset);
  ASSERT_TRUE(loaded.Ok()) << Dump(loaded.diagnostics);
  core::Scene expected;
  expected.atmosphere.planet.ground_albedo = {0.1, 0.12, 0.07};
  EXPECT_EQ(loaded.preset->scene, expected);
}

// The time of day agrees with every built-in: each sun lies on its arc, so the slider starts where
// the sun is and a nudge moves it a quarter degree a minute (not 0 -> 131 deg as before issue 13).
TEST(BuiltinPresets, EachSunLiesOnItsTimeOfDayArc) {
  for (const BuiltinPresetInfo& info : ListBuiltinPresets()) {
    const LoadResult loaded = LoadBuiltinPreset(info.name);
    ASSERT_TRUE(loaded.Ok()) << info.name;
    core::Sun sun = loaded.preset->scene.sun;
    EXPECT_TRUE(core::OnArc(sun)) << info.name << " at " << core::TimeOfDay(sun) << " h";
    const double azimuth = sun.azimuth_deg;
    core::SetTimeOfDay(sun, core::TimeOfDay(sun) + 1.0 / 60.0);
    EXPECT_NEAR(std::remainder(sun.azimuth_deg - azimuth, 360.0), 0.25, 1e-6) << info.name;
  }
  const LoadResult sunset = LoadBuiltinPreset("earth-sunset");
  ASSERT_TRUE(sunset.Ok());
  EXPECT_GT(core::TimeOfDay(sunset.preset->scene.sun), 17.0);  // an evening, stated in the file
}

TEST(BuiltinPresets, EachDiffersFromTheDefaultsWhereItsNameSays) {
  const auto scene = [](std::string_view name) {
    const LoadResult loaded = LoadBuiltinPreset(name);
    EXPECT_TRUE(loaded.Ok()) << name << "\n" << Dump(loaded.diagnostics);
    return loaded.preset.value_or(Preset{}).scene;
  };
  const core::Scene defaults;
  const core::Scene sunset = scene("earth-sunset");
  EXPECT_GT(sunset.sun.elevation_deg, 0.0);
  EXPECT_LE(sunset.sun.elevation_deg, 5.0);
  EXPECT_EQ(sunset.atmosphere.planet.ground_albedo, scene("earth-clear").atmosphere.planet.ground_albedo);
  core::Atmosphere sunset_air = sunset.atmosphere;
  sunset_air.planet.ground_albedo = defaults.atmosphere.planet.ground_albedo;
  EXPECT_EQ(sunset_air, defaults.atmosphere);

  const core::Scene hazy = scene("earth-hazy");
  EXPECT_GT(hazy.atmosphere.mie.scattering_per_km.g, 5 * defaults.atmosphere.mie.scattering_per_km.g);

  const core::Scene orbit = scene("earth-orbit");
  EXPECT_GE(orbit.camera.position_km.y, 300.0);
  EXPECT_TRUE(orbit.terrain.enabled);      // the planet-wide terrain, seen from orbit
  EXPECT_LT(orbit.camera.pitch_deg, 0.0);  // looking down at the limb

  const core::Scene mars = scene("mars");
  EXPECT_EQ(mars.atmosphere.planet.radius_km, 3390.0);
  EXPECT_NEAR(mars.atmosphere.mie.scale_height_km, 11.0, 0.5);
  EXPECT_LT(mars.atmosphere.rayleigh.scattering_per_km.b,
            defaults.atmosphere.rayleigh.scattering_per_km.b / 10);
  EXPECT_GT(mars.atmosphere.mie.absorption_per_km.b,
            mars.atmosphere.mie.absorption_per_km.r);  // reddish dust
}

TEST(LoadPreset, UnknownBuiltinListsTheAvailableOnes) {
  const LoadResult result = LoadPreset("builtin:venus");
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_NE(result.diagnostics[0].message.find("venus"), std::string::npos);
  EXPECT_NE(result.diagnostics[0].message.find("earth-clear"), std::string::npos);
}

TEST(LoadPreset, PathsAreFiles) {
  const LoadResult from_file = LoadPreset((kPresetDir / "mars.json").string());
  ASSERT_TRUE(from_file.Ok()) << Dump(from_file.diagnostics);
  EXPECT_EQ(from_file.preset->scene, LoadBuiltinPreset("mars").preset->scene);
}

TEST(LoadPresetFile, MissingFileNamesThePath) {
  const std::string path = "/nonexistent-skyeditor-dir/preset.json";
  const LoadResult result = LoadPresetFile(path);
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_NE(result.diagnostics[0].ToString().find(path), std::string::npos)
      << result.diagnostics[0].ToString();
  EXPECT_NE(result.diagnostics[0].ToString().find("No such file"), std::string::npos);
}

TEST(LoadPresetFile, DirectoryIsAnError) {
  const LoadResult result = LoadPresetFile(kPresetDir);
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_NE(result.diagnostics[0].message.find(kPresetDir.string()), std::string::npos);
}

}  // namespace
}  // namespace sky::presets
