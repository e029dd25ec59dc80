// The editor's Accuracy panel driving (app/editor/accuracy_run.h).
#include "app/editor/accuracy_run.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "app/analysis/plot.h"

namespace sky::app {

void AccuracyRun::Measure(const core::Scene& scene) {
  AccuracyOptions options;
  options.width = 160;
  options.height = 90;
  options.frames = 2;
  options.warmup = 1;
  options.probes_per_step = 6;
  scene_ = scene;
  measurement_ = std::make_unique<AccuracyMeasurement>(scene_, PanelSweep(scene_), options);
  if (!renderer_) renderer_ = std::make_unique<render::SkyRenderer>();
  view_.running = true;
  view_.rows.clear();
  view_.current_row = -1;
  shown_ = true;
  status_(
      "measuring accuracy: " + std::to_string(measurement_->configurations().size()) + " settings at 160x90",
      false);
}

void AccuracyRun::Frame(const std::string& name) {
  if (!measurement_) return;
  // Slices until ~30 ms have passed, at least one: a slice is a few reference probes or one setting.
  const auto start = std::chrono::steady_clock::now();
  try {
    do {
      if (measurement_->Step(*renderer_)) break;
    } while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(30));
  } catch (const std::exception& error) {
    measurement_.reset();
    view_.running = false;
    status_(std::string("accuracy measurement failed: ") + error.what(), true);
    return;
  }
  view_.progress = measurement_->Progress();
  view_.stage = measurement_->Stage();
  if (measurement_->Done()) Finish(name);
}

void AccuracyRun::Finish(const std::string& name) {
  const std::vector<ReportRow>& rows = measurement_->rows();
  view_.rows.clear();
  std::optional<std::pair<double, double>> current;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReportRow& row = rows[i];
    view_.rows.push_back({row.label, row.method, row.view_samples, row.light_samples, row.frame_ms,
                          RankError(row), row.lut_scale});
    if (i + 1 == rows.size()) {  // PanelSweep puts the current settings last
      view_.current_row = static_cast<int>(i);
      current = std::make_pair(row.frame_ms, RankError(row));
    }
  }
  const PlotImage plot = ErrorTimePlot(rows, name + ", 160x90", current, 720, 480);
  std::vector<float> texels(plot.rgba.size());
  // The image's top row first: texture coordinate v = 0, which ImGui::Image draws at the top.
  for (std::size_t i = 0; i < plot.rgba.size(); ++i) texels[i] = static_cast<float>(plot.rgba[i]) / 255.0f;
  plot_ = gl::Texture::Create2D("accuracy plot", plot.width, plot.height, gl::TextureFormat::kRGBA8);
  plot_.Upload(texels);
  plot_.SetFilter(GL_LINEAR);
  view_.plot_texture = plot_.id();
  view_.plot_width = plot.width;
  view_.plot_height = plot.height;
  view_.note =
      std::to_string(measurement_->probe_count()) + " probes at 160x90; reference: " +
      (measurement_->options().multiple_scattering ? "path tracer" : "deterministic single scattering") +
      "; timings on this machine (GL_TIMESTAMP)";
  view_.running = false;
  status_("accuracy measured: " + std::to_string(rows.size()) + " settings", false);
  measurement_.reset();
}

void AccuracyRun::Cancel() {
  measurement_.reset();
  view_.running = false;
  status_("accuracy measurement cancelled", false);
}

core::Result AccuracyRun::ApplyCheapest(double budget, core::Scene& scene, std::string& label) const {
  const std::optional<int> best = ui::CheapestRowUnder(view_.rows, budget);
  if (!best)
    return core::Result::Error("no measured setting reaches " + std::to_string(100.0 * budget) + " %");
  const ui::AccuracyRow& row = view_.rows[static_cast<std::size_t>(*best)];
  ui::ApplyRow(row, scene);
  label = row.label;
  return {};
}

void AccuracyRun::DrawPanel(const core::Scene& scene, const std::function<void(double budget)>& apply) {
  if (!shown_) return;
  ImGui::SetNextWindowSize(ImVec2(560.0f, 560.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Accuracy", &shown_)) {
    const ui::AccuracyAction action = ui::DrawAccuracyPanel(view_, state_);
    if (action.type == ui::AccuracyActionType::kMeasure) Measure(scene);
    if (action.type == ui::AccuracyActionType::kCancel) Cancel();
    if (action.type == ui::AccuracyActionType::kApply) apply(state_.budget_percent / 100.0);
  }
  ImGui::End();
}

void AccuracyRun::ReleaseGl() {
  renderer_.reset();
  plot_ = gl::Texture();
}

}  // namespace sky::app
