// `skyeditor presets`: lists the built-in presets (name and description); --print NAME writes one
// as JSON, a starting point for a new preset file.
#include <algorithm>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "presets/builtin_presets.h"

namespace sky::app {

Command RegisterPresetsCommand(CLI::App& root) {
  auto print = std::make_shared<std::string>();
  CLI::App* command = root.add_subcommand("presets", "List the built-in presets (load one as builtin:NAME)");
  CLI::Option* print_option =
      command->add_option("--print", *print, "Print the JSON of the built-in preset NAME")->type_name("NAME");

  return {command, [print, print_option](const CommandContext& context) {
            if (print_option->count() > 0) {  // also --print "": no preset has an empty name
              const std::optional<std::string_view> text = presets::BuiltinPresetText(*print);
              if (!text) {
                context.err << "skyeditor presets: no built-in preset named \"" << *print
                            << "\"; 'skyeditor presets' lists them\n";
                return static_cast<int>(kExitFailure);
              }
              context.out << *text;
              return static_cast<int>(kExitOk);
            }
            const std::vector<presets::BuiltinPresetInfo> list = presets::ListBuiltinPresets();
            std::size_t width = 0;
            for (const auto& info : list) width = std::max(width, info.name.size());
            for (const auto& info : list) {
              context.out << info.name << std::string(width - info.name.size() + 2, ' ') << info.description
                          << "\n";
            }
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace sky::app
