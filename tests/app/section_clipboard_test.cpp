// Copy and paste of an inspector section as preset JSON, validated by the preset format.
#include "app/editor/section_clipboard.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "presets/builtin_presets.h"

namespace sky::app {
namespace {

presets::Preset Sunset() {
  const presets::LoadResult loaded = presets::LoadPreset("builtin:earth-sunset");
  EXPECT_TRUE(loaded.Ok());
  return *loaded.preset;
}

TEST(SectionClipboard, CopyHoldsTheSectionsFieldsOnly) {
  presets::Preset preset = Sunset();
  preset.scene.atmosphere.mie.g = 0.7;
  preset.unknown_json = R"({"mie": {"colour": "grey"}, "extra": 1})";
  const nlohmann::json copied = nlohmann::json::parse(SectionJson(preset, "mie"));
  ASSERT_EQ(copied.size(), 1u);
  ASSERT_TRUE(copied.contains("mie"));
  EXPECT_EQ(copied["mie"]["g"], 0.7);
  EXPECT_FALSE(copied["mie"].contains("colour"));  // an unknown key stays behind
  EXPECT_EQ(SectionJson(preset, "nonsense"), "");
  // The keys in the preset file's order (the field table's), not sorted.
  const std::string text = SectionJson(preset, "mie");
  EXPECT_LT(text.find("\"scattering_per_km\""), text.find("\"g\""));
}

TEST(SectionClipboard, ACopyPastedIntoAnotherPresetCarriesTheSection) {
  presets::Preset source = Sunset();
  source.scene.atmosphere.mie.g = 0.62;
  source.scene.atmosphere.mie.scale_height_km = 3.5;
  presets::Preset target;
  const SectionPaste paste = PasteSection(target, "mie", SectionJson(source, "mie"));
  ASSERT_TRUE(paste.scene) << paste.error;
  EXPECT_EQ(paste.scene->atmosphere.mie, source.scene.atmosphere.mie);
  core::Scene rest = *paste.scene;
  rest.atmosphere.mie = target.scene.atmosphere.mie;
  EXPECT_EQ(rest, target.scene);  // nothing outside the section changed
}

TEST(SectionClipboard, TheSectionsObjectAloneReplacesOnlyTheKeysGiven) {
  presets::Preset preset = Sunset();
  const SectionPaste paste = PasteSection(preset, "mie", R"({"g": 0.5})");
  ASSERT_TRUE(paste.scene) << paste.error;
  EXPECT_EQ(paste.scene->atmosphere.mie.g, 0.5);
  EXPECT_EQ(paste.scene->atmosphere.mie.scale_height_km, preset.scene.atmosphere.mie.scale_height_km);
}

TEST(SectionClipboard, ErrorsNameTheJsonPointerAndGiveNoScene) {
  const presets::Preset preset = Sunset();
  const SectionPaste range = PasteSection(preset, "mie", R"({"mie": {"g": 1.5}})");
  EXPECT_FALSE(range.scene);
  EXPECT_EQ(range.error.rfind("/mie/g: ", 0), 0u) << range.error;
  const SectionPaste key = PasteSection(preset, "mie", R"({"gee": 0.5})");
  EXPECT_FALSE(key.scene);
  EXPECT_EQ(key.error.rfind("/mie/gee: ", 0), 0u) << key.error;
  const SectionPaste type = PasteSection(preset, "sun", R"({"sun": {"elevation_deg": "high"}})");
  EXPECT_FALSE(type.scene);
  EXPECT_EQ(type.error.rfind("/sun/elevation_deg: ", 0), 0u) << type.error;
  const SectionPaste other = PasteSection(preset, "mie", R"({"rayleigh": {"scale_height_km": 8}})");
  EXPECT_FALSE(other.scene);
  EXPECT_NE(other.error.find("/rayleigh, not /mie"), std::string::npos) << other.error;
  EXPECT_FALSE(PasteSection(preset, "mie", "{\"g\": ").scene);
  EXPECT_FALSE(PasteSection(preset, "mie", "[1, 2]").scene);
  EXPECT_EQ(PasteSection(preset, "mie", " \n").error, "the clipboard is empty");
  EXPECT_FALSE(PasteSection(preset, "mie", R"({"mie": 3})").scene);
  EXPECT_FALSE(PasteSection(preset, "mie", R"({"mie": {}, "sun": {}})").scene);
}

}  // namespace
}  // namespace sky::app
