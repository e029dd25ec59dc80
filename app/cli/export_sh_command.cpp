// `skyeditor export-sh PRESET`: renders the preset's environment map (equirect, linear radiance, no sun
// disk) headless and prints its order-2 spherical-harmonic radiance and irradiance
// (app/io/spherical_harmonics.h) as JSON, on stdout or atomically into a file.
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "app/io/sh_export.h"
#include "presets/atomic_file.h"
#include "renderer/gl/headless_context.h"
#include "renderer/sky_renderer.h"

namespace sky::app {
namespace {

struct ExportShOptions : SceneOptions {
  std::string preset;
  std::string output;  // empty: stdout
  int map_width = 256;
};

int Run(const ExportShOptions& options, const CommandContext& context) {
  const auto fail = [&](const std::string& message) {
    context.err << "skyeditor export-sh: " << message << "\n";
    return kExitFailure;
  };
  int exit_code = kExitOk;
  const std::optional<core::Scene> scene =
      LoadScene("export-sh", options.preset, options, context, &exit_code);
  if (!scene) return exit_code;
  std::optional<gl::HeadlessContext> gl_context;
  if (!MakeContext("export-sh", context, &gl_context)) return kExitFailure;
  std::string json;
  try {
    render::SkyRenderer renderer;
    const ShRgb radiance = RenderShRadiance(renderer, *scene, options.map_width);
    json = ShIrradianceJson(options.preset, radiance, options.map_width, std::max(1, options.map_width / 2));
  } catch (const std::exception& error) {
    return fail(std::string("rendering failed: ") + error.what());
  }
  if (options.output.empty()) {
    context.out << json;
    return kExitOk;
  }
  const presets::WriteResult written = presets::WriteFileAtomically(options.output, json);
  if (!written.Ok()) return fail(written.error);
  context.out << "wrote " << options.output << " (order-2 SH irradiance, JSON)\n";
  return kExitOk;
}

}  // namespace

Command RegisterExportShCommand(CLI::App& root) {
  auto options = std::make_shared<ExportShOptions>();
  CLI::App* command = root.add_subcommand(
      "export-sh", "Print the order-2 spherical-harmonic irradiance of a preset's environment map as JSON");
  command->add_option("preset", options->preset, "Preset file, or builtin:NAME")
      ->type_name("PRESET")
      ->required();
  command->add_option("-o,--output", options->output, "Write the JSON to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  command->add_option("--map-width", options->map_width, "Width of the equirect map projected (height W/2)")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  command
      ->add_option(
          "--set", options->overrides,
          "Override a preset field: /json/pointer=value (JSON, or a bare word as a string); repeatable")
      ->type_name("POINTER=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  command->footer("Exit codes: 0 printed or written, 1 the render or the write failed, 2 bad command line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
