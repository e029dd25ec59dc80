// The Render sequence window (ui/sequence_panel.h).
#include "ui/sequence_panel.h"

#include <imgui.h>

#include <array>
#include <cstring>

#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_arc.h"

namespace sky::ui {

std::vector<std::string> SweepablePointers() {
  std::vector<std::string> pointers{std::string(core::kTimeOfDayPointer)};
  for (const core::FieldDescriptor& field : core::SceneFields()) {
    if (field.type == core::FieldType::kNumber || field.type == core::FieldType::kInteger) {
      pointers.emplace_back(field.pointer);
    }
  }
  return pointers;
}

std::string SweepText(const SequencePanelState& state) {
  return state.pointer + "=" + core::FormatNumber(state.from) + ":" + core::FormatNumber(state.to) + ":" +
         std::to_string(state.count);
}

SequenceAction DrawSequencePanel(SequencePanelState& state, const SequenceView& view) {
  SequenceAction action = SequenceAction::kNone;
  ImGui::BeginDisabled(view.running);
  if (ImGui::BeginCombo("field", state.pointer.c_str())) {
    for (const std::string& pointer : SweepablePointers()) {
      if (ImGui::Selectable(pointer.c_str(), pointer == state.pointer)) state.pointer = pointer;
    }
    ImGui::EndCombo();
  }
  ImGui::InputDouble("from", &state.from, 0.0, 0.0, "%.6g");
  ImGui::InputDouble("to", &state.to, 0.0, 0.0, "%.6g");
  ImGui::InputInt("frames", &state.count);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Values from 'from' to 'to', evenly spaced, both ends included");
  std::array<char, 512> pattern{};
  std::strncpy(pattern.data(), state.pattern.c_str(), pattern.size() - 1);
  if (ImGui::InputText("output", pattern.data(), pattern.size())) state.pattern = pattern.data();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip(
        "One printf-style frame index (%%d, %%04d); .png, .hdr or .exr; relative to the working folder");
  }
  ImGui::InputInt("width", &state.width);
  ImGui::InputInt("height", &state.height);
  if (ImGui::Button("Render")) action = SequenceAction::kRender;
  ImGui::EndDisabled();
  if (view.running) {
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) action = SequenceAction::kCancel;
    ImGui::ProgressBar(view.count > 0 ? static_cast<float>(view.done) / static_cast<float>(view.count)
                                      : 0.0f);
  }
  if (!view.last.empty()) ImGui::TextWrapped("%s", view.last.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "Only the field changes from frame to frame; the LUTs that it does not touch are reused.");
  ImGui::PopStyleColor();
  return action;
}

}  // namespace sky::ui
