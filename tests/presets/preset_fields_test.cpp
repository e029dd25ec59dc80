// The field table against the format's specification, and every rule of every field: each range
// bound just inside passes and just outside fails with the field's pointer; types; enums; integers.
#include "renderer/core/scene_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "presets/preset.h"
#include "tests/presets/test_support.h"

namespace sky::presets {
using core::FieldDescriptor;
using core::FieldType;
using core::FindField;
using core::FormatNumber;
using core::FormatRange;
using core::FormatValue;
using core::FieldReferenceMarkdown;
using core::SceneFields;
namespace {

using testing::Dump;
using testing::FieldText;
using testing::Find;

// The ranges as the preset format specifies them, written out independently of the table.
struct SpecifiedRange {
  const char* pointer;
  double min;
  double max;
};
constexpr SpecifiedRange kSpecifiedRanges[] = {
    {"/planet/radius_km", 1, 1e6},
    {"/planet/atmosphere_height_km", 0.001, 1e4},
    {"/planet/ground_albedo", 0, 1},
    {"/rayleigh/scattering_per_km", 0, 100},
    {"/rayleigh/scale_height_km", 0.001, 1e4},
    {"/mie/scattering_per_km", 0, 100},
    {"/mie/absorption_per_km", 0, 100},
    {"/mie/scale_height_km", 0.001, 1e4},
    {"/mie/g", -0.999, 0.999},
    {"/ozone/absorption_per_km", 0, 100},
    {"/ozone/peak_altitude_km", 0, 1e4},
    {"/ozone/half_width_km", 0.001, 1e4},
    {"/sun/elevation_deg", -90, 90},
    {"/sun/azimuth_deg", -360, 360},
    {"/sun/irradiance", 0, 1e5},
    {"/sun/angular_radius_deg", 0, 20},
    {"/sun/noon_elevation_deg", 1, 90},  // the time-of-day arc (issue 13)
    {"/sun/north_azimuth_deg", -360, 360},
    {"/camera/position_km", -1e7, 1e7},
    {"/camera/yaw_deg", -360, 360},
    {"/camera/pitch_deg", -90, 90},
    {"/camera/fov_y_deg", 1, 179},
    {"/camera/exposure_ev", -20, 20},
    {"/camera/exposure_compensation_ev", -10, 10},  // auto exposure (issue 13)
    {"/camera/adaptation_speed_per_s", 0.1, 50},
    {"/terrain/seed", 0, 4294967295.0},
    {"/terrain/feature_km", 0.035, 350},
    {"/terrain/max_height_km", 0, 20},
    {"/terrain/rock_albedo", 0, 1},  // the terrain's albedo (format version 2)
    {"/terrain/rock_slope_deg", 0, 90},
    {"/terrain/snow_albedo", 0, 1},
    {"/terrain/snow_line_km", 0, 20},
    {"/terrain/snow_band_km", 0.001, 20},
    {"/terrain/snow_max_slope_deg", 0, 90},
    {"/render/view_samples", 1, 1024},
    {"/render/light_samples", 0, 1024},
    {"/render/lut_scale", 0.25, 4},  // the Accuracy panel's Apply (issue 13)
};

const std::map<std::string, FieldType> kSpecifiedTypes = {
    {"/planet/ground_albedo", FieldType::kRgb},
    {"/terrain/rock_albedo", FieldType::kRgb},
    {"/terrain/snow_albedo", FieldType::kRgb},
    {"/rayleigh/scattering_per_km", FieldType::kRgb},
    {"/mie/scattering_per_km", FieldType::kRgb},
    {"/mie/absorption_per_km", FieldType::kRgb},
    {"/ozone/absorption_per_km", FieldType::kRgb},
    {"/sun/irradiance", FieldType::kRgb},
    {"/camera/position_km", FieldType::kVector3},
    {"/sun/show_disk", FieldType::kBoolean},
    {"/terrain/enabled", FieldType::kBoolean},
    {"/render/multiple_scattering", FieldType::kBoolean},
    {"/render/terrain_shadows", FieldType::kBoolean},
    {"/render/light_shafts", FieldType::kBoolean},
    {"/render/antialias", FieldType::kBoolean},
    {"/mie/phase", FieldType::kEnum},
    {"/render/method", FieldType::kEnum},
    {"/render/tonemap", FieldType::kEnum},
    {"/camera/exposure_mode", FieldType::kEnum},
    {"/terrain/seed", FieldType::kInteger},
    {"/render/view_samples", FieldType::kInteger},
    {"/render/light_samples", FieldType::kInteger},
};

bool IsRanged(const FieldDescriptor& field) {
  return field.type != FieldType::kBoolean && field.type != FieldType::kEnum;
}
bool IsTriple(const FieldDescriptor& field) {
  return field.type == FieldType::kRgb || field.type == FieldType::kVector3;
}

// A number as JSON text that reads back as exactly the same double.
std::string Exact(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// A value that passes for the field, used for the other channels of a triple.
double Inside(const FieldDescriptor& field) { return field.min + (field.max - field.min) * 0.5; }

// The JSON for `value` in the field, at `channel` of a triple (the other channels inside the range).
std::string ValueText(const FieldDescriptor& field, double value, int channel) {
  if (!IsTriple(field)) return Exact(value);
  std::string text = "[";
  for (int i = 0; i < 3; ++i) text += (i ? ", " : "") + Exact(i == channel ? value : Inside(field));
  return text + "]";
}

std::string ChannelPointer(const FieldDescriptor& field, int channel) {
  return IsTriple(field) ? std::string(field.pointer) + "/" + std::to_string(channel)
                         : std::string(field.pointer);
}

TEST(SceneFields, CoverEveryFieldOfTheSceneOnce) {
  EXPECT_EQ(SceneFields().size(), 47u);  // scene.h: 3 + 2 + 5 + 3 + 7 + 8 + 10 + 9 leaf fields
  std::map<std::string_view, int> seen;
  for (const FieldDescriptor& field : SceneFields()) ++seen[field.pointer];
  for (const auto& [pointer, count] : seen) EXPECT_EQ(count, 1) << pointer;

  // Changing one field through its accessor changes what that field reads and no other field.
  core::Scene scene;
  for (const FieldDescriptor& changed : SceneFields()) {
    std::map<std::string_view, std::string> before;
    for (const FieldDescriptor& field : SceneFields()) before[field.pointer] = FormatValue(field, scene);
    switch (changed.type) {
      case FieldType::kNumber:
        *changed.number(scene) = changed.min + (changed.max - changed.min) * 0.37;
        break;
      case FieldType::kRgb:
      case FieldType::kVector3:
        *changed.vector(scene) = glm::dvec3(changed.min + (changed.max - changed.min) * 0.61);
        break;
      case FieldType::kBoolean:
        *changed.boolean(scene) = !*changed.boolean(scene);
        break;
      case FieldType::kInteger:
        changed.set_integer(scene, static_cast<std::int64_t>(changed.max) - 3);
        break;
      case FieldType::kEnum:
        changed.set_integer(
            scene, (changed.get_integer(scene) + 1) % static_cast<std::int64_t>(changed.choices.size()));
        break;
    }
    for (const FieldDescriptor& field : SceneFields()) {
      const bool differs = FormatValue(field, scene) != before[field.pointer];
      EXPECT_EQ(differs, &field == &changed)
          << "changing " << changed.pointer << " changed " << field.pointer;
    }
  }
  EXPECT_NE(scene, core::Scene{});
  Preset preset;
  preset.scene = scene;
  const LoadResult back = ParsePreset(ToJson(preset));
  ASSERT_TRUE(back.Ok()) << Dump(back.diagnostics);
  EXPECT_EQ(back.preset->scene, scene);
}

TEST(SceneFields, RangesAreTheSpecifiedOnes) {
  for (const SpecifiedRange& range : kSpecifiedRanges) {
    const FieldDescriptor* field = FindField(range.pointer);
    ASSERT_NE(field, nullptr) << range.pointer;
    EXPECT_EQ(field->min, range.min) << range.pointer;
    EXPECT_EQ(field->max, range.max) << range.pointer;
  }
  for (const FieldDescriptor& field : SceneFields()) {
    if (!IsRanged(field)) continue;
    const bool specified = std::any_of(std::begin(kSpecifiedRanges), std::end(kSpecifiedRanges),
                                       [&](const SpecifiedRange& r) { return r.pointer == field.pointer; });
    EXPECT_TRUE(specified) << field.pointer << " has a range the specification does not give";
  }
}

TEST(SceneFields, TypesAreTheSpecifiedOnes) {
  for (const FieldDescriptor& field : SceneFields()) {
    const auto it = kSpecifiedTypes.find(std::string(field.pointer));
    const FieldType expected = it == kSpecifiedTypes.end() ? FieldType::kNumber : it->second;
    EXPECT_EQ(field.type, expected) << field.pointer;
  }
  const auto choices = [](const char* pointer) {
    const auto span = FindField(pointer)->choices;
    return std::vector<std::string_view>(span.begin(), span.end());
  };
  EXPECT_EQ(choices("/mie/phase"), (std::vector<std::string_view>{"cornette-shanks", "henyey-greenstein"}));
  EXPECT_EQ(choices("/render/method"), (std::vector<std::string_view>{"raymarch", "lut"}));
  EXPECT_EQ(choices("/render/tonemap"), (std::vector<std::string_view>{"aces", "reinhard", "none"}));
  EXPECT_EQ(choices("/camera/exposure_mode"), (std::vector<std::string_view>{"manual", "auto"}));
}

TEST(SceneFields, EnumChoicesMapToTheEnumerators) {
  const auto parse = [](const char* pointer, const char* value) {
    const LoadResult result = ParsePreset(FieldText(pointer, std::string("\"") + value + "\""));
    EXPECT_TRUE(result.Ok()) << pointer << " " << value << "\n" << Dump(result.diagnostics);
    return result.preset.value_or(Preset{}).scene;
  };
  EXPECT_EQ(parse("/mie/phase", "henyey-greenstein").atmosphere.mie.phase, core::MiePhase::kHenyeyGreenstein);
  EXPECT_EQ(parse("/mie/phase", "cornette-shanks").atmosphere.mie.phase, core::MiePhase::kCornetteShanks);
  EXPECT_EQ(parse("/render/method", "lut").render.method, core::Method::kLut);
  EXPECT_EQ(parse("/render/method", "raymarch").render.method, core::Method::kRaymarch);
  EXPECT_EQ(parse("/camera/exposure_mode", "auto").camera.exposure_mode, core::ExposureMode::kAuto);
  EXPECT_EQ(parse("/camera/exposure_mode", "manual").camera.exposure_mode, core::ExposureMode::kManual);
  EXPECT_EQ(parse("/render/tonemap", "reinhard").render.tonemap, core::Tonemap::kReinhard);
  EXPECT_EQ(parse("/render/tonemap", "none").render.tonemap, core::Tonemap::kNone);
  EXPECT_EQ(parse("/render/tonemap", "aces").render.tonemap, core::Tonemap::kAces);
}

TEST(SceneFields, EveryBoundJustInsidePassesAndJustOutsideFails) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (!IsRanged(field)) continue;
    const bool integer = field.type == FieldType::kInteger;
    for (int channel = 0; channel < (IsTriple(field) ? 3 : 1); ++channel) {
      const std::string pointer = ChannelPointer(field, channel);
      for (const double bound : {field.min, field.max}) {
        const LoadResult inside = ParsePreset(FieldText(field.pointer, ValueText(field, bound, channel)));
        ASSERT_TRUE(inside.Ok()) << pointer << " = " << Exact(bound) << "\n" << Dump(inside.diagnostics);
        const std::string written = FormatValue(field, inside.preset->scene);
        EXPECT_NE(written.find(FormatNumber(bound)), std::string::npos) << pointer << ": " << written;

        const double direction = bound == field.min ? -1.0 : 1.0;
        const double outside = integer ? bound + direction : std::nextafter(bound, direction * 1e300);
        const LoadResult rejected = ParsePreset(FieldText(field.pointer, ValueText(field, outside, channel)));
        EXPECT_FALSE(rejected.Ok()) << pointer << " = " << Exact(outside);
        ASSERT_EQ(rejected.diagnostics.size(), 1u) << pointer << "\n" << Dump(rejected.diagnostics);
        EXPECT_EQ(rejected.diagnostics[0].pointer, pointer);
        EXPECT_EQ(rejected.diagnostics[0].message,
                  "must be in " + FormatRange(field) + ", got " + FormatNumber(outside))
            << pointer;
      }
    }
  }
}

TEST(SceneFields, NumbersRejectOtherTypes) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (!IsRanged(field)) continue;
    const std::string kind = field.type == FieldType::kInteger ? "an integer" : "a number";
    for (const char* wrong : {R"("abc")", "true", "null", "{}"}) {
      const std::string value = IsTriple(field) ? std::string("[") + Exact(Inside(field)) + ", " + wrong +
                                                      ", " + Exact(Inside(field)) + "]"
                                                : wrong;
      const LoadResult result = ParsePreset(FieldText(field.pointer, value));
      EXPECT_FALSE(result.Ok()) << field.pointer << " = " << value;
      ASSERT_EQ(result.diagnostics.size(), 1u) << field.pointer << " = " << value << "\n"
                                               << Dump(result.diagnostics);
      EXPECT_EQ(result.diagnostics[0].pointer, ChannelPointer(field, 1));
      EXPECT_EQ(result.diagnostics[0].message, "must be " + kind + ", got " + wrong);
    }
  }
}

