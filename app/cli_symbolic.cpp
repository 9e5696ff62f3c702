#include "cli_symbolic.hpp"

#include "cli_common.hpp"

#include "io/atomic_file.hpp"
#include "io/project_file.hpp"
#include "symbolic/export.hpp"
#include "symbolic/symbolic_model.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace ms::cli {
namespace {

struct SymbolicOptions {
  std::string project;
  std::string robot;
  std::string what;
  std::string format = "text";
  std::string out;
  std::string function;
  bool symbolicConstants = false;
  bool overwrite = false;
  bool timing = false;
};

void runSymbolic(const SymbolicOptions& o) {
  // Check the words before the (possibly long) generation.
  const symbolic::Quantity what = symbolic::quantityFromName(o.what);
  const symbolic::Format format = symbolic::formatFromName(o.format);
  if (!o.function.empty()) symbolic::requireCIdentifier(o.function);
  if (!o.out.empty()) requireOutput(o.out, o.overwrite);
  const Project project = loadProject(o.project);
  const Robot* robot = &chooseRobot(project, o.robot, o.project);
  symbolic::Options options;
  options.symbolicConstants = o.symbolicConstants;
  const symbolic::Model model = symbolic::generate(*robot, what, options);
  const std::string text = symbolic::exportModel(model, format, o.function);
  if (o.timing)
    std::cerr << "generated " << symbolic::quantityName(what) << " of '" << robot->name << "' in "
              << model.seconds << " s (" << model.terms() << " terms)\n";
  if (o.out.empty()) {
    std::cout << text;
  } else {
    writeFileAtomically(o.out, text, outputMode(o.overwrite));
    std::cerr << "wrote " << o.out << '\n';
  }
}

} // namespace

void addSymbolicCommand(CLI::App& app) {
  auto o = std::make_shared<SymbolicOptions>();
  CLI::App* cmd = app.add_subcommand(
      "symbolic", "symbolic model (GiNaC): FK, Jacobian, M, G or Newton-Euler tau as LaTeX, C "
                  "or text");
  cmd->add_option("project", o->project, "project file (JSON)")->required();
  cmd->add_option("--robot", o->robot,
                  "robot name or 0-based index (needed when the project has several)");
  cmd->add_option("--what", o->what, "fk, jacobian, mass, gravity or tau")->required();
  cmd->add_option("--format", o->format, "latex, c or text (default)");
  cmd->add_flag("--symbolic-constants", o->symbolicConstants,
                "keep the non-zero DH constants and link masses as symbols");
  cmd->add_option("--function", o->function, "name of the C function (default ms_ROBOT_WHAT)");
  cmd->add_option("-o,--out", o->out, "write to this file (atomically) instead of stdout");
  cmd->add_flag("--force", o->overwrite, "replace the --out file if it exists");
  cmd->add_flag("--time", o->timing, "print the generation time and size on stderr");
  cmd->callback(verb([o] {
    runSymbolic(*o);
    return 0;
  }));
}

} // namespace ms::cli
