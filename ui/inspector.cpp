// The inspector panel (ui/inspector.h): ImGui controls generated from the field table.
#include "ui/inspector.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "renderer/core/sun_arc.h"
#include "ui/coefficient_color.h"
#include "ui/field_edit.h"

namespace sky::ui {
namespace {

using core::FieldDescriptor;
using core::FieldType;

// The scale slider of a colour x scale control spans this much below the field's maximum; its far
// left end is exactly 0 (the constituent switched off).
constexpr double kScaleDecades = 8.0;

std::string NumberFormat(const FieldDescriptor& field) {
  std::string format = "%.6g";
  if (!field.unit.empty()) {
    format.push_back(' ');
    format.append(field.unit);
  }
  return format;
}

bool IsZero(const glm::dvec3& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

class FieldEditor {
 public:
  FieldEditor(core::Scene& scene, const core::Scene& opened, const core::Scene& defaults,
              InspectorResult& result)
      : scene_(scene), opened_(opened), defaults_(defaults), result_(result) {}

  void Draw(const FieldDescriptor& field) {
    ImGui::PushID(field.pointer.data(), field.pointer.data() + field.pointer.size());
    const std::string reason = DisabledReason(field, scene_);
    const core::Scene before = scene_;
    ImGui::BeginDisabled(!reason.empty());
    ImGui::BeginGroup();
    bool finished = false;
    switch (field.type) {
      case FieldType::kNumber:
        finished = Number(field);
        break;
      case FieldType::kInteger:
        finished = Integer(field);
        break;
      case FieldType::kBoolean:
        if (bool checked = *field.boolean(scene_); ImGui::Checkbox(FieldLabel(field).c_str(), &checked)) {
          FieldValue value;
          value.boolean = checked;
          Apply(field, value);
        }
        finished = ImGui::IsItemDeactivatedAfterEdit();
        break;
      case FieldType::kEnum:
        finished = Enum(field);
        break;
      case FieldType::kRgb:
        finished = EditsAsColorScale(field) ? ColorScaleControl(field) : Albedo(field);
        break;
      case FieldType::kVector3:
        finished = Vector(field);
        break;
    }
    ImGui::EndGroup();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
      ImGui::BeginTooltip();
      ImGui::Text("%.*s", static_cast<int>(field.pointer.size()), field.pointer.data());
      ImGui::TextUnformatted(std::string(field.description).c_str());
      const std::string range = core::FormatRange(field);
      if (!range.empty()) ImGui::Text("range %s %.*s", range.c_str(), static_cast<int>(field.unit.size()), field.unit.data());
      if (!reason.empty()) ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "disabled: %s", reason.c_str());
      ImGui::EndTooltip();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("R")) {
      ResetField(field, scene_, opened_);
      finished = true;
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("Back to the value it was opened with: %s\nRight-click: the default, %s",
                        core::FormatValue(field, opened_).c_str(),
                        core::FormatValue(field, defaults_).c_str());
    }
    if (ImGui::BeginPopupContextItem("reset")) {
      const std::string label = "Reset to the default (" + core::FormatValue(field, defaults_) + ")";
      if (ImGui::MenuItem(label.c_str())) {
        ResetField(field, scene_, defaults_);
        finished = true;
      }
      ImGui::EndPopup();
    }
    if (scene_ != before) {
      result_.changed = true;
      result_.merge_key = std::string(field.pointer);
    }
    if (finished) result_.edit_finished = true;
    ImGui::PopID();
  }

 private:
  // Every control's edit goes into the scene through ui::SetField (ui/field_edit.h), as a script's `set`.
  void Apply(const FieldDescriptor& field, const FieldValue& value) {
    FieldEdit edit = SetField(field, scene_, value);
    for (std::string& message : edit.messages) result_.messages.push_back(std::move(message));
  }
  void ApplyNumber(const FieldDescriptor& field, double value) {
    FieldValue typed;
    typed.number = value;
    Apply(field, typed);
  }
  void ApplyVector(const FieldDescriptor& field, const glm::dvec3& value) {
    FieldValue typed;
    typed.vector = value;
    Apply(field, typed);
  }

  bool Number(const FieldDescriptor& field) {
    const double previous = *field.number(scene_);
    double edited = previous;
    double* value = &edited;
    const std::string format = NumberFormat(field);
    const bool wide = field.min >= 0.0 && field.max / std::max(field.min, 1e-3) >= 1e3;
    const ImGuiSliderFlags flags = wide ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
    ImGui::SliderScalar(FieldLabel(field).c_str(), ImGuiDataType_Double, value, &field.min, &field.max,
                        format.c_str(), flags);
    if (edited != previous) ApplyNumber(field, edited);
    return ImGui::IsItemDeactivatedAfterEdit();
  }