TEST(SceneFields, TriplesNeedExactlyThreeNumbers) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (!IsTriple(field)) continue;
    for (const char* wrong :
         {"0.5", "[]", "[0.5, 0.5]", "[0.5, 0.5, 0.5, 0.5]", R"({"r": 0.5})", R"("0.5")"}) {
      const LoadResult result = ParsePreset(FieldText(field.pointer, wrong));
      EXPECT_FALSE(result.Ok()) << field.pointer << " = " << wrong;
      const Diagnostic* error = Find(result.diagnostics, field.pointer);
      ASSERT_NE(error, nullptr) << field.pointer << " = " << wrong << "\n" << Dump(result.diagnostics);
      EXPECT_EQ(error->message.rfind("must be an array of 3 numbers, got ", 0), 0u) << error->message;
    }
  }
}

TEST(SceneFields, IntegersRejectFractionsAndAcceptIntegralNumbers) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (field.type != FieldType::kInteger) continue;
    const LoadResult fraction = ParsePreset(FieldText(field.pointer, Exact(field.min + 0.5)));
    EXPECT_FALSE(fraction.Ok()) << field.pointer;
    ASSERT_EQ(fraction.diagnostics.size(), 1u) << Dump(fraction.diagnostics);
    EXPECT_EQ(fraction.diagnostics[0].ToString(),
              std::string(field.pointer) + ": must be an integer, got " + FormatNumber(field.min + 0.5));

    const double integral = field.min + 2;
    const LoadResult spelled_as_float = ParsePreset(FieldText(field.pointer, FormatNumber(integral) + ".0"));
    ASSERT_TRUE(spelled_as_float.Ok()) << field.pointer << "\n" << Dump(spelled_as_float.diagnostics);
    EXPECT_EQ(field.get_integer(spelled_as_float.preset->scene), static_cast<std::int64_t>(integral));
  }
  const LoadResult seed = ParsePreset(FieldText("/terrain/seed", "4294967295"));
  ASSERT_TRUE(seed.Ok());
  EXPECT_EQ(seed.preset->scene.terrain.seed, 4294967295u);
  EXPECT_FALSE(ParsePreset(FieldText("/terrain/seed", "18446744073709551615")).Ok());
  EXPECT_FALSE(ParsePreset(FieldText("/terrain/seed", "-9223372036854775808")).Ok());
}

