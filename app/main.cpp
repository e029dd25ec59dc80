// skyeditor entry point: runs the command line and turns any escaping exception into one line
// on stderr and a non-zero exit code.
#include <exception>
#include <iostream>

#include "app/cli/cli.h"

int main(int argc, char** argv) {
  try {
    return sky::app::RunCli(argc, argv, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "skyeditor: " << error.what() << "\n";
  } catch (...) {
    std::cerr << "skyeditor: unknown error\n";
  }
  return 1;
}
