// manipulator-cli: the design core from the command line. Each verb group lives in its own
// file (cli_model.cpp, cli_analysis.cpp, cli_design.cpp, cli_urdf.cpp, cli_symbolic.cpp) and
// every verb runs as its subcommand's callback (cli_common.hpp: verb()).
//
//   manipulator-cli fk       PROJECT [--robot NAME|INDEX] [--q LIST] [--deg] [--json]
//   manipulator-cli jacobian PROJECT ...
//   manipulator-cli dynamics PROJECT ... [--qd LIST] [--qdd LIST] [--wrench fx,fy,fz,nx,ny,nz]
//   manipulator-cli indices  PROJECT ... [--rows position|pose|x,y,z,...] [--length L|auto]
//   manipulator-cli analyze  PROJECT [--robot ...] [--format text|csv|md|tex] [--choose ...]
//   manipulator-cli compare  PROJECT [--robots a,b] [--format text|csv|md|tex] [--json] [-o FILE]
//   manipulator-cli design   PROJECT [--robot ...] [--algorithm ...] -o RESULT.json [--resume]
//   manipulator-cli workspace PROJECT [--robot ...] [--samples N] [--rows ...] [--region ...]
//                            [--seed S] [--threads T] [--json] [-o CLOUD.csv|.vtp [--force]]
//   manipulator-cli trajectory PROJECT [--robot ...] [--dt S] [--segments ...] [--json] [-o CSV]
//   manipulator-cli size     PROJECT [--robot ...] [--catalogue FILE] [--margin 0.2] [--check]
//                            [--criterion mass|price|rating] [--json] [-o PROJECT [--force]]
//   manipulator-cli symbolic PROJECT --robot NAME --what fk|jacobian|mass|gravity|tau
//                            --format latex|c|text [--symbolic-constants] [-o FILE [--force]]
//   manipulator-cli campaign plan|run|job|slurm|status|merge|verify ... (docs/campaigns.md)
//   manipulator-cli export-urdf PROJECT [--robot ...] -o ROBOT.urdf [--force]
//   manipulator-cli import-urdf ROBOT.urdf -o PROJECT.json [--force]
//
// docs/cli.md describes every verb and option.

#include "cli_common.hpp"
#ifdef MS_HAVE_SYMBOLIC
#include "cli_symbolic.hpp"
#endif
#ifdef MS_HAVE_URDF
#include "cli_urdf.hpp"
#endif

int main(int argc, char** argv) {
  using namespace ms::cli;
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
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  return 0;
}
