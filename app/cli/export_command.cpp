// `skyeditor export PRESET --format unreal|unreal-python`: the preset's atmosphere as Unreal Engine's
// SkyAtmosphere component properties (app/io/unreal_export.h), on stdout or atomically into a file; what does
// not map is listed as warnings on stderr.
#include <memory>
#include <optional>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "app/io/unreal_export.h"
#include "presets/atomic_file.h"

namespace sky::app {
namespace {

struct ExportOptions : SceneOptions {
  std::string preset;
  std::string format;
  std::string output;  // empty: stdout
};

int Run(const ExportOptions& options, const CommandContext& context) {
  int exit_code = kExitOk;
  const std::optional<core::Scene> scene = LoadScene("export", options.preset, options, context, &exit_code);
  if (!scene) return exit_code;
  const UnrealExport exported = ToUnreal(*scene);
  const std::string text = options.format == "unreal-python" ? FormatUnrealPython(exported.component)
                                                             : FormatUnrealT3d(exported.component);
  for (const std::string& warning : exported.warnings)
    context.err << options.preset << ": warning: " << warning << "\n";
  for (const std::string& note : exported.notes) context.err << options.preset << ": note: " << note << "\n";
  if (options.output.empty()) {
    context.out << text;
    return kExitOk;
  }
  const presets::WriteResult written = presets::WriteFileAtomically(options.output, text);
  if (!written.Ok()) {
    context.err << "skyeditor export: " << written.error << "\n";
    return kExitFailure;
  }
  context.out << "wrote " << options.output << " (Unreal Engine SkyAtmosphere, "
              << (options.format == "unreal-python" ? "editor Python script" : "T3D properties") << ")\n";
  return kExitOk;
}

}  // namespace

Command RegisterExportCommand(CLI::App& root) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = root.add_subcommand(
      "export", "Write a preset's atmosphere for an engine (Unreal Engine's SkyAtmosphere)");
  command->add_option("preset", options->preset, "Preset file, or builtin:NAME")
      ->type_name("PRESET")
      ->required();
  command
      ->add_option(
          "--format", options->format,
          "unreal: the component's properties as Unreal's editor copies them (T3D); unreal-python: an "
          "editor script that sets them on the selected SkyAtmosphere")
      ->check(CLI::IsMember({"unreal", "unreal-python"}))
      ->required();
  command->add_option("-o,--output", options->output, "Write to FILE (atomically) instead of stdout")
      ->type_name("FILE");
  command
      ->add_option(
          "--set", options->overrides,
          "Override a preset field: /json/pointer=value (JSON, or a bare word as a string); repeatable")
      ->type_name("POINTER=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  command->footer(
      "Units and what does not map: docs/cli.md. Exit codes: 0 written (warnings on stderr), 1 an invalid "
      "preset or a failed write, 2 bad command line.");
  return {command, [options](const CommandContext& context) { return Run(*options, context); }};
}

}  // namespace sky::app
