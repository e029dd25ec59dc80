// The sliced error-against-time measurement (app/analysis/accuracy.h).
#include "app/analysis/accuracy.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>

#include "app/analysis/frame_timing.h"
#include "app/analysis/plot.h"
#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/scene_fields.h"
#include "renderer/core/sun_disk.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_params.h"

namespace sky::app {
namespace {

glm::dvec3 PixelAt(const std::vector<float>& image, int width, int i, int j) {
  const std::size_t p = (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)) * 4;
  return {image[p], image[p + 1], image[p + 2]};
}

int CountNonFinite(const std::vector<float>& image) {
  int count = 0;
  for (std::size_t p = 0; p + 3 < image.size(); p += 4) {
    if (!std::isfinite(image[p]) || !std::isfinite(image[p + 1]) || !std::isfinite(image[p + 2])) ++count;
  }
  return count;
}

glm::dvec3 SunDirection(const core::Scene& scene) {
  return core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
}

}  // namespace

std::vector<ProbePixel> ProbePixels(const core::Scene& scene, int width, int height) {
  const glm::dvec3 sun = SunDirection(scene);
  // Outside the disk too, when it is wider than the exclusion: as drawn, at least
  // core::kSunDiskMinRadiusPixels in radius, and its anti-aliased edge half a pixel beyond.
  const double pixel_deg = scene.camera.fov_y_deg / std::max(height, 1);
  const double drawn_deg =
      std::max(scene.sun.angular_radius_deg, core::kSunDiskMinRadiusPixels * pixel_deg) + 0.5 * pixel_deg;
  const double exclusion = std::max(kSunExclusionDeg, scene.sun.show_disk ? drawn_deg + 1.0 : 0.0);
  std::vector<ProbePixel> probes;
  for (int row = 0; row < kProbeRows; ++row) {
    for (int column = 0; column < kProbeColumns; ++column) {
      const int i = static_cast<int>((column + 0.5) * width / kProbeColumns);
      const int j = static_cast<int>((row + 0.5) * height / kProbeRows);
      const glm::dvec3 direction = render::PerspectiveDirection(scene.camera, i, j, width, height);
      if (core::Degrees(std::acos(std::clamp(glm::dot(direction, sun), -1.0, 1.0))) < exclusion) continue;
      probes.push_back({i, j, direction});
    }
  }
  return probes;
}

std::vector<AccuracyConfiguration> RaymarchSweep(const std::vector<int>& view_samples,
                                                 const std::vector<int>& light_samples) {
  std::vector<AccuracyConfiguration> configurations;
  for (const int view : view_samples) {
    for (const int light : light_samples) {
      configurations.push_back({core::Method::kRaymarch, view, light,
                                "raymarch " + std::to_string(view) + "x" + std::to_string(light)});
    }
  }
  return configurations;
}

std::vector<AccuracyConfiguration> LutSweep(const std::vector<int>& view_samples, const std::vector<double>& lut_scales) {
  std::vector<AccuracyConfiguration> configurations;
  const int default_samples = core::RenderSettings{}.view_samples;
  for (const int view : view_samples) {
    configurations.push_back({core::Method::kLut, view, 0, "lut " + std::to_string(view), 1.0});
  }
  for (const double scale : lut_scales) {
    if (scale == 1.0) continue;
    std::ostringstream label;
    label << "lut " << default_samples << " (LUTs x" << scale << ")";
    configurations.push_back({core::Method::kLut, default_samples, 0, label.str(), scale});
  }
  return configurations;
}

std::vector<AccuracyConfiguration> PanelSweep(const core::Scene& scene) {
  std::vector<AccuracyConfiguration> sweep = RaymarchSweep({8, 16, 32, 64}, {0, 4, 8, 16});
  const std::vector<AccuracyConfiguration> lut = LutSweep({4, 8, 16, 32, 64}, {0.5, 2.0});
  sweep.insert(sweep.end(), lut.begin(), lut.end());
  const core::Method method = scene.render.method;
  const std::string label = std::string(core::MethodText(method)) + " " +
                            std::to_string(scene.render.view_samples) + "x" +
                            std::to_string(scene.render.light_samples) + " (current)";
  sweep.push_back({method, scene.render.view_samples, scene.render.light_samples, label,
                   method == core::Method::kLut ? scene.render.lut_scale : 1.0});
  return sweep;
}

