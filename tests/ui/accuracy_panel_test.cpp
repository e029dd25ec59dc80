// The Accuracy panel's choice of the cheapest measured setting under an error budget, and a headless
// ImGui frame of the panel with and without results.
#include "ui/accuracy_panel.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <limits>

namespace sky::ui {
namespace {

std::vector<AccuracyRow> Rows() {
  return {{"raymarch 8x0", core::Method::kRaymarch, 8, 0, 2.0, 0.30},
          {"raymarch 16x8", core::Method::kRaymarch, 16, 8, 20.0, 0.009},
          {"raymarch 64x16", core::Method::kRaymarch, 64, 16, 150.0, 0.001},
          {"broken", core::Method::kRaymarch, 1, 1, 0.5, std::numeric_limits<double>::infinity()}};
}

TEST(AccuracyPanel, CheapestRowUnderABudget) {
  EXPECT_EQ(CheapestRowUnder(Rows(), 0.01), std::optional<int>(1));
  EXPECT_EQ(CheapestRowUnder(Rows(), 0.005), std::optional<int>(2));
  EXPECT_EQ(CheapestRowUnder(Rows(), 0.5), std::optional<int>(0));  // the infinite row never qualifies
  EXPECT_EQ(CheapestRowUnder(Rows(), 1e-4), std::nullopt);
  EXPECT_EQ(CheapestRowUnder({}, 1.0), std::nullopt);
}

// Apply sets everything the row was measured with: a LUT row's scale too (render.lut_scale, which
// presets save); a raymarch row leaves the scale, which it does not use.
TEST(AccuracyPanel, ApplySetsTheRowsMethodSamplesAndLutScale) {
  core::Scene scene;
  scene.render.method = core::Method::kRaymarch;
  ApplyRow({"lut 32 (LUTs x0.5)", core::Method::kLut, 32, 0, 3.0, 0.004, 0.5}, scene);
  EXPECT_EQ(scene.render.method, core::Method::kLut);
  EXPECT_EQ(scene.render.view_samples, 32);
  EXPECT_EQ(scene.render.lut_scale, 0.5);
  ApplyRow({"raymarch 16x8", core::Method::kRaymarch, 16, 8, 20.0, 0.009}, scene);
  EXPECT_EQ(scene.render.method, core::Method::kRaymarch);
  EXPECT_EQ(scene.render.view_samples, 16);
  EXPECT_EQ(scene.render.light_samples, 8);
  EXPECT_EQ(scene.render.lut_scale, 0.5);
}

TEST(AccuracyPanel, DrawsHeadlessWithAndWithoutResults) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(800.0f, 600.0f);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int width = 0;
  int height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  AccuracyPanelState state;
  for (const bool with_rows : {false, true}) {
    AccuracyView view;
    view.running = !with_rows;
    view.progress = 0.4;
    view.stage = "reference 40 of 142 probes";
    if (with_rows) {
      view.rows = Rows();
      view.current_row = 1;
    }
    ImGui::NewFrame();
    ImGui::Begin("Accuracy");
    const AccuracyAction action = DrawAccuracyPanel(view, state);
    ImGui::End();
    ImGui::Render();
    EXPECT_EQ(action.type, AccuracyActionType::kNone);  // nothing was clicked
  }
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace sky::ui
