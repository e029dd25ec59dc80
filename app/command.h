// A skyeditor subcommand: each lives in its own file, registers its options on the root CLI11 app
// and returns the action that runs when the command line chose it. New commands add one line to cli.cpp.
#pragma once

#include <functional>
#include <ostream>

#include <CLI/CLI.hpp>

namespace sky::app {

enum ExitCode : int {
  kExitOk = 0,       // success, help, --version
  kExitFailure = 1,  // the command ran and failed (an invalid preset, a missing file)
  kExitUsage = 2,    // bad command line: unknown option or command, missing argument
};

struct CommandContext {
  std::ostream& out;  // results
  std::ostream& err;  // failures that are not results
};

struct Command {
  CLI::App* app;                                  // the subcommand, owned by the root app
  std::function<int(const CommandContext&)> run;  // returns the exit code
};

Command RegisterValidateCommand(CLI::App& root);
Command RegisterPresetsCommand(CLI::App& root);
Command RegisterRenderCommand(CLI::App& root);
Command RegisterBenchCommand(CLI::App& root);
Command RegisterReportCommand(CLI::App& root);
Command RegisterTestCommand(CLI::App& root);
Command RegisterExportShCommand(CLI::App& root);
Command RegisterExportCommand(CLI::App& root);

}  // namespace sky::app
