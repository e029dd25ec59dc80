// ParsePreset and ToJson: defaults, the minimal sunset, format and version rules, unknown keys,
// every problem reported, parse positions, and the written layout.
#include "presets/preset.h"

#include "renderer/core/sun_arc.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>

#include "presets/json_reader.h"
#include "renderer/core/scene_fields.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
using core::FieldDescriptor;
using core::SceneFields;
using core::SceneSections;
namespace {

using testing::Dump;
using testing::Find;
using testing::PresetText;

TEST(ParsePreset, MinimalSunsetTakesDefaultsForEverythingElse) {
  const LoadResult result =
      ParsePreset(R"({"format": "skyeditor-preset", "version": 2, "sun": {"elevation_deg": 3}})");
  ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
  EXPECT_TRUE(result.diagnostics.empty()) << Dump(result.diagnostics);
  core::Scene expected;
  expected.sun.elevation_deg = 3.0;
  // Without /sun/north_azimuth_deg the time-of-day arc is turned through the sun (a morning sun).
  expected.sun.north_azimuth_deg = result.preset->scene.sun.north_azimuth_deg;
  EXPECT_EQ(result.preset->scene, expected);
  EXPECT_TRUE(core::OnArc(result.preset->scene.sun));
  EXPECT_LT(core::TimeOfDay(result.preset->scene.sun), 12.0);
  EXPECT_EQ(result.preset->name, "Untitled");
  EXPECT_EQ(result.preset->unknown_json, "");
}

// Files from before the time of day was saved: its arc passes through their sun, so the slider
// starts where the sun is (it read 08:21 for a sun at azimuth 0 and swung it to 131 deg); a file that
// states either field of the arc keeps what it states, sun on the arc or not.
TEST(ParsePreset, OlderFilesGetATimeOfDayArcThroughTheirSun) {
  for (const char* sun :
       {R"("elevation_deg": 30, "azimuth_deg": 0)", R"("elevation_deg": 12, "azimuth_deg": 0)",
        R"("elevation_deg": 25, "azimuth_deg": 30)", R"("elevation_deg": 75, "azimuth_deg": -40)",
        R"("elevation_deg": -4, "azimuth_deg": 200)"}) {
    const LoadResult result = ParsePreset(PresetText(std::string(R"("sun": {)") + sun + "}"));
    ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
    EXPECT_TRUE(core::OnArc(result.preset->scene.sun)) << sun;
  }
  const LoadResult stated =
      ParsePreset(PresetText(R"("sun": {"elevation_deg": 10, "azimuth_deg": 0, "north_azimuth_deg": 0})"));
  ASSERT_TRUE(stated.Ok());
  EXPECT_EQ(stated.preset->scene.sun.north_azimuth_deg, 0.0);
  EXPECT_FALSE(core::OnArc(stated.preset->scene.sun));
  const LoadResult noon =
      ParsePreset(PresetText(R"("sun": {"elevation_deg": 50, "noon_elevation_deg": 20})"));
  ASSERT_TRUE(noon.Ok());
  EXPECT_EQ(noon.preset->scene.sun.noon_elevation_deg, 20.0);
  EXPECT_EQ(noon.preset->scene.sun.north_azimuth_deg, core::Sun{}.north_azimuth_deg);
}

TEST(ParsePreset, EmptyPresetIsTheDefaultScene) {
  const LoadResult result = ParsePreset(PresetText(""));
  ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
  EXPECT_EQ(result.preset->scene, core::Scene{});
}

TEST(ParsePreset, EmptySectionKeepsDefaults) {
  const LoadResult result = ParsePreset(PresetText(R"("mie": {}, "camera": {"fov_y_deg": 90})"));
  ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
  EXPECT_EQ(result.preset->scene.atmosphere.mie, core::Mie{});
  EXPECT_EQ(result.preset->scene.camera.fov_y_deg, 90.0);
  EXPECT_EQ(result.preset->scene.camera.pitch_deg, core::Camera{}.pitch_deg);
}

TEST(ParsePreset, ReadsNameAndDescription) {
  const LoadResult result = ParsePreset(PresetText(R"("name": "Dusk \u00e9", "description": "one line")"));
  ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
  EXPECT_EQ(result.preset->name, "Dusk \xc3\xa9");
  EXPECT_EQ(result.preset->description, "one line");
}

TEST(ParsePreset, NameMustBeAString) {
  const LoadResult result = ParsePreset(PresetText(R"("name": 5, "description": null)"));
  EXPECT_FALSE(result.Ok());
  ASSERT_NE(Find(result.diagnostics, "/name"), nullptr) << Dump(result.diagnostics);
  EXPECT_EQ(Find(result.diagnostics, "/name")->message, "must be a string, got 5");
  EXPECT_NE(Find(result.diagnostics, "/description"), nullptr) << Dump(result.diagnostics);
}

TEST(ParsePreset, FormatIsRequired) {
  const LoadResult result = ParsePreset(R"({"version": 1})");
  EXPECT_FALSE(result.Ok());
  const Diagnostic* format = Find(result.diagnostics, "/format");
  ASSERT_NE(format, nullptr) << Dump(result.diagnostics);
  EXPECT_NE(format->message.find("missing"), std::string::npos);
}

TEST(ParsePreset, WrongFormatIsRefused) {
  for (const char* value : {R"("skyeditor-scene")", "1", "null", R"(["skyeditor-preset"])"}) {
    const LoadResult result = ParsePreset(std::string(R"({"format": )") + value + R"(, "version": 1})");
    EXPECT_FALSE(result.Ok()) << value;
    const Diagnostic* format = Find(result.diagnostics, "/format");
    ASSERT_NE(format, nullptr) << value << "\n" << Dump(result.diagnostics);
    EXPECT_EQ(format->message, std::string(R"(must be "skyeditor-preset", got )") + value);
  }
}

TEST(ParsePreset, VersionIsRequired) {
  const LoadResult result = ParsePreset(R"({"format": "skyeditor-preset"})");
  EXPECT_FALSE(result.Ok());
  EXPECT_NE(Find(result.diagnostics, "/version"), nullptr) << Dump(result.diagnostics);
}

TEST(ParsePreset, NewerVersionIsRefusedWithoutReadingTheRest) {
  const LoadResult result =
      ParsePreset(R"({"format": "skyeditor-preset", "version": 3, "mie": {"g": 7}, "shiny": true})");
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u) << Dump(result.diagnostics);
  EXPECT_EQ(result.diagnostics[0].ToString(), "/version: version 3 is newer than this build supports (2)");
}

