// `skyeditor report PRESET -o DIR`: sweeps methods and sample counts, times each configuration and
// measures its error against the CPU reference at fixed probe directions, and writes report.csv,
// report.md and error_vs_time.png into DIR (docs/report.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "app/command.h"
#include "app/frame_timing.h"
#include "app/image_io.h"
#include "app/plot.h"
#include "app/report.h"
#include "app/stability_suite.h"
#include "app/scene_options.h"
#include "presets/atomic_file.h"
#include "renderer/core/geometry.h"
#include "renderer/core/path_tracer.h"
#include "renderer/core/reference_integrator.h"
#include "renderer/core/terrain.h"
#include "renderer/expected_radiance.h"
#include "renderer/sky_renderer.h"

#ifndef SKY_VERSION
#error "SKY_VERSION must be defined by the build (app/CMakeLists.txt)"
#endif

namespace sky::app {
namespace {

// Probes: the pixel centres of a kProbeColumns x kProbeRows grid over the image, minus those within
// kSunExclusionDeg of the sun (the disk, which the reference leaves out, and the aureole's peak, where a
// pixel's footprint matters more than the method).
constexpr int kProbeColumns = 16;
constexpr int kProbeRows = 9;
constexpr double kSunExclusionDeg = 5.0;
// The floor of the relative error's denominator, per unit of sun irradiance (radiance 1/sr): a black
// reference (night, vacuum) compares absolute differences against this.
constexpr double kRadianceFloor = 1e-6;

struct ReportOptions : SceneOptions {
  std::string preset;
  std::string output;
  int frames = 5;
  int warmup = 1;
  std::string multiple_scattering = "off";
  std::vector<int> view_samples = {4, 8, 16, 32, 64, 128, 256};
  std::vector<int> light_samples = {0, 4, 8, 16, 32, 64};
  long paths = 4096;
  bool stability = false;
};

struct Probe {
  int i;
  int j;
  glm::dvec3 direction;
  std::optional<double> terrain_km;
  glm::dvec3 reference;
  double reference_sigma = 0.0;  // path tracer: relative standard error of the reference
};

struct Configuration {
  std::string method;
  int view_samples;
  int light_samples;
  std::string label;
};

std::vector<Configuration> Configurations(const ReportOptions& options) {
  std::vector<Configuration> configurations;
  for (const int view : options.view_samples) {
    for (const int light : options.light_samples) {
      configurations.push_back({"raymarch", view, light,
                                "raymarch " + std::to_string(view) + "x" + std::to_string(light)});
    }
  }
  return configurations;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

std::string Seconds(std::chrono::steady_clock::time_point start) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1)
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s";
  return text.str();
}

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

// The probes of the image, their terrain distances (from a render: the terrain does not depend on the
// method) and their reference radiance.
std::vector<Probe> MakeProbes(const core::Scene& scene, const ReportOptions& options, bool multiple_scattering,
                              render::SkyRenderer& renderer, const CommandContext& context, std::string* reference_text) {
  const glm::dvec3 sun = core::DirectionFromAngles(scene.sun.elevation_deg, scene.sun.azimuth_deg);
  core::Scene geometry = scene;
  geometry.render.view_samples = 1;
  geometry.render.light_samples = 0;
  renderer.Render(geometry, options.width, options.height, render::Projection::kPerspective);
  const std::vector<float> distance = renderer.ReadTerrainDistanceKm();
  std::vector<Probe> probes;
  for (int row = 0; row < kProbeRows; ++row) {
    for (int column = 0; column < kProbeColumns; ++column) {
      const int i = static_cast<int>((column + 0.5) * options.width / kProbeColumns);
      const int j = static_cast<int>((row + 0.5) * options.height / kProbeRows);
      const glm::dvec3 direction = render::PerspectiveDirection(scene.camera, i, j, options.width, options.height);
      if (core::Degrees(std::acos(std::clamp(glm::dot(direction, sun), -1.0, 1.0))) < kSunExclusionDeg) continue;
      const float d = distance[static_cast<std::size_t>(j) * static_cast<std::size_t>(options.width) +
                               static_cast<std::size_t>(i)];
      // The path tracer knows the planet's sphere but not the terrain: with multiple scattering the
      // terrain's pixels are left out.
      if (multiple_scattering && std::isfinite(d)) continue;
      probes.push_back({i, j, direction, std::isfinite(d) ? std::optional<double>(d) : std::nullopt, {}, 0.0});
    }
  }
  const auto start = std::chrono::steady_clock::now();
  if (!multiple_scattering) {
    const core::ReferenceIntegrator reference(scene.atmosphere);
    const core::TerrainMesh mesh =
        scene.terrain.enabled
            ? core::BuildTerrainMesh(scene.terrain, scene.atmosphere.planet.radius_km, core::kTerrainMeshResolution)
            : core::TerrainMesh{};
    for (Probe& probe : probes) {
      probe.reference = render::ExpectedRadiance(reference, scene, probe.direction, probe.terrain_km,
                                                 scene.terrain.enabled ? &mesh : nullptr);
    }
    *reference_text =
        "the deterministic single-scattering integrator (core::ReferenceIntegrator, adaptive Gauss-Kronrod, "
        "relative tolerance 1e-8 per integral; agrees with a 1000x tighter tolerance within 1e-5) plus the "
        "renderer's ground and terrain shading model on the same terrain mesh (renderer/expected_radiance.h)";
  } else {
    core::PathTracerOptions pt_options;
    pt_options.paths = options.paths;
    pt_options.threads = std::max(1u, std::thread::hardware_concurrency());
    const core::PathTracer tracer(scene.atmosphere, pt_options);
    const glm::dvec3 camera = render::RenderedCameraKm(scene);
    std::vector<glm::dvec3> directions;
    for (const Probe& probe : probes) directions.push_back(probe.direction);
    const std::vector<core::RadianceEstimate> estimates = tracer.RadianceBatch(camera, directions, sun, scene.sun.irradiance);
    std::vector<double> sigmas;
    for (std::size_t k = 0; k < probes.size(); ++k) {
      probes[k].reference = estimates[k].radiance;
      const double norm = glm::length(estimates[k].radiance);
      probes[k].reference_sigma = norm > 0.0 ? glm::length(estimates[k].standard_error) / norm : 0.0;
      sigmas.push_back(probes[k].reference_sigma);
    }
    std::ostringstream text;
    text << "the Monte Carlo path tracer (core::PathTracer, all orders, Lambertian ground, " << options.paths
         << " paths per probe and channel, seed 1): relative standard error median "
         << std::setprecision(3) << 100.0 * Median(sigmas) << " %, max "
         << 100.0 * *std::max_element(sigmas.begin(), sigmas.end())
         << " %; errors below about twice that are noise of the reference. Its ground is Lambertian lit by "
            "the actual sky; the renderer's ground uses a constant ambient term, which shows as error there.";
    *reference_text = text.str();
  }
  context.out << "reference: " << probes.size() << " probes in " << Seconds(start) << "\n";
  return probes;
}

// Times `configuration` on `scene` (median of options.frames after options.warmup) and compares its
// linear image at the probes with their reference.
ReportRow Measure(render::SkyRenderer& renderer, const core::Scene& scene, const Configuration& configuration,
                  const std::vector<Probe>& probes, const std::vector<glm::dvec3>& expected,
                  const ReportOptions& options) {
  core::Scene configured = scene;
  configured.render.method = configuration.method == "lut" ? core::Method::kLut : core::Method::kRaymarch;
  configured.render.view_samples = configuration.view_samples;
  configured.render.light_samples = configuration.light_samples;
  // Each timed frame moves the camera by a micrometre, so work that depends on the view reruns as it
  // would while the user flies; the image is read from the unmoved camera.
  const FrameTimes times = RunFrames(options.warmup, options.frames, renderer.timer(), [&](int frame) {
    core::Scene moved = configured;
    moved.camera.position_km.x += 1e-9 * (frame % 2);
    renderer.Render(moved, options.width, options.height, render::Projection::kPerspective);
  });
  renderer.Render(configured, options.width, options.height, render::Projection::kPerspective);
  const std::vector<float> image = renderer.ReadLinearRgba();
  std::vector<glm::dvec3> actual;
  for (const Probe& probe : probes) actual.push_back(PixelAt(image, options.width, probe.i, probe.j));
  ReportRow row;
  row.method = configuration.method;
  row.label = configuration.label;
  row.view_samples = configuration.view_samples;
  row.light_samples = configuration.light_samples;
  row.frame_ms = times.frame_ms;
  row.wall_ms = times.wall_ms;
  const double floor = kRadianceFloor * std::max(glm::length(scene.sun.irradiance), 1e-30);
  row.error = ComputeErrorStats(actual, expected, floor);
  row.non_finite_pixels = CountNonFinite(image);
  return row;
}

std::vector<std::pair<double, double>> Points(const std::vector<ReportRow>& rows, const std::string& method) {
  std::vector<std::pair<double, double>> points;
  for (const ReportRow& row : rows) {
    if (row.method == method) points.emplace_back(row.frame_ms * 1e-3, RankError(row));
  }
  return points;
}

std::string WritePlot(const std::string& path, const std::vector<ReportRow>& rows, const std::string& title) {
  PlotSpec spec;
  spec.title = title;
  spec.x_label = "GPU time per frame";
  spec.y_label = "relative RMSE against the reference";
  int index = 0;
  for (const std::string method : {"raymarch", "lut"}) {
    std::vector<std::pair<double, double>> points = Points(rows, method);
    if (points.empty()) continue;
    std::sort(points.begin(), points.end());
    PlotSeries series;
    series.name = method;
    series.points = points;
    series.color = DefaultColor(index++);
    series.connect = false;
    spec.series.push_back(series);
  }
  for (const std::size_t i : ParetoFront(rows)) spec.front.emplace_back(rows[i].frame_ms * 1e-3, RankError(rows[i]));
  spec.x_seconds = true;
  spec.y_reference_lines = {0.01, 0.02, 0.05};
  const std::vector<std::uint8_t> pixels = RenderPlot(spec);
  const EncodedImage image = EncodePng(pixels, spec.width, spec.height);
  if (!image.Ok()) return path + ": " + image.error;
  const presets::WriteResult written = presets::WriteFileAtomically(path, image.bytes);
  return written.Ok() ? std::string() : written.error;
}

// The configurations every stability case runs: the raymarch at its defaults and at high counts.
std::vector<Configuration> StabilityConfigurations() {
  return {{"raymarch", 32, 8, "raymarch 32x8"}, {"raymarch", 128, 32, "raymarch 128x32"}};
}

int RunStability(const ReportOptions& options, const CommandContext& context, gl::HeadlessContext& gl_context) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<StabilityCase> suite = StabilitySuite();
  const std::vector<Configuration> configurations = StabilityConfigurations();
  std::ostringstream csv;
  csv << "case,method,label,frame_ms,probes,rmse_rel,median_rel,p95_rel,max_rel,non_finite_pixels,max_rmse_rel,"
         "limitation_rmse_rel,status\n";
  csv.precision(9);
  std::ostringstream table;
  std::vector<std::string> failures;
  int done = 0;
  render::SkyRenderer renderer;
  for (const StabilityCase& stability_case : suite) {
    std::string reference_text;
    const std::vector<Probe> probes = MakeProbes(stability_case.scene, options, false, renderer, context, &reference_text);
    std::vector<glm::dvec3> expected;
    for (const Probe& probe : probes) expected.push_back(probe.reference);
    for (const Configuration& configuration : configurations) {
      const ReportRow row = Measure(renderer, stability_case.scene, configuration, probes, expected, options);
      const std::string status =
          StabilityStatus(stability_case, row.error.rmse, row.non_finite_pixels + row.error.non_finite);
      const bool ok = status == "ok";
      csv << stability_case.name << ',' << row.method << ",\"" << row.label << "\"," << row.frame_ms << ','
          << row.error.probes << ',' << row.error.rmse << ',' << row.error.median << ',' << row.error.p95 << ','
          << row.error.max << ',' << row.non_finite_pixels << ',' << stability_case.max_rmse << ','
          << stability_case.limitation_rmse << ',' << status << '\n';
      std::ostringstream line;
      line << std::setprecision(3) << "| " << stability_case.name << " | " << row.label << " | " << std::fixed
           << std::setprecision(2) << row.frame_ms << " | " << row.non_finite_pixels << " | " << std::setprecision(3)
           << 100.0 * row.error.rmse << " % | " << 100.0 * row.error.p95 << " % | " << 100.0 * row.error.max
           << " % | " << 100.0 * stability_case.max_rmse << " % | " << status << " |";
      table << line.str() << "\n";
      if (!ok) failures.push_back(line.str());
      ++done;
      context.out << "[" << done << "/" << suite.size() * configurations.size() << "] " << stability_case.name << ", "
                  << row.label << ": " << status << ", RMSE " << std::setprecision(3) << 100.0 * row.error.rmse
                  << " % (elapsed " << Seconds(start) << ")" << std::endl;
    }
  }
  std::ostringstream md;
  md << "# Stability study\n\n- skyeditor " << SKY_VERSION << ", " << UtcNow() << "; GL_RENDERER: `" << gl_context.renderer()
     << "`\n- Image: " << options.width << "x" << options.height << " perspective, " << options.frames
     << " timed frames per configuration; probes: a " << kProbeColumns << "x" << kProbeRows
     << " grid of pixel centres, none within 5 degrees of the sun\n"
     << "- Reference: the deterministic single-scattering integrator plus the renderer's ground and terrain "
        "model; the relative error's denominator is at least 1e-6 x |irradiance|\n"
     << "- Status: ok (RMSE within the usual 5 %), limitation (above it, within a documented limitation's bound, "
        "docs/limitations.md), failed (above both, or a non-finite pixel); bounds in app/stability_suite.cpp\n\n"
     << "| case | configuration | frame ms | non-finite pixels | RMSE | p95 | max | usual bound | status |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n"
     << table.str() << "\n## Cases\n\n";
  for (const StabilityCase& stability_case : suite) md << "- `" << stability_case.name << "`: " << stability_case.description << "\n";
  md << "\n## Above the usual level (limitations: docs/limitations.md)\n\n";
  if (failures.empty()) md << "None.\n";
  for (const std::string& line : failures) md << line << "\n";
  const std::filesystem::path dir(options.output);
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"stability.csv", csv.str()}, {"stability.md", md.str()}}) {
    const presets::WriteResult written = presets::WriteFileAtomically(dir / name, text);
    if (!written.Ok()) {
      context.err << "skyeditor report: " << written.error << "\n";
      return kExitFailure;
    }
  }
  context.out << "wrote " << (dir / "stability.csv").string() << ", " << (dir / "stability.md").string() << " ("
              << failures.size() << " of " << done << " runs above the usual level, " << Seconds(start) << ")\n";
  return kExitOk;
}

