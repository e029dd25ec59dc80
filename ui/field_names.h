// The names the inspector shows for preset sections and fields, also used by undo labels
// (ui/undo_label.h). No ImGui: pure text from the field table (renderer/core/scene_fields.h).
#pragma once

#include <string>
#include <string_view>

#include "renderer/core/scene_fields.h"

namespace sky::ui {

// "Mie" for "mie": the section's title in the inspector (and in undo labels).
std::string SectionTitle(std::string_view section);

// "scale height" for "scale_height_km", "scattering" for "scattering_per_km": the key without its unit
// suffix, underscores as spaces.
std::string FieldLabel(const core::FieldDescriptor& field);

}  // namespace sky::ui
