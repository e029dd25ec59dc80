// ApplyOverrides: the preset as JSON, each pointer checked against the field table and set, then
// ParsePreset on the result.
#include "presets/overrides.h"

#include <nlohmann/json.hpp>

#include "renderer/core/scene_fields.h"

namespace sky::presets {
namespace {

using Json = nlohmann::ordered_json;

// True when `pointer` names a field a preset has: a scene field, an element 0-2 of a vector
// field, or the top-level name or description.
bool IsKnownPointer(const std::string& pointer) {
  if (pointer == "/name" || pointer == "/description") return true;
  if (core::FindField(pointer) != nullptr) return true;
  const std::size_t slash = pointer.rfind('/');
  if (slash == 0 || slash == std::string::npos) return false;
  const std::string index = pointer.substr(slash + 1);
  const core::FieldDescriptor* parent = core::FindField(pointer.substr(0, slash));
  return parent != nullptr &&
         (parent->type == core::FieldType::kRgb || parent->type == core::FieldType::kVector3) &&
         (index == "0" || index == "1" || index == "2");
}

}  // namespace

std::optional<Override> ParseOverride(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || !text.starts_with('/')) return std::nullopt;
  return Override{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

LoadResult ApplyOverrides(const Preset& preset, std::span<const Override> overrides) {
  LoadResult result;
  Json doc = Json::parse(ToJson(preset));
  for (const Override& item : overrides) {
    if (!IsKnownPointer(item.pointer)) {
      result.diagnostics.push_back(
          {Severity::kError, item.pointer, "no such preset field (docs/presets.md)"});
      continue;
    }
    Json value = Json::parse(item.value, nullptr, false);
    if (value.is_discarded()) value = item.value;
    doc[Json::json_pointer(item.pointer)] = std::move(value);
  }
  if (HasErrors(result.diagnostics)) return result;
  return ParsePreset(doc.dump());
}

}  // namespace sky::presets
