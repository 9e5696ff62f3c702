// manipulator-cli: the design core from the command line. The program is a library (cli_app.hpp:
// ms::cli::run, callable in process); each verb group lives in its own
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

#include "cli_app.hpp"

int main(int argc, char** argv) {
  return ms::cli::run(argc, argv);
}
