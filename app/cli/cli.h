// The skyeditor command line: parses arguments with CLI11, runs the chosen subcommand and maps
// every outcome to an exit code (app/command.h). Without a subcommand it prints the help.
#pragma once

#include <ostream>

namespace sky::app {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace sky::app
