// The one table of preset fields: JSON pointer, type, unit, inclusive range, default and accessor.
// Preset validation and saving, docs/presets.md (checked by a test) and the UI's sliders all read it;
// it lives in core so the UI can use it without the presets layer.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "renderer/core/scene.h"

namespace sky::core {

enum class FieldType {
  kNumber,   // a finite double in [min, max]
  kInteger,  // an integral number in [min, max]
  kBoolean,  // true or false
  kEnum,     // one of `choices`, stored as the index of the enumerator
  kRgb,      // three numbers (R, G, B), each in [min, max]
  kVector3,  // three numbers (x, y, z), each in [min, max]
};

struct FieldDescriptor {
  std::string_view pointer;  // JSON pointer in a preset file, "/section/key"
  FieldType type;
  std::string_view unit;  // empty when dimensionless
  double min;             // inclusive bounds (per channel for kRgb, kVector3); unused for kBoolean, kEnum
  double max;
  std::span<const std::string_view> choices;  // kEnum: the allowed strings, in enumerator order
  std::string_view description;

  // Accessors; the one matching `type` is set, the others are null.
  double* (*number)(core::Scene&);                  // kNumber
  glm::dvec3* (*vector)(core::Scene&);              // kRgb, kVector3
  bool* (*boolean)(core::Scene&);                   // kBoolean
  std::int64_t (*get_integer)(const core::Scene&);  // kInteger, kEnum
  void (*set_integer)(core::Scene&, std::int64_t);  // kInteger, kEnum (value already validated)

  std::string_view Section() const;  // "mie" for "/mie/g"
  std::string_view Key() const;      // "g" for "/mie/g"
};

// Every field of core::Scene, grouped by section in file order.
std::span<const FieldDescriptor> SceneFields();
// The section names in file order: planet, rayleigh, mie, ozone, sun, camera, terrain, render.
std::span<const std::string_view> SceneSections();
const FieldDescriptor* FindField(std::string_view pointer);

// The render method's text in presets, the CLI and reports ("raymarch", "lut"): the field table's
// choices for /render/method, the one place the names are spelled. MethodFromText is nullopt for others.
std::string_view MethodText(Method method);
std::optional<Method> MethodFromText(std::string_view name);

// Numbers as messages and docs print them: integers without a fraction ("1000000"), others in the
// shortest form that reads back exactly ("0.999", "1e-07").
std::string FormatNumber(double value);
// "[-0.999, 0.999]"; empty for kBoolean and kEnum.
std::string FormatRange(const FieldDescriptor& field);
// The field's value in `scene` as messages and docs print it ("0.8", "[0.3, 0.3, 0.3]", "\"aces\"").
std::string FormatValue(const FieldDescriptor& field, const core::Scene& scene);
// The Markdown table of every field (pointer, type, unit, range, default, description) that
// docs/presets.md embeds between its "fields:begin" and "fields:end" markers.
std::string FieldReferenceMarkdown();

}  // namespace sky::core