  bool Integer(const FieldDescriptor& field) {
    const std::int64_t previous = field.get_integer(scene_);
    std::int64_t value = previous;
    const std::int64_t min = static_cast<std::int64_t>(field.min);
    const std::int64_t max = static_cast<std::int64_t>(field.max);
    if (max - min <= 4096) {
      // Sample counts (1 or 0 to 1024) are logarithmic: 8, 16 and 32 get as much room as 256 to 1024.
      const bool wide = max >= 100 * std::max<std::int64_t>(min, 1);
      ImGui::SliderScalar(FieldLabel(field).c_str(), ImGuiDataType_S64, &value, &min, &max, "%lld",
                          wide ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
    } else {
      ImGui::InputScalar(FieldLabel(field).c_str(), ImGuiDataType_S64, &value);
    }
    const bool finished = ImGui::IsItemDeactivatedAfterEdit();
    if (value != previous) ApplyNumber(field, static_cast<double>(value));
    return finished;
  }

  bool Enum(const FieldDescriptor& field) {
    const std::int64_t current = field.get_integer(scene_);
    const std::string preview(field.choices[static_cast<std::size_t>(std::clamp<std::int64_t>(
        current, 0, static_cast<std::int64_t>(field.choices.size()) - 1))]);
    bool finished = false;
    if (ImGui::BeginCombo(FieldLabel(field).c_str(), preview.c_str())) {
      for (std::size_t i = 0; i < field.choices.size(); ++i) {
        const bool selected = static_cast<std::int64_t>(i) == current;
        if (ImGui::Selectable(std::string(field.choices[i]).c_str(), selected)) {
          FieldValue choice;
          choice.choice = static_cast<std::int64_t>(i);
          Apply(field, choice);
          finished = true;
        }
      }
      ImGui::EndCombo();
    }
    return finished;
  }

  // An albedo: a plain colour in [0, 1] plus its numbers.
  bool Albedo(const FieldDescriptor& field) {
    const glm::dvec3 previous = *field.vector(scene_);
    std::array<float, 3> color{static_cast<float>(previous.x), static_cast<float>(previous.y),
                               static_cast<float>(previous.z)};
    ImGui::ColorEdit3(FieldLabel(field).c_str(), color.data(), ImGuiColorEditFlags_Float);
    bool finished = ImGui::IsItemDeactivatedAfterEdit();
    const glm::dvec3 edited(color[0], color[1], color[2]);
    if (glm::dvec3(static_cast<float>(previous.x), static_cast<float>(previous.y),
                   static_cast<float>(previous.z)) != edited) {
      ApplyVector(field, edited);
    }
    return finished;
  }

  // Colour (largest channel 1) x scale on a logarithmic slider, and the raw values (field unit).
  bool ColorScaleControl(const FieldDescriptor& field) {
    const glm::dvec3 previous = *field.vector(scene_);
    glm::dvec3 edited = previous;
    glm::dvec3* value = &edited;
    ColorScale color_scale = ToColorScale(previous);
    const std::string label = FieldLabel(field);
    bool finished = false;

    std::array<float, 3> color{static_cast<float>(color_scale.color.r), static_cast<float>(color_scale.color.g),
                               static_cast<float>(color_scale.color.b)};
    if (ImGui::ColorEdit3("##color", color.data(), ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs)) {
      color_scale.color = glm::dvec3(color[0], color[1], color[2]);
      if (color_scale.scale == 0.0) color_scale.scale = field.max * std::pow(10.0, -kScaleDecades / 2.0);
      *value = ToCoefficients(color_scale);
    }
    finished |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine();
    const double max = field.max;
    const double min = max * std::pow(10.0, -kScaleDecades);
    double position = LogSliderPosition(color_scale.scale, min, max);
    const double zero = 0.0;
    const double one = 1.0;
    char text[64];
    std::snprintf(text, sizeof text, color_scale.scale == 0.0 ? "off (0)" : "x %.4g %s", color_scale.scale,
                  std::string(field.unit).c_str());
    ImGui::SetNextItemWidth(std::max(60.0f, ImGui::CalcItemWidth() - ImGui::GetFrameHeight() -
                                                ImGui::GetStyle().ItemInnerSpacing.x));
    if (ImGui::SliderScalar(("##scale" + label).c_str(), ImGuiDataType_Double, &position, &zero, &one, text,
                            ImGuiSliderFlags_NoInput)) {
      color_scale.scale = position <= 0.0 ? 0.0 : LogSliderValue(position, min, max);
      *value = ToCoefficients(color_scale);
    }
    finished |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label.c_str());

    glm::dvec3 raw = *value;
    const std::string format = "%.6g";
    if (ImGui::InputScalarN(("per channel " + std::string(field.unit)).c_str(), ImGuiDataType_Double, &raw.x, 3,
                            nullptr, nullptr, format.c_str())) {
      *value = raw;
    }
    finished |= ImGui::IsItemDeactivatedAfterEdit();
    if (edited != previous) ApplyVector(field, edited);
    return finished;
  }