int Run(const ReportOptions& options, const CommandContext& context) {
  const auto fail = [&](const std::string& message) {
    context.err << "skyeditor report: " << message << "\n";
    return kExitFailure;
  };
  const bool multiple_scattering = options.multiple_scattering == "on";
  if (options.stability) {
    if (!options.preset.empty()) {
      context.err << "skyeditor report: --stability runs its own suite; give no PRESET\n";
      return kExitUsage;
    }
    std::error_code error;
    std::filesystem::create_directories(options.output, error);
    if (error || !std::filesystem::is_directory(options.output)) {
      return fail(options.output + ": cannot create the output folder" + (error ? ": " + error.message() : ""));
    }
    std::optional<gl::HeadlessContext> gl_context;
    if (!MakeContext("report", context, &gl_context)) return kExitFailure;
    try {
      return RunStability(options, context, *gl_context);
    } catch (const std::exception& exception) {
      return fail(std::string("failed: ") + exception.what());
    }
  }
  if (options.preset.empty()) {
    context.err << "skyeditor report: a PRESET is required (or --stability)\n";
    return kExitUsage;
  }
  int exit_code = kExitOk;
  std::optional<core::Scene> loaded = LoadScene("report", options.preset, options, context, &exit_code);
  if (!loaded) return exit_code;
  core::Scene scene = *loaded;
  scene.render.multiple_scattering = multiple_scattering;

  std::error_code error;
  std::filesystem::create_directories(options.output, error);
  if (error || !std::filesystem::is_directory(options.output)) {
    return fail(options.output + ": cannot create the output folder" + (error ? ": " + error.message() : ""));
  }
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("report", context, &gl_context)) return kExitFailure;

  const auto start = std::chrono::steady_clock::now();
  const std::vector<Configuration> configurations = Configurations(options);
  std::vector<ReportRow> rows;
  ReportContext report;
  try {
    render::SkyRenderer renderer;
    const std::vector<Probe> probes = MakeProbes(scene, options, multiple_scattering, renderer, context, &report.reference);
    if (probes.empty()) return fail("no probe direction left (all within 5 degrees of the sun?)");
    std::vector<glm::dvec3> expected;
    for (const Probe& probe : probes) expected.push_back(probe.reference);
    for (std::size_t k = 0; k < configurations.size(); ++k) {
      const ReportRow row = Measure(renderer, scene, configurations[k], probes, expected, options);
      rows.push_back(row);
      context.out << "[" << k + 1 << "/" << configurations.size() << "] " << row.label << ": " << std::fixed
                  << std::setprecision(2) << row.frame_ms << " ms, RMSE " << std::setprecision(3)
                  << 100.0 * row.error.rmse << " % (elapsed " << Seconds(start) << ")" << std::endl;
    }
    report.probes = std::to_string(probes.size()) + " pixel centres of a " + std::to_string(kProbeColumns) + "x" +
                    std::to_string(kProbeRows) + " grid over the image, none within " +
                    std::to_string(static_cast<int>(kSunExclusionDeg)) + " degrees of the sun" +
                    (multiple_scattering ? ", none on the terrain" : " (sky, ground and terrain)");
  } catch (const std::exception& exception) {
    return fail(std::string("failed: ") + exception.what());
  }

  report.preset = options.preset;
  report.gl_renderer = gl_context->renderer();
  report.machine = std::to_string(std::thread::hardware_concurrency()) + " CPU threads";
  report.date = UtcNow();
  report.version = SKY_VERSION;
  report.width = options.width;
  report.height = options.height;
  report.frames = options.frames;
  report.multiple_scattering = multiple_scattering;
  const std::filesystem::path dir(options.output);
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"report.csv", ReportCsv(rows)},
                                   {"report.md", ReportMarkdown(report, rows)}}) {
    const presets::WriteResult written = presets::WriteFileAtomically(dir / name, text);
    if (!written.Ok()) return fail(written.error);
  }
  const std::string plot_error =
      WritePlot((dir / "error_vs_time.png").string(), rows,
                options.preset + ", " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                    (multiple_scattering ? ", multiple scattering" : ", single scattering"));
  if (!plot_error.empty()) return fail(plot_error);
  context.out << "wrote " << (dir / "report.csv").string() << ", " << (dir / "report.md").string() << ", "
              << (dir / "error_vs_time.png").string() << " (" << rows.size() << " configurations, "
              << Seconds(start) << ")\n";
  return kExitOk;
}

}  // namespace

