// Typed-in values for a scene field: clamped to the field's range (the preset format's validation,
// renderer/core/scene_fields.h), with a message for the status line; never a NaN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/scene_fields.h"

namespace sky::ui {

struct ClampedValue {
  double value;
  bool changed;         // the typed value was replaced
  std::string message;  // e.g. "/mie/g: 1.2 is outside [-0.999, 0.999], clamped to 0.999"; empty when not changed
};

// `typed` clamped into [field.min, field.max]; a non-finite value keeps `previous`. Integer fields
// are also rounded to the nearest integer.
ClampedValue ClampToField(const core::FieldDescriptor& field, double typed, double previous);

// A value for one field as a control or a script gives it; the member of the field's type is read:
// `number` (kNumber, kInteger), `vector` (kRgb, kVector3), `boolean` (kBoolean), `choice` (kEnum: the
// index into the field's choices).
struct FieldValue {
  double number = 0.0;
  glm::dvec3 vector{0.0};
  bool boolean = false;
  std::int64_t choice = 0;
};

struct FieldEdit {
  bool changed = false;               // the scene's field now differs from before
  std::vector<std::string> messages;  // values clamped or refused, for the status line
};

// The one way an edit reaches a field of the scene, the inspector's controls and a script's `set`
// alike: numbers clamped into the field's range (ClampToField, per channel for vectors; a non-finite
// value keeps the field's value), integers rounded, a choice outside the field's choices refused with a
// message.
FieldEdit SetField(const core::FieldDescriptor& field, core::Scene& scene, const FieldValue& value);

}  // namespace sky::ui
