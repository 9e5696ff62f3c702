#include "cli_app.hpp"

#include "cli_common.hpp"

#include <iostream>
#ifdef MS_HAVE_SYMBOLIC
#include "cli_symbolic.hpp"
#endif
#ifdef MS_HAVE_URDF
#include "cli_urdf.hpp"
#endif

namespace ms::cli {

int run(int argc, const char* const* argv) {
  CLI::App app{"manipulator-cli: kinematics, dynamics, performance indices and design of the "
               "robots in a Manipulator Studio project"};
  app.set_version_flag("--version", "manipulator-cli " MS_VERSION);
  app.require_subcommand(1);
  Options o;
  addModelCommands(app, o);
  addAnalysisCommands(app, o);
  addDesignCommand(app, o);
  addWorkspaceCommand(app, o);
  addTrajectoryCommand(app, o);
  addSizeCommand(app, o);
  addCampaignCommands(app);
#ifdef MS_HAVE_SYMBOLIC
  addSymbolicCommand(app);
#endif
#ifdef MS_HAVE_URDF
  addUrdfCommands(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // How every verb ends (verb() in cli_common.hpp): success, or its exit status.
    if (e.get_name() == "RuntimeError") return e.get_exit_code();
    // Help and version exit 0; any other command-line error is reported and exits 2.
    const int status = app.exit(e, std::cout, std::cerr);
    return status == 0 ? 0 : 2;
  }
  return 0;
}

int run(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"manipulator-cli"};
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  argv.push_back(nullptr);
  return run(static_cast<int>(args.size() + 1), argv.data());
}

} // namespace ms::cli
