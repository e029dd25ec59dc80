// Typed-in values for a scene field: clamped to the field's range (the preset format's validation,
// renderer/core/scene_fields.h), with a message for the status line; never a NaN.
#pragma once

#include <string>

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

}  // namespace sky::ui
