// The editor's Accuracy panel driving: a measurement of the document's scene in progress (slices of about
// 30 ms per editor frame on its own renderer, app/analysis/accuracy.h), its rows and error-vs-time plot for
// the panel (ui/accuracy_panel.h), Cancel, and Apply of the cheapest measured setting under a budget.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "app/analysis/accuracy.h"
#include "renderer/core/result.h"
#include "renderer/core/scene.h"
#include "renderer/gl/texture.h"
#include "renderer/sky_renderer.h"
#include "ui/accuracy_panel.h"

namespace sky::app {

class AccuracyRun {
 public:
  // Where a message for the status line goes, and whether it is an error.
  using Status = std::function<void(const std::string& message, bool error)>;
  explicit AccuracyRun(Status status) : status_(std::move(status)) {}

  // Starts measuring `scene` over PanelSweep(scene) at 160 x 90 and shows the panel.
  void Measure(const core::Scene& scene);
  bool running() const { return measurement_ != nullptr; }
  // One editor frame's slices (a GL context current); at the end the rows and the plot, titled `name`.
  void Frame(const std::string& name);
  void Cancel();
  // The cheapest measured setting whose error is under `budget` (a fraction) into `scene`; its label in
  // `label`. An error when no measured setting reaches the budget.
  core::Result ApplyCheapest(double budget, core::Scene& scene, std::string& label) const;
  // The panel (when shown) and what its buttons ask: Measure of `scene`, Cancel, Apply. Apply's scene
  // and label go through `apply`.
  void DrawPanel(const core::Scene& scene, const std::function<void(double budget)>& apply);
  bool* shown() { return &shown_; }
  void ReleaseGl();  // before the GL context goes

 private:
  void Finish(const std::string& name);

  Status status_;
  std::unique_ptr<AccuracyMeasurement> measurement_;
  std::unique_ptr<render::SkyRenderer> renderer_;
  core::Scene scene_;
  gl::Texture plot_;
  ui::AccuracyView view_;
  ui::AccuracyPanelState state_;
  bool shown_ = false;
};

}  // namespace sky::app
