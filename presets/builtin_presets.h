// The presets shipped inside the binary (resources/presets/*.json, embedded at build time), reachable
// as "builtin:NAME", and the one loader that takes either a file path or such a name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "presets/preset.h"

namespace sky::presets {

inline constexpr std::string_view kBuiltinPrefix = "builtin:";
inline constexpr std::string_view kDefaultBuiltinPreset = "earth-clear";  // equals core::Scene{}

struct BuiltinPresetInfo {
  std::string name;         // "earth-sunset": the file name without ".json"
  std::string title;        // the preset's "name"
  std::string description;  // the preset's "description"
};

// Every built-in preset, sorted by name.
std::vector<BuiltinPresetInfo> ListBuiltinPresets();
// The JSON text of a built-in preset, or nullopt when there is none of that name.
std::optional<std::string_view> BuiltinPresetText(std::string_view name);
LoadResult LoadBuiltinPreset(std::string_view name);
// "builtin:NAME" loads a built-in preset; anything else is a file path.
LoadResult LoadPreset(std::string_view file_or_builtin);

}  // namespace sky::presets
