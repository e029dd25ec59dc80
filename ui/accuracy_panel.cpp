// The Accuracy panel (ui/accuracy_panel.h).
#include "ui/accuracy_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace sky::ui {

std::optional<int> CheapestRowUnder(const std::vector<AccuracyRow>& rows, double budget) {
  std::optional<int> best;
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const AccuracyRow& row = rows[static_cast<std::size_t>(i)];
    if (!(row.rmse <= budget)) continue;
    if (!best || row.frame_ms < rows[static_cast<std::size_t>(*best)].frame_ms) best = i;
  }
  return best;
}

void ApplyRow(const AccuracyRow& row, core::Scene& scene) {
  scene.render.method = row.method;
  scene.render.view_samples = row.view_samples;
  scene.render.light_samples = row.light_samples;
  if (scene.render.method == core::Method::kLut) scene.render.lut_scale = row.lut_scale;
}

AccuracyAction DrawAccuracyPanel(const AccuracyView& view, AccuracyPanelState& state) {
  AccuracyAction action;
  if (view.running) {
    ImGui::ProgressBar(static_cast<float>(view.progress), ImVec2(-90.0f, 0.0f), view.stage.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) action.type = AccuracyActionType::kCancel;
  } else if (ImGui::Button("Measure")) {
    action.type = AccuracyActionType::kMeasure;
  }
  if (ImGui::IsItemHovered() && !view.running) {
    ImGui::SetTooltip("Time each method and sample count on this scene and compare it with the CPU reference");
  }
  if (!view.note.empty()) ImGui::TextWrapped("%s", view.note.c_str());
  if (view.plot_texture != 0 && view.plot_width > 0) {
    const float width = std::max(100.0f, ImGui::GetContentRegionAvail().x);
    const float height = width * static_cast<float>(view.plot_height) / static_cast<float>(view.plot_width);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(view.plot_texture)), ImVec2(width, height));
  }
  if (view.rows.empty()) return action;
  if (view.current_row >= 0) {
    const AccuracyRow& current = view.rows[static_cast<std::size_t>(view.current_row)];
    ImGui::Text("Current settings (%s): %.2f ms, RMSE %.3f %%", current.label.c_str(), current.frame_ms,
                100.0 * current.rmse);
  }
  ImGui::SetNextItemWidth(160.0f);
  ImGui::SliderFloat("error budget", &state.budget_percent, 0.1f, 20.0f, "%.1f %%", ImGuiSliderFlags_Logarithmic);
  const std::optional<int> best = CheapestRowUnder(view.rows, state.budget_percent / 100.0);
  if (best) {
    const AccuracyRow& row = view.rows[static_cast<std::size_t>(*best)];
    ImGui::Text("Cheapest under %.1f %%: %s, %.2f ms, RMSE %.3f %%", state.budget_percent, row.label.c_str(),
                row.frame_ms, 100.0 * row.rmse);
    ImGui::SameLine();
    if (ImGui::Button("Apply")) action = {AccuracyActionType::kApply, *best};
  } else {
    ImGui::Text("No measured setting reaches %.1f %%", state.budget_percent);
  }
  if (ImGui::TreeNode("All measured settings")) {
    if (ImGui::BeginTable("rows", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders)) {
      ImGui::TableSetupColumn("setting");
      ImGui::TableSetupColumn("ms");
      ImGui::TableSetupColumn("RMSE");
      ImGui::TableHeadersRow();
      for (const AccuracyRow& row : view.rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row.label.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", row.frame_ms);
        ImGui::TableNextColumn();
        ImGui::Text("%.3f %%", 100.0 * row.rmse);
      }
      ImGui::EndTable();
    }
    ImGui::TreePop();
  }
  return action;
}

}  // namespace sky::ui