TEST(SceneFields, BooleansRejectOtherTypes) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (field.type != FieldType::kBoolean) continue;
    for (const char* wrong : {"1", "0", R"("true")", "null"}) {
      const LoadResult result = ParsePreset(FieldText(field.pointer, wrong));
      EXPECT_FALSE(result.Ok()) << field.pointer << " = " << wrong;
      ASSERT_EQ(result.diagnostics.size(), 1u) << Dump(result.diagnostics);
      EXPECT_EQ(result.diagnostics[0].ToString(),
                std::string(field.pointer) + ": must be true or false, got " + wrong);
    }
    for (const bool value : {true, false}) {
      const LoadResult result = ParsePreset(FieldText(field.pointer, value ? "true" : "false"));
      ASSERT_TRUE(result.Ok()) << Dump(result.diagnostics);
      core::Scene scene = result.preset->scene;
      EXPECT_EQ(*field.boolean(scene), value) << field.pointer;
    }
  }
}

TEST(SceneFields, EnumsListTheAllowedValues) {
  for (const FieldDescriptor& field : SceneFields()) {
    if (field.type != FieldType::kEnum) continue;
    for (const char* wrong : {R"("nope")", R"("")", "1", "null", R"("ACES")"}) {
      const LoadResult result = ParsePreset(FieldText(field.pointer, wrong));
      EXPECT_FALSE(result.Ok()) << field.pointer << " = " << wrong;
      ASSERT_EQ(result.diagnostics.size(), 1u) << Dump(result.diagnostics);
      const std::string& message = result.diagnostics[0].message;
      EXPECT_EQ(message.rfind("must be one of ", 0), 0u) << message;
      for (const std::string_view choice : field.choices) {
        EXPECT_NE(message.find(std::string("\"").append(choice).append("\"")), std::string::npos) << message;
      }
      EXPECT_NE(message.find(std::string(", got ") + wrong), std::string::npos) << message;
    }
  }
}