  bool Vector(const FieldDescriptor& field) {
    const glm::dvec3 previous = *field.vector(scene_);
    glm::dvec3 edited = previous;
    glm::dvec3* value = &edited;
    const float speed = static_cast<float>(std::max(0.001, 0.005 * std::abs(previous.y)));
    const std::string format = NumberFormat(field);
    ImGui::DragScalarN(FieldLabel(field).c_str(), ImGuiDataType_Double, &value->x, 3, speed, &field.min,
                       &field.max, format.c_str());
    const bool finished = ImGui::IsItemDeactivatedAfterEdit();
    if (edited != previous) ApplyVector(field, edited);
    return finished;
  }

  core::Scene& scene_;
  const core::Scene& opened_;
  const core::Scene& defaults_;
  InspectorResult& result_;
};

// Hours as "14:30".
std::string ClockText(double hours) {
  const int minutes = static_cast<int>(std::lround(hours * 60.0)) % (24 * 60);
  char text[16];
  std::snprintf(text, sizeof text, "%02d:%02d", minutes / 60, minutes % 60);
  return text;
}

void TimeOfDay(core::Scene& scene, InspectorState& state, InspectorResult& result) {
  double hours = core::TimeOfDay(scene.sun);
  const double min_hours = 0.0;
  const double max_hours = 24.0;
  const std::string text = ClockText(hours);
  if (ImGui::SliderScalar("time of day", ImGuiDataType_Double, &hours, &min_hours, &max_hours, text.c_str(),
                          ImGuiSliderFlags_NoInput)) {
    core::SetTimeOfDay(scene.sun, hours);
    result.changed = true;
    result.merge_key = std::string(kTimeOfDayMergeKey);
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) result.edit_finished = true;
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "Moves the sun along its daily arc: sunrise 6:00 at north + 90 deg, noon at north + 180 deg at the\n"
        "noon elevation, sunset 18:00. Moving the sun by hand turns the arc through it (north moves).");
  }
  if (ImGui::SmallButton(state.playing ? "Pause" : "Play")) state.playing = !state.playing;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Play the time of day at the speed beside (one undo step per run)");
  ImGui::SameLine();
  const double min_speed = kMinHoursPerSecond;
  const double max_speed = kMaxHoursPerSecond;
  ImGui::SetNextItemWidth(
      std::max(60.0f, ImGui::CalcItemWidth() - ImGui::GetItemRectSize().x - ImGui::GetStyle().ItemSpacing.x));
  ImGui::SliderScalar("speed", ImGuiDataType_Double, &state.hours_per_second, &min_speed, &max_speed,
                      "%.3g h/s", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Hours of the day per second of playing");
}

}  // namespace

std::string DisabledReason(const FieldDescriptor& field, const core::Scene& scene) {
  const std::string_view pointer = field.pointer;
  const core::Mie& mie = scene.atmosphere.mie;
  if ((pointer == "/mie/g" || pointer == "/mie/phase") && IsZero(mie.scattering_per_km)) {
    return "no Mie scattering";
  }
  if (pointer == "/mie/scale_height_km" && IsZero(mie.scattering_per_km) && IsZero(mie.absorption_per_km)) {
    return "no Mie scattering or absorption";
  }
  if (pointer == "/rayleigh/scale_height_km" && IsZero(scene.atmosphere.rayleigh.scattering_per_km)) {
    return "no Rayleigh scattering";
  }
  if ((pointer == "/ozone/peak_altitude_km" || pointer == "/ozone/half_width_km") &&
      IsZero(scene.atmosphere.ozone.absorption_per_km)) {
    return "no ozone absorption";
  }
  if (pointer == "/sun/angular_radius_deg" && !scene.sun.show_disk) return "the sun disk is off";
  if (field.Section() == "terrain" && pointer != "/terrain/enabled" && !scene.terrain.enabled) {
    return "the terrain is off";
  }
  if ((pointer == "/render/terrain_shadows" || pointer == "/render/light_shafts") && !scene.terrain.enabled) {
    return "the terrain is off (only the terrain casts these shadows)";
  }
  if (pointer == "/render/light_samples" && scene.render.method == core::Method::kLut) {
    return "the LUT method reads the sun's transmittance from its LUT (method raymarch marches toward the "
           "sun)";
  }
  const bool auto_exposure = scene.camera.exposure_mode == core::ExposureMode::kAuto;
  if (pointer == "/camera/exposure_ev" && auto_exposure) {
    return "auto exposure measures the image (exposure mode manual uses this)";
  }
  if ((pointer == "/camera/exposure_compensation_ev" || pointer == "/camera/adaptation_speed_per_s") &&
      !auto_exposure) {
    return "manual exposure (exposure mode auto uses this)";
  }
  if (pointer == "/render/lut_scale" && scene.render.method == core::Method::kRaymarch) {
    return "the raymarch uses no LUTs (method lut does)";
  }
  if (pointer == "/render/antialias" && !scene.terrain.enabled) return "no terrain: no silhouette to smooth";
  if (pointer == "/render/multiple_scattering" && scene.render.method == core::Method::kRaymarch) {
    return "the raymarch computes single scattering only (method lut adds multiple scattering)";
  }
  return {};
}