AccuracyMeasurement::AccuracyMeasurement(const core::Scene& scene, std::vector<AccuracyConfiguration> configurations,
                                         AccuracyOptions options)
    : scene_(scene), configurations_(std::move(configurations)), options_(options) {
  scene_.render.multiple_scattering = options_.multiple_scattering;
}

double AccuracyMeasurement::Progress() const {
  // The reference counts as much as the configurations together (it is the slow part with the path tracer).
  const double reference = probes_.empty() ? (probes_made_ ? 1.0 : 0.0)
                                           : static_cast<double>(next_probe_) / static_cast<double>(probes_.size());
  const double sweep = configurations_.empty()
                           ? 1.0
                           : static_cast<double>(next_configuration_) / static_cast<double>(configurations_.size());
  return 0.5 * reference + 0.5 * sweep;
}

std::string AccuracyMeasurement::Stage() const {
  if (!probes_made_) return "probe geometry";
  if (!reference_done_) {
    return "reference " + std::to_string(next_probe_) + " of " + std::to_string(probes_.size()) + " probes";
  }
  if (next_configuration_ < configurations_.size()) {
    return "configuration " + std::to_string(next_configuration_ + 1) + " of " + std::to_string(configurations_.size()) +
           ": " + configurations_[next_configuration_].label;
  }
  return "done";
}

bool AccuracyMeasurement::Step(render::SkyRenderer& renderer) {
  if (!probes_made_) {
    MakeProbes(renderer);
  } else if (!reference_done_) {
    ReferenceSlice();
  } else if (next_configuration_ < configurations_.size()) {
    rows_.push_back(Measure(renderer, configurations_[next_configuration_]));
    ++next_configuration_;
  }
  return Done();
}

// The probes and their terrain distances, from a render (the terrain does not depend on the method).
void AccuracyMeasurement::MakeProbes(render::SkyRenderer& renderer) {
  core::Scene geometry = scene_;
  geometry.render.method = core::Method::kRaymarch;
  geometry.render.view_samples = 1;
  geometry.render.light_samples = 0;
  renderer.Render(geometry, options_.width, options_.height, render::Projection::kPerspective);
  const std::vector<float> distance = renderer.ReadTerrainDistanceKm();
  for (const ProbePixel& pixel : ProbePixels(scene_, options_.width, options_.height)) {
    const float d = distance[static_cast<std::size_t>(pixel.j) * static_cast<std::size_t>(options_.width) +
                             static_cast<std::size_t>(pixel.i)];
    // The path tracer knows the planet's sphere but not the terrain: with multiple scattering the
    // terrain's pixels are left out.
    if (options_.multiple_scattering && std::isfinite(d)) continue;
    probes_.push_back(
        {pixel.i, pixel.j, pixel.direction, std::isfinite(d) ? std::optional<double>(d) : std::nullopt});
  }
  if (scene_.terrain.enabled && !options_.multiple_scattering) mesh_ = renderer.terrain_mesh().mesh();
  probes_made_ = true;
  reference_done_ = probes_.empty();
}

