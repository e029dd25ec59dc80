// A skyeditor subcommand: each lives in its own file, registers its options on the root CLI11 app
// and returns the action that runs when the command line chose it. New commands add one line to
// app/cli/cli.cpp.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "app/command.h"

namespace sky::app {

// A check for integer options: decimal digits only, an optional leading '-' (CLI11 alone reads 0x40
// as 64 and 0b11 as 3). Put it before a CLI::Range check.
inline CLI::Validator DecimalInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::size_t digits = !text.empty() && text[0] == '-' ? 1 : 0;
        if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos) {
          return "expected a decimal integer, got \"" + text + "\"";
        }
        return {};
      },
      "INT");
}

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
