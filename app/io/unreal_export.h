// Unreal Engine's SkyAtmosphere component (USkyAtmosphereComponent, Engine/Classes/Components/
// SkyAtmosphereComponent.h; the same model, Hillaire 2020) from a preset's atmosphere: the property values
// with their unit conversions, what does not map (warnings), the text Unreal's editor pastes, and the way
// back. Pure (no GL, no files).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/scene.h"

namespace sky::app {

// The component's properties (Unreal's names), in Unreal's units: lengths in km, coefficients as a colour
// (its largest channel 1) times a scale in 1/km. The defaults are the component's (Earth).
struct UnrealSkyAtmosphere {
  double bottom_radius_km = 6360.0;                          // BottomRadius
  double atmosphere_height_km = 60.0;                        // AtmosphereHeight
  std::array<int, 3> ground_albedo_srgb8 = {170, 170, 170};  // GroundAlbedo: FColor, 8-bit sRGB, R G B
  double multi_scattering_factor = 1.0;                      // MultiScatteringFactor
  glm::dvec3 rayleigh_scattering{0.175287, 0.409607, 1.0};   // RayleighScattering (colour)
  double rayleigh_scattering_scale = 0.0331;                 // RayleighScatteringScale (1/km)
  double rayleigh_exponential_distribution_km = 8.0;         // RayleighExponentialDistribution
  glm::dvec3 mie_scattering{1.0, 1.0, 1.0};                  // MieScattering (colour)
  double mie_scattering_scale = 0.003996;                    // MieScatteringScale (1/km)
  glm::dvec3 mie_absorption{1.0, 1.0, 1.0};                  // MieAbsorption (colour)
  double mie_absorption_scale = 0.000444;                    // MieAbsorptionScale (1/km)
  double mie_anisotropy = 0.8;                               // MieAnisotropy (Henyey-Greenstein g)
  double mie_exponential_distribution_km = 1.2;              // MieExponentialDistribution
  glm::dvec3 other_absorption{0.345561, 1.0, 0.045189};      // OtherAbsorption (colour)
  double other_absorption_scale = 0.001881;                  // OtherAbsorptionScale (1/km)
  double tent_tip_altitude_km = 25.0;                        // OtherTentDistribution.TipAltitude
  double tent_tip_value = 1.0;                               // OtherTentDistribution.TipValue
  double tent_width_km = 15.0;                               // OtherTentDistribution.Width (tip to zero)
};

struct UnrealExport {
  UnrealSkyAtmosphere component;
  std::vector<std::string> warnings;  // what maps with a loss or not at all, one sentence each
  std::vector<std::string> notes;     // what belongs elsewhere in Unreal (the sun) or is not exported
};

// coefficient (1/km per channel) = colour x scale with the colour's largest channel 1; zero -> white x 0.
void SplitCoefficient(const glm::dvec3& coefficient, glm::dvec3* colour, double* scale);

// Linear [0, 1] <-> 8-bit sRGB (IEC 61966-2-1), as FColor holds it.
int LinearToSrgb8(double linear);
double Srgb8ToLinear(int srgb);

UnrealExport ToUnreal(const core::Scene& scene);

// The atmosphere Unreal's properties describe, on top of `base` (what Unreal has no property for, such as
// the Mie phase function, stays as in `base`). MultiScatteringFactor maps to render.multiple_scattering,
// not to the atmosphere (factor > 0: on).
core::Atmosphere AtmosphereFromUnreal(const UnrealSkyAtmosphere& component, const core::Atmosphere& base);

// The component in the text form Unreal's editor copies (T3D): a "Begin Object Class=..." ... "End Object"
// block, one Name=Value line per property (FLinearColor (R=,G=,B=,A=), FColor (B=,G=,R=,A=),
// FTentDistribution (TipAltitude=,TipValue=,Width=)).
std::string FormatUnrealT3d(const UnrealSkyAtmosphere& component);

// A Python script for Unreal's editor (Tools > Execute Python Script) that sets these properties on the
// SkyAtmosphere component of each selected actor (unreal.SkyAtmosphereComponent.set_editor_property).
std::string FormatUnrealPython(const UnrealSkyAtmosphere& component);

// Reads FormatUnrealT3d's text back (any order of lines; unknown properties ignored). nullopt with `error`
// naming the line when a known property's value does not parse.
std::optional<UnrealSkyAtmosphere> ParseUnrealT3d(std::string_view text, std::string* error);

}  // namespace sky::app