void AccuracyMeasurement::ReferenceSlice() {
  const std::size_t end = std::min(probes_.size(), next_probe_ + static_cast<std::size_t>(std::max(options_.probes_per_step, 1)));
  if (!options_.multiple_scattering) {
    const core::ReferenceIntegrator reference(scene_.atmosphere);
    for (; next_probe_ < end; ++next_probe_) {
      Probe& probe = probes_[next_probe_];
      // The normal the rasterizer interpolated there: the same triangles' (the smooth surface's where the
      // CPU's ray misses them, a silhouette pixel).
      // There the CPU's own hit on the same triangles, in double: the GPU's float distance can put the
      // point a millimetre under the surface, where its ray toward the sun would meet the surface itself.
      std::optional<glm::dvec3> normal;
      std::optional<double> distance = probe.terrain_km;
      if (probe.terrain_km && mesh_) {
        if (const auto hit =
                core::IntersectTerrainMesh(*mesh_, render::RenderedCameraKm(scene_), probe.direction)) {
          normal = hit->normal;
          distance = hit->distance_km;
        }
      }
      // The same mesh shadows the sun (the terrain's shadows and light shafts of the render).
      probe.reference = render::ExpectedRadiance(reference, scene_, probe.direction, distance, normal,
                                                 mesh_ ? &*mesh_ : nullptr);
    }
  } else {
    core::PathTracerOptions pt_options;
    pt_options.paths = options_.paths;
    pt_options.threads = std::max(1u, std::thread::hardware_concurrency());
    const core::PathTracer tracer(scene_.atmosphere, pt_options);
    const glm::dvec3 camera = render::RenderedCameraKm(scene_);
    for (; next_probe_ < end; ++next_probe_) {
      Probe& probe = probes_[next_probe_];
      // The probe's index seeds its paths: the same as RadianceBatch over all probes.
      const core::RadianceEstimate estimate =
          tracer.Radiance(camera, probe.direction, SunDirection(scene_), scene_.sun.irradiance, next_probe_);
      probe.reference = estimate.radiance;
      const double norm = glm::length(estimate.radiance);
      probe.reference_sigma = norm > 0.0 ? glm::length(estimate.standard_error) / norm : 0.0;
    }
  }
  reference_done_ = next_probe_ >= probes_.size();
}

