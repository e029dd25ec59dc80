// Command-line overrides of preset fields: "/json/pointer=value" applied to a preset's JSON, then
// validated exactly like a file, so an override gets the same field-level messages.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "presets/preset.h"

namespace sky::presets {

struct Override {
  std::string pointer;  // JSON pointer of a preset field ("/mie/g", "/sun/irradiance/0", "/name")
  std::string value;    // JSON text ("2", "[1, 1, 1]", "\"aces\""); text that is not JSON is a string
};

// Splits "POINTER=VALUE" at the first '='; nullopt when there is none or POINTER does not start with '/'.
std::optional<Override> ParseOverride(std::string_view text);

// `preset` with each override applied in order, validated like a file. A pointer that names no
// field of the format is an error naming it; so is any value the field does not accept.
LoadResult ApplyOverrides(const Preset& preset, std::span<const Override> overrides);

}  // namespace sky::presets
