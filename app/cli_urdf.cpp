// manipulator-cli export-urdf and import-urdf (see cli_urdf.hpp).

#include "cli_urdf.hpp"

#include "cli_common.hpp"

#include "io/project_file.hpp"
#include "urdf/urdf_export.hpp"
#include "urdf/urdf_import.hpp"

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

namespace ms::cli {
namespace {

struct UrdfOptions {
  std::string input;
  std::string robot;
  std::string out;
  bool overwrite = false;
};

void refuseToOverwrite(const UrdfOptions& o) {
  requireOutput(o.out, o.overwrite);
}

std::string jointTypes(const Robot& robot) {
  std::string types;
  for (const Joint& j : robot.joints)
    types += j.isRevolute() ? 'R' : 'P';
  return types;
}

void exportUrdf(const UrdfOptions& o) {
  const Project project = loadProject(o.input);
  if (project.robots.empty()) throw std::invalid_argument(o.input + ": the project has no robots");
  if (o.robot.empty() && project.robots.size() > 1) {
    std::string names;
    for (const Robot& r : project.robots)
      names += (names.empty() ? "" : ", ") + r.name;
    throw std::invalid_argument("the project has " + std::to_string(project.robots.size()) +
                                " robots (" + names + "); choose one with --robot NAME or INDEX");
  }
  const Robot& robot = o.robot.empty() ? project.robots.front() : project.robot(o.robot);
  refuseToOverwrite(o);
  saveUrdf(robot, o.out, outputMode(o.overwrite));
  std::cerr << "wrote " << o.out << " (robot '" << robot.name << "', " << robot.dof()
            << " joints)\n";
}

void importUrdf(const UrdfOptions& o) {
  refuseToOverwrite(o);
  Project project;
  project.robots.push_back(loadUrdf(o.input));
  const Robot& robot = project.robots.front();
  saveProject(project, o.out, outputMode(o.overwrite));
  std::cerr << "wrote " << o.out << " with robot '" << robot.name << "': " << robot.dof()
            << " joints (" << jointTypes(robot) << "), standard DH\n";
}

} // namespace

void addUrdfCommands(CLI::App& app) {
  auto ex = std::make_shared<UrdfOptions>();
  CLI::App* exportCmd =
      app.add_subcommand("export-urdf", "write a robot of a project as URDF (for ROS tools)");
  exportCmd->add_option("project", ex->input, "project file (JSON)")->required();
  exportCmd->add_option("--robot", ex->robot,
                        "robot name or 0-based index (needed when the project has several)");
  exportCmd->add_option("-o,--out", ex->out, "URDF file to write (atomically)")->required();
  exportCmd->add_flag("--force", ex->overwrite, "replace the --out file if it exists");
  exportCmd->callback(verb([ex] {
    exportUrdf(*ex);
    return 0;
  }));

  auto im = std::make_shared<UrdfOptions>();
  CLI::App* importCmd = app.add_subcommand(
      "import-urdf", "convert a URDF serial chain to a project with that robot (standard DH)");
  importCmd->add_option("urdf", im->input, "URDF file")->required();
  importCmd->add_option("-o,--out", im->out, "project file to write (atomically)")->required();
  importCmd->add_flag("--force", im->overwrite, "replace the --out file if it exists");
  importCmd->callback(verb([im] {
    importUrdf(*im);
    return 0;
  }));
}

} // namespace ms::cli
