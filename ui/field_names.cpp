// Section and field names (ui/field_names.h).
#include "ui/field_names.h"

#include <algorithm>

namespace sky::ui {

using core::FieldDescriptor;

std::string SectionTitle(std::string_view section) {
  if (section == "planet") return "Planet";
  if (section == "rayleigh") return "Rayleigh";
  if (section == "mie") return "Mie";
  if (section == "ozone") return "Ozone";
  if (section == "sun") return "Sun";
  if (section == "camera") return "Camera";
  if (section == "terrain") return "Terrain";
  if (section == "render") return "Render";
  return std::string(section);
}

std::string FieldLabel(const FieldDescriptor& field) {
  std::string key(field.Key());
  for (const std::string_view suffix : {"_per_km", "_km", "_deg", "_ev"}) {
    if (key.size() > suffix.size() && key.ends_with(suffix)) {
      key.resize(key.size() - suffix.size());
      break;
    }
  }
  std::replace(key.begin(), key.end(), '_', ' ');
  return key;
}

}  // namespace sky::ui
