// `skyeditor test PRESET... --baseline DIR`: renders each preset headless and compares its linear radiance
// with the approved image DIR/NAME.exr (app/analysis/image_compare.h), or with --update approves the new
// renders; per-preset tolerances from DIR/NAME.tolerance.json; JUnit XML for CI; diff images beside failures.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/analysis/image_compare.h"
#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "app/io/image_io.h"
#include "presets/atomic_file.h"
#include "presets/builtin_presets.h"
#include "renderer/gl/headless_context.h"
#include "renderer/sky_renderer.h"

namespace sky::app {
namespace {

namespace fs = std::filesystem;

struct TestOptions : SceneOptions {
  std::vector<std::string> presets;
  std::string baseline_dir;
  std::string diff_dir;  // empty: the baseline folder
  std::string junit;
  bool update = false;
  CompareTolerance tolerance;
};

struct CaseResult {
  std::string name;    // the baseline's stem
  std::string preset;  // as given
  bool passed = false;
  std::string kind;     // "", "updated", "mismatch", "missing-baseline", "error"
  std::string summary;  // one line: the statistics, or what went wrong
  std::string detail;   // the failure message's body in JUnit
  double seconds = 0.0;
};

// The baseline's stem for a preset: builtin:NAME -> builtin-NAME, a file -> its stem.
std::string BaselineName(const std::string& preset) {
  if (preset.starts_with(presets::kBuiltinPrefix)) {
    return "builtin-" + preset.substr(presets::kBuiltinPrefix.size());
  }
  return fs::path(preset).stem().string();
}

std::optional<std::string> ReadFile(const fs::path& path, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = path.string() + ": " + presets::ErrnoText(errno);
    return std::nullopt;
  }
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

// Overrides `tolerance` with the keys of the sidecar at `path`, if it exists. Returns an error naming the
// file and the key, empty when fine.
std::string ApplySidecar(const fs::path& path, CompareTolerance* tolerance) {
  std::error_code ignored;
  if (!fs::exists(path, ignored)) return {};
  std::string error;
  const std::optional<std::string> text = ReadFile(path, &error);
  if (!text) return error;
  const nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return path.string() + ": expected a JSON object";
  const std::map<std::string, double CompareTolerance::*> fields = {
      {"floor", &CompareTolerance::floor},
      {"pixel_threshold", &CompareTolerance::pixel_threshold},
      {"max_failing_fraction", &CompareTolerance::max_failing_fraction},
      {"max_median", &CompareTolerance::max_median},
      {"max_p99", &CompareTolerance::max_p99},
      {"max_error", &CompareTolerance::max_error},
      {"max_mean", &CompareTolerance::max_mean},
  };
  for (const auto& [key, value] : json.items()) {
    const auto field = fields.find(key);
    if (field == fields.end()) {
      return path.string() + ": /" + key +
             ": unknown key (floor, pixel_threshold, max_failing_fraction, max_median, max_p99, max_error, "
             "max_mean)";
    }
    if (!value.is_number() || value.get<double>() < 0.0) {
      return path.string() + ": /" + key + ": must be a number >= 0, got " + value.dump();
    }
    tolerance->*(field->second) = value.get<double>();
  }
  if (!(tolerance->floor > 0.0)) return path.string() + ": /floor: must be > 0";
  return {};
}

std::string XmlEscape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string Seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

// JUnit XML as Jenkins, GitLab and GitHub's test reporters read it: one testsuite, one testcase per preset,
// a <failure> with the statistics when it failed.
std::string JunitXml(const std::vector<CaseResult>& results) {
  int failures = 0;
  double total = 0.0;
  for (const CaseResult& result : results) {
    failures += result.passed ? 0 : 1;
    total += result.seconds;
  }
  std::ostringstream xml;
  const std::string counts = "tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"0\" skipped=\"0\" time=\"" +
                             Seconds(total) + "\"";
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml << "<testsuites name=\"skyeditor test\" " << counts << ">\n";
  xml << "  <testsuite name=\"skyeditor test\" " << counts << ">\n";
  for (const CaseResult& result : results) {
    xml << "    <testcase classname=\"skyeditor.test\" name=\"" << XmlEscape(result.name) << "\" file=\""
        << XmlEscape(result.preset) << "\" time=\"" << Seconds(result.seconds) << "\"";
    if (result.passed) {
      xml << ">\n      <system-out>" << XmlEscape(result.summary) << "</system-out>\n    </testcase>\n";
    } else {
      xml << ">\n      <failure type=\"" << result.kind << "\" message=\"" << XmlEscape(result.summary)
          << "\">" << XmlEscape(result.detail) << "</failure>\n    </testcase>\n";
    }
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

// Writes `bytes` atomically; appends an error to `errors`.
void Write(const fs::path& path, const EncodedImage& image, std::vector<std::string>* errors) {
  if (!image.Ok()) {
    errors->push_back(path.string() + ": " + image.error);
    return;
  }
  const presets::WriteResult written = presets::WriteFileAtomically(path, image.bytes);
  if (!written.Ok()) errors->push_back(written.error);
}

CaseResult RunCase(const TestOptions& options, const std::string& preset, const core::Scene& scene,
                   render::SkyRenderer& renderer) {
  CaseResult result;
  result.preset = preset;
  result.name = BaselineName(preset);
  const fs::path baseline_dir(options.baseline_dir);
  const fs::path baseline = baseline_dir / (result.name + ".exr");
  const auto fail = [&](const std::string& kind, const std::string& summary, const std::string& detail) {
    result.kind = kind;
    result.summary = summary;
    result.detail = detail.empty() ? summary : detail;
    return result;
  };

  renderer.Render(scene, options.width, options.height, ProjectionOf(options));
  const std::vector<float> actual = renderer.ReadLinearRgba();

  if (options.update) {
    std::error_code error;
    fs::create_directories(baseline_dir, error);
    std::vector<std::string> errors;
    Write(baseline, EncodeExr(actual, options.width, options.height), &errors);
    if (!errors.empty()) return fail("error", errors.front(), "");
    result.passed = true;
    result.kind = "updated";
    result.summary = "wrote " + baseline.string();
    return result;
  }

  CompareTolerance tolerance = options.tolerance;
  const std::string sidecar_error =
      ApplySidecar(baseline_dir / (result.name + ".tolerance.json"), &tolerance);
  if (!sidecar_error.empty()) return fail("error", sidecar_error, "");

  std::error_code ignored;
  if (!fs::exists(baseline, ignored)) {
    return fail("missing-baseline", "no baseline " + baseline.string() + " (run with --update to create it)",
                "");
  }
  std::string read_error;
  const std::optional<std::string> bytes = ReadFile(baseline, &read_error);
  if (!bytes) return fail("error", read_error, "");
  const DecodedImage approved = DecodeExr(*bytes);
  if (!approved.Ok()) return fail("error", baseline.string() + ": " + approved.error, "");
  if (approved.width != options.width || approved.height != options.height) {
    return fail("mismatch",
                "rendered " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                    ", but " + baseline.string() + " is " + std::to_string(approved.width) + "x" +
                    std::to_string(approved.height),
                "");
  }

  const CompareStats stats = CompareImages(actual, approved.rgba, options.width, options.height,
                                           tolerance.floor, tolerance.pixel_threshold);
  const std::vector<std::string> exceeded = ExceededLimits(stats, tolerance);
  if (exceeded.empty()) {
    result.passed = true;
    result.summary = FormatStats(stats);
    return result;
  }

  std::string limits;
  for (const std::string& limit : exceeded) limits += (limits.empty() ? "" : ", ") + limit;
  const fs::path diff_dir = options.diff_dir.empty() ? baseline_dir : fs::path(options.diff_dir);
  std::error_code error;
  fs::create_directories(diff_dir, error);
  std::vector<std::string> errors;
  const fs::path actual_exr = diff_dir / (result.name + ".actual.exr");
  const fs::path actual_png = diff_dir / (result.name + ".actual.png");
  const fs::path diff_png = diff_dir / (result.name + ".diff.png");
  Write(actual_exr, EncodeExr(actual, options.width, options.height), &errors);
  Write(actual_png, EncodePng(renderer.ReadDisplayRgba8(), options.width, options.height), &errors);
  Write(diff_png,
        EncodePng(FalseColourDiff(actual, approved.rgba, options.width, options.height, tolerance.floor,
                                  tolerance.pixel_threshold),
                  options.width, options.height),
        &errors);
  std::string wrote = "wrote " + actual_exr.string() + ", " + actual_png.string() + ", " + diff_png.string();
  for (const std::string& message : errors) wrote += "; " + message;
  return fail("mismatch", limits + "; " + FormatStats(stats) + "; " + wrote,
              "exceeded: " + limits + "\nstatistics: " + FormatStats(stats) +
                  "\nbaseline: " + baseline.string() + "\n" + wrote);
}

int Run(const TestOptions& options, const CommandContext& context) {
  const auto usage = [&](const std::string& message) {
    context.err << "skyeditor test: " << message << "\n";
    return kExitUsage;
  };
  if (!(options.tolerance.floor > 0.0)) return usage("--floor must be > 0");
  std::map<std::string, std::string> names;
  for (const std::string& preset : options.presets) {
    const std::string name = BaselineName(preset);
    if (name.empty()) return usage(preset + ": no file name to name its baseline after");
    const auto [it, inserted] = names.emplace(name, preset);
    if (!inserted) return usage(it->second + " and " + preset + " would share the baseline " + name + ".exr");
  }

  // Every preset loads first: a malformed --set is a bad command line (2) before anything renders.
  std::vector<std::optional<core::Scene>> scenes;
  for (const std::string& preset : options.presets) {
    int exit_code = kExitOk;
    scenes.push_back(LoadScene("test", preset, options, context, &exit_code));
    if (exit_code == kExitUsage) return kExitUsage;
  }

  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("test", context, &gl_context)) return kExitFailure;
  render::SkyRenderer renderer;
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < options.presets.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    CaseResult result;
    if (!scenes[i]) {
      result.preset = options.presets[i];
      result.name = BaselineName(options.presets[i]);
      result.kind = "error";
      result.summary = options.presets[i] + ": invalid preset (errors above)";
      result.detail = result.summary;
    } else {
      try {
        result = RunCase(options, options.presets[i], *scenes[i], renderer);
      } catch (const std::exception& error) {
        result.preset = options.presets[i];
        result.name = BaselineName(options.presets[i]);
        result.kind = "error";
        result.summary = std::string("rendering failed: ") + error.what();
        result.detail = result.summary;
      }
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    context.out << (result.passed ? (result.kind == "updated" ? "UPDATED " : "PASS ") : "FAIL ")
                << result.name << " (" << result.preset << "): " << result.summary << " ["
                << Seconds(result.seconds) << " s]\n";
    results.push_back(result);
  }

  int failed = 0;
  for (const CaseResult& result : results) failed += result.passed ? 0 : 1;
  int exit_code = failed == 0 ? kExitOk : kExitFailure;
  if (!options.junit.empty()) {
    const presets::WriteResult written = presets::WriteFileAtomically(options.junit, JunitXml(results));
    if (!written.Ok()) {
      context.err << "skyeditor test: " << written.error << "\n";
      exit_code = kExitFailure;
    }
  }
  context.out << results.size() - static_cast<std::size_t>(failed) << " passed, " << failed << " failed\n";
  return exit_code;
}

}  // namespace

Command RegisterTestCommand(CLI::App& root) {
  auto options = std::make_shared<TestOptions>();
  options->width = 256;
  options->height = 144;
  CLI::App* command = root.add_subcommand(
      "test", "Render presets headless and compare them with approved images (render tests for CI)");
  command->add_option("presets", options->presets, "Preset files, or builtin:NAME")
      ->type_name("PRESET")
      ->required();
  command->add_option("--baseline", options->baseline_dir, "Folder of the approved images NAME.exr")
      ->type_name("DIR")
      ->required();
  command->add_flag("--update", options->update, "Write (replace) the approved images instead of comparing");
  command->add_option("--junit", options->junit, "Also write the results as JUnit XML")->type_name("FILE");
  command
      ->add_option("--diff-dir", options->diff_dir,
                   "Where a failure's images go (default: the baseline folder)")
      ->type_name("DIR");
  AddSceneOptions(command, options.get());
  const auto fraction = [&](const char* name, double* value, const char* help) {
    command->add_option(name, *value, help)->check(CLI::NonNegativeNumber)->capture_default_str();
  };
  CompareTolerance& tolerance = options->tolerance;
  fraction("--floor", &tolerance.floor, "Errors are relative to max(|approved|, FLOOR) (radiance units)");
  fraction("--pixel-threshold", &tolerance.pixel_threshold, "A pixel fails above this relative error");
  fraction("--max-failing", &tolerance.max_failing_fraction, "Largest fraction of failing pixels");
  fraction("--max-median", &tolerance.max_median, "Largest median pixel error");
  fraction("--max-p99", &tolerance.max_p99, "Largest 99th-percentile pixel error");
  fraction("--max-error", &tolerance.max_error, "Largest channel error (default: no limit)");
  fraction("--max-mean", &tolerance.max_mean, "Largest mean channel error (default: no limit)");
  command->footer(
      "Errors are fractions (0.002 = 0.2 %). DIR/NAME.tolerance.json overrides them for one preset "
      "(docs/cli.md). Exit codes: 0 every preset passed, 1 any failed or had no baseline, 2 bad command "
      "line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
