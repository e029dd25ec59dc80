// Unreal Engine SkyAtmosphere export and its inverse; see unreal_export.h.
#include "app/io/unreal_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sky::app {
namespace {

// Fixed notation with ten decimals: any float parser reads it, and the smallest coefficient scales
// (1e-5 /km) keep five significant digits.
std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10f", value);
  return text;
}

std::string LinearColor(const glm::dvec3& c) {
  return "(R=" + Number(c.r) + ",G=" + Number(c.g) + ",B=" + Number(c.b) + ",A=1.0000000000)";
}

std::string PyColor(const glm::dvec3& c) {
  return "unreal.LinearColor(" + Number(c.r) + ", " + Number(c.g) + ", " + Number(c.b) + ", 1.0)";
}

// "(R=1,G=2,B=3,A=4)" -> {"R": "1", ...}; false when it is no parenthesised list of Key=Value.
bool ParseStruct(std::string_view text, std::map<std::string, std::string>* fields) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') return false;
  std::string body(text.substr(1, text.size() - 2));
  std::stringstream items(body);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) return false;
    (*fields)[item.substr(0, equals)] = item.substr(equals + 1);
  }
  return true;
}

bool ParseDouble(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(*value);
}

}  // namespace

void SplitCoefficient(const glm::dvec3& coefficient, glm::dvec3* colour, double* scale) {
  *scale = std::max({coefficient.r, coefficient.g, coefficient.b, 0.0});
  *colour = *scale > 0.0 ? coefficient / *scale : glm::dvec3(1.0);
}

int LinearToSrgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(srgb * 255.0));
}

