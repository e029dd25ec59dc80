// The field table of preset format version 2 and the formatting shared by messages and docs.
// Ranges come from the preset issue; kMaxAbsG from renderer/core/atmosphere.h.
#include "renderer/core/scene_fields.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "renderer/core/atmosphere.h"

namespace sky::core {
namespace {

using core::Scene;

constexpr std::array<std::string_view, 2> kMiePhaseChoices{"cornette-shanks", "henyey-greenstein"};
constexpr std::array<std::string_view, 2> kMethodChoices{"raymarch", "lut"};
constexpr std::array<std::string_view, 3> kTonemapChoices{"aces", "reinhard", "none"};
constexpr std::array<std::string_view, 2> kExposureModeChoices{"manual", "auto"};

constexpr std::array<std::string_view, 8> kSections{"planet", "rayleigh", "mie",     "ozone",
                                                    "sun",    "camera",   "terrain", "render"};

constexpr FieldDescriptor Base(std::string_view pointer, FieldType type, std::string_view unit, double min,
                               double max, std::string_view description) {
  FieldDescriptor field{};
  field.pointer = pointer;
  field.type = type;
  field.unit = unit;
  field.min = min;
  field.max = max;
  field.description = description;
  return field;
}

constexpr FieldDescriptor Number(std::string_view pointer, std::string_view unit, double min, double max,
                                 std::string_view description, double* (*number)(Scene&)) {
  FieldDescriptor field = Base(pointer, FieldType::kNumber, unit, min, max, description);
  field.number = number;
  return field;
}

constexpr FieldDescriptor Vector(FieldType type, std::string_view pointer, std::string_view unit, double min,
                                 double max, std::string_view description, glm::dvec3* (*vector)(Scene&)) {
  FieldDescriptor field = Base(pointer, type, unit, min, max, description);
  field.vector = vector;
  return field;
}

constexpr FieldDescriptor Rgb(std::string_view pointer, std::string_view unit, double min, double max,
                              std::string_view description, glm::dvec3* (*vector)(Scene&)) {
  return Vector(FieldType::kRgb, pointer, unit, min, max, description, vector);
}

constexpr FieldDescriptor Boolean(std::string_view pointer, std::string_view description,
                                  bool* (*boolean)(Scene&)) {
  FieldDescriptor field = Base(pointer, FieldType::kBoolean, "", 0, 0, description);
  field.boolean = boolean;
  return field;
}

constexpr FieldDescriptor Integer(std::string_view pointer, double min, double max,
                                  std::string_view description, std::int64_t (*get)(const Scene&),
                                  void (*set)(Scene&, std::int64_t)) {
  FieldDescriptor field = Base(pointer, FieldType::kInteger, "", min, max, description);
  field.get_integer = get;
  field.set_integer = set;
  return field;
}

// Stored as the enumerator's index: min 0, max the last index.
constexpr FieldDescriptor Enum(std::string_view pointer, std::span<const std::string_view> choices,
                               std::string_view description, std::int64_t (*get)(const Scene&),
                               void (*set)(Scene&, std::int64_t)) {
  FieldDescriptor field =
      Base(pointer, FieldType::kEnum, "", 0, static_cast<double>(choices.size() - 1), description);
  field.choices = choices;
  field.get_integer = get;
  field.set_integer = set;
  return field;
}

constexpr double kMaxCoefficientPerKm = 100.0;
constexpr double kMaxLengthKm = 1e4;

constexpr std::array kFields{
    // planet -> Scene::atmosphere.planet
    Number("/planet/radius_km", "km", 1, 1e6, "Ground radius of the planet",
           [](Scene& s) { return &s.atmosphere.planet.radius_km; }),
    Number("/planet/atmosphere_height_km", "km", 0.001, kMaxLengthKm,
           "Height of the top of the atmosphere above the ground",
           [](Scene& s) { return &s.atmosphere.planet.atmosphere_height_km; }),
    Rgb("/planet/ground_albedo", "", 0, 1,
        "Diffuse (Lambertian) albedo of the planet's ground and the terrain's lowland (rock and snow blend over it)",
        [](Scene& s) { return &s.atmosphere.planet.ground_albedo; }),
    // rayleigh -> Scene::atmosphere.rayleigh
    Rgb("/rayleigh/scattering_per_km", "1/km", 0, kMaxCoefficientPerKm,
        "Rayleigh scattering coefficient at the ground",
        [](Scene& s) { return &s.atmosphere.rayleigh.scattering_per_km; }),
    Number("/rayleigh/scale_height_km", "km", 0.001, kMaxLengthKm,
           "Altitude over which the Rayleigh density falls by a factor e",
           [](Scene& s) { return &s.atmosphere.rayleigh.scale_height_km; }),
    // mie -> Scene::atmosphere.mie
    Rgb("/mie/scattering_per_km", "1/km", 0, kMaxCoefficientPerKm,
        "Mie (aerosol) scattering coefficient at the ground",
        [](Scene& s) { return &s.atmosphere.mie.scattering_per_km; }),
    Rgb("/mie/absorption_per_km", "1/km", 0, kMaxCoefficientPerKm,
        "Mie (aerosol) absorption coefficient at the ground",
        [](Scene& s) { return &s.atmosphere.mie.absorption_per_km; }),
    Number("/mie/scale_height_km", "km", 0.001, kMaxLengthKm,
           "Altitude over which the aerosol density falls by a factor e",
           [](Scene& s) { return &s.atmosphere.mie.scale_height_km; }),
    Number("/mie/g", "", -core::kMaxAbsG, core::kMaxAbsG,
           "Asymmetry parameter of the Mie phase function (> 0 scatters forward)",
           [](Scene& s) { return &s.atmosphere.mie.g; }),
    Enum(
        "/mie/phase", kMiePhaseChoices, "Mie phase function",
        [](const Scene& s) { return static_cast<std::int64_t>(s.atmosphere.mie.phase); },
        [](Scene& s, std::int64_t v) { s.atmosphere.mie.phase = static_cast<core::MiePhase>(v); }),
    // ozone -> Scene::atmosphere.ozone
    Rgb("/ozone/absorption_per_km", "1/km", 0, kMaxCoefficientPerKm,
        "Ozone absorption coefficient at the density peak",
        [](Scene& s) { return &s.atmosphere.ozone.absorption_per_km; }),
    Number("/ozone/peak_altitude_km", "km", 0, kMaxLengthKm, "Altitude of the peak of the ozone density tent",
           [](Scene& s) { return &s.atmosphere.ozone.peak_altitude_km; }),
    Number("/ozone/half_width_km", "km", 0.001, kMaxLengthKm,
           "Half width of the tent: density 0 at peak - half width and peak + half width",
           [](Scene& s) { return &s.atmosphere.ozone.half_width_km; }),
    // sun
    Number("/sun/elevation_deg", "deg", -90, 90, "Elevation of the sun above the horizon",
           [](Scene& s) { return &s.sun.elevation_deg; }),
    Number("/sun/azimuth_deg", "deg", -360, 360, "Azimuth of the sun",
           [](Scene& s) { return &s.sun.azimuth_deg; }),
    Rgb("/sun/irradiance", "", 0, 1e5,
        "Solar irradiance at the top of the atmosphere per channel (1 = default sun)",
        [](Scene& s) { return &s.sun.irradiance; }),
    Number("/sun/angular_radius_deg", "deg", 0, 20, "Angular radius of the sun disk",
           [](Scene& s) { return &s.sun.angular_radius_deg; }),
    Boolean("/sun/show_disk", "Draw the sun disk", [](Scene& s) { return &s.sun.show_disk; }),
    Number("/sun/noon_elevation_deg", "deg", 1, 90,
           "Time of day: the sun's elevation at 12:00 (its daily arc's highest point; not rendered)",
           [](Scene& s) { return &s.sun.noon_elevation_deg; }),
    Number("/sun/north_azimuth_deg", "deg", -360, 360,
           "Time of day: the azimuth of north (sunrise at north + 90, noon at north + 180; not rendered)",
           [](Scene& s) { return &s.sun.north_azimuth_deg; }),
    // camera
    Vector(FieldType::kVector3, "/camera/position_km", "km", -1e7, 1e7,
           "Camera position relative to the sea-level origin on top of the planet (y up)",
           [](Scene& s) { return &s.camera.position_km; }),
    Number("/camera/yaw_deg", "deg", -360, 360, "Azimuth of the view direction",
           [](Scene& s) { return &s.camera.yaw_deg; }),
    Number("/camera/pitch_deg", "deg", -90, 90, "Elevation of the view direction",
           [](Scene& s) { return &s.camera.pitch_deg; }),
    Number("/camera/fov_y_deg", "deg", 1, 179, "Vertical field of view",
           [](Scene& s) { return &s.camera.fov_y_deg; }),
    Number("/camera/exposure_ev", "EV", -20, 20,
           "Exposure: the image is radiance x 2^exposure_ev before tone mapping",
           [](Scene& s) { return &s.camera.exposure_ev; }),
    Enum(
        "/camera/exposure_mode", kExposureModeChoices,
        "Exposure: manual (exposure_ev) or auto (the mean luminance of the image's brighter half to middle "
        "grey)",
        [](const Scene& s) { return static_cast<std::int64_t>(s.camera.exposure_mode); },
        [](Scene& s, std::int64_t v) { s.camera.exposure_mode = static_cast<core::ExposureMode>(v); }),
    Number("/camera/exposure_compensation_ev", "EV", -10, 10,
           "Auto exposure: stops added to the exposure that maps the average to middle grey",
           [](Scene& s) { return &s.camera.exposure_compensation_ev; }),
    Number("/camera/adaptation_speed_per_s", "1/s", 0.1, 50,
           "Auto exposure in the editor: the viewport closes 1 - e^(-speed x seconds) of its gap to the "
           "measured exposure (headless renders use it at once)",
           [](Scene& s) { return &s.camera.adaptation_speed_per_s; }),
    // terrain
    Boolean("/terrain/enabled", "Draw the terrain heightfield", [](Scene& s) { return &s.terrain.enabled; }),
    Integer(
        "/terrain/seed", 0, 4294967295.0, "Seed of the terrain noise",
        [](const Scene& s) { return static_cast<std::int64_t>(s.terrain.seed); },
        [](Scene& s, std::int64_t v) { s.terrain.seed = static_cast<std::uint32_t>(v); }),
    Number("/terrain/feature_km", "km", 0.035, 350,
           "Wavelength of the largest hills (the terrain covers the planet)",
           [](Scene& s) { return &s.terrain.feature_km; }),
    Number("/terrain/max_height_km", "km", 0, 20, "Highest terrain altitude",
           [](Scene& s) { return &s.terrain.max_height_km; }),
    Rgb("/terrain/rock_albedo", "", 0, 1,
        "Albedo of rock on steep slopes (blended over the ground's albedo, the lowland colour)",
        [](Scene& s) { return &s.terrain.rock_albedo; }),
    Number("/terrain/rock_slope_deg", "deg", 0, 90,
           "Slope where rock begins; it covers slopes 8 deg steeper (90: no rock)",
           [](Scene& s) { return &s.terrain.rock_slope_deg; }),
    Rgb("/terrain/snow_albedo", "", 0, 1, "Albedo of snow above the snow line",
        [](Scene& s) { return &s.terrain.snow_albedo; }),
    Number("/terrain/snow_line_km", "km", 0, 20,
           "Altitude above the sphere where snow begins (at or above the highest terrain: no snow)",
           [](Scene& s) { return &s.terrain.snow_line_km; }),
    Number("/terrain/snow_band_km", "km", 0.001, 20,
           "Height of the soft transition from no snow at the snow line to full snow",
           [](Scene& s) { return &s.terrain.snow_band_km; }),
    Number("/terrain/snow_max_slope_deg", "deg", 0, 90,
           "Slope above which snow does not hold (fading out over the 8 deg below it)",
           [](Scene& s) { return &s.terrain.snow_max_slope_deg; }),
    // render
    Enum(
        "/render/method", kMethodChoices, "Sky rendering method",
        [](const Scene& s) { return static_cast<std::int64_t>(s.render.method); },
        [](Scene& s, std::int64_t v) { s.render.method = static_cast<core::Method>(v); }),
    Integer(
        "/render/view_samples", 1, 1024, "Samples along each view ray",
        [](const Scene& s) { return static_cast<std::int64_t>(s.render.view_samples); },
        [](Scene& s, std::int64_t v) { s.render.view_samples = static_cast<int>(v); }),
    Integer(
        "/render/light_samples", 0, 1024, "Samples along each ray toward the sun (0: no light march)",
        [](const Scene& s) { return static_cast<std::int64_t>(s.render.light_samples); },
        [](Scene& s, std::int64_t v) { s.render.light_samples = static_cast<int>(v); }),
    Boolean("/render/multiple_scattering", "Add multiple scattering",
            [](Scene& s) { return &s.render.multiple_scattering; }),
    Enum(
        "/render/tonemap", kTonemapChoices, "Tone-mapping operator",
        [](const Scene& s) { return static_cast<std::int64_t>(s.render.tonemap); },
        [](Scene& s, std::int64_t v) { s.render.tonemap = static_cast<core::Tonemap>(v); }),
    Number("/render/lut_scale", "", 0.25, 4,
           "LUT method: every LUT's resolution times this (1: Hillaire 2020's; the Accuracy panel's Apply "
           "sets it)",
           [](Scene& s) { return &s.render.lut_scale; }),
    Boolean("/render/terrain_shadows", "The terrain casts the sun's shadow on itself (a shadow map around the camera)",
            [](Scene& s) { return &s.render.terrain_shadows; }),
    Boolean("/render/light_shafts",
            "The terrain's shadow in the air too: light shafts (volumetric shadows) in the sky and the haze",
            [](Scene& s) { return &s.render.light_shafts; }),
    Boolean("/render/antialias",
            "Smooth the terrain's silhouette against the sky (an edge filter on the silhouette's pixels)",
            [](Scene& s) { return &s.render.antialias; }),
};

constexpr bool TableIsConsistent() {
  for (const FieldDescriptor& field : kFields) {
    if (field.min > field.max) return false;
    bool has_accessor = false;
    switch (field.type) {
      case FieldType::kNumber:
        has_accessor = field.number != nullptr;
        break;
      case FieldType::kRgb:
      case FieldType::kVector3:
        has_accessor = field.vector != nullptr;
        break;
      case FieldType::kBoolean:
        has_accessor = field.boolean != nullptr;
        break;
      case FieldType::kInteger:
      case FieldType::kEnum:
        has_accessor = field.get_integer != nullptr && field.set_integer != nullptr;
        break;
    }
    if (!has_accessor) return false;
  }
  return true;
}
static_assert(TableIsConsistent(), "every field needs min <= max and the accessor of its type");

std::string_view TypeName(FieldType type) {
  switch (type) {
    case FieldType::kNumber:
      return "number";
    case FieldType::kInteger:
      return "integer";
    case FieldType::kBoolean:
      return "boolean";
    case FieldType::kEnum:
      return "string";
    case FieldType::kRgb:
      return "RGB: 3 numbers";
    case FieldType::kVector3:
      return "x, y, z: 3 numbers";
  }
  return "";
}

}  // namespace

std::string_view FieldDescriptor::Section() const {
  const std::size_t end = pointer.find('/', 1);
  return pointer.substr(1, end - 1);
}

std::string_view FieldDescriptor::Key() const { return pointer.substr(pointer.find('/', 1) + 1); }

std::span<const FieldDescriptor> SceneFields() { return kFields; }

std::span<const std::string_view> SceneSections() { return kSections; }

const FieldDescriptor* FindField(std::string_view pointer) {
  for (const FieldDescriptor& field : kFields) {
    if (field.pointer == pointer) return &field;
  }
  return nullptr;
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

std::string FormatRange(const FieldDescriptor& field) {
  if (field.type == FieldType::kBoolean || field.type == FieldType::kEnum) return "";
  std::string range = "[";  // appended piece by piece: "[" + std::string trips GCC 12's -Wrestrict at -O3
  range += FormatNumber(field.min) + ", " + FormatNumber(field.max) + "]";
  return range;
}

std::string FormatValue(const FieldDescriptor& field, const core::Scene& scene) {
  core::Scene copy = scene;  // the accessors hand out pointers into a mutable scene
  switch (field.type) {
    case FieldType::kNumber:
      return FormatNumber(*field.number(copy));
    case FieldType::kInteger:
      return std::to_string(field.get_integer(copy));
    case FieldType::kBoolean:
      return *field.boolean(copy) ? "true" : "false";
    case FieldType::kEnum: {
      const auto index = static_cast<std::size_t>(field.get_integer(copy));
      std::string quoted = "\"";
      quoted += index < field.choices.size() ? field.choices[index] : "?";
      return quoted + "\"";
    }
    case FieldType::kRgb:
    case FieldType::kVector3: {
      const glm::dvec3& v = *field.vector(copy);
      std::string triple = "[";
      triple += FormatNumber(v.x) + ", " + FormatNumber(v.y) + ", " + FormatNumber(v.z) + "]";
      return triple;
    }
  }
  return "";
}

std::string FieldReferenceMarkdown() {
  const core::Scene defaults;
  std::string out =
      "| Field | Type | Unit | Range | Default | Description |\n"
      "| --- | --- | --- | --- | --- | --- |\n";
  for (const FieldDescriptor& field : kFields) {
    std::string range = FormatRange(field);
    if (field.type == FieldType::kEnum) {
      for (std::size_t i = 0; i < field.choices.size(); ++i) {
        range += (i ? ", `" : "`") + std::string(field.choices[i]) + "`";
      }
    }
    out += "| `" + std::string(field.pointer) + "` | " + std::string(TypeName(field.type)) + " | " +
           std::string(field.unit.empty() ? "-" : field.unit) + " | " + (range.empty() ? "-" : range) +
           " | `" + FormatValue(field, defaults) + "` | " + std::string(field.description) + " |\n";
  }
  return out;
}

std::string_view MethodText(Method method) { return kMethodChoices[static_cast<std::size_t>(method)]; }

std::optional<Method> MethodFromText(std::string_view name) {
  for (std::size_t i = 0; i < kMethodChoices.size(); ++i) {
    if (kMethodChoices[i] == name) return static_cast<Method>(i);
  }
  return std::nullopt;
}

}  // namespace sky::core
