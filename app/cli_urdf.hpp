#pragma once
// The URDF verbs of manipulator-cli:
//
//   manipulator-cli export-urdf PROJECT [--robot NAME|INDEX] -o ROBOT.urdf [--force]
//   manipulator-cli import-urdf ROBOT.urdf -o PROJECT.json [--force]

#include <CLI/CLI.hpp>

namespace ms::cli {

/// Adds the subcommands `export-urdf` and `import-urdf` to `app` (run as every verb is: see
/// verb() in cli_common.hpp).
void addUrdfCommands(CLI::App& app);

} // namespace ms::cli