TEST(ParsePreset, VersionMustBeAPositiveInteger) {
  for (const char* value : {R"("1")", "1.5", "0", "-1", "true", "null"}) {
    const LoadResult result =
        ParsePreset(std::string(R"({"format": "skyeditor-preset", "version": )") + value + "}");
    EXPECT_FALSE(result.Ok()) << value;
    EXPECT_NE(Find(result.diagnostics, "/version"), nullptr) << value << "\n" << Dump(result.diagnostics);
  }
  EXPECT_EQ(ParsePreset(R"({"format": "skyeditor-preset", "version": "1"})").diagnostics.at(0).message,
            R"(must be an integer, got "1")");
  EXPECT_TRUE(ParsePreset(R"({"format": "skyeditor-preset", "version": 1.0})").Ok());
}

TEST(ParsePreset, DocumentMustBeAnObject) {
  for (const char* text : {"[]", "5", R"("skyeditor-preset")", "null"}) {
    const LoadResult result = ParsePreset(text);
    EXPECT_FALSE(result.Ok()) << text;
    ASSERT_FALSE(result.diagnostics.empty()) << text;
    EXPECT_EQ(result.diagnostics[0].pointer, "");
    EXPECT_NE(result.diagnostics[0].message.find("must be a JSON object"), std::string::npos) << text;
  }
}

TEST(ParsePreset, SectionMustBeAnObject) {
  const LoadResult result = ParsePreset(PresetText(R"("sun": 5, "camera": [1, 2])"));
  EXPECT_FALSE(result.Ok());
  ASSERT_NE(Find(result.diagnostics, "/sun"), nullptr) << Dump(result.diagnostics);
  EXPECT_EQ(Find(result.diagnostics, "/sun")->message, "must be an object, got 5");
  EXPECT_NE(Find(result.diagnostics, "/camera"), nullptr) << Dump(result.diagnostics);
}

TEST(ParsePreset, ExampleMessagesFromTheFormat) {
  const LoadResult result =
      ParsePreset(PresetText(R"("mie": {"g": 1.2, "phase": "isotropic"}, "sun": {"elevation_deg": "abc"})"));
  EXPECT_FALSE(result.Ok());
  std::vector<std::string> lines;
  for (const Diagnostic& d : result.diagnostics) lines.push_back(d.ToString());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "/mie/g: must be in [-0.999, 0.999], got 1.2"), lines.end())
      << Dump(result.diagnostics);
  EXPECT_NE(std::find(lines.begin(), lines.end(), R"(/sun/elevation_deg: must be a number, got "abc")"),
            lines.end())
      << Dump(result.diagnostics);
  EXPECT_NE(
      std::find(lines.begin(), lines.end(),
                R"(/mie/phase: must be one of "cornette-shanks", "henyey-greenstein", got "isotropic")"),
      lines.end())
      << Dump(result.diagnostics);
}

