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
  // import-urdf
  std::string root, tip;
  bool carryBranches = false;
  std::vector<std::string> branchPositions; // NAME=VALUE
  bool listTree = false;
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
  for (const std::string& note : urdfExportNotes(robot))
    std::cerr << "note: " << note << "\n";
  std::cerr << "wrote " << o.out << " (robot '" << robot.name << "', " << robot.dof()
            << " joints)\n";
}

/// The link tree as an indented list, for --list.
void printTree(const UrdfTree& tree) {
  for (const UrdfTreeLink& l : tree.links) {
    std::cout << std::string(static_cast<std::size_t>(2 * l.depth), ' ') << l.name;
    if (l.parent >= 0)
      std::cout << "  <- " << l.jointType << " '" << l.joint << "'" << (l.mimic ? " (mimic)" : "");
    if (l.hasInertial) std::cout << "  " << l.mass << " kg";
    std::cout << "\n";
  }
}

void importUrdf(const UrdfOptions& o) {
  const std::string xml = readUrdfFile(o.input);
  if (o.listTree) {
    printTree(urdfTree(xml, o.input));
    return;
  }
  refuseToOverwrite(o);
  UrdfImportOptions options;
  options.root = o.root;
  options.tip = o.tip;
  options.carryBranches = o.carryBranches || !o.branchPositions.empty();
  for (const std::string& item : o.branchPositions) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--branch-q: '" + item + "' is not JOINT=VALUE");
    const std::vector<double> v = parseList(item.substr(eq + 1), "--branch-q");
    if (v.size() != 1)
      throw std::invalid_argument("--branch-q: '" + item + "' needs one value after '='");
    options.branchPositions[item.substr(0, eq)] = v.front();
  }
  UrdfImport imported;
  try {
    imported = importUrdf(xml, options, o.input);
  } catch (const UrdfAmbiguousTip& e) {
    throw UrdfError(std::string(e.what()) + "; pass --tip LINK (--list shows the tree)");
  }
  Project project;
  project.robots.push_back(imported.robot);
  const Robot& robot = project.robots.front();
  saveProject(project, o.out, outputMode(o.overwrite));
  for (const std::string& note : imported.notes)
    std::cerr << "note: " << note << "\n";
  std::cerr << "wrote " << o.out << " with robot '" << robot.name << "': " << robot.dof()
            << " joints (" << jointTypes(robot) << "), standard DH, from link '" << imported.root
            << "' to link '" << imported.tip << "'\n";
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
  CLI::Option* out =
      importCmd->add_option("-o,--out", im->out, "project file to write (atomically)");
  importCmd->add_flag("--list", im->listTree,
                      "print the link tree (joint types, masses) and write nothing");
  importCmd->add_option("--root", im->root, "first link of the chain (default: the tree's root)");
  importCmd->add_option("--tip", im->tip,
                        "last link of the chain, the tool frame (default: chosen when the tree "
                        "has one arm; see docs/urdf.md)");
  importCmd->add_flag("--carry-branches", im->carryBranches,
                      "carry moving side branches (fingers) as fixed bodies at their zero "
                      "position instead of leaving them out");
  importCmd->add_option("--branch-q", im->branchPositions,
                        "JOINT=VALUE: a side branch joint's position when carried (implies "
                        "--carry-branches; repeatable)");
  importCmd->add_flag("--force", im->overwrite, "replace the --out file if it exists");
  importCmd->callback(verb([im, out] {
    if (!im->listTree && out->count() == 0)
      throw CLI::RequiredError("--out (-o), unless --list is given,");
    importUrdf(*im);
    return 0;
  }));
}

} // namespace ms::cli
