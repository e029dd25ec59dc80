// `skyeditor validate FILE...`: loads each preset (a path or builtin:NAME) and prints every
// diagnostic as "FILE: error: /mie/g: ..." and "FILE: ok" for a file without errors.
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "presets/builtin_presets.h"

namespace sky::app {

Command RegisterValidateCommand(CLI::App& root) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* command = root.add_subcommand("validate", "Check preset files and print every problem found");
  command->add_option("files", *files, "Preset files, or builtin:NAME for a built-in preset")
      ->type_name("FILE")
      ->required();
  command->footer(
      "Exit codes: 0 every file is valid (warnings allowed), 1 a file has an error, 2 bad command line.");

  return {command, [files](const CommandContext& context) {
            int code = kExitOk;
            for (const std::string& file : *files) {
              const presets::LoadResult result = presets::LoadPreset(file);
              for (const presets::Diagnostic& diagnostic : result.diagnostics) {
                context.out << file << ": " << presets::SeverityName(diagnostic.severity) << ": "
                            << diagnostic.ToString() << "\n";
              }
              if (result.Ok()) {
                context.out << file << ": ok\n";
              } else {
                code = kExitFailure;
              }
            }
            return code;
          }};
}

}  // namespace sky::app