TEST(SceneFields, FormatNumber) {
  EXPECT_EQ(FormatNumber(1e6), "1000000");
  EXPECT_EQ(FormatNumber(-0.999), "-0.999");
  EXPECT_EQ(FormatNumber(0.001), "0.001");
  EXPECT_EQ(FormatNumber(4294967295.0), "4294967295");
  EXPECT_EQ(FormatNumber(1.2), "1.2");
  EXPECT_EQ(std::strtod(FormatNumber(0.1 + 0.2).c_str(), nullptr), 0.1 + 0.2);
  EXPECT_EQ(FormatRange(*FindField("/mie/g")), "[-0.999, 0.999]");
}

// docs/presets.md embeds the table generated from the descriptors; regenerate with SKY_UPDATE_DOCS=1.
TEST(SceneFields, DocsTableMatchesTheDescriptors) {
  const std::filesystem::path docs = testing::kSourceDir / "docs" / "presets.md";
  std::string text = testing::ReadFile(docs);
  ASSERT_FALSE(text.empty()) << docs;
  const std::string begin_marker = "<!-- fields:begin -->\n";
  const std::string end_marker = "<!-- fields:end -->";
  const std::size_t begin = text.find(begin_marker);
  const std::size_t end = text.find(end_marker);
  ASSERT_NE(begin, std::string::npos) << docs;
  ASSERT_NE(end, std::string::npos) << docs;
  const std::string expected = FieldReferenceMarkdown();
  const std::string actual = text.substr(begin + begin_marker.size(), end - begin - begin_marker.size());
  if (actual != expected && std::getenv("SKY_UPDATE_DOCS") != nullptr) {
    text.replace(begin + begin_marker.size(), actual.size(), expected);
    testing::WriteFile(docs, text);
    GTEST_SKIP() << "rewrote the field table of " << docs;
  }
  EXPECT_EQ(actual, expected) << "docs/presets.md is out of date: run this test with SKY_UPDATE_DOCS=1";
  for (const FieldDescriptor& field : SceneFields()) {
    EXPECT_NE(text.find(std::string("`").append(field.pointer).append("`")), std::string::npos)
        << field.pointer;
  }
}

// The render method's text (reports, the overlay, the CLI) is the field table's choice for its enumerator,
// and reads back; the preset file writes the same text.
TEST(SceneFields, MethodTextIsTheFieldTablesChoice) {
  const FieldDescriptor* field = FindField("/render/method");
  ASSERT_NE(field, nullptr);
  ASSERT_EQ(field->choices.size(), 2u);
  for (const core::Method method : {core::Method::kRaymarch, core::Method::kLut}) {
    core::Scene scene;
    scene.render.method = method;
    EXPECT_EQ(core::MethodText(method), field->choices[static_cast<std::size_t>(field->get_integer(scene))]);
    EXPECT_EQ(core::MethodFromText(core::MethodText(method)), method);
    std::string quoted(1, '"');  // FormatValue prints a choice as a JSON string
    quoted.append(core::MethodText(method)).push_back('"');
    EXPECT_EQ(core::FormatValue(*field, scene), quoted);
  }
  EXPECT_EQ(core::MethodText(core::Method::kLut), "lut");
  EXPECT_FALSE(core::MethodFromText("fast"));
  EXPECT_FALSE(core::MethodFromText("LUT"));
}

}  // namespace
}  // namespace sky::presets