TEST(ParsePreset, ReportsEveryProblemNotOnlyTheFirst) {
  const LoadResult result = ParsePreset(R"({
    "format": "skyeditor-preset", "version": 1, "name": false,
    "planet": {"radius_km": 0, "ground_albedo": [0.3, 1.5, -1]},
    "mie": {"g": 1.2},
    "ozone": {"half_width_km": "wide"},
    "sun": {"show_disk": "yes"},
    "camera": {"position_km": [0, 1]},
    "terrain": {"seed": -1},
    "render": {"method": "path-tracing", "view_samples": 2.5}
  })");
  EXPECT_FALSE(result.Ok());
  for (const char* pointer :
       {"/name", "/planet/radius_km", "/planet/ground_albedo/1", "/planet/ground_albedo/2", "/mie/g",
        "/ozone/half_width_km", "/sun/show_disk", "/camera/position_km", "/terrain/seed", "/render/method",
        "/render/view_samples"}) {
    EXPECT_NE(Find(result.diagnostics, pointer), nullptr) << pointer << "\n" << Dump(result.diagnostics);
  }
  EXPECT_EQ(result.diagnostics.size(), 11u) << Dump(result.diagnostics);
}

TEST(ParsePreset, UnknownKeysWarnByPointerAndSurviveARoundTrip) {
  const LoadResult first = ParsePreset(PresetText(R"(
    "x-author": "me",
    "sun": {"elevation_deg": 10, "color_temperature_k": 5800},
    "clouds": {"layers": [{"altitude_km": 2, "cover": 0.5}], "enabled": true},
    "a/b~c": 1)"));
  ASSERT_TRUE(first.Ok()) << Dump(first.diagnostics);
  for (const char* pointer : {"/x-author", "/sun/color_temperature_k", "/clouds", "/a~1b~0c"}) {
    const Diagnostic* warning = Find(first.diagnostics, pointer, Severity::kWarning);
    ASSERT_NE(warning, nullptr) << pointer << "\n" << Dump(first.diagnostics);
    EXPECT_NE(warning->message.find("unknown key"), std::string::npos);
  }
  EXPECT_EQ(first.diagnostics.size(), 4u) << Dump(first.diagnostics);  // not one per nested key of /clouds
  EXPECT_EQ(first.preset->scene.sun.elevation_deg, 10.0);

  const std::string saved = ToJson(*first.preset);
  EXPECT_NE(saved.find("\"color_temperature_k\": 5800"), std::string::npos) << saved;
  // Unknown values nested below a section's level are written compactly, on one line.
  EXPECT_NE(saved.find("\"layers\": [{\"altitude_km\":2,\"cover\":0.5}]"), std::string::npos) << saved;
  const LoadResult second = ParsePreset(saved);
  ASSERT_TRUE(second.Ok()) << Dump(second.diagnostics);
  EXPECT_EQ(*second.preset, *first.preset);
  const auto sorted = [](const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> lines;
    for (const Diagnostic& d : diagnostics) lines.push_back(d.ToString());
    std::sort(lines.begin(), lines.end());
    return lines;
  };
  EXPECT_EQ(sorted(second.diagnostics), sorted(first.diagnostics));
  EXPECT_EQ(ToJson(*second.preset), saved);
}

TEST(ParsePreset, UnknownKeyInsideASectionIsWrittenInThatSection) {
  const LoadResult loaded = ParsePreset(PresetText(R"("render": {"denoise": true})"));
  ASSERT_TRUE(loaded.Ok()) << Dump(loaded.diagnostics);
  const std::string saved = ToJson(*loaded.preset);
  const std::size_t render = saved.find("\"render\": {");
  const std::size_t denoise = saved.find("\"denoise\": true");
  ASSERT_NE(render, std::string::npos);
  ASSERT_NE(denoise, std::string::npos);
  EXPECT_GT(denoise, render);
  EXPECT_EQ(saved.find("\"denoise\"", denoise + 1), std::string::npos);  // once
}

TEST(ParsePreset, WarningsAloneAreOk) {
  const LoadResult result = ParsePreset(PresetText(R"("comment": "hello")"));
  EXPECT_TRUE(result.Ok());
  EXPECT_FALSE(HasErrors(result.diagnostics));
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].severity, Severity::kWarning);
}

