// The preset browser's window (ui/preset_browser.h).
#include "ui/preset_browser.h"

#include <imgui.h>

#include <algorithm>

namespace sky::ui {

std::optional<std::size_t> DrawPresetBrowser(bool* open, const std::vector<BrowserCard>& cards) {
  std::optional<std::size_t> clicked;
  if (!*open) return clicked;
  ImGui::SetNextWindowSize(ImVec2(720.0f, 460.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Preset browser", open)) {
    const float thumb_w = 160.0f;
    const float thumb_h = 90.0f;
    const float card_w = thumb_w + 270.0f;
    const int columns = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / (card_w + 8.0f)));
    bool recent_heading = false;
    ImGui::TextDisabled("Built-in presets");
    int column = 0;
    for (std::size_t i = 0; i < cards.size(); ++i) {
      const BrowserCard& card = cards[i];
      if (!card.builtin && !recent_heading) {
        recent_heading = true;
        column = 0;
        ImGui::Separator();
        ImGui::TextDisabled("Recent files");
      }
      if (column > 0) ImGui::SameLine();
      ImGui::PushID(static_cast<int>(i));
      ImGui::BeginGroup();
      const ImVec2 corner = ImGui::GetCursorScreenPos();
      const float text_width = card_w - thumb_w - 14.0f;
      const float text_height = ImGui::CalcTextSize(card.description.c_str(), nullptr, false, text_width).y;
      const float card_h = std::max(thumb_h + 4.0f, 24.0f + text_height);
      if (!card.loadable) ImGui::BeginDisabled();
      if (ImGui::Selectable("##card", false, 0, ImVec2(card_w, card_h)) && card.loadable) clicked = i;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", card.source.c_str());
      if (!card.loadable) ImGui::EndDisabled();
      ImDrawList* draw = ImGui::GetWindowDrawList();
      const ImVec2 image_min(corner.x + 2.0f, corner.y + 2.0f);
      const ImVec2 image_max(image_min.x + thumb_w, image_min.y + thumb_h);
      if (card.texture != 0) {
        draw->AddImage(reinterpret_cast<ImTextureID>(card.texture), image_min, image_max);
      } else {
        draw->AddRectFilled(image_min, image_max, IM_COL32(40, 40, 46, 255));
        draw->AddText(ImVec2(image_min.x + 8.0f, image_min.y + thumb_h * 0.5f - 7.0f),
                      IM_COL32(160, 160, 160, 255), card.loadable ? "rendering..." : "not loadable");
      }
      const float text_x = image_max.x + 8.0f;
      const float wrap = corner.x + card_w - 4.0f;
      draw->AddText(ImVec2(text_x, corner.y + 2.0f), IM_COL32(255, 255, 255, 255), card.title.c_str());
      draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(text_x, corner.y + 20.0f),
                    card.loadable ? IM_COL32(190, 190, 190, 255) : IM_COL32(255, 120, 110, 255),
                    card.description.c_str(), nullptr, wrap - text_x);
      ImGui::EndGroup();
      ImGui::PopID();
      column = (column + 1) % columns;
    }
    if (!recent_heading) {
      ImGui::Separator();
      ImGui::TextDisabled("Recent files: none yet (files you open or save appear here)");
    }
  }
  ImGui::End();
  return clicked;
}

}  // namespace sky::ui
