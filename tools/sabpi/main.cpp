// SPDX-License-Identifier: MIT
// The sabpi command-line tool. Subcommands register themselves from their own files in this
// folder (command_registry.hpp); this file only hands the arguments to the registry.
#include <iostream>

#include "atomic_file.hpp"
#include "command_registry.hpp"

#ifndef SABPI_VERSION
#error "SABPI_VERSION must come from the build (tools/CMakeLists.txt)"
#endif

int main(int argc, char** argv) {
  sabpi::cli::install_signal_handlers();
  return sabpi::cli::registry().run(argc, argv, SABPI_VERSION, std::cout, std::cerr);
}
