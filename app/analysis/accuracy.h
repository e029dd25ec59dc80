// Measuring error against run time on one scene, in slices: the probe geometry, the reference at the
// probes (a few per slice), then one configuration per slice (timed, compared). `skyeditor report` runs
// it to the end; the editor's Accuracy panel runs a slice per frame so the UI never freezes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "app/analysis/report.h"
#include "renderer/core/scene.h"
#include "renderer/core/terrain.h"
#include "renderer/sky_renderer.h"

namespace sky::app {

// Probes: the pixel centres of a kProbeColumns x kProbeRows grid over the image, minus those within
// kSunExclusionDeg of the sun (the disk, which the reference leaves out, and the aureole's peak, where a
// pixel's footprint matters more than the method).
inline constexpr int kProbeColumns = 16;
inline constexpr int kProbeRows = 9;
inline constexpr double kSunExclusionDeg = 5.0;
// The floor of the relative error's denominator, per unit of sun irradiance (radiance 1/sr): a black
// reference (night, vacuum) compares absolute differences against this.
inline constexpr double kRadianceFloor = 1e-6;

// A probe's pixel (column i, row j from the top) and the view direction through its centre.
struct ProbePixel {
  int i;
  int j;
  glm::dvec3 direction;
};
// The probe grid of `scene`'s perspective camera at width x height: column k at (k + 0.5) W / kProbeColumns,
// row l at (l + 0.5) H / kProbeRows, minus the pixels within kSunExclusionDeg of the sun (or within the
// disk's angular radius plus 1 degree, when the disk is shown and that is wider). Row by row, from the top
// left.
std::vector<ProbePixel> ProbePixels(const core::Scene& scene, int width, int height);

struct AccuracyConfiguration {
  core::Method method = core::Method::kRaymarch;
  int view_samples;
  int light_samples;
  std::string label;       // unique within a sweep
  double lut_scale = 1.0;  // lut: every LUT's resolution times this (render::LutSizes::Scaled)
};

// Every (view, light) pair of the raymarch.
std::vector<AccuracyConfiguration> RaymarchSweep(const std::vector<int>& view_samples,
                                                 const std::vector<int>& light_samples);
// The LUT method at each of `view_samples` (the sky-view LUT's march) with the default LUT sizes, and at
// the default samples with every LUT at each of `lut_scales` (reduced and raised resolutions).
std::vector<AccuracyConfiguration> LutSweep(const std::vector<int>& view_samples, const std::vector<double>& lut_scales);
// The editor's Accuracy panel's sweep: the raymarch at counts whose frames stay short at the panel's size
// (a slice is one configuration), the LUT method's, and last the scene's own settings (labelled
// "METHOD VxL (current)"), so the plot can mark them.
std::vector<AccuracyConfiguration> PanelSweep(const core::Scene& scene);

struct AccuracyOptions {
  int width = 320;
  int height = 180;
  int frames = 3;  // timed frames per configuration
  int warmup = 1;
  bool multiple_scattering = false;  // reference: the path tracer instead of the deterministic integrator
  long paths = 4096;                 // path tracer: per probe and channel
  int probes_per_step = 8;           // reference probes computed per Step
};

class AccuracyMeasurement {
 public:
  AccuracyMeasurement(const core::Scene& scene, std::vector<AccuracyConfiguration> configurations,
                      AccuracyOptions options);

  // Does the next slice of the work with `renderer` (its targets are resized to the options' size).
  // Returns true once everything is done. Throws what the renderer throws.
  bool Step(render::SkyRenderer& renderer);
  bool Done() const { return next_configuration_ >= configurations_.size() && reference_done_; }
  // Fraction of the work done, in [0, 1], and what the next slice does.
  double Progress() const;
  std::string Stage() const;

  const std::vector<ReportRow>& rows() const { return rows_; }
  const std::vector<AccuracyConfiguration>& configurations() const { return configurations_; }
  std::size_t probe_count() const { return probes_.size(); }
  // The reference and its own error bound, in words (for report.md).
  std::string ReferenceDescription() const;
  std::string ProbeDescription() const;
  const AccuracyOptions& options() const { return options_; }

 private:
  struct Probe {
    int i;
    int j;
    glm::dvec3 direction;
    std::optional<double> terrain_km;
    glm::dvec3 reference{0.0};
    double reference_sigma = 0.0;  // path tracer: relative standard error
  };

  void MakeProbes(render::SkyRenderer& renderer);
  void ReferenceSlice();
  ReportRow Measure(render::SkyRenderer& renderer, const AccuracyConfiguration& configuration) const;

  core::Scene scene_;
  std::vector<AccuracyConfiguration> configurations_;
  AccuracyOptions options_;
  bool probes_made_ = false;
  std::vector<Probe> probes_;
  std::size_t next_probe_ = 0;
  bool reference_done_ = false;
  std::optional<core::TerrainMesh> mesh_;
  std::size_t next_configuration_ = 0;
  std::vector<ReportRow> rows_;
};

// Encodes the error-against-time plot of `rows` (Pareto front marked; `highlight` as a cross, e.g. the
// current settings) as PNG bytes' RGBA8 pixels, width x height.
struct PlotImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};
PlotImage ErrorTimePlot(const std::vector<ReportRow>& rows, const std::string& title,
                        std::optional<std::pair<double, double>> highlight_ms_error = std::nullopt,
                        int width = 1200, int height = 800);

}  // namespace sky::app
