// Labels of undo steps, for the Edit menu and the history list: what changed, by the field table's
// names (renderer/core/scene_fields.h) with the old and the new value, e.g. "Mie g 0.76 → 0.8".
#pragma once

#include <string>

#include "renderer/core/scene.h"

namespace sky::ui {

struct DocumentState;

// The arrow between the old and the new value (U+2192). ImGui's built-in font has no glyph for it:
// ForDisplay() draws it as "->".
inline constexpr const char* kLabelArrow = " \xE2\x86\x92 ";

// One changed field: "Mie g 0.76 → 0.8" (section title, FieldLabel, values to 4 significant
// digits); two: "Sun elevation 10 → 20, azimuth 100 → 120" ("; " between sections); more:
// "Camera position, yaw, pitch" or "5 fields in Mie, Sun". A sun moved along its unchanged
// time-of-day arc is "Time of day 08:00 → 09:30". Empty when nothing differs.
std::string DescribeSceneEdit(const core::Scene& before, const core::Scene& after);

// The scene's change, then `Name "A" → "B"` and "Description edited", joined by "; ".
std::string DescribeDocumentEdit(const DocumentState& before, const DocumentState& after);

// A label in ImGui's built-in font: the arrow as "->".
std::string ForDisplay(const std::string& label);

// Values as labels print them: numbers to 4 significant digits ("0.8", "6360", "1.5e-05"), whole
// numbers from 1000 up without an exponent ("123457"), triples as "[0.0058, 0.0135, 0.0331]".
std::string LabelNumber(double value);

}  // namespace sky::ui