TEST(ParsePreset, DuplicateKeysAreErrors) {
  const LoadResult result = ParsePreset(PresetText(R"("sun": {"elevation_deg": 3, "elevation_deg": 40})"));
  EXPECT_FALSE(result.Ok());
  const Diagnostic* duplicate = Find(result.diagnostics, "/sun/elevation_deg");
  ASSERT_NE(duplicate, nullptr) << Dump(result.diagnostics);
  EXPECT_NE(duplicate->message.find("duplicate key"), std::string::npos);
}

TEST(ParsePreset, ParseErrorsGiveLineAndColumn) {
  const LoadResult result = ParsePreset("{\n  \"format\": \"skyeditor-preset\",\n  \"version\": NaN\n}\n");
  EXPECT_FALSE(result.Ok());
  ASSERT_EQ(result.diagnostics.size(), 1u) << Dump(result.diagnostics);
  EXPECT_EQ(result.diagnostics[0].line, 3);
  EXPECT_GE(result.diagnostics[0].column, 14);  // the N of NaN is byte 14 of line 3
  EXPECT_LE(result.diagnostics[0].column, 16);
  EXPECT_EQ(result.diagnostics[0].ToString().rfind("line 3, column ", 0), 0u)
      << result.diagnostics[0].ToString();
  EXPECT_EQ(result.diagnostics[0].message.find("[json.exception"), std::string::npos);
}

TEST(ParsePreset, HugeNumberNamesTheFieldAndNeverBecomesInfinity) {
  const LoadResult result = ParsePreset(PresetText(R"("sun": {"elevation_deg": 1e999})"));
  EXPECT_FALSE(result.Ok());
  const Diagnostic* huge = Find(result.diagnostics, "/sun/elevation_deg");
  ASSERT_NE(huge, nullptr) << Dump(result.diagnostics);
  EXPECT_EQ(huge->message, "must be a finite number, got 1e999");
  EXPECT_GT(huge->line, 0);

  const LoadResult in_array = ParsePreset(PresetText(R"("camera": {"position_km": [0, -1e400, 0]})"));
  EXPECT_NE(Find(in_array.diagnostics, "/camera/position_km/1"), nullptr) << Dump(in_array.diagnostics);
}

TEST(ToJson, WritesEveryFieldInTableOrderWithTwoSpaceIndent) {
  const std::string text = ToJson(Preset{});
  EXPECT_EQ(
      text.rfind("{\n  \"format\": \"skyeditor-preset\",\n  \"version\": 2,\n  \"name\": \"Untitled\",", 0),
      0u)
      << text;
  EXPECT_EQ(text.back(), '\n');
  std::size_t previous = 0;
  for (const std::string_view section : SceneSections()) {
    const std::size_t at = text.find("\n  \"" + std::string(section) + "\": {\n");
    ASSERT_NE(at, std::string::npos) << section << "\n" << text;
    EXPECT_GT(at, previous) << section;
    previous = at;
  }
  for (const FieldDescriptor& field : SceneFields()) {
    const std::size_t section = text.find("\n  \"" + std::string(field.Section()) + "\": {\n");
    const std::size_t key = text.find("\n    \"" + std::string(field.Key()) + "\": ", section);
    EXPECT_NE(key, std::string::npos) << field.pointer << "\n" << text;
    EXPECT_LT(key, text.find("\n  }", section)) << field.pointer << " is not in its section";
  }
  const LoadResult back = ParsePreset(text);
  ASSERT_TRUE(back.Ok()) << Dump(back.diagnostics);
  EXPECT_TRUE(back.diagnostics.empty()) << Dump(back.diagnostics);
}

TEST(ToJson, RoundTripsExactDoubles) {
  Preset preset;
  preset.name = "exact \"quoted\" \\ name";
  preset.scene.atmosphere.mie.g = 0.1 + 0.2;  // 0.30000000000000004
  preset.scene.sun.elevation_deg = std::nextafter(3.0, 4.0);
  preset.scene.atmosphere.rayleigh.scattering_per_km = {1e-300, 5e-324, 99.99999999999999};
  const LoadResult back = ParsePreset(ToJson(preset));
  ASSERT_TRUE(back.Ok()) << Dump(back.diagnostics);
  EXPECT_EQ(*back.preset, preset);
}