Command RegisterReportCommand(CLI::App& root) {
  auto options = std::make_shared<ReportOptions>();
  options->width = 320;
  options->height = 180;
  CLI::App* command =
      root.add_subcommand("report", "Sweep methods and sample counts: GPU time and error against the CPU reference");
  command->add_option("preset", options->preset, "Preset file, or builtin:NAME (not with --stability)")
      ->type_name("PRESET");
  command->add_flag("--stability", options->stability,
                    "Run the stability suite of stiff and extreme scenes instead (stability.csv, stability.md)");
  command->add_option("-o,--output", options->output, "Output folder for report.csv, report.md, error_vs_time.png")
      ->type_name("DIR")
      ->required();
  command->add_option("--width", options->width, "Image width (default 320)")->check(CLI::Range(16, 8192));
  command->add_option("--height", options->height, "Image height (default 180)")->check(CLI::Range(16, 8192));
  command->add_option("--frames", options->frames, "Timed frames per configuration (default 5)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--multiple-scattering", options->multiple_scattering,
                      "off: single scattering against the deterministic integrator; on: multiple scattering against "
                      "the path tracer")
      ->check(CLI::IsMember({"on", "off"}));
  command->add_option("--view-samples", options->view_samples, "View sample counts to sweep (default 4,8,...,256)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1024));
  command->add_option("--light-samples", options->light_samples, "Light sample counts to sweep (default 0,4,...,64)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1024));
  command->add_option("--paths", options->paths, "Path tracer paths per probe and channel (default 4096)")
      ->check(CLI::Range(16L, 100000000L));
  command->add_option("--set", options->overrides, "Override a preset field: /json/pointer=value (repeatable)")
      ->type_name("POINTER=VALUE");
  command->footer("Exit codes: 0 written, 1 the preset, the GL context or a write failed, 2 bad command line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
