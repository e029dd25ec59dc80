// The error-against-time report (`skyeditor report`): per-configuration error statistics against a
// reference, the Pareto front of time against error, the cheapest configuration under an error budget,
// and the CSV and Markdown tables. Pure functions; the command (app/cli/report_command.cpp) measures.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/core/scene.h"

namespace sky::app {

// Relative error of one probe: |actual - expected| / max(|expected|, floor) over RGB (Euclidean norms);
// the floor keeps black references (night, vacuum) from dividing by zero.
struct ErrorStats {
  int probes = 0;      // finite probes compared
  int non_finite = 0;  // probes (or pixels, see ReportRow) with a NaN or Inf channel
  double rmse = 0.0;   // sqrt(mean(relative error^2))
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};
ErrorStats ComputeErrorStats(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                             double floor);

// The value at `fraction` in [0, 1] of the sorted values (nearest rank); 0 for none.
double Percentile(std::vector<double> values, double fraction);
double Median(std::vector<double> values);

struct ReportRow {
  core::Method method = core::Method::kRaymarch;
  std::string label;      // "raymarch 16x8", unique within a report
  int view_samples = 0;
  int light_samples = 0;  // raymarch: 0 = no light march
  std::string settings;   // further settings ("transmittance 256x64; ..."), may be empty; never a comma or quote
  double lut_scale = 1.0;  // lut: the render.lut_scale measured
  double frame_ms = 0.0;  // median GPU time of a frame
  double wall_ms = 0.0;   // median wall time of a frame
  ErrorStats error;
  int non_finite_pixels = 0;  // over the whole image
};

// The error a configuration is ranked by: the relative RMSE.
double RankError(const ReportRow& row);

// Indices of the rows that no other row beats in both time and error (ties kept), by increasing time.
std::vector<std::size_t> ParetoFront(const std::vector<ReportRow>& rows);
// The fastest row whose RankError is at most `budget`, if any.
std::optional<std::size_t> CheapestUnder(const std::vector<ReportRow>& rows, double budget);

// One header line naming each column with its unit, then one line per row.
std::string ReportCsv(const std::vector<ReportRow>& rows);

struct ReportContext {
  std::string preset;
  std::string gl_renderer;
  std::string machine;     // e.g. "2 CPU cores"
  std::string date;        // UTC
  std::string version;
  int width = 0;
  int height = 0;
  int frames = 0;
  bool multiple_scattering = false;
  std::string probes;      // how the probe directions were chosen
  std::string reference;   // the reference and its own error bound
};
std::string ReportMarkdown(const ReportContext& context, const std::vector<ReportRow>& rows);

}  // namespace sky::app