TEST(ToJson, StableAcrossRepeatedSaves) {
  Preset preset;
  preset.scene.render.tonemap = core::Tonemap::kReinhard;
  const std::string once = ToJson(preset);
  const LoadResult back = ParsePreset(once);
  ASSERT_TRUE(back.Ok());
  EXPECT_EQ(ToJson(*back.preset), once);
}

}  // namespace
}  // namespace sky::presets

namespace sky::presets {
namespace {

using testing::ScratchDir;

TEST(Diagnostic, JoinDiagnosticsKeepsOneSeverityInOrder) {
  const std::vector<Diagnostic> diagnostics = {{Severity::kError, "/mie/g", "too large"},
                                               {Severity::kWarning, "/terrain/extent_km", "retired"},
                                               {Severity::kError, "", "trailing comma", 3, 7}};
  EXPECT_EQ(JoinDiagnostics(diagnostics), "/mie/g: too large; line 3, column 7: trailing comma");
  EXPECT_EQ(JoinDiagnostics(diagnostics, Severity::kWarning), "/terrain/extent_km: retired");
  EXPECT_EQ(JoinDiagnostics({}), "");
}

TEST(Diagnostic, KeysAreEscapedSoTheyCannotForgeOutputLines) {
  const LoadResult result = ParsePreset(PresetText(R"("x\nevil.json: ok\u0007": 1)"));
  ASSERT_EQ(result.diagnostics.size(), 1u) << Dump(result.diagnostics);
  const std::string line = result.diagnostics[0].ToString();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.find('\a'), std::string::npos) << line;
  EXPECT_NE(line.find("\\x0a"), std::string::npos) << line;
}

// The settings issue 13 added (auto exposure, the LUT scale the Accuracy panel applies) are saved and
// read back: a saved file holds them under their sections and loads to the same scene.
TEST(SavePresetFile, ExposureAndLutScaleRoundTrip) {
  Preset preset;
  preset.scene.camera.exposure_mode = core::ExposureMode::kAuto;
  preset.scene.camera.exposure_compensation_ev = -1.25;
  preset.scene.camera.adaptation_speed_per_s = 7.0;
  preset.scene.render.lut_scale = 0.5;
  ScratchDir dir;
  const WriteResult saved = SavePresetFile(dir.Path() / "p.json", preset);
  ASSERT_TRUE(saved.Ok()) << saved.error;
  const std::string json = ToJson(preset);
  EXPECT_NE(json.find("\"lut_scale\": 0.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"exposure_mode\": \"auto\""), std::string::npos) << json;
  const LoadResult loaded = LoadPresetFile(dir.Path() / "p.json");
  ASSERT_TRUE(loaded.Ok()) << Dump(loaded.diagnostics);
  EXPECT_EQ(loaded.preset->scene, preset.scene);
}

TEST(SavePresetFile, ALargeValidPresetThatLoadsAlsoSaves) {
  // Unknown keys bring a compact file close to the load limit; its pretty form is larger.
  std::string big = R"("blob": [)";
  for (int i = 0; i < 100000; ++i) big += (i ? ",[1]" : "[1]");
  big += "]";
  const std::string text = PresetText(big);
  ASSERT_LT(text.size(), internal::kMaxTextBytes);
  const LoadResult loaded = ParsePreset(text);
  ASSERT_TRUE(loaded.Ok()) << Dump(loaded.diagnostics);
  ScratchDir dir;
  const WriteResult saved = SavePresetFile(dir.Path() / "big.json", *loaded.preset);
  EXPECT_TRUE(saved.Ok()) << saved.error;
}

TEST(SavePresetFile, RefusesMalformedUnknownKeysInsteadOfDroppingThem) {
  Preset preset;
  preset.unknown_json = R"({"x": [1,2)";
  ScratchDir dir;
  const std::filesystem::path path = dir.Path() / "p.json";
  const WriteResult saved = SavePresetFile(path, preset);
  EXPECT_FALSE(saved.Ok());
  EXPECT_NE(saved.error.find(path.string()), std::string::npos) << saved.error;
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(LoadPresetFile, AFifoIsRefusedWithoutBlocking) {
  ScratchDir dir;
  const std::filesystem::path fifo = dir.Path() / "pipe.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const LoadResult result = LoadPresetFile(fifo);  // would block forever on a plain open()
  EXPECT_FALSE(result.Ok());
  EXPECT_NE(Dump(result.diagnostics).find("not a regular file"), std::string::npos) << Dump(result.diagnostics);
}

}  // namespace
}  // namespace sky::presets
