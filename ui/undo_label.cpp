// Labels of undo steps (ui/undo_label.h).
#include "ui/undo_label.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"
#include "ui/document.h"
#include "ui/field_names.h"

namespace sky::ui {
namespace {

using core::FieldDescriptor;
using core::FieldType;

std::string LabelValue(const FieldDescriptor& field, const core::Scene& scene) {
  core::Scene copy = scene;  // the accessors hand out pointers into a mutable scene
  switch (field.type) {
    case FieldType::kNumber:
      return LabelNumber(*field.number(copy));
    case FieldType::kRgb:
    case FieldType::kVector3: {
      const glm::dvec3& v = *field.vector(copy);
      std::string triple = "[";
      triple.append(LabelNumber(v.x)).append(", ").append(LabelNumber(v.y)).append(", ");
      triple.append(LabelNumber(v.z)).append("]");
      return triple;
    }
    case FieldType::kEnum: {
      const auto index = static_cast<std::size_t>(field.get_integer(copy));
      return index < field.choices.size() ? std::string(field.choices[index]) : std::string("?");
    }
    case FieldType::kInteger:
    case FieldType::kBoolean:
      return core::FormatValue(field, copy);
  }
  return {};
}

std::string ClockText(double hours) {
  const int minutes = static_cast<int>(std::lround(hours * 60.0)) % (24 * 60);
  char text[16];
  std::snprintf(text, sizeof text, "%02d:%02d", minutes / 60, minutes % 60);
  return text;
}

// The sun moved along an unchanged arc: only its elevation and azimuth differ, both on the arc.
bool MovedAlongArc(const core::Scene& before, const core::Scene& after) {
  core::Sun same = before.sun;
  same.elevation_deg = after.sun.elevation_deg;
  same.azimuth_deg = after.sun.azimuth_deg;
  core::Scene rest = before;
  rest.sun = after.sun;
  return same == after.sun && rest == after && core::OnArc(before.sun, 1e-6) && core::OnArc(after.sun, 1e-6);
}

}  // namespace

std::string LabelNumber(double value) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : value < 0 ? "-inf" : "nan";
  char text[32];
  if (std::abs(value) >= 1000.0 && std::abs(value) < 1e9) {
    std::snprintf(text, sizeof text, "%.0f", value);
  } else {
    std::snprintf(text, sizeof text, "%.4g", value);
  }
  return text;
}

std::string DescribeSceneEdit(const core::Scene& before, const core::Scene& after) {
  if (before == after) return {};
  if (MovedAlongArc(before, after)) {
    return "Time of day " + ClockText(core::TimeOfDay(before.sun)) + kLabelArrow +
           ClockText(core::TimeOfDay(after.sun));
  }
  std::vector<const FieldDescriptor*> changed;
  for (const FieldDescriptor& field : core::SceneFields()) {
    if (core::FormatValue(field, before) != core::FormatValue(field, after)) changed.push_back(&field);
  }
  if (changed.empty()) return "Edit";  // a difference the field table does not show (never expected)
  std::vector<std::string_view> sections;
  for (const FieldDescriptor* field : changed) {
    if (sections.empty() || sections.back() != field->Section()) sections.push_back(field->Section());
  }
  std::string label;
  if (changed.size() <= 2) {
    std::string_view section;
    for (const FieldDescriptor* field : changed) {
      if (!label.empty()) label += field->Section() == section ? ", " : "; ";
      if (field->Section() != section) label += SectionTitle(field->Section()) + " ";
      section = field->Section();
      label +=
          FieldLabel(*field) + " " + LabelValue(*field, before) + kLabelArrow + LabelValue(*field, after);
    }
    return label;
  }
  if (sections.size() == 1 && changed.size() <= 4) {
    label = SectionTitle(sections.front());
    for (std::size_t i = 0; i < changed.size(); ++i) label += (i == 0 ? " " : ", ") + FieldLabel(*changed[i]);
    return label;
  }
  label = std::to_string(changed.size()) + " fields in ";
  for (std::size_t i = 0; i < sections.size(); ++i) label += (i == 0 ? "" : ", ") + SectionTitle(sections[i]);
  return label;
}

std::string DescribeDocumentEdit(const DocumentState& before, const DocumentState& after) {
  std::string label = DescribeSceneEdit(before.scene, after.scene);
  const auto add = [&label](const std::string& part) {
    if (!label.empty()) label.append("; ");
    label.append(part);
  };
  if (before.name != after.name) {
    std::string part = "Name \"";
    part.append(before.name).append("\"").append(kLabelArrow).append("\"").append(after.name).append("\"");
    add(part);
  }
  if (before.description != after.description) add("Description edited");
  return label;
}

std::string ForDisplay(const std::string& label) {
  std::string text = label;
  const std::string arrow = "\xE2\x86\x92";
  for (std::size_t at = text.find(arrow); at != std::string::npos; at = text.find(arrow, at + 2)) {
    text.replace(at, arrow.size(), "->");
  }
  return text;
}

}  // namespace sky::ui
