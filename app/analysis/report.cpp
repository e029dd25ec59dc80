// Error statistics, Pareto front and tables of the report (app/analysis/report.h).
#include "app/analysis/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>

#include "renderer/core/scene_fields.h"

namespace sky::app {
namespace {

bool Finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string Percent(double fraction) {
  if (!std::isfinite(fraction)) return "inf";
  return Fixed(100.0 * fraction, fraction < 0.001 ? 4 : fraction < 0.1 ? 3 : 2) + " %";
}

std::string Row(const ReportRow& row) {
  return "| " + row.label + " | " + Fixed(row.frame_ms, 2) + " | " + Percent(row.error.rmse) + " | " +
         Percent(row.error.median) + " | " + Percent(row.error.p95) + " | " + Percent(row.error.max) + " | " +
         std::to_string(row.non_finite_pixels) + " |";
}

}  // namespace

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  return values[static_cast<std::size_t>(std::lround(rank))];
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

ErrorStats ComputeErrorStats(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                             double floor) {
  ErrorStats stats;
  std::vector<double> errors;
  const std::size_t n = std::min(actual.size(), expected.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!Finite(actual[i])) {
      ++stats.non_finite;
      continue;
    }
    errors.push_back(glm::length(actual[i] - expected[i]) / std::max(glm::length(expected[i]), floor));
  }
  stats.probes = static_cast<int>(errors.size());
  if (errors.empty()) return stats;
  double sum_squares = 0.0;
  for (const double e : errors) sum_squares += e * e;
  stats.rmse = std::sqrt(sum_squares / static_cast<double>(errors.size()));
  stats.median = Median(errors);
  stats.p95 = Percentile(errors, 0.95);
  stats.max = *std::max_element(errors.begin(), errors.end());
  return stats;
}

double RankError(const ReportRow& row) {
  return row.error.non_finite > 0 || row.non_finite_pixels > 0 ? std::numeric_limits<double>::infinity()
                                                              : row.error.rmse;
}

std::vector<std::size_t> ParetoFront(const std::vector<ReportRow>& rows) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < rows.size() && !dominated; ++j) {
      if (i == j) continue;
      const bool no_worse = rows[j].frame_ms <= rows[i].frame_ms && RankError(rows[j]) <= RankError(rows[i]);
      const bool better = rows[j].frame_ms < rows[i].frame_ms || RankError(rows[j]) < RankError(rows[i]);
      dominated = no_worse && better;
    }
    if (!dominated && std::isfinite(RankError(rows[i]))) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) { return rows[a].frame_ms < rows[b].frame_ms; });
  return front;
}

std::optional<std::size_t> CheapestUnder(const std::vector<ReportRow>& rows, double budget) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!(RankError(rows[i]) <= budget)) continue;
    if (!best || rows[i].frame_ms < rows[*best].frame_ms) best = i;
  }
  return best;
}

std::string ReportCsv(const std::vector<ReportRow>& rows) {
  std::ostringstream csv;
  csv << "label,method,view_samples,light_samples,settings,frame_ms,wall_ms,probes,rmse_rel,median_rel,p95_rel,"
         "max_rel,non_finite_probes,non_finite_pixels\n";
  csv.precision(9);
  for (const ReportRow& row : rows) {
    csv << '"' << row.label << "\"," << core::MethodText(row.method) << ',' << row.view_samples << ','
        << row.light_samples << ",\"" << row.settings << "\"," << row.frame_ms << ',' << row.wall_ms << ','
        << row.error.probes << ',' << row.error.rmse << ',' << row.error.median << ',' << row.error.p95 << ','
        << row.error.max << ',' << row.error.non_finite << ',' << row.non_finite_pixels << '\n';
  }
  return csv.str();
}

std::string ReportMarkdown(const ReportContext& context, const std::vector<ReportRow>& rows) {
  std::ostringstream md;
  md << "# Error against time: " << context.preset << "\n\n";
  md << "- skyeditor " << context.version << ", " << context.date << "\n";
  md << "- Machine: " << context.machine << "; GL_RENDERER: `" << context.gl_renderer << "`\n";
  md << "- Image: " << context.width << "x" << context.height << " perspective, median of " << context.frames
     << " timed frames per configuration (GL_TIMESTAMP before the frame and after its glFinish)\n";
  md << "- Multiple scattering: " << (context.multiple_scattering ? "on" : "off") << "\n";
  md << "- Probes: " << context.probes << "\n";
  md << "- Reference: " << context.reference << "\n";
  md << "- Error: relative, |actual - reference| / |reference| over RGB per probe; configurations are ranked by its RMSE\n\n";
  md << "![error against time](error_vs_time.png)\n\n";
  md << "## Pareto-optimal configurations\n\n";
  md << "| configuration | frame ms | RMSE | median | p95 | max | non-finite pixels |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const std::size_t i : ParetoFront(rows)) md << Row(rows[i]) << "\n";
  md << "\n## Cheapest configuration under an error budget (RMSE)\n\n";
  md << "| budget | configuration | frame ms | RMSE |\n| --- | --- | ---: | ---: |\n";
  for (const double budget : {0.01, 0.02, 0.05}) {
    const std::optional<std::size_t> best = CheapestUnder(rows, budget);
    md << "| " << Percent(budget) << " | ";
    if (best) {
      md << rows[*best].label << " | " << Fixed(rows[*best].frame_ms, 2) << " | " << Percent(rows[*best].error.rmse);
    } else {
      md << "none reaches it | | ";
    }
    md << " |\n";
  }
  md << "\n## All configurations\n\n";
  md << "| configuration | frame ms | RMSE | median | p95 | max | non-finite pixels |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const ReportRow& row : rows) md << Row(row) << "\n";
  return md.str();
}

}  // namespace sky::app