bool EditsAsColorScale(const FieldDescriptor& field) { return field.type == FieldType::kRgb && field.max > 1.0; }

void ResetField(const FieldDescriptor& field, core::Scene& scene, const core::Scene& source) {
  core::Scene copy = source;  // the accessors hand out pointers into a mutable scene
  switch (field.type) {
    case FieldType::kNumber:
      *field.number(scene) = *field.number(copy);
      break;
    case FieldType::kInteger:
    case FieldType::kEnum:
      field.set_integer(scene, field.get_integer(copy));
      break;
    case FieldType::kBoolean:
      *field.boolean(scene) = *field.boolean(copy);
      break;
    case FieldType::kRgb:
    case FieldType::kVector3:
      *field.vector(scene) = *field.vector(copy);
      break;
  }
}

PresetTextEdit DrawPresetText(const std::string& name, const std::string& description) {
  PresetTextEdit edit;
  edit.name = name;
  edit.description = description;
  edit.name_changed = ImGui::InputText("name", &edit.name);
  edit.finished |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("/name: shown in the title and preset lists; Save As suggests a file name from it");
  edit.description_changed = ImGui::InputTextMultiline("description", &edit.description,
                                                       ImVec2(0.0f, ImGui::GetTextLineHeight() * 3.5f));
  edit.finished |= ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("/description: one line, shown in preset lists");
  return edit;
}

InspectorResult DrawInspector(core::Scene& scene, const core::Scene& opened, const core::Scene& defaults,
                              InspectorState& state) {
  InspectorResult result;
  FieldEditor editor(scene, opened, defaults, result);
  if (ImGui::SmallButton("Expand all")) state.expand_all = true;
  ImGui::SameLine();
  const bool collapse_all = ImGui::SmallButton("Collapse all");
  for (const std::string_view section : core::SceneSections()) {
    const std::string title = SectionTitle(section);
    const ImGuiTreeNodeFlags flags = section == "sun" || section == "camera" ? ImGuiTreeNodeFlags_DefaultOpen : 0;
    if (state.expand_all || collapse_all) {
      ImGui::SetNextItemOpen(state.expand_all, ImGuiCond_Always);
    } else if (state.apply_sections) {
      ImGui::SetNextItemOpen(state.open_sections.contains(std::string(section)), ImGuiCond_Always);
    }
    const bool open = ImGui::CollapsingHeader(title.c_str(), flags);
    if (open != state.open_sections.contains(std::string(section))) {
      if (open) {
        state.open_sections.insert(std::string(section));
      } else {
        state.open_sections.erase(std::string(section));
      }
      state.sections_changed = true;
    }
    if (!open) continue;
    ImGui::PushID(title.c_str());
    if (ImGui::SmallButton("Copy")) result.copy_section = std::string(section);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Copy the %s section to the clipboard as preset JSON", title.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("Paste")) result.paste_section = std::string(section);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip(
          "Paste preset JSON from the clipboard into %s ({\"%s\": {...}} or the section's object):\n"
          "the keys given replace those fields, one undo step; an invalid paste changes nothing",
          title.c_str(), std::string(section).c_str());
    }
    if (section == "sun") TimeOfDay(scene, state, result);
    for (const FieldDescriptor& field : core::SceneFields()) {
      if (field.Section() == section) editor.Draw(field);
    }
    if (section == "camera") {
      if (ImGui::Button("Preset camera (Home)")) result.reset_camera = true;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to the camera of the preset as it was opened");
    }
    ImGui::PopID();
  }
  state.expand_all = false;
  state.apply_sections = false;
  return result;
}

}  // namespace sky::ui
