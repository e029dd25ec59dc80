// The report's statistics: relative errors with a floor, non-finite probes, the Pareto front, the
// cheapest configuration under a budget, and the CSV's header and rows.
#include "app/analysis/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace sky::app {
namespace {

TEST(Report, ErrorStatsOfKnownErrors) {
  // Relative errors 0.1, 0.2, 0.3, 0.4 (x direction), reference length 1.
  const std::vector<glm::dvec3> expected(4, glm::dvec3(1.0, 0.0, 0.0));
  const std::vector<glm::dvec3> actual = {{1.1, 0, 0}, {0.8, 0, 0}, {1.3, 0, 0}, {0.6, 0, 0}};
  const ErrorStats stats = ComputeErrorStats(actual, expected, 1e-6);
  EXPECT_EQ(stats.probes, 4);
  EXPECT_EQ(stats.non_finite, 0);
  EXPECT_NEAR(stats.rmse, std::sqrt((0.01 + 0.04 + 0.09 + 0.16) / 4.0), 1e-12);
  EXPECT_NEAR(stats.median, 0.25, 1e-12);
  EXPECT_NEAR(stats.max, 0.4, 1e-12);
  EXPECT_NEAR(stats.p95, 0.4, 1e-12);
}

TEST(Report, FloorAndNonFinite) {
  const std::vector<glm::dvec3> expected = {glm::dvec3(0.0), glm::dvec3(1.0)};
  const std::vector<glm::dvec3> actual = {glm::dvec3(1e-7, 0.0, 0.0),
                                          glm::dvec3(std::numeric_limits<double>::quiet_NaN())};
  const ErrorStats stats = ComputeErrorStats(actual, expected, 1e-6);
  EXPECT_EQ(stats.probes, 1);
  EXPECT_EQ(stats.non_finite, 1);
  EXPECT_NEAR(stats.max, 0.1, 1e-12);  // 1e-7 against the floor 1e-6
}

ReportRow Row(const std::string& label, double ms, double rmse) {
  ReportRow row;
  row.method = core::Method::kRaymarch;
  row.label = label;
  row.frame_ms = ms;
  row.error.rmse = rmse;
  return row;
}

TEST(Report, ParetoFrontKeepsTheUndominated) {
  const std::vector<ReportRow> rows = {Row("a", 10, 0.05), Row("b", 20, 0.01), Row("c", 30, 0.02),
                                       Row("d", 5, 0.5), Row("e", 40, 0.001), Row("f", 10, 0.05)};
  const std::vector<std::size_t> front = ParetoFront(rows);
  // c is beaten by b; a and f tie and both stay; by increasing time.
  ASSERT_EQ(front.size(), 5u);
  EXPECT_EQ(rows[front[0]].label, "d");
  EXPECT_EQ(rows[front.back()].label, "e");
  for (const std::size_t i : front) EXPECT_NE(rows[i].label, "c");
}

TEST(Report, NonFiniteRowsAreNeverOnTheFrontNorCheapest) {
  std::vector<ReportRow> rows = {Row("broken", 1, 0.0), Row("ok", 10, 0.03)};
  rows[0].non_finite_pixels = 3;
  const std::vector<std::size_t> front = ParetoFront(rows);
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(rows[front[0]].label, "ok");
  EXPECT_EQ(CheapestUnder(rows, 0.05), std::optional<std::size_t>(1));
  EXPECT_EQ(CheapestUnder(rows, 0.01), std::nullopt);
}

TEST(Report, CheapestUnderABudget) {
  const std::vector<ReportRow> rows = {Row("slow", 100, 0.001), Row("mid", 20, 0.009), Row("fast", 2, 0.2)};
  EXPECT_EQ(CheapestUnder(rows, 0.01), std::optional<std::size_t>(1));
  EXPECT_EQ(CheapestUnder(rows, 0.005), std::optional<std::size_t>(0));
  EXPECT_EQ(CheapestUnder(rows, 0.5), std::optional<std::size_t>(2));
}

TEST(Report, CsvHasAHeaderWithUnitsAndOneLinePerRow) {
  const std::vector<ReportRow> rows = {Row("raymarch 4x0", 1.5, 0.3), Row("raymarch 8x4", 3.0, 0.1)};
  std::istringstream csv(ReportCsv(rows));
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("frame_ms"), std::string::npos);
  EXPECT_NE(header.find("rmse_rel"), std::string::npos);
  int lines = 0;
  for (std::string line; std::getline(csv, line);) {
    ++lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(header.begin(), header.end(), ','));
  }
  EXPECT_EQ(lines, 2);
}

TEST(Report, MarkdownNamesTheFrontAndTheBudgets) {
  ReportContext context;
  context.preset = "builtin:earth-clear";
  const std::string md = ReportMarkdown(context, {Row("raymarch 16x8", 5.0, 0.008), Row("raymarch 4x0", 1.0, 0.4)});
  EXPECT_NE(md.find("Pareto"), std::string::npos);
  EXPECT_NE(md.find("| 1.000 % | raymarch 16x8"), std::string::npos);
  EXPECT_NE(md.find("error_vs_time.png"), std::string::npos);
}

}  // namespace
}  // namespace sky::app
