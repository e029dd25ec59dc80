// Copy and paste of one inspector section (Planet, Rayleigh, ...) as preset JSON: the text the
// clipboard carries, and the validation of a paste through the preset format's own diagnostics
// (presets/preset.h), so an error names the JSON pointer and a bad paste changes nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "presets/preset.h"

namespace sky::app {

// `{"mie": {"scattering_per_km": [...], "g": 0.76, ...}}`: the section's fields as a preset file
// writes them (2-space indent, the field table's keys only), ending with a newline. Empty for a name
// that is not a section.
std::string SectionJson(const presets::Preset& preset, std::string_view section);

struct SectionPaste {
  std::optional<core::Scene> scene;  // `preset`'s scene with the pasted fields, when valid
  std::string error;                 // else why not, naming the JSON pointer ("/mie/g: must be in ...")
};

// Pastes `text` into `section` of `preset`: either `{"mie": {...}}` (the section named must be
// `section`) or the section's object alone (`{"g": 0.8}`). The keys given replace those fields; the
// others keep their values. A key that is no field of the section, a value the field refuses, text that
// is not JSON: an error, and no scene.
SectionPaste PasteSection(const presets::Preset& preset, std::string_view section, std::string_view text);

}  // namespace sky::app
