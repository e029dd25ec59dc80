// The Accuracy panel: runs the error-against-time measurement on the current scene (the app does it in
// slices, one per frame), shows its plot with the current settings marked, and offers the cheapest
// measured setting that reaches a chosen error.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/scene.h"

namespace sky::ui {

struct AccuracyRow {
  std::string label;  // "raymarch 16x8"
  core::Method method = core::Method::kRaymarch;
  int view_samples = 0;
  int light_samples = 0;
  double frame_ms = 0.0;
  double rmse = 0.0;  // relative; infinite when a pixel was not finite
  double lut_scale = 1.0;  // lut: render.lut_scale
};

struct AccuracyView {
  bool running = false;
  double progress = 0.0;  // [0, 1]
  std::string stage;
  std::uint64_t plot_texture = 0;  // ImTextureID of the plot (0: none yet), its first row the image's top
  int plot_width = 0;
  int plot_height = 0;
  std::vector<AccuracyRow> rows;
  int current_row = -1;  // the row measured with the scene's own settings
  std::string note;       // image size, reference
};

struct AccuracyPanelState {
  float budget_percent = 2.0f;
};

enum class AccuracyActionType { kNone, kMeasure, kCancel, kApply };
struct AccuracyAction {
  AccuracyActionType type = AccuracyActionType::kNone;
  int row = -1;  // kApply: the row whose method and samples to use
};

// The fastest row whose rmse is at most `budget` (a fraction), or nullopt.
std::optional<int> CheapestRowUnder(const std::vector<AccuracyRow>& rows, double budget);

// What Apply makes the scene's: the row's method and samples, and for the LUT method its LUT scale
// (render.lut_scale), everything the row was measured with.
void ApplyRow(const AccuracyRow& row, core::Scene& scene);

// Draws the panel into the current window.
AccuracyAction DrawAccuracyPanel(const AccuracyView& view, AccuracyPanelState& state);

}  // namespace sky::ui
