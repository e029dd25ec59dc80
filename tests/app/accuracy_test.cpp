// The error-against-time measurement's pure parts (app/analysis/accuracy.h), without a GL context: the probe
// grid and its sun exclusion, the sweeps, the measurement's state before its first step, and the plot's size.
#include "app/analysis/accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "renderer/core/geometry.h"
#include "renderer/sky_params.h"

namespace sky::app {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;

double DegreesFromSun(const core::Scene& scene, const glm::dvec3& direction) {
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  return core::Degrees(std::acos(std::clamp(glm::dot(direction, sun), -1.0, 1.0)));
}

core::Scene LookingAtTheSun() {
  core::Scene scene;
  scene.sun.elevation_deg = 20.0;
  scene.sun.azimuth_deg = 30.0;
  scene.sun.show_disk = false;
  scene.camera.yaw_deg = scene.sun.azimuth_deg;
  scene.camera.pitch_deg = scene.sun.elevation_deg;
  scene.camera.fov_y_deg = 40.0;
  return scene;
}

TEST(AccuracyProbes, TheWholeGridWhenTheSunIsBehindTheCamera) {
  core::Scene scene;
  scene.camera.yaw_deg = scene.sun.azimuth_deg + 180.0;
  const std::vector<ProbePixel> probes = ProbePixels(scene, kWidth, kHeight);
  ASSERT_EQ(probes.size(), static_cast<std::size_t>(kProbeColumns * kProbeRows));
  // Row by row from the top left; each the pixel under its grid cell's centre (10 x 10 pixel cells here).
  for (int row = 0; row < kProbeRows; ++row) {
    for (int column = 0; column < kProbeColumns; ++column) {
      const ProbePixel& probe = probes[static_cast<std::size_t>(row * kProbeColumns + column)];
      EXPECT_EQ(probe.i, column * (kWidth / kProbeColumns) + kWidth / kProbeColumns / 2);
      EXPECT_EQ(probe.j, row * (kHeight / kProbeRows) + kHeight / kProbeRows / 2);
      EXPECT_NEAR(glm::length(probe.direction -
                              render::PerspectiveDirection(scene.camera, probe.i, probe.j, kWidth, kHeight)),
                  0.0, 1e-15);
    }
  }
}

TEST(AccuracyProbes, NoneWithinTheExclusionOfTheSun) {
  const core::Scene scene = LookingAtTheSun();
  const std::vector<ProbePixel> probes = ProbePixels(scene, kWidth, kHeight);
  // The centre of a 40 degree view is the sun: some probes go, most stay.
  EXPECT_LT(probes.size(), static_cast<std::size_t>(kProbeColumns * kProbeRows));
  EXPECT_GT(probes.size(), static_cast<std::size_t>(kProbeColumns * kProbeRows / 2));
  std::set<std::pair<int, int>> kept;
  for (const ProbePixel& probe : probes) {
    EXPECT_GE(DegreesFromSun(scene, probe.direction), kSunExclusionDeg) << probe.i << "," << probe.j;
    kept.insert({probe.i, probe.j});
  }
  EXPECT_EQ(kept.size(), probes.size());
  // And every grid pixel left out is within the exclusion.
  for (int row = 0; row < kProbeRows; ++row) {
    for (int column = 0; column < kProbeColumns; ++column) {
      const int i = static_cast<int>((column + 0.5) * kWidth / kProbeColumns);
      const int j = static_cast<int>((row + 0.5) * kHeight / kProbeRows);
      if (kept.count({i, j}) != 0) continue;
      EXPECT_LT(DegreesFromSun(scene, render::PerspectiveDirection(scene.camera, i, j, kWidth, kHeight)),
                kSunExclusionDeg)
          << i << "," << j;
    }
  }
}

TEST(AccuracyProbes, AWideSunDiskWidensTheExclusion) {
  core::Scene scene = LookingAtTheSun();
  const std::size_t without_disk = ProbePixels(scene, kWidth, kHeight).size();
  scene.sun.show_disk = true;
  scene.sun.angular_radius_deg = 0.2678;  // narrower than the exclusion: nothing changes
  EXPECT_EQ(ProbePixels(scene, kWidth, kHeight).size(), without_disk);
  scene.sun.angular_radius_deg = 9.0;
  const std::vector<ProbePixel> probes = ProbePixels(scene, kWidth, kHeight);
  EXPECT_LT(probes.size(), without_disk);
  for (const ProbePixel& probe : probes) EXPECT_GE(DegreesFromSun(scene, probe.direction), 10.0);
  // The hidden disk does not widen it.
  scene.sun.show_disk = false;
  EXPECT_EQ(ProbePixels(scene, kWidth, kHeight).size(), without_disk);
  // In a tiny image the default sun is drawn 1.5 pixels in radius (6.7 deg pixels at 60 deg and 9 rows),
  // its edge half a pixel beyond: no probe within 1 deg of that.
  scene.sun.show_disk = true;
  scene.sun.angular_radius_deg = 0.2678;
  scene.camera.fov_y_deg = 60.0;
  const std::vector<ProbePixel> tiny = ProbePixels(scene, 16, 9);
  EXPECT_FALSE(tiny.empty());
  for (const ProbePixel& probe : tiny) {
    EXPECT_GE(DegreesFromSun(scene, probe.direction), (1.5 + 0.5) * 60.0 / 9.0 + 1.0);
  }
}

TEST(AccuracySweeps, RaymarchHasEveryPairOnce) {
  const std::vector<int> views = {4, 8, 32};
  const std::vector<int> lights = {0, 4};
  const std::vector<AccuracyConfiguration> sweep = RaymarchSweep(views, lights);
  ASSERT_EQ(sweep.size(), views.size() * lights.size());
  std::set<std::pair<int, int>> pairs;
  std::set<std::string> labels;
  for (const AccuracyConfiguration& configuration : sweep) {
    EXPECT_EQ(configuration.method, core::Method::kRaymarch);
    EXPECT_EQ(configuration.lut_scale, 1.0);
    pairs.insert({configuration.view_samples, configuration.light_samples});
    labels.insert(configuration.label);
    // The label names both counts, so the report's rows can be told apart.
    EXPECT_NE(configuration.label.find(std::to_string(configuration.view_samples)), std::string::npos);
    EXPECT_NE(configuration.label.find(std::to_string(configuration.light_samples)), std::string::npos);
  }
  EXPECT_EQ(pairs.size(), sweep.size());
  EXPECT_EQ(labels.size(), sweep.size());
  EXPECT_TRUE(RaymarchSweep({}, lights).empty());
}

TEST(AccuracySweeps, LutSamplesAtDefaultSizesThenScalesAtDefaultSamples) {
  const int default_samples = core::RenderSettings{}.view_samples;
  const std::vector<AccuracyConfiguration> sweep = LutSweep({8, 16}, {0.5, 1.0, 2.0});
  // Scale 1 is the default sizes, already swept by the sample counts: left out.
  ASSERT_EQ(sweep.size(), 4u);
  std::set<std::string> labels;
  for (const AccuracyConfiguration& configuration : sweep) {
    EXPECT_EQ(configuration.method, core::Method::kLut);
    EXPECT_EQ(configuration.light_samples, 0);
    labels.insert(configuration.label);
  }
  EXPECT_EQ(labels.size(), sweep.size());
  EXPECT_EQ(sweep[0].view_samples, 8);
  EXPECT_EQ(sweep[0].lut_scale, 1.0);
  EXPECT_EQ(sweep[1].view_samples, 16);
  EXPECT_EQ(sweep[1].lut_scale, 1.0);
  EXPECT_EQ(sweep[2].view_samples, default_samples);
  EXPECT_EQ(sweep[2].lut_scale, 0.5);
  EXPECT_EQ(sweep[3].view_samples, default_samples);
  EXPECT_EQ(sweep[3].lut_scale, 2.0);
}

TEST(AccuracyMeasurement, NothingIsDoneBeforeTheFirstStep) {
  AccuracyOptions options;
  options.multiple_scattering = false;
  const AccuracyMeasurement measurement(core::Scene{}, RaymarchSweep({4}, {0, 4}), options);
  EXPECT_FALSE(measurement.Done());
  EXPECT_EQ(measurement.Progress(), 0.0);
  EXPECT_EQ(measurement.Stage(), "probe geometry");
  EXPECT_TRUE(measurement.rows().empty());
  EXPECT_EQ(measurement.configurations().size(), 2u);
  EXPECT_EQ(measurement.probe_count(), 0u);
}

TEST(AccuracyMeasurement, TheReferenceFollowsTheMultipleScatteringOption) {
  AccuracyOptions options;
  options.multiple_scattering = true;
  options.paths = 1234;
  const AccuracyMeasurement traced(core::Scene{}, {}, options);
  EXPECT_NE(traced.ReferenceDescription().find("path tracer"), std::string::npos);
  EXPECT_NE(traced.ReferenceDescription().find("1234 paths"), std::string::npos);
  EXPECT_NE(traced.ProbeDescription().find("none on the terrain"), std::string::npos);
  options.multiple_scattering = false;
  const AccuracyMeasurement integrated(core::Scene{}, {}, options);
  EXPECT_EQ(integrated.ReferenceDescription().find("path tracer"), std::string::npos);
  EXPECT_EQ(integrated.ProbeDescription().find("none on the terrain"), std::string::npos);
}

TEST(AccuracyPlot, PixelsMatchTheReportedSize) {
  ReportRow row;
  row.method = core::Method::kRaymarch;
  row.label = "raymarch 4x0";
  row.frame_ms = 2.0;
  row.error.rmse = 0.03;
  for (const auto& [width, height] : {std::pair{320, 200}, std::pair{100, 64}}) {
    const PlotImage plot = ErrorTimePlot({row}, "title", std::pair{2.0, 0.03}, width, height);
    EXPECT_EQ(plot.width, width);
    EXPECT_EQ(plot.height, height);
    EXPECT_EQ(plot.rgba.size(), static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  }
}

// The Accuracy panel's sweep ends with the scene's own settings, so the panel can mark and apply them; a LUT
// scale only where the method has LUTs; every label unique.
TEST(AccuracySweeps, ThePanelsSweepEndsWithTheScenesOwnSettings) {
  core::Scene scene;
  scene.render.method = core::Method::kRaymarch;
  scene.render.view_samples = 24;
  scene.render.light_samples = 6;
  scene.render.lut_scale = 2.0;
  const std::vector<AccuracyConfiguration> raymarch = PanelSweep(scene);
  ASSERT_FALSE(raymarch.empty());
  const AccuracyConfiguration& current = raymarch.back();
  EXPECT_EQ(current.method, core::Method::kRaymarch);
  EXPECT_EQ(current.view_samples, 24);
  EXPECT_EQ(current.light_samples, 6);
  EXPECT_EQ(current.lut_scale, 1.0);  // the raymarch has no LUTs to scale
  EXPECT_EQ(current.label, "raymarch 24x6 (current)");
  std::set<std::string> labels;
  for (const AccuracyConfiguration& configuration : raymarch) labels.insert(configuration.label);
  EXPECT_EQ(labels.size(), raymarch.size());

  scene.render.method = core::Method::kLut;
  const AccuracyConfiguration lut = PanelSweep(scene).back();
  EXPECT_EQ(lut.method, core::Method::kLut);
  EXPECT_EQ(lut.lut_scale, 2.0);
  EXPECT_EQ(lut.label, "lut 24x6 (current)");
}

}  // namespace
}  // namespace sky::app
