// manipulator-cli size: the drives of a robot for the task's timed path (core/drive/sizing.hpp),
// from the bundled catalogue and the user's; or, with --check, the checks of the drives the
// project already gives. Exit status 3 when a joint has no drive that passes, naming the joint
// and the check.

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "cli_path.hpp"

#include "drive/sizing.hpp"
#include "io/drive_catalogue.hpp"
#include "io/drive_export.hpp"

#include <iostream>

namespace ms::cli {
namespace {

using nlohmann::json;

struct SizeCli {
  PathCli path;
  std::vector<std::string> catalogues;
  bool onlyGiven = false;
  double margin = 0.2;
  double dwell = 0.0;
  std::string criterion = "mass";
  std::string keep; ///< 1-based joints whose drive stays
  bool check = false;
};

json utilisationJson(const DriveUtilisation& u) {
  json checks = json::object();
  for (DriveCheck c : kAllDriveChecks) {
    const int i = static_cast<int>(c);
    checks[std::string(driveCheckName(c))] = {{"utilisation", u.utilisation[i]},
                                              {"value", u.value[i]},
                                              {"rating", number(u.rating[i])},
                                              {"time", u.time[i]}};
  }
  return checks;
}

int runSize(const Options& o, const SizeCli& c) {
  if (!o.out.empty()) requireOutput(o.out, o.overwrite);
  Loaded l = load(o);
  requireTask(l, o);
  const Robot& robot = *l.robot;
  Task task = l.project.task;
  task.path = pathOf(task, c.path);
  const auto criterion = sizingCriterionFromName(c.criterion);
  if (!criterion) throw std::invalid_argument("--criterion must be mass, price or rating");
  if (c.check && !robot.hasDrives())
    throw std::invalid_argument("robot '" + robot.name + "' has no drives to check (run size "
                                "without --check to choose them)");

  TrajectoryOptions topt;
  topt.timeStep = c.path.dt;
  topt.maxJointStep = c.path.maxStep;
  const TrajectoryResult plan = planTrajectory(robot, task, topt);
  for (const PathEvent& e : plan.events)
    if (e.kind != PathEvent::Kind::EffortLimit && e.kind != PathEvent::Kind::VelocityLimit)
      throw std::invalid_argument("the path cannot be followed, so there is no motion to size "
                                  "the drives for: t = " + text(e.time, 4) + " s, " +
                                  std::string(pathEventName(e.kind)) + ": " + e.message);

  Robot result = robot;
  DriveReport report;
  SizingResult sizing;
  if (c.check) {
    report = checkDrives(robot, task.path->payload, plan.samples, c.margin, c.dwell);
  } else {
    DriveCatalogue catalogue = c.onlyGiven ? DriveCatalogue{} : bundledDriveCatalogue();
    for (const std::string& file : c.catalogues)
      catalogue = mergeCatalogues(std::move(catalogue), loadDriveCatalogue(file));
    SizingOptions so;
    so.margin = c.margin;
    so.dwell = c.dwell;
    so.criterion = *criterion;
    so.keep.assign(static_cast<std::size_t>(robot.dof()), false);
    for (const std::string& k : splitList(c.keep)) {
      const std::vector<double> v = parseList(k, "--keep");
      const int j = static_cast<int>(v.at(0));
      if (j < 1 || j > robot.dof() || j != v.at(0))
        throw std::invalid_argument("--keep: '" + k + "' is not a joint number 1 to " +
                                    std::to_string(robot.dof()));
      if (!robot.drive(j - 1))
        throw std::invalid_argument("--keep: joint " + k + " has no drive to keep");
      so.keep[static_cast<std::size_t>(j - 1)] = true;
    }
    sizing = sizeDrives(robot, task.path->payload, plan.samples, catalogue, so);
    result = sizing.robot;
    report = sizing.report;
  }
  // Every drive must pass, the kept ones too.
  const bool ok = report.passes() && (c.check || sizing.feasible);
  if (!o.out.empty()) {
    Project out = l.project;
    for (Robot& r : out.robots)
      if (r.name == robot.name) r = result;
    saveProject(out, o.out, outputMode(o.overwrite));
  }

  if (o.asJson) {
    json out = header(result, c.check ? "size --check" : "size");
    out["feasible"] = ok;
    out["margin"] = c.margin;
    out["dwell"] = c.dwell;
    out["duration"] = plan.duration;
    out["samples"] = plan.samples.size();
    out["drive_mass"] = report.driveMass;
    if (!c.check) {
      out["criterion"] = c.criterion;
      out["converged"] = sizing.converged;
      out["iterations"] = sizing.iterations;
    }
    out["message"] = ok                                  ? ""
                     : c.check || sizing.message.empty() ? report.summary(result)
                                                         : sizing.message;
    json joints = json::array();
    for (int j = 0; j < result.dof(); ++j) {
      json row = {{"joint", j + 1}, {"name", result.joints[static_cast<std::size_t>(j)].name}};
      const Drive* d = result.drive(j);
      const auto& u = report.joints[static_cast<std::size_t>(j)];
      if (d && u) {
        row["motor"] = d->motor.name;
        row["gearbox"] = d->gearbox.name;
        row["ratio"] = d->gearbox.ratio;
        row["mass"] = d->mass();
        row["armature"] = d->armature();
        row["worst"] = std::string(driveCheckName(u->worst));
        row["worst_utilisation"] = u->worstUtilisation();
        row["passes"] = u->passes(c.margin);
        row["checks"] = utilisationJson(*u);
      } else {
        row["motor"] = nullptr;
      }
      if (!c.check) {
        row["sized"] = sizing.joints[static_cast<std::size_t>(j)].sized;
        row["candidates"] = sizing.joints[static_cast<std::size_t>(j)].candidates;
      }
      joints.push_back(std::move(row));
    }
    out["joints"] = std::move(joints);
    out["project"] = o.out.empty() ? json(nullptr) : json(o.out);
    std::cout << out.dump(2) << '\n';
    return ok ? 0 : 3;
  }

  std::cout << describe(result) << "\n" << plan.samples.size() << " samples over "
            << text(plan.duration, 4) << " s; safety margin " << text(100.0 * c.margin, 3) << " %";
  if (c.dwell > 0.0) std::cout << ", dwell " << text(c.dwell) << " s";
  if (!c.check)
    std::cout << "; " << c.criterion << " criterion, " << sizing.iterations << " pass"
              << (sizing.iterations == 1 ? "" : "es");
  std::cout << "\n\n" << driveTable(result, report, TableFormat::Text) << '\n';
  if (ok) {
    std::cout << (c.check ? "every drive passes; worst: " : "sized; worst: ")
              << report.summary(result) << '\n';
  } else {
    const std::string why = c.check || (!sizing.feasible && sizing.message.empty())
                                ? report.summary(result)
                            : !sizing.feasible ? sizing.message
                                               : "a kept drive fails: " + report.summary(result);
    std::cout << "not feasible: " << why << '\n';
  }
  if (!o.out.empty()) std::cout << "project with the drives written to " << o.out << '\n';
  return ok ? 0 : 3;
}

} // namespace

void addSizeCommand(CLI::App& app, Options& o) {
  static SizeCli c; // lives as long as the parse
  CLI::App* cmd = app.add_subcommand(
      "size", "choose every joint's motor and gearbox from the drive catalogues for the task's "
              "timed path (or --check the project's drives); exit status 3 when some joint has "
              "no drive that passes");
  addCommonOptions(cmd, o, /*jointValues=*/false);
  addPathOptions(cmd, c.path);
  cmd->add_option("--catalogue", c.catalogues,
                  "a drive catalogue file (JSON) added to the bundled one; its entries replace "
                  "bundled ones of the same name (repeatable)");
  cmd->add_flag("--only-catalogue", c.onlyGiven, "use only the --catalogue files, not the bundled one");
  cmd->add_option("--margin", c.margin,
                  "safety margin: every utilisation times (1 + margin) at most 1 (default 0.2)")
      ->check(kNonNegative);
  cmd->add_option("--dwell", c.dwell,
                  "seconds of holding the last pose added to the cycle for the RMS checks")
      ->check(kNonNegative);
  cmd->add_option("--criterion", c.criterion,
                  "mass (lightest, default), price (cheapest of the priced pairs) or rating "
                  "(least continuous output torque)");
  cmd->add_option("--keep", c.keep, "joints (1-based, comma-separated) whose drive stays as it is");
  cmd->add_flag("--check", c.check, "check the project's drives instead of choosing them");
  cmd->add_option("-o", o.out, "write the project with the chosen drives");
  cmd->add_flag("--force", o.overwrite, "replace an existing -o file");
  cmd->callback(verb([&o] { return runSize(o, c); }));
}

} // namespace ms::cli
