#pragma once
// manipulator-cli symbolic: symbolic models (GiNaC) exported as LaTeX, C or text.

namespace CLI {
class App;
}

namespace ms::cli {

/// Registers `symbolic PROJECT --robot NAME --what fk|jacobian|mass|gravity|tau
/// --format latex|c|text [--symbolic-constants] [--function NAME] [-o FILE [--force]]` on `app`.
/// The subcommand runs from its own callback during app.parse(): it prints errors as the other
/// verbs do ("manipulator-cli: error: ...") and ends the parse with CLI::Success or
/// CLI::RuntimeError(1), which main() turns into the exit status through app.exit().
void addSymbolicCommand(CLI::App& app);

} // namespace ms::cli
