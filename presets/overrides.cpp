// ApplyOverrides: the preset as JSON, each pointer checked against the field table and set, then
// ParsePreset on the result.
#include "presets/overrides.h"

#include <algorithm>
#include <vector>

#include <nlohmann/json.hpp>

#include "presets/json_reader.h"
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

bool IsUtf8(const std::string& text) {
  try {
    (void)Json(text).dump();
    return true;
  } catch (const Json::exception&) {
    return false;
  }
}

// The override's value: its JSON, read by the same guarded reader as a file (iterative, depth and
// size limits, 1e999 refused), or the text itself as a string when it is not JSON. nullopt, with an
// error naming the pointer, for JSON the reader refuses (too deep, a number beyond a double, too large).
std::optional<Json> ValueOf(const Override& item, std::vector<Diagnostic>& diagnostics) {
  std::vector<Diagnostic> read;
  std::optional<Json> value = internal::ReadJson(item.value, read);
  if (value && !HasErrors(read)) return value;
  // A syntax error (it has a line) other than a number beyond a double: the text is not JSON.
  const auto syntax = [](const Diagnostic& d) {
    return d.line > 0 && !d.message.starts_with("must be a finite number");
  };
  const bool empty = item.value.find_first_not_of(" \t\r\n") == std::string::npos;
  const bool not_json = !value && std::all_of(read.begin(), read.end(), [&](const Diagnostic& d) {
    return d.severity != Severity::kError || syntax(d);
  });
  if (empty || not_json) {  // a bare word is a string, which JSON holds only as UTF-8
    if (!IsUtf8(item.value)) {
      diagnostics.push_back({Severity::kError, item.pointer,
                             "must be JSON or UTF-8 text, got " + internal::Printable(item.value, 60)});
      return std::nullopt;
    }
    return Json(item.value);
  }
  for (const Diagnostic& d : read) {
    if (d.severity != Severity::kError || syntax(d)) continue;
    Diagnostic error = d;
    error.pointer = item.pointer + d.pointer;  // the reader's pointer is relative to the value
    error.line = 0;
    error.column = 0;
    diagnostics.push_back(std::move(error));
  }
  return std::nullopt;
}

LoadResult ApplyOverridesOrThrow(const Preset& preset, std::span<const Override> overrides) {
  LoadResult result;
  Json doc = Json::parse(ToJson(preset));
  for (const Override& item : overrides) {
    if (!IsKnownPointer(item.pointer)) {
      result.diagnostics.push_back(
          {Severity::kError, item.pointer, "no such preset field (docs/presets.md)"});
      continue;
    }
    std::optional<Json> value = ValueOf(item, result.diagnostics);
    if (!value) continue;
    doc[Json::json_pointer(item.pointer)] = std::move(*value);
  }
  if (HasErrors(result.diagnostics)) return result;
  return ParsePreset(doc.dump());
}

}  // namespace

std::optional<Override> ParseOverride(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || !text.starts_with('/')) return std::nullopt;
  return Override{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

LoadResult ApplyOverrides(const Preset& preset, std::span<const Override> overrides) {
  try {
    return ApplyOverridesOrThrow(preset, overrides);
  } catch (const std::exception& error) {  // bad_alloc and the like: an error, as for a file
    LoadResult result;
    result.diagnostics.push_back(
        {Severity::kError, "", std::string("cannot apply the overrides: ") + error.what()});
    return result;
  }
}

}  // namespace sky::presets
