// Clamping of typed values to the field table's ranges; see field_edit.h.
#include "ui/field_edit.h"

#include <algorithm>
#include <cmath>

namespace sky::ui {

ClampedValue ClampToField(const core::FieldDescriptor& field, double typed, double previous) {
  const std::string name(field.pointer);
  if (!std::isfinite(typed)) {
    return {previous, true, name + ": not a finite number, kept " + core::FormatNumber(previous)};
  }
  double value = std::clamp(typed, field.min, field.max);
  if (field.type == core::FieldType::kInteger) value = std::round(value);
  if (value == typed) return {value, false, {}};
  const bool outside = typed < field.min || typed > field.max;
  return {value, true,
          name + ": " + core::FormatNumber(typed) + (outside ? " is outside " + core::FormatRange(field) : " is not an integer") +
              ", set to " + core::FormatNumber(value)};
}

FieldEdit SetField(const core::FieldDescriptor& field, core::Scene& scene, const FieldValue& value) {
  FieldEdit edit;
  const auto clamp = [&](double typed, double previous) {
    const ClampedValue clamped = ClampToField(field, typed, previous);
    if (!clamped.message.empty()) edit.messages.push_back(clamped.message);
    return clamped.value;
  };
  switch (field.type) {
    case core::FieldType::kNumber: {
      double* number = field.number(scene);
      const double previous = *number;
      *number = clamp(value.number, previous);
      edit.changed = *number != previous;
      break;
    }
    case core::FieldType::kInteger: {
      const std::int64_t previous = field.get_integer(scene);
      const auto set = static_cast<std::int64_t>(clamp(value.number, static_cast<double>(previous)));
      field.set_integer(scene, set);
      edit.changed = set != previous;
      break;
    }
    case core::FieldType::kBoolean: {
      bool* boolean = field.boolean(scene);
      edit.changed = *boolean != value.boolean;
      *boolean = value.boolean;
      break;
    }
    case core::FieldType::kEnum: {
      if (value.choice < 0 || value.choice >= static_cast<std::int64_t>(field.choices.size())) {
        edit.messages.push_back(std::string(field.pointer) + ": no choice " + std::to_string(value.choice));
        break;
      }
      edit.changed = field.get_integer(scene) != value.choice;
      field.set_integer(scene, value.choice);
      break;
    }
    case core::FieldType::kRgb:
    case core::FieldType::kVector3: {
      glm::dvec3* vector = field.vector(scene);
      const glm::dvec3 previous = *vector;
      for (int c = 0; c < 3; ++c) (*vector)[c] = clamp(value.vector[c], previous[c]);
      edit.changed = *vector != previous;
      break;
    }
  }
  return edit;
}

}  // namespace sky::ui
