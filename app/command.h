// What every mode of skyeditor shares, the subcommands (app/cli/) and the editor (app/editor/): the exit
// codes and the streams a mode prints on. No CLI11 here, so the editor does not depend on the command line.
#pragma once

#include <ostream>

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

}  // namespace sky::app
