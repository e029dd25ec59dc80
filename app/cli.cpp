// Root of the command line: global options, the list of subcommands, CLI11 errors -> exit codes.
#include "app/cli.h"

#include <vector>

#include "app/command.h"

#ifndef SKY_VERSION
#error "SKY_VERSION must be defined by the build (app/CMakeLists.txt)"
#endif

namespace sky::app {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app("skyeditor: a physically based sky editor.", "skyeditor");
  app.set_version_flag("--version", "skyeditor " SKY_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Run 'skyeditor COMMAND --help' for the options of a command.\n"
      "Exit codes: 0 success, 1 the command failed, 2 bad command line.");

  const std::vector<Command> commands = {
      RegisterValidateCommand(app),
      RegisterPresetsCommand(app),
      RegisterRenderCommand(app),
      RegisterBenchCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version arrive as "errors" with exit code 0; everything else is a usage error.
    const int code = app.exit(error, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }

  const CommandContext context{out, err};
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run(context);
  }
  // No subcommand: the editor will open here; until then, explain what there is.
  out << app.help();
  return kExitOk;
}

}  // namespace sky::app
