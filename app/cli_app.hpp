#pragma once
/// \file
/// manipulator-cli as a library: the whole program, option parsing and every verb, callable in
/// process. The program's main() is run(argc, argv); tests call run({"design", ...}) and read
/// what it writes to std::cout and std::cerr, without spawning a process. Verbs that must be
/// their own process to be tested (exit status on signals, a campaign job's lock and log, which
/// redirect the process's file descriptors) keep their spawning tests.

#include <string>
#include <vector>

namespace ms::cli {

/// Parses the command line (argv[0] is the program's name) and runs its verb; returns the exit
/// status: 0, 1 for a verb's error (printed as "manipulator-cli: error: ..." on std::cerr), 2
/// for a command-line error, 3 for a verb's own "not all" status (docs/cli.md).
int run(int argc, const char* const* argv);
/// run() with the words after the program's name.
int run(const std::vector<std::string>& args);

} // namespace ms::cli
