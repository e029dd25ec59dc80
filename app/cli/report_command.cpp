// `skyeditor report PRESET -o DIR`: sweeps methods and sample counts, times each configuration and
// measures its error against the CPU reference at fixed probe directions, and writes report.csv,
// report.md and error_vs_time.png into DIR (docs/report.md).
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/analysis/accuracy.h"
#include "app/analysis/report.h"
#include "app/analysis/stability_suite.h"
#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "app/io/image_io.h"
#include "presets/atomic_file.h"
#include "renderer/core/scene_fields.h"
#include "renderer/sky_renderer.h"

#ifndef SKY_VERSION
#error "SKY_VERSION must be defined by the build (app/CMakeLists.txt)"
#endif

namespace sky::app {
namespace {

struct ReportOptions : SceneOptions {
  std::string preset;
  std::string output;
  int frames = 3;
  int warmup = 1;
  std::string multiple_scattering = "off";
  std::vector<int> view_samples = {4, 8, 16, 32, 64, 128, 256};
  std::vector<int> light_samples = {0, 4, 8, 16, 32, 64};
  long paths = 16384;
  bool stability = false;
  bool lut = true;
  std::vector<int> lut_view_samples = {4, 8, 16, 32, 64, 128};
  std::vector<double> lut_scales = {0.25, 0.5, 2.0};
};

// Creates the output folder (and its parents); an error message naming it, empty on success.
std::string MakeOutputFolder(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (!error && std::filesystem::is_directory(path)) return {};
  return path + ": cannot create the output folder" + (error ? ": " + error.message() : "");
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

std::string WritePlot(const std::string& path, const std::vector<ReportRow>& rows, const std::string& title) {
  const PlotImage plot = ErrorTimePlot(rows, title);
  const EncodedImage image = EncodePng(plot.rgba, plot.width, plot.height);
  if (!image.Ok()) return path + ": " + image.error;
  const presets::WriteResult written = presets::WriteFileAtomically(path, image.bytes);
  return written.Ok() ? std::string() : written.error;
}

AccuracyOptions MeasurementOptions(const ReportOptions& options) {
  AccuracyOptions accuracy;
  accuracy.width = options.width;
  accuracy.height = options.height;
  accuracy.frames = options.frames;
  accuracy.warmup = options.warmup;
  accuracy.multiple_scattering = options.multiple_scattering == "on";
  accuracy.paths = options.paths;
  return accuracy;
}

// The configurations every stability case runs: the raymarch at its defaults and at high counts.
std::vector<AccuracyConfiguration> StabilityConfigurations() {
  return {{core::Method::kRaymarch, 32, 8, "raymarch 32x8"},
          {core::Method::kRaymarch, 128, 32, "raymarch 128x32"},
          {core::Method::kLut, 32, 0, "lut 32"}};
}

int RunStability(const ReportOptions& options, const CommandContext& context, gl::HeadlessContext& gl_context) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<StabilityCase> suite = StabilitySuite();
  const std::vector<AccuracyConfiguration> configurations = StabilityConfigurations();
  std::ostringstream csv;
  csv << "case,method,label,frame_ms,probes,rmse_rel,median_rel,p95_rel,max_rel,non_finite_pixels,max_rmse_rel,"
         "limitation_rmse_rel,status\n";
  csv.precision(9);
  std::ostringstream table;
  std::vector<std::string> failures;
  int done = 0;
  render::SkyRenderer renderer;
  AccuracyOptions accuracy = MeasurementOptions(options);
  accuracy.multiple_scattering = false;
  for (const StabilityCase& stability_case : suite) {
    AccuracyMeasurement measurement(stability_case.scene, configurations, accuracy);
    while (!measurement.Done()) measurement.Step(renderer);
    for (const ReportRow& row : measurement.rows()) {
      const std::string status =
          StabilityStatus(stability_case, row.error.rmse, row.non_finite_pixels + row.error.non_finite);
      const bool ok = status == "ok";
      csv << stability_case.name << ',' << core::MethodText(row.method) << ",\"" << row.label << "\","
          << row.frame_ms << ',' << row.error.probes << ',' << row.error.rmse << ',' << row.error.median
          << ',' << row.error.p95 << ',' << row.error.max << ',' << row.non_finite_pixels << ','
          << stability_case.max_rmse << ',' << stability_case.limitation_rmse << ',' << status << '\n';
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
        "docs/limitations.md), failed (above both, or a non-finite pixel); bounds in "
        "app/analysis/stability_suite.cpp\n\n"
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
    if (const std::string error = MakeOutputFolder(options.output); !error.empty()) return fail(error);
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

  if (const std::string error = MakeOutputFolder(options.output); !error.empty()) return fail(error);
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("report", context, &gl_context)) return kExitFailure;

  const auto start = std::chrono::steady_clock::now();
  std::vector<AccuracyConfiguration> configurations = RaymarchSweep(options.view_samples, options.light_samples);
  if (options.lut) {
    const std::vector<AccuracyConfiguration> lut = LutSweep(options.lut_view_samples, options.lut_scales);
    configurations.insert(configurations.end(), lut.begin(), lut.end());
  }
  std::vector<ReportRow> rows;
  ReportContext report;
  try {
    render::SkyRenderer renderer;
    AccuracyMeasurement measurement(scene, configurations, MeasurementOptions(options));
    std::size_t printed = 0;
    bool reference_printed = false;
    while (!measurement.Done()) {
      measurement.Step(renderer);
      if (!reference_printed && measurement.Progress() >= 0.5) {
        context.out << "reference: " << measurement.probe_count() << " probes (elapsed " << Seconds(start) << ")"
                    << std::endl;
        reference_printed = true;
      }
      for (; printed < measurement.rows().size(); ++printed) {
        const ReportRow& row = measurement.rows()[printed];
        context.out << "[" << printed + 1 << "/" << configurations.size() << "] " << row.label << ": " << std::fixed
                    << std::setprecision(2) << row.frame_ms << " ms, RMSE " << std::setprecision(3)
                    << 100.0 * row.error.rmse << " % (elapsed " << Seconds(start) << ")" << std::endl;
      }
    }
    if (measurement.probe_count() == 0) return fail("no probe direction left (all within 5 degrees of the sun?)");
    rows = measurement.rows();
    report.probes = measurement.ProbeDescription();
    report.reference = measurement.ReferenceDescription();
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
  command->add_option("--width", options->width, "Image width (default 320)")->check(DecimalInteger())->check(CLI::Range(16, 8192));
  command->add_option("--height", options->height, "Image height (default 180)")->check(DecimalInteger())->check(CLI::Range(16, 8192));
  command->add_option("--frames", options->frames, "Timed frames per configuration (default 3)")
      ->check(DecimalInteger())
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
  command->add_option("--lut-view-samples", options->lut_view_samples,
                      "The LUT method's sky-view march counts to sweep (default 4,8,...,128)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1024));
  command->add_option("--lut-scales", options->lut_scales,
                      "LUT resolution factors to sweep at the default samples (default 0.25,0.5,2)")
      ->delimiter(',')
      ->check(CLI::Range(0.05, 4.0));
  command->add_flag("!--no-lut", options->lut, "Sweep the raymarch only");
  command->add_option("--paths", options->paths, "Path tracer paths per probe and channel (default 16384: about 1 % noise)")
      ->check(CLI::Range(16L, 100000000L));
  command->add_option("--set", options->overrides, "Override a preset field: /json/pointer=value (repeatable)")
      ->type_name("POINTER=VALUE");
  command->footer("Exit codes: 0 written, 1 the preset, the GL context or a write failed, 2 bad command line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
