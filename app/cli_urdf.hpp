#pragma once
// The URDF verbs of manipulator-cli:
//
//   manipulator-cli export-urdf PROJECT [--robot NAME|INDEX] -o ROBOT.urdf [--force]
//   manipulator-cli import-urdf ROBOT.urdf -o PROJECT.json [--force]

#include <CLI/CLI.hpp>

namespace ms::cli {

/// Adds the subcommands `export-urdf` and `import-urdf` to `app`. Their callbacks run while
/// app.parse() runs: a verb's error (std::exception, as the other verbs throw) is printed as
/// "manipulator-cli: error: ..." and leaves app.parse() as CLI::RuntimeError (exit status 1);
/// success leaves it as CLI::Success (exit status 0), so main's `catch (CLI::ParseError&)` with
/// app.exit() ends the program either way.
void addUrdfCommands(CLI::App& app);

} // namespace ms::cli
