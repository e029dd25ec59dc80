// Copy and paste of one inspector section as preset JSON (app/editor/section_clipboard.h).
#include "app/editor/section_clipboard.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "renderer/core/scene_fields.h"

namespace sky::app {
namespace {

using nlohmann::json;

bool IsSection(std::string_view name) {
  const auto sections = core::SceneSections();
  return std::find(sections.begin(), sections.end(), name) != sections.end();
}

bool IsFieldOf(std::string_view section, const std::string& key) {
  for (const core::FieldDescriptor& field : core::SceneFields()) {
    if (field.Section() == section && field.Key() == key) return true;
  }
  return false;
}

}  // namespace

std::string SectionJson(const presets::Preset& preset, std::string_view section) {
  if (!IsSection(section)) return {};
  presets::Preset known = preset;
  known.unknown_json.clear();  // the field table's keys only
  // ordered_json: the keys in the order the preset file has them.
  const nlohmann::ordered_json file = nlohmann::ordered_json::parse(presets::ToJson(known));
  const std::string name(section);
  nlohmann::ordered_json body = nlohmann::ordered_json::object();
  if (file.contains(name)) {
    for (const auto& [key, value] : file[name].items()) {
      if (IsFieldOf(section, key)) body[key] = value;
    }
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  out[name] = body;
  return out.dump(2) + "\n";
}

SectionPaste PasteSection(const presets::Preset& preset, std::string_view section, std::string_view text) {
  const std::string name(section);
  if (!IsSection(section)) return {std::nullopt, name + ": not a preset section"};
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    return {std::nullopt, "the clipboard is empty"};
  json pasted;
  try {
    pasted = json::parse(text);
  } catch (const json::parse_error& error) {
    return {std::nullopt, "the clipboard is not JSON (byte " + std::to_string(error.byte) + ")"};
  }
  if (!pasted.is_object()) return {std::nullopt, "the clipboard holds no JSON object"};
  // {"mie": {...}} or the section's object alone.
  json body = pasted;
  for (const auto& [key, value] : pasted.items()) {
    if (!IsSection(key)) continue;
    if (key != name) {
      return {std::nullopt,
              "the clipboard holds /" + key + ", not /" + name + " (paste it into " + key + ")"};
    }
    if (pasted.size() != 1) return {std::nullopt, "the clipboard holds more than the /" + name + " section"};
    body = value;
  }
  if (!body.is_object()) return {std::nullopt, "/" + name + ": must be an object"};
  json file = json::parse(presets::ToJson(preset));
  for (const auto& [key, value] : body.items()) {
    if (!IsFieldOf(section, key)) return {std::nullopt, "/" + name + "/" + key + ": not a field of " + name};
    file[name][key] = value;
  }
  const presets::LoadResult loaded = presets::ParsePreset(file.dump());
  if (!loaded.Ok()) {
    std::string errors;
    for (const presets::Diagnostic& diagnostic : loaded.diagnostics) {
      if (diagnostic.severity != presets::Severity::kError) continue;
      errors += (errors.empty() ? "" : "; ") + diagnostic.ToString();
    }
    return {std::nullopt, errors};
  }
  return {loaded.preset->scene, {}};
}

}  // namespace sky::app