// Times `configuration` (median of options.frames after options.warmup) and compares its linear image at
// the probes with their reference.
ReportRow AccuracyMeasurement::Measure(render::SkyRenderer& renderer, const AccuracyConfiguration& configuration) const {
  core::Scene configured = scene_;
  configured.render.method = configuration.method;
  configured.render.view_samples = configuration.view_samples;
  configured.render.light_samples = configuration.light_samples;
  configured.render.lut_scale = configuration.lut_scale;  // absolute: the sweep's, not x the scene's
  // Each timed frame moves the camera by a millionth of its distance from the origin (at least 1 mm,
  // which float still resolves), so work that depends on the view reruns as it would while the user
  // flies; the image is read from the unmoved camera.
  const double nudge_km = 1e-6 * std::max(1.0, glm::length(configured.camera.position_km));
  const FrameTimes times = RunFrames(
      options_.warmup, options_.frames, renderer.timer(),
      [&](int frame) {
        core::Scene moved = configured;
        moved.camera.position_km.x += nudge_km * (frame % 2);
        renderer.Render(moved, options_.width, options_.height, render::Projection::kPerspective);
      },
      [&] { return renderer.report(); });
  renderer.Render(configured, options_.width, options_.height, render::Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  std::vector<glm::dvec3> actual;
  std::vector<glm::dvec3> expected;
  for (const Probe& probe : probes_) {
    actual.push_back(PixelAt(image, options_.width, probe.i, probe.j));
    expected.push_back(probe.reference);
  }
  ReportRow row;
  row.method = configuration.method;
  row.label = configuration.label;
  row.view_samples = configuration.view_samples;
  row.light_samples = configuration.light_samples;
  row.lut_scale = configuration.lut_scale;
  if (configuration.method == core::Method::kLut) {
    const render::LutSizes sizes = render::LutSizes{}.Scaled(configuration.lut_scale);
    std::ostringstream settings;
    settings << "transmittance " << sizes.transmittance_width << "x" << sizes.transmittance_height
             << "; multiple scattering " << sizes.multiple_scattering << "x" << sizes.multiple_scattering
             << "; sky view " << sizes.sky_view_width << "x" << sizes.sky_view_height
             << "; aerial perspective " << sizes.aerial_perspective << "^3"
             << "; sky irradiance " << sizes.sky_irradiance_width << "x" << sizes.sky_irradiance_height;
    // The ground-air interreflection's rounds (docs/conventions.md, "Light on the ground"), where they run.
    if (scene_.render.multiple_scattering && scene_.atmosphere.planet.ground_albedo != core::Rgb(0.0)) {
      settings << "; ground-air rounds " << render::kGroundBounceRounds;
    }
    row.settings = settings.str();
  }
  row.frame_ms = times.frame_ms;
  row.wall_ms = times.wall_ms;
  const double floor = kRadianceFloor * std::max(glm::length(scene_.sun.irradiance), 1e-30);
  row.error = ComputeErrorStats(actual, expected, floor);
  row.non_finite_pixels = CountNonFinite(image);
  return row;
}

std::string AccuracyMeasurement::ProbeDescription() const {
  return std::to_string(probes_.size()) + " pixel centres of a " + std::to_string(kProbeColumns) + "x" +
         std::to_string(kProbeRows) + " grid over the image, none within " +
         std::to_string(static_cast<int>(kSunExclusionDeg)) + " degrees of the sun" +
         (options_.multiple_scattering ? ", none on the terrain" : " (sky, ground and terrain)");
}

std::string AccuracyMeasurement::ReferenceDescription() const {
  if (!options_.multiple_scattering) {
    return "the deterministic single-scattering integrator (core::ReferenceIntegrator, adaptive Gauss-Kronrod, "
           "relative tolerance 1e-8 per integral; agrees with a 1000x tighter tolerance within 1e-5) plus the "
           "renderer's ground and terrain shading model on the same terrain mesh (renderer/expected_radiance.h)";
  }
  std::vector<double> sigmas;
  for (const Probe& probe : probes_) sigmas.push_back(probe.reference_sigma);
  std::ostringstream text;
  text << "the Monte Carlo path tracer (core::PathTracer, all orders, Lambertian ground, " << options_.paths
       << " paths per probe and channel, seed 1): relative standard error median " << std::setprecision(3)
       << 100.0 * Median(sigmas) << " %, max "
       << (sigmas.empty() ? 0.0 : 100.0 * *std::max_element(sigmas.begin(), sigmas.end()))
       << " %; errors below about twice that are the reference's noise. Its ground is Lambertian lit by the "
          "actual sky; the renderer's higher orders are Hillaire 2020's isotropic approximation, its ground lit "
          "through the sky irradiance LUT (docs/limitations.md), which shows as error";
  return text.str();
}

PlotImage ErrorTimePlot(const std::vector<ReportRow>& rows, const std::string& title,
                        std::optional<std::pair<double, double>> highlight_ms_error, int width, int height) {
  PlotSpec spec;
  spec.title = title;
  spec.x_label = "GPU time per frame";
  spec.y_label = "relative RMSE against the reference";
  spec.x_seconds = true;
  spec.width = width;
  spec.height = height;
  int index = 0;
  for (const core::Method method : {core::Method::kRaymarch, core::Method::kLut}) {
    PlotSeries series;
    for (const ReportRow& row : rows) {
      if (row.method == method) series.points.emplace_back(row.frame_ms * 1e-3, RankError(row));
    }
    if (series.points.empty()) continue;
    std::sort(series.points.begin(), series.points.end());
    series.name = core::MethodText(method);
    series.color = DefaultColor(index++);
    series.connect = false;
    spec.series.push_back(series);
  }
  for (const std::size_t i : ParetoFront(rows)) spec.front.emplace_back(rows[i].frame_ms * 1e-3, RankError(rows[i]));
  if (highlight_ms_error) {
    spec.highlight.emplace_back(highlight_ms_error->first * 1e-3, highlight_ms_error->second);
    spec.highlight_name = "current settings";
  }
  spec.y_reference_lines = {0.01, 0.02, 0.05};
  PlotImage image;
  image.rgba = RenderPlot(spec);
  image.width = std::max(spec.width, 64);
  image.height = std::max(spec.height, 64);
  return image;
}

}  // namespace sky::app
