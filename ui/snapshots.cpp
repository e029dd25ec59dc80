// A/B snapshots (ui/snapshots.h).
#include "ui/snapshots.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

namespace sky::ui {

core::Result Snapshots::Take(const std::string& name, const core::Scene& scene) {
  if (name.empty()) return core::Result::Error("a snapshot needs a name");
  for (std::size_t i = 0; i < snapshots_.size(); ++i) {
    if (snapshots_[i].name == name) {
      snapshots_[i].scene = scene;
      selected_ = i;
      return core::Result::Ok();
    }
  }
  if (snapshots_.size() >= kMaxSnapshots) {
    return core::Result::Error("at most " + std::to_string(kMaxSnapshots) + " snapshots: delete one first");
  }
  snapshots_.push_back({name, scene});
  selected_ = snapshots_.size() - 1;
  return core::Result::Ok();
}

bool Snapshots::Remove(const std::string& name) {
  const auto found = std::find_if(snapshots_.begin(), snapshots_.end(),
                                  [&](const Snapshot& snapshot) { return snapshot.name == name; });
  if (found == snapshots_.end()) return false;
  const auto index = static_cast<std::size_t>(found - snapshots_.begin());
  if (index == selected_) mode_ = CompareMode::kCurrent;
  snapshots_.erase(found);
  if (selected_ > index || selected_ >= snapshots_.size()) selected_ = selected_ > 0 ? selected_ - 1 : 0;
  return true;
}

bool Snapshots::Select(const std::string& name) {
  for (std::size_t i = 0; i < snapshots_.size(); ++i) {
    if (snapshots_[i].name == name) {
      selected_ = i;
      return true;
    }
  }
  return false;
}

const Snapshot* Snapshots::Find(const std::string& name) const {
  for (const Snapshot& snapshot : snapshots_) {
    if (snapshot.name == name) return &snapshot;
  }
  return nullptr;
}

const Snapshot* Snapshots::selected() const {
  return selected_ < snapshots_.size() ? &snapshots_[selected_] : nullptr;
}

core::Scene Snapshots::Viewed(const core::Scene& current) const {
  return mode() == CompareMode::kSnapshot ? B(current) : current;
}

core::Scene Snapshots::B(const core::Scene& current) const {
  return selected() ? WithView(selected()->scene, current) : current;
}

core::Scene WithView(const core::Scene& snapshot, const core::Scene& current) {
  core::Scene scene = snapshot;
  scene.camera.position_km = current.camera.position_km;
  scene.camera.yaw_deg = current.camera.yaw_deg;
  scene.camera.pitch_deg = current.camera.pitch_deg;
  scene.camera.fov_y_deg = current.camera.fov_y_deg;
  return scene;
}

SplitRects SplitViewport(const PixelRect& viewport) {
  if (viewport.width < kSplitDividerPixels + 2)
    return {viewport,
            {viewport.x + viewport.width, viewport.y, 0, viewport.height},
            {viewport.x + viewport.width, viewport.y, 0, viewport.height}};
  const int divider_x = viewport.x + (viewport.width - kSplitDividerPixels) / 2;
  SplitRects rects;
  rects.left = {viewport.x, viewport.y, divider_x - viewport.x, viewport.height};
  rects.divider = {divider_x, viewport.y, kSplitDividerPixels, viewport.height};
  rects.right = {divider_x + kSplitDividerPixels, viewport.y,
                 viewport.x + viewport.width - divider_x - kSplitDividerPixels, viewport.height};
  return rects;
}

SnapshotAction DrawSnapshotPanel(bool* open, const Snapshots& snapshots, SnapshotPanelState& state) {
  SnapshotAction action;
  if (!*open) return action;
  ImGui::SetNextWindowSize(ImVec2(480.0f, 240.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Snapshots", open)) {
    ImGui::SetNextItemWidth(160.0f);
    ImGui::InputText("##name", &state.new_name);
    ImGui::SameLine();
    if (ImGui::Button("Take snapshot")) action = {SnapshotAction::Type::kTake, state.new_name};
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("Keep the current scene under this name (at most %d; the same name replaces it)",
                        static_cast<int>(kMaxSnapshots));
    }
    const CompareMode mode = snapshots.mode();
    const bool any = snapshots.selected() != nullptr;
    ImGui::TextUnformatted("Viewport:");
    ImGui::SameLine();
    if (ImGui::RadioButton("A (current)", mode == CompareMode::kCurrent)) {
      action = {SnapshotAction::Type::kMode, {}, CompareMode::kCurrent};
    }
    ImGui::SameLine();
    if (!any) ImGui::BeginDisabled();
    if (ImGui::RadioButton("B (snapshot)", mode == CompareMode::kSnapshot)) {
      action = {SnapshotAction::Type::kMode, {}, CompareMode::kSnapshot};
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("Split A | B", mode == CompareMode::kSplit)) {
      action = {SnapshotAction::Type::kMode, {}, CompareMode::kSplit};
    }
    if (!any) ImGui::EndDisabled();
    ImGui::Separator();
    for (const Snapshot& snapshot : snapshots.all()) {
      ImGui::PushID(snapshot.name.c_str());
      const bool is_b = snapshots.selected() == &snapshot;
      if (ImGui::RadioButton(snapshot.name.c_str(), is_b))
        action = {SnapshotAction::Type::kSelect, snapshot.name};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Compare with this snapshot (B)");
      ImGui::SameLine(200.0f);
      if (ImGui::SmallButton("Restore")) action = {SnapshotAction::Type::kRestore, snapshot.name};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Make this the current scene (one undo step)");
      ImGui::SameLine();
      if (ImGui::SmallButton("Delete")) action = {SnapshotAction::Type::kRemove, snapshot.name};
      ImGui::PopID();
    }
    if (!any) ImGui::TextDisabled("No snapshots yet: take one, edit, then compare.");
  }
  ImGui::End();
  return action;
}

}  // namespace sky::ui