double Srgb8ToLinear(int srgb) {
  const double c = std::clamp(srgb, 0, 255) / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

UnrealExport ToUnreal(const core::Scene& scene) {
  const core::Atmosphere& atmosphere = scene.atmosphere;
  UnrealExport result;
  UnrealSkyAtmosphere& u = result.component;
  u.bottom_radius_km = atmosphere.planet.radius_km;
  u.atmosphere_height_km = atmosphere.planet.atmosphere_height_km;
  for (int c = 0; c < 3; ++c) u.ground_albedo_srgb8[c] = LinearToSrgb8(atmosphere.planet.ground_albedo[c]);
  u.multi_scattering_factor = scene.render.multiple_scattering ? 1.0 : 0.0;
  SplitCoefficient(atmosphere.rayleigh.scattering_per_km, &u.rayleigh_scattering,
                   &u.rayleigh_scattering_scale);
  u.rayleigh_exponential_distribution_km = atmosphere.rayleigh.scale_height_km;
  SplitCoefficient(atmosphere.mie.scattering_per_km, &u.mie_scattering, &u.mie_scattering_scale);
  SplitCoefficient(atmosphere.mie.absorption_per_km, &u.mie_absorption, &u.mie_absorption_scale);
  u.mie_anisotropy = atmosphere.mie.g;
  u.mie_exponential_distribution_km = atmosphere.mie.scale_height_km;
  SplitCoefficient(atmosphere.ozone.absorption_per_km, &u.other_absorption, &u.other_absorption_scale);
  u.tent_tip_altitude_km = atmosphere.ozone.peak_altitude_km;
  u.tent_tip_value = 1.0;
  u.tent_width_km = atmosphere.ozone.half_width_km;

  std::vector<std::string>& w = result.warnings;
  if (atmosphere.mie.phase == core::MiePhase::kCornetteShanks) {
    w.push_back(
        "mie.phase: the preset uses Cornette-Shanks; Unreal's MieAnisotropy drives a Henyey-Greenstein "
        "phase, whose forward peak and backscatter differ at the same g (set mie.phase to "
        "\"henyey-greenstein\" here to preview Unreal's)");
  }
  for (int c = 0; c < 3; ++c) {
    const double quantised = Srgb8ToLinear(u.ground_albedo_srgb8[c]);
    if (std::abs(quantised - atmosphere.planet.ground_albedo[c]) > 1e-3) {
      w.push_back("planet.ground_albedo: GroundAlbedo is an 8-bit sRGB FColor; " +
                  Number(atmosphere.planet.ground_albedo[c]).substr(0, 8) + " becomes " +
                  Number(quantised).substr(0, 8));
      break;
    }
  }
  if (atmosphere.ozone.peak_altitude_km < atmosphere.ozone.half_width_km) {
    w.push_back("ozone: the tent reaches below the ground (peak " +
                Number(atmosphere.ozone.peak_altitude_km).substr(0, 6) + " km, half width " +
                Number(atmosphere.ozone.half_width_km).substr(0, 6) +
                " km); not checked whether Unreal clamps its lower half the same way");
  }
  if (atmosphere.mie.g < 0.0) {
    w.push_back("mie.g: " + Number(atmosphere.mie.g).substr(0, 7) +
                " is negative (backward scattering); Unreal's MieAnisotropy slider starts at 0 (its clamp "
                "not verified)");
  }
  std::vector<std::string>& n = result.notes;
  n.push_back(
      "sun: not part of the component; on the DirectionalLight set Atmosphere Sun Light, SourceAngle " +
      Number(2.0 * scene.sun.angular_radius_deg).substr(0, 6) +
      " (degrees, the disk's diameter) and its rotation from sun.elevation_deg " +
      Number(scene.sun.elevation_deg).substr(0, 6) +
      " (pitch -elevation) and sun.azimuth_deg; the "
      "irradiance's scale and colour do not carry over (radiance here is per unit sun irradiance)");
  n.push_back(
      "not exported: camera, terrain, render settings (method, samples, tone map, exposure): Unreal has "
      "its own");
  return result;
}

core::Atmosphere AtmosphereFromUnreal(const UnrealSkyAtmosphere& u, const core::Atmosphere& base) {
  core::Atmosphere a = base;
  a.planet.radius_km = u.bottom_radius_km;
  a.planet.atmosphere_height_km = u.atmosphere_height_km;
  for (int c = 0; c < 3; ++c) a.planet.ground_albedo[c] = Srgb8ToLinear(u.ground_albedo_srgb8[c]);
  a.rayleigh.scattering_per_km = u.rayleigh_scattering * u.rayleigh_scattering_scale;
  a.rayleigh.scale_height_km = u.rayleigh_exponential_distribution_km;
  a.mie.scattering_per_km = u.mie_scattering * u.mie_scattering_scale;
  a.mie.absorption_per_km = u.mie_absorption * u.mie_absorption_scale;
  a.mie.g = u.mie_anisotropy;
  a.mie.scale_height_km = u.mie_exponential_distribution_km;
  a.ozone.absorption_per_km = u.other_absorption * (u.other_absorption_scale * u.tent_tip_value);
  a.ozone.peak_altitude_km = u.tent_tip_altitude_km;
  a.ozone.half_width_km = u.tent_width_km;
  return a;
}

std::string FormatUnrealT3d(const UnrealSkyAtmosphere& u) {
  std::ostringstream t3d;
  t3d << "Begin Object Class=/Script/Engine.SkyAtmosphereComponent Name=\"SkyAtmosphereComponent0\"\n"
      << "   BottomRadius=" << Number(u.bottom_radius_km) << "\n"
      << "   GroundAlbedo=(B=" << u.ground_albedo_srgb8[2] << ",G=" << u.ground_albedo_srgb8[1]
      << ",R=" << u.ground_albedo_srgb8[0] << ",A=255)\n"
      << "   AtmosphereHeight=" << Number(u.atmosphere_height_km) << "\n"
      << "   MultiScatteringFactor=" << Number(u.multi_scattering_factor) << "\n"
      << "   RayleighScatteringScale=" << Number(u.rayleigh_scattering_scale) << "\n"
      << "   RayleighScattering=" << LinearColor(u.rayleigh_scattering) << "\n"
      << "   RayleighExponentialDistribution=" << Number(u.rayleigh_exponential_distribution_km) << "\n"
      << "   MieScatteringScale=" << Number(u.mie_scattering_scale) << "\n"
      << "   MieScattering=" << LinearColor(u.mie_scattering) << "\n"
      << "   MieAbsorptionScale=" << Number(u.mie_absorption_scale) << "\n"
      << "   MieAbsorption=" << LinearColor(u.mie_absorption) << "\n"
      << "   MieAnisotropy=" << Number(u.mie_anisotropy) << "\n"
      << "   MieExponentialDistribution=" << Number(u.mie_exponential_distribution_km) << "\n"
      << "   OtherAbsorptionScale=" << Number(u.other_absorption_scale) << "\n"
      << "   OtherAbsorption=" << LinearColor(u.other_absorption) << "\n"
      << "   OtherTentDistribution=(TipAltitude=" << Number(u.tent_tip_altitude_km)
      << ",TipValue=" << Number(u.tent_tip_value) << ",Width=" << Number(u.tent_width_km) << ")\n"
      << "End Object\n";
  return t3d.str();
}

std::string FormatUnrealPython(const UnrealSkyAtmosphere& u) {
  std::ostringstream py;
  py << "# Sets the SkyAtmosphere component of each selected actor (Unreal Editor: Tools > Execute Python "
        "Script).\n"
     << "import unreal\n\n"
     << "properties = {\n"
     << "    \"bottom_radius\": " << Number(u.bottom_radius_km) << ",\n"
     << "    \"ground_albedo\": unreal.Color(r=" << u.ground_albedo_srgb8[0]
     << ", g=" << u.ground_albedo_srgb8[1] << ", b=" << u.ground_albedo_srgb8[2] << ", a=255),\n"
     << "    \"atmosphere_height\": " << Number(u.atmosphere_height_km) << ",\n"
     << "    \"multi_scattering_factor\": " << Number(u.multi_scattering_factor) << ",\n"
     << "    \"rayleigh_scattering_scale\": " << Number(u.rayleigh_scattering_scale) << ",\n"
     << "    \"rayleigh_scattering\": " << PyColor(u.rayleigh_scattering) << ",\n"
     << "    \"rayleigh_exponential_distribution\": " << Number(u.rayleigh_exponential_distribution_km)
     << ",\n"
     << "    \"mie_scattering_scale\": " << Number(u.mie_scattering_scale) << ",\n"
     << "    \"mie_scattering\": " << PyColor(u.mie_scattering) << ",\n"
     << "    \"mie_absorption_scale\": " << Number(u.mie_absorption_scale) << ",\n"
     << "    \"mie_absorption\": " << PyColor(u.mie_absorption) << ",\n"
     << "    \"mie_anisotropy\": " << Number(u.mie_anisotropy) << ",\n"
     << "    \"mie_exponential_distribution\": " << Number(u.mie_exponential_distribution_km) << ",\n"
     << "    \"other_absorption_scale\": " << Number(u.other_absorption_scale) << ",\n"
     << "    \"other_absorption\": " << PyColor(u.other_absorption) << ",\n"
     << "}\n"
     << "tent = unreal.TentDistribution()\n"
     << "tent.set_editor_property(\"tip_altitude\", " << Number(u.tent_tip_altitude_km) << ")\n"
     << "tent.set_editor_property(\"tip_value\", " << Number(u.tent_tip_value) << ")\n"
     << "tent.set_editor_property(\"width\", " << Number(u.tent_width_km) << ")\n"
     << "properties[\"other_tent_distribution\"] = tent\n\n"
     << "actors = unreal.get_editor_subsystem(unreal.EditorActorSubsystem).get_selected_level_actors()\n"
     << "components = [c for a in actors for c in a.get_components_by_class(unreal.SkyAtmosphereComponent)]\n"
     << "if not components:\n"
     << "    unreal.log_warning(\"select the SkyAtmosphere actor first\")\n"
     << "for component in components:\n"
     << "    for name, value in properties.items():\n"
     << "        component.set_editor_property(name, value)\n"
     << "    unreal.log(\"skyeditor: set \" + str(len(properties)) + \" properties on \" + "
        "component.get_name())\n";
  return py.str();
}

std::optional<UnrealSkyAtmosphere> ParseUnrealT3d(std::string_view text, std::string* error) {
  UnrealSkyAtmosphere u;
  const std::map<std::string, double*> numbers = {
      {"BottomRadius", &u.bottom_radius_km},
      {"AtmosphereHeight", &u.atmosphere_height_km},
      {"MultiScatteringFactor", &u.multi_scattering_factor},
      {"RayleighScatteringScale", &u.rayleigh_scattering_scale},
      {"RayleighExponentialDistribution", &u.rayleigh_exponential_distribution_km},
      {"MieScatteringScale", &u.mie_scattering_scale},
      {"MieAbsorptionScale", &u.mie_absorption_scale},
      {"MieAnisotropy", &u.mie_anisotropy},
      {"MieExponentialDistribution", &u.mie_exponential_distribution_km},
      {"OtherAbsorptionScale", &u.other_absorption_scale},
  };
  const std::map<std::string, glm::dvec3*> colours = {
      {"RayleighScattering", &u.rayleigh_scattering},
      {"MieScattering", &u.mie_scattering},
      {"MieAbsorption", &u.mie_absorption},
      {"OtherAbsorption", &u.other_absorption},
  };
  std::istringstream lines{std::string(text)};
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    line = line.substr(first);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    const std::size_t equals = line.find('=');
    if (line.starts_with("Begin ") || line.starts_with("End ") || equals == std::string::npos) continue;
    const std::string key = line.substr(0, equals);
    const std::string value = line.substr(equals + 1);
    const auto bad = [&]() {
      *error = "line " + std::to_string(number) + ": " + key + ": cannot read \"" + value + "\"";
      return std::nullopt;
    };
    std::map<std::string, std::string> fields;
    if (const auto it = numbers.find(key); it != numbers.end()) {
      if (!ParseDouble(value, it->second)) return bad();
    } else if (const auto colour = colours.find(key); colour != colours.end()) {
      if (!ParseStruct(value, &fields)) return bad();
      for (int c = 0; c < 3; ++c) {
        if (!ParseDouble(fields[std::string(1, "RGB"[c])], &(*colour->second)[c])) return bad();
      }
    } else if (key == "GroundAlbedo") {
      if (!ParseStruct(value, &fields)) return bad();
      for (int c = 0; c < 3; ++c) {
        double channel = 0.0;
        if (!ParseDouble(fields[std::string(1, "RGB"[c])], &channel)) return bad();
        u.ground_albedo_srgb8[c] = static_cast<int>(channel);
      }
    } else if (key == "OtherTentDistribution") {
      if (!ParseStruct(value, &fields) || !ParseDouble(fields["TipAltitude"], &u.tent_tip_altitude_km) ||
          !ParseDouble(fields["TipValue"], &u.tent_tip_value) ||
          !ParseDouble(fields["Width"], &u.tent_width_km)) {
        return bad();
      }
    }
  }
  return u;
}

}  // namespace sky::app
