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

}  // namespace sky::ui
