// manipulator-cli: the design core from the command line.
//
//   manipulator-cli analyze  PROJECT [--robot ...] [--format text|csv|md|tex] [--choose ...]
//   [--json] manipulator-cli compare  PROJECT [--robots a,b] [--format text|csv|md|tex] [--json]
//   [-o FILE] manipulator-cli fk       PROJECT [--robot NAME|INDEX] [--q LIST] [--deg] [--json]
//   manipulator-cli jacobian PROJECT ...
//   manipulator-cli dynamics PROJECT ... [--qd LIST] [--qdd LIST] [--wrench fx,fy,fz,nx,ny,nz]
//   manipulator-cli indices  PROJECT ... [--rows position|pose|x,y,z,...] [--length L|auto]
//   manipulator-cli symbolic PROJECT --robot NAME --what fk|jacobian|mass|gravity|tau
//                            --format latex|c|text [--symbolic-constants] [-o FILE [--force]]
//   manipulator-cli export-urdf PROJECT [--robot ...] -o ROBOT.urdf [--force]
//   manipulator-cli import-urdf ROBOT.urdf -o PROJECT.json [--force]

#include "cli_output.hpp"
#ifdef MS_HAVE_SYMBOLIC
#include "cli_symbolic.hpp"
#endif
#ifdef MS_HAVE_URDF
#include "cli_urdf.hpp"
#endif

#include "dynamics/dynamics.hpp"
#include "indices/indices.hpp"
#include "analysis/task_analysis.hpp"
#include "io/design_run.hpp"
#include "io/atomic_file.hpp"
#include "io/project_file.hpp"
#include "io/table_export.hpp"
#include "kinematics/jacobian.hpp"
#include "model/validation.hpp"
#include "design/design_optimizer.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace ms::cli {
namespace {

using nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

struct Options {
  std::string project;
  std::string robot;
  std::string q, qd, qdd, wrench;
  std::string rows;
  std::string length = "auto";
  std::string robots;          // compare: comma-separated names or indices
  std::string format = "text"; // analyze, compare
  std::string choose = "best"; // analyze, compare
  std::string method = "lm";   // analyze, compare
  std::string out;             // compare: output file
  int restarts = 24;
  std::uint64_t seed = 1;
  // design
  std::string algorithm = "evonorm";
  std::string fitness = "thesis";
  int population = 100;
  int generations = 100;
  int threads = 0;
  bool seeded = false;
  bool jsonLines = false;
  bool degrees = false;
  bool asJson = false;
  bool overwrite = false;
  bool resume = false;
  std::string free, bounds, indices; // design: design space and index set
  const CLI::App* designCommand = nullptr;
};

std::vector<double> parseList(const std::string& text, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw std::invalid_argument(std::string(option) + ": '" + item +
                                  "' is not a finite number (value " +
                                  std::to_string(values.size() + 1) + " of '" + text + "')");
    values.push_back(v);
  }
  return values;
}

/// A joint-space vector from the command line: one value per joint, revolute values in degrees
/// when --deg; zeros when not given.
Eigen::VectorXd jointValues(const Robot& robot, const std::string& text, const char* option,
                            bool degrees) {
  const int n = robot.dof();
  if (text.empty()) return Eigen::VectorXd::Zero(n);
  const std::vector<double> values = parseList(text, option);
  if (static_cast<int>(values.size()) != n)
    throw std::invalid_argument(std::string(option) + " has " + std::to_string(values.size()) +
                                " values; robot '" + robot.name + "' has " + std::to_string(n) +
                                " joints");
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i)
    q(i) = values[i] * (degrees && robot.joints[i].isRevolute() ? kDeg : 1.0);
  return q;
}

struct Loaded {
  Project project;
  const Robot* robot = nullptr;
};

Loaded load(const Options& o) {
  Loaded l;
  l.project = loadProject(o.project);
  if (l.project.robots.empty())
    throw std::invalid_argument(o.project + ": the project has no robots");
  if (o.robot.empty()) {
    if (l.project.robots.size() > 1) {
      std::string names;
      for (const Robot& r : l.project.robots)
        names += (names.empty() ? "" : ", ") + r.name;
      throw std::invalid_argument("the project has " + std::to_string(l.project.robots.size()) +
                                  " robots (" + names + "); choose one with --robot NAME or INDEX");
    }
    l.robot = &l.project.robots.front();
  } else {
    l.robot = &l.project.robot(o.robot);
  }
  return l;
}

std::string describe(const Robot& r) {
  std::string types;
  for (const Joint& j : r.joints)
    types += j.isRevolute() ? 'R' : 'P';
  return "robot '" + r.name + "': " + std::to_string(r.dof()) + " joints (" + types + "), " +
         (r.convention == DhConvention::Standard ? "standard" : "modified") + " DH";
}

std::string jointRow(const Robot& r, const Eigen::VectorXd& v, bool degrees) {
  std::string s;
  for (int i = 0; i < r.dof(); ++i) {
    const double f = degrees && r.joints[i].isRevolute() ? 1.0 / kDeg : 1.0;
    s += (i ? ", " : "") + text(v(i) * f);
  }
  return s;
}

json poseJson(const Eigen::Isometry3d& X) {
  return json{{"position", vectorJson(X.translation())},
              {"rotation", matrixJson(X.linear())},
              {"rpy", vectorJson(rpyFromRotation(X.linear()))}};
}

json header(const Robot& r, const char* verb) {
  return json{{"verb", verb}, {"robot", r.name}, {"dof", r.dof()}};
}

int runFk(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  KinematicsData kin;
  forwardKinematics(r, q, kin);
  if (o.asJson) {
    json out = header(r, "fk");
    out["q"] = vectorJson(q);
    json frames = json::array();
    for (int i = 0; i <= r.dof(); ++i)
      frames.push_back(poseJson(kin.frames[i]));
    out["frames"] = std::move(frames);
    out["tool"] = poseJson(kin.tool);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  const double af = o.degrees ? 1.0 / kDeg : 1.0;
  const char* au = o.degrees ? "deg" : "rad";
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees) << ")\n\n";
  Table t({"frame", "x [m]", "y [m]", "z [m]", std::string("roll [") + au + "]",
           std::string("pitch [") + au + "]", std::string("yaw [") + au + "]"});
  auto row = [&](const std::string& name, const Eigen::Isometry3d& X) {
    const Eigen::Vector3d p = X.translation(), rpy = rpyFromRotation(X.linear());
    t.add({name, text(p.x()), text(p.y()), text(p.z()), text(rpy.x() * af), text(rpy.y() * af),
           text(rpy.z() * af)});
  };
  for (int i = 0; i <= r.dof(); ++i)
    row(i == 0 ? "0 (base)" : std::to_string(i), kin.frames[i]);
  row("tool", kin.tool);
  std::cout << t.str();
  return 0;
}

int runJacobian(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  KinematicsData kin;
  Jacobian J, Ja;
  geometricJacobian(r, q, kin, J);
  const Eigen::Vector3d rpy = rpyFromRotation(kin.tool.linear());
  std::string analyticError;
  try {
    analyticJacobianRpy(J, rpy, Ja);
  } catch (const std::domain_error& e) {
    analyticError = e.what();
  }
  if (o.asJson) {
    json out = header(r, "jacobian");
    out["q"] = vectorJson(q);
    out["rows"] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    out["geometric"] = matrixJson(J);
    if (analyticError.empty())
      out["analytic_rpy"] = matrixJson(Ja);
    else
      out["analytic_rpy"] = nullptr, out["analytic_rpy_error"] = analyticError;
    out["tool_rpy"] = vectorJson(rpy);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees) << ")\n\n"
            << "Geometric Jacobian of the tool point, rows [vx vy vz wx wy wz] in the world frame\n"
            << "(columns per joint; m/rad or 1 for revolute, 1 or 0 for prismatic):\n"
            << matrixText(J)
            << "\nAnalytic Jacobian, rows [x y z roll pitch yaw] (thesis Eq. 2.2.4):\n"
            << (analyticError.empty() ? matrixText(Ja) : "  " + analyticError + "\n");
  return 0;
}

int runDynamics(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  const Eigen::VectorXd qd = jointValues(r, o.qd, "--qd", o.degrees);
  const Eigen::VectorXd qdd = jointValues(r, o.qdd, "--qdd", o.degrees);
  Vector6d wrench = Vector6d::Zero();
  if (!o.wrench.empty()) {
    const std::vector<double> w = parseList(o.wrench, "--wrench");
    if (w.size() != 6)
      throw std::invalid_argument("--wrench needs 6 values fx,fy,fz,nx,ny,nz; got " +
                                  std::to_string(w.size()));
    for (int i = 0; i < 6; ++i)
      wrench(i) = w[i];
  }
  DynamicsData dyn;
  const Eigen::VectorXd tau = rnea(r, dyn, q, qd, qdd, o.wrench.empty() ? nullptr : &wrench);
  const Eigen::MatrixXd M = massMatrix(r, dyn, q);
  const Eigen::MatrixXd C = coriolisMatrix(r, dyn, q, qd);
  const Eigen::VectorXd G = gravityTorques(r, dyn, q);
  const Eigen::VectorXd Cqd = C * qd;
  if (o.asJson) {
    json out = header(r, "dynamics");
    out["q"] = vectorJson(q);
    out["qd"] = vectorJson(qd);
    out["qdd"] = vectorJson(qdd);
    out["tip_wrench"] = vectorJson(wrench);
    out["gravity"] = vectorJson(r.gravity);
    out["tau"] = vectorJson(tau);
    out["mass_matrix"] = matrixJson(M);
    out["coriolis_matrix"] = matrixJson(C);
    out["coriolis_torques"] = vectorJson(Cqd);
    out["gravity_torques"] = vectorJson(G);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq   = (" << jointRow(r, q, o.degrees) << ")\nqd  = ("
            << jointRow(r, qd, o.degrees) << ")" << (o.degrees ? " per s" : "") << "\nqdd = ("
            << jointRow(r, qdd, o.degrees) << ")" << (o.degrees ? " per s^2" : "") << "\n";
  if (!o.wrench.empty())
    std::cout << "tool exerts on its environment: f = (" << text(wrench(0)) << ", "
              << text(wrench(1)) << ", " << text(wrench(2)) << ") N, n = (" << text(wrench(3))
              << ", " << text(wrench(4)) << ", " << text(wrench(5)) << ") N m\n";
  std::cout << "\ntau = M(q) qdd + C(q, qd) qd + G(q)" << (o.wrench.empty() ? "" : " + J^T w")
            << " [N m or N]\n";
  Table t({"joint", "tau", "C qd", "G"});
  for (int i = 0; i < r.dof(); ++i)
    t.add({r.joints[i].name, text(tau(i)), text(Cqd(i)), text(G(i))});
  std::cout << t.str() << "\nM(q) [kg m^2, kg m, kg]:\n"
            << matrixText(M) << "\nC(q, qd):\n"
            << matrixText(C);
  return 0;
}

ComponentMask parseRows(const std::string& text) {
  if (text == "position") return ComponentMask::position();
  if (text == "pose") return ComponentMask::fullPose();
  ComponentMask mask;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto c = componentFromName(item);
    if (!c)
      throw std::invalid_argument("--rows: '" + item +
                                  "' is not position, pose or one of x, y, z, roll, pitch, yaw");
    mask.set(*c);
  }
  if (mask.empty()) throw std::invalid_argument("--rows selects no component");
  return mask;
}

int runIndices(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  ComponentMask rows = ComponentMask::position();
  std::string rowsSource = "default";
  if (!o.rows.empty()) {
    rows = parseRows(o.rows);
    rowsSource = "--rows";
  } else if (!l.project.task.waypoints.empty()) {
    rows = l.project.task.waypoints.front().constrained;
    rowsSource = "task";
  }
  IndexData data;
  double L = 1.0;
  std::string lengthSource = "unused";
  if (needsCharacteristicLength(rows)) {
    if (o.length == "auto") {
      const std::vector<Eigen::VectorXd> qs{q};
      L = optimalCharacteristicLength(r, data, qs, rows);
      lengthSource = "auto";
    } else {
      const std::vector<double> v = parseList(o.length, "--length");
      if (v.size() != 1 || !(v[0] > 0.0))
        throw std::invalid_argument("--length must be a positive length in metres or 'auto'");
      L = v[0];
      lengthSource = "user";
    }
  }
  const IndexValues v = evaluateIndices(r, data, q, {rows, L});
  std::vector<std::string> notes;
  if (v.flags.jacobianSingular)
    notes.push_back("the task Jacobian is singular here: CN = inf, KM = MSV = 0, FM = inf");
  if (v.flags.massless)
    notes.push_back("the robot has no mass: DI is undefined");
  else if (v.flags.massMatrixSingular)
    notes.push_back("M(q) is singular (a joint moves no inertia, e.g. a point mass on its axis): "
                    "DM is undefined");

  if (o.asJson) {
    json out = header(r, "indices");
    out["q"] = vectorJson(q);
    out["rows"] = rows.toString();
    out["rows_source"] = rowsSource;
    out["characteristic_length"] = v.characteristicLength;
    out["characteristic_length_source"] = lengthSource;
    json indices = json::object(), better = json::object();
    for (Index i : kAllIndices) {
      indices[std::string(indexName(i))] = number(v.value(i));
      better[std::string(indexName(i))] = indexDirection(i) == Better::Lower ? "lower" : "higher";
    }
    indices["CN_frobenius"] = number(v.cnFrobenius);
    better["CN_frobenius"] = "lower";
    out["indices"] = std::move(indices);
    out["better"] = std::move(better);
    out["singular_values"] = vectorJson(data.sigma);
    out["flags"] = {{"jacobian_singular", v.flags.jacobianSingular},
                    {"mass_matrix_singular", v.flags.massMatrixSingular},
                    {"massless", v.flags.massless}};
    out["notes"] = notes;
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees)
            << ")\ntask rows: " << rows.toString() << " (" << v.rows << " x " << r.dof()
            << " Jacobian, from " << rowsSource << ")\ncharacteristic length L: "
            << (lengthSource == "unused"
                    ? std::string("not needed (rows do not mix translation and rotation)")
                    : text(v.characteristicLength) + " m (" + lengthSource + ")")
            << "\n\n";
  Table t({"index", "value", "better", "meaning"}, "lrll");
  for (Index i : kAllIndices)
    t.add({std::string(indexName(i)), text(v.value(i)),
           indexDirection(i) == Better::Lower ? "lower" : "higher", std::string(indexLongName(i))});
  t.add({"CN_F", text(v.cnFrobenius), "lower", "condition number, Frobenius form"});
  std::cout << t.str();
  for (const std::string& n : notes)
    std::cout << "note: " << n << '\n';
  return 0;
}

AnalysisOptions analysisOptions(const Options& o, const Robot* robot) {
  AnalysisOptions a;
  if (o.method == "evonorm")
    a.method = IkMethod::EvoNorm;
  else if (o.method != "lm")
    throw std::invalid_argument("--method must be lm or evonorm, not '" + o.method + "'");
  if (o.restarts < 0) throw std::invalid_argument("--restarts must not be negative");
  a.ik.restarts = o.restarts;
  a.ik.seed = o.seed;
  a.evonorm.seed = o.seed;
  if (o.choose == "best")
    a.choice = SolutionChoice::BestIndices;
  else if (o.choose == "first")
    a.choice = SolutionChoice::FirstFound;
  else if (o.choose == "closest")
    a.choice = SolutionChoice::ClosestToStart;
  else {
    bool found = false;
    for (Index i : kAllIndices)
      if (o.choose == indexName(i)) {
        a.choice = SolutionChoice::BestIndex;
        a.preferredIndex = i;
        found = true;
      }
    if (!found)
      throw std::invalid_argument(
          "--choose must be best, first, closest or an index (CN, KM, FM, MSV, DM, DI), not '" +
          o.choose + "'");
  }
  if (o.length != "auto") {
    const std::vector<double> v = parseList(o.length, "--length");
    if (v.size() != 1 || !(v[0] > 0.0))
      throw std::invalid_argument("--length must be a positive length in metres or 'auto'");
    a.characteristicLength = v[0];
  }
  if (robot && !o.q.empty()) a.initialGuess = jointValues(*robot, o.q, "--q", o.degrees);
  return a;
}

json indicesJson(const IndexValues& v) {
  json out = json::object();
  for (Index i : kAllIndices)
    out[std::string(indexName(i))] = number(v.value(i));
  out["CN_frobenius"] = number(v.cnFrobenius);
  return out;
}

json analysisJson(const TaskAnalysis& a, const Task& task) {
  json out = json::object();
  out["robot"] = a.robot;
  out["task"] = task.name;
  out["characteristic_length"] = a.characteristicLength;
  out["characteristic_length_source"] =
      !a.lengthNeeded ? "unused" : (a.lengthAutomatic ? "auto" : "user");
  out["reached"] = a.reachedCount;
  json wps = json::array();
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
    const WaypointAnalysis& x = a.waypoints[w];
    wps.push_back({{"waypoint", w + 1},
                   {"status", std::string(ikStatusName(x.status))},
                   {"position_error", number(x.positionError)},
                   {"orientation_error", number(x.orientationError)},
                   {"q", vectorJson(x.q)},
                   {"reached_position", vectorJson(x.reached.translation())},
                   {"reached_rpy", vectorJson(rpyFromRotation(x.reached.linear()))},
                   {"solutions_found", x.solutionsFound},
                   {"rows", x.rows.toString()},
                   {"indices", indicesJson(x.indices)},
                   {"flags",
                    {{"jacobian_singular", x.indices.flags.jacobianSingular},
                     {"mass_matrix_singular", x.indices.flags.massMatrixSingular},
                     {"massless", x.indices.flags.massless}}}});
  }
  out["waypoints"] = std::move(wps);
  json summary = json::object();
  for (std::size_t k = 0; k < 6; ++k) {
    const IndexSummary& s = a.summary[k];
    summary[std::string(indexName(kAllIndices[k]))] = {{"min", number(s.min)},
                                                       {"mean", number(s.mean)},
                                                       {"max", number(s.max)},
                                                       {"count", s.count}};
  }
  out["summary"] = std::move(summary);
  return out;
}

json betterJson() {
  json better = json::object();
  for (Index i : kAllIndices)
    better[std::string(indexName(i))] = indexDirection(i) == Better::Lower ? "lower" : "higher";
  return better;
}

void requireTask(const Loaded& l, const Options& o) {
  if (l.project.task.waypoints.empty())
    throw std::invalid_argument(o.project + ": the project has no task waypoints to analyse");
}

int runAnalyze(const Options& o) {
  const Loaded l = load(o);
  requireTask(l, o);
  const Robot& r = *l.robot;
  const TaskAnalysis a = analyzeTask(r, l.project.task, analysisOptions(o, &r));
  if (o.asJson) {
    json out = header(r, "analyze");
    out.update(analysisJson(a, l.project.task));
    out["better"] = betterJson();
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  const TableFormat format = tableFormatFromName(o.format);
  if (format == TableFormat::Text) {
    std::cout << describe(r) << "\ntask '" << l.project.task.name << "': " << a.reachedCount
              << " of " << a.waypoints.size() << " waypoints reached\ncharacteristic length L: "
              << (!a.lengthNeeded ? std::string("not needed")
                                  : text(a.characteristicLength) + " m (" +
                                        (a.lengthAutomatic ? "auto" : "user") + ")")
              << "\n\n";
  }
  std::cout << analysisTable(r, a, format, o.degrees);
  return a.reachedCount == static_cast<int>(a.waypoints.size()) ? 0 : 3;
}

int runCompare(const Options& o) {
  Options first = o;
  first.robot.clear();
  Project project = loadProject(o.project);
  if (project.task.waypoints.empty())
    throw std::invalid_argument(o.project + ": the project has no task waypoints to compare on");
  std::vector<const Robot*> robots;
  if (o.robots.empty()) {
    for (const Robot& r : project.robots)
      robots.push_back(&r);
  } else {
    std::stringstream in(o.robots);
    std::string name;
    while (std::getline(in, name, ','))
      robots.push_back(&project.robot(name));
  }
  if (robots.empty()) throw std::invalid_argument(o.project + ": the project has no robots");
  const AnalysisOptions options = analysisOptions(o, nullptr);
  std::vector<TaskAnalysis> analyses;
  for (const Robot* r : robots)
    analyses.push_back(analyzeTask(*r, project.task, options));
  const Comparison c = compareAnalyses(analyses);
  std::string output;
  if (o.asJson) {
    json out = {{"verb", "compare"}, {"task", project.task.name}};
    json names = json::array(), list = json::array(), best = json::array();
    for (const TaskAnalysis& a : analyses) {
      names.push_back(a.robot);
      list.push_back(analysisJson(a, project.task));
    }
    for (int w = 0; w < c.waypoints; ++w)
      for (std::size_t k = 0; k < 6; ++k) {
        json who = json::array();
        for (std::size_t r = 0; r < analyses.size(); ++r)
          if (c.best[w][k][r]) who.push_back(analyses[r].robot);
        best.push_back({{"waypoint", w + 1},
                        {"index", std::string(indexName(kAllIndices[k]))},
                        {"robots", who}});
      }
    json bestMean = json::object();
    for (std::size_t k = 0; k < 6; ++k) {
      json who = json::array();
      for (std::size_t r = 0; r < analyses.size(); ++r)
        if (c.bestMean[k][r]) who.push_back(analyses[r].robot);
      bestMean[std::string(indexName(kAllIndices[k]))] = who;
    }
    out["robots"] = names;
    out["analyses"] = list;
    out["best"] = best;
    out["best_mean"] = bestMean;
    out["better"] = betterJson();
    output = out.dump(2) + "\n";
  } else {
    output = comparisonTable(c, tableFormatFromName(o.format));
  }
  if (o.out.empty()) {
    std::cout << output;
  } else {
    if (std::filesystem::exists(o.out) && !o.overwrite)
      throw std::invalid_argument(o.out + " exists; pass --force to replace it");
    writeFileAtomically(o.out, output);
    std::cerr << "wrote " << o.out << '\n';
  }
  return 0;
}

RunControl* g_control = nullptr;
extern "C" void onInterrupt(int) {
  if (g_control) g_control->stop = true;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

/// The design settings: those stored in the project's "design" section (when they are for this
/// template), then the command line's.
DesignSettings designSettings(const Options& o, const std::optional<DesignRun>& stored,
                              const Robot& robot) {
  DesignSettings s;
  if (stored &&
      (stored->settings.templateRobot.empty() || stored->settings.templateRobot == robot.name))
    s = stored->settings;
  s.templateRobot = robot.name;
  const CLI::App& cmd = *o.designCommand;
  const auto given = [&](const char* option) { return cmd.count(option) > 0; };
  if (given("--algorithm")) s.algorithm = o.algorithm;
  requireAlgorithmName(s.algorithm);
  if (given("--fitness")) {
    if (o.fitness != "thesis" && o.fitness != "weighted")
      throw std::invalid_argument("--fitness must be thesis or weighted");
    s.fitness = o.fitness == "weighted" ? FitnessForm::Weighted : FitnessForm::Thesis;
  }
  if (given("--population")) s.population = o.population;
  if (given("--generations")) s.generations = o.generations;
  if (given("--seed")) s.seed = o.seed;
  if (given("--seeded")) s.seeded = o.seeded;
  if (s.population < 2 || s.generations < 1)
    throw std::invalid_argument("--population must be >= 2, --generations >= 1");

  if (given("--free")) {
    const DesignSpace defaults = DesignSpace::thesisDefault(robot);
    std::vector<DesignParameter> chosen;
    for (const std::string& name : splitList(o.free)) {
      const DesignParameter p = parseDesignParameter(name, 0.0, 0.0);
      const auto found = std::find_if(
          defaults.parameters.begin(), defaults.parameters.end(),
          [&](const DesignParameter& d) { return d.joint == p.joint && d.quantity == p.quantity; });
      if (found != defaults.parameters.end())
        chosen.push_back(*found);
      else if (o.bounds.find(name + "=") == std::string::npos)
        throw std::invalid_argument("--free " + name +
                                    ": not in the default design space; give its bounds with "
                                    "--bounds " +
                                    name + "=LOWER:UPPER");
    }
    s.parameters = chosen;
  }
  if (given("--bounds")) {
    if (s.parameters.empty()) s.parameters = DesignSpace::thesisDefault(robot).parameters;
    for (const std::string& item : splitList(o.bounds)) {
      const auto eq = item.find('='), colon = item.find(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq)
        throw std::invalid_argument("--bounds " + item +
                                    ": expected NAME=LOWER:UPPER, e.g. a2=0.1:0.9");
      const std::vector<double> lo = parseList(item.substr(eq + 1, colon - eq - 1), "--bounds");
      const std::vector<double> hi = parseList(item.substr(colon + 1), "--bounds");
      if (lo.size() != 1 || hi.size() != 1)
        throw std::invalid_argument("--bounds " + item + ": expected NAME=LOWER:UPPER");
      const DesignParameter p = parseDesignParameter(item.substr(0, eq), lo[0], hi[0]);
      const auto found =
          std::find_if(s.parameters.begin(), s.parameters.end(), [&](const DesignParameter& d) {
            return d.joint == p.joint && d.quantity == p.quantity;
          });
      if (found != s.parameters.end())
        *found = p;
      else
        s.parameters.push_back(p);
    }
  }
  if (given("--indices")) {
    s.useIndex.fill(false);
    for (const std::string& item : splitList(o.indices)) {
      const auto colon = item.find(':');
      const std::string name = item.substr(0, colon);
      std::size_t k = 0;
      while (k < 6 && indexName(kAllIndices[k]) != name)
        ++k;
      if (k == 6)
        throw std::invalid_argument("--indices: '" + name +
                                    "' is not an index (CN, KM, FM, MSV, DM, DI)");
      s.useIndex[k] = true;
      if (colon != std::string::npos) {
        const std::string better = item.substr(colon + 1);
        if (better != "lower" && better != "higher")
          throw std::invalid_argument("--indices " + item +
                                      ": the direction must be lower or higher");
        s.directions[k] = better == "lower" ? Better::Lower : Better::Higher;
      }
    }
  }
  return s;
}

int runDesign(const Options& given) {
  Options o = given;
  std::optional<DesignRun> stored;
  {
    const Project saved = loadProject(o.project);
    const auto found = saved.extra.find("design");
    if (found != saved.extra.end()) stored = designRunFromJson(found->second);
  }
  if (o.resume) {
    if (!stored)
      throw std::invalid_argument(o.project +
                                  ": there is no design run to resume (no \"design\" section)");
    if (!stored->checkpoint)
      throw std::invalid_argument(
          o.project + ": the design run has no checkpoint (only EvoNorm runs can be resumed)");
    if (o.designCommand->count("--generations") == 0)
      throw std::invalid_argument("--resume needs --generations, the number of generations in all");
    // Continue the run stored in the project: its template, settings and state.
    o.robot = stored->settings.templateRobot;
  }
  Loaded l = load(o);
  requireTask(l, o);
  if (o.out.empty()) throw std::invalid_argument("design needs --out RESULT.json");
  if (std::filesystem::exists(o.out) && !o.overwrite)
    throw std::invalid_argument(o.out + " exists; pass --force to replace it");
  const Robot robot = *l.robot;
  DesignSettings settings;
  if (o.resume) {
    for (const char* option : {"--algorithm", "--fitness", "--population", "--seed", "--seeded",
                               "--free", "--bounds", "--indices"})
      if (o.designCommand->count(option) > 0)
        throw std::invalid_argument(std::string(option) +
                                    " cannot change a resumed run: it keeps its settings");
    settings = stored->settings;
    if (o.generations <= static_cast<int>(stored->checkpoint->history.size()))
      throw std::invalid_argument(
          "--generations " + std::to_string(o.generations) + " is not more than the " +
          std::to_string(stored->checkpoint->history.size()) + " generations already run");
    settings.generations = o.generations;
  } else {
    settings = designSettings(o, stored, robot);
  }
  const DesignSpace space = settings.space(robot);
  DesignOptions d = settings.options();
  d.threads = o.threads;
  for (const Waypoint& w : l.project.task.waypoints)
    if (needsCharacteristicLength(w.constrained)) {
      d.characteristicLength = analyzeTask(robot, l.project.task).characteristicLength;
      break;
    }

  RunControl control;
  g_control = &control;
  std::signal(SIGINT, onInterrupt);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto progress = [&](const GenerationReport& r) {
    if (o.jsonLines) std::cout << reportToJson(r) << std::endl; // as the history stores it
    if (!tty) return;
    const int done = r.generation + 1;
    const double eta = r.seconds / done * (r.generations - done);
    const int width = 30, filled = width * done / r.generations;
    std::fprintf(stderr, "\r[%s%s] %d/%d  best %.4g  QEP %.3g  reached %d  ETA %.1f s   ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done,
                 r.generations, r.bestFitness, r.best.qep, r.best.reached, eta);
  };
  const std::string& algorithm = settings.algorithm;
  const DesignResult result =
      algorithm == "nsga2"   ? optimizeDesignNsga2(space, l.project.task, d, progress, &control)
      : algorithm == "cmaes" ? optimizeDesignCmaes(space, l.project.task, d, progress, &control)
                             : optimizeDesign(space, l.project.task, d, progress, &control,
                                              o.resume ? &*stored->checkpoint : nullptr);
  g_control = nullptr;
  std::signal(SIGINT, SIG_DFL);
  if (tty) std::fprintf(stderr, "\n");

  Project out = l.project;
  if (o.resume) // a resumed run replaces its earlier result robot
    std::erase_if(out.robots, [&](const Robot& r) { return r.name == stored->resultRobot; });
  Robot designed = result.bestRobot;
  std::string name = robot.name + "-designed";
  for (int k = 2; std::any_of(out.robots.begin(), out.robots.end(),
                              [&](const Robot& r) { return r.name == name; });
       ++k)
    name = robot.name + "-designed-" + std::to_string(k);
  designed.name = name;
  designed.description = "Designed by " + algorithm + " from '" + robot.name + "' (seed " +
                         std::to_string(settings.seed) + ")";
  out.robots.push_back(designed);
  DesignRun run;
  run.settings = settings;
  run.settings.parameters = space.parameters; // the space actually used, written out in full
  run.resultRobot = name;
  run.stopped = result.stopped;
  run.bestFitness = result.bestFitness;
  run.best = result.best;
  run.bestDesign = result.bestDesign;
  run.history = result.history;
  run.pareto = result.pareto;
  if (algorithm == "evonorm") run.checkpoint = result.checkpoint;
  out.extra["design"] = designRunToJson(run);
  saveProject(out, o.out);
  std::cerr << (result.stopped ? "stopped; " : "") << "best fitness " << text(result.bestFitness)
            << " (QEP " << text(result.best.qep) << ", " << result.best.reached << " of "
            << l.project.task.waypoints.size() << " waypoints reached) after "
            << result.history.size() << " generations; wrote " << o.out << " with robot '" << name
            << "'\n";
  return 0;
}

void addAnalysis(CLI::App* cmd, Options& o) {
  cmd->add_option("--format", o.format, "table format: text (default), csv, md, tex");
  cmd->add_option("--choose", o.choose,
                  "which IK solution per waypoint: best (best on most indices, default), first, "
                  "closest, or an index name");
  cmd->add_option("--method", o.method,
                  "IK method: lm (Levenberg-Marquardt, default) or evonorm (as the thesis)");
  cmd->add_option("--restarts", o.restarts, "random IK restarts per waypoint (default 24)");
  cmd->add_option("--seed", o.seed, "seed of the random restarts (default 1)");
  cmd->add_option("--length", o.length, "characteristic length L in metres, or auto (default)");
}

void addCommon(CLI::App* cmd, Options& o) {
  cmd->add_option("project", o.project, "project file (JSON)")->required();
  cmd->add_option("--robot", o.robot,
                  "robot name or 0-based index (needed when the project has several)");
  cmd->add_option("--q", o.q,
                  "joint values, comma separated (rad or m; deg with --deg); default 0");
  cmd->add_flag("--deg", o.degrees, "revolute joint values in degrees (prismatic stay in metres)");
  cmd->add_flag("--json", o.asJson, "print a JSON document instead of tables");
}

} // namespace
} // namespace ms::cli

int main(int argc, char** argv) {
  using namespace ms::cli;
  CLI::App app{"manipulator-cli: kinematics, dynamics and performance indices of the robots in a "
               "Manipulator Studio project"};
  app.require_subcommand(1);
  Options o;
  CLI::App* fk = app.add_subcommand("fk", "forward kinematics: every DH frame and the tool");
  addCommon(fk, o);
  CLI::App* jac =
      app.add_subcommand("jacobian", "geometric and analytic (roll-pitch-yaw) Jacobians");
  addCommon(jac, o);
  CLI::App* dyn = app.add_subcommand("dynamics", "Newton-Euler torques, M(q), C(q, qd), G(q)");
  addCommon(dyn, o);
  dyn->add_option("--qd", o.qd, "joint velocities (rad/s or m/s; deg/s with --deg); default 0");
  dyn->add_option("--qdd", o.qdd, "joint accelerations; default 0");
  dyn->add_option("--wrench", o.wrench,
                  "fx,fy,fz,nx,ny,nz: wrench the tool exerts on its environment, world frame, "
                  "moment about the tool point");
  CLI::App* ind = app.add_subcommand("indices", "the six performance indices at one configuration");
  addCommon(ind, o);
  ind->add_option("--rows", o.rows,
                  "task rows: position, pose, or a list of x,y,z,roll,pitch,yaw (default: the "
                  "task's first waypoint, else position)");
  ind->add_option("--length", o.length, "characteristic length L in metres, or auto (default)");
  CLI::App* ana =
      app.add_subcommand("analyze", "IK at every waypoint of the task and the six indices there");
  addCommon(ana, o);
  addAnalysis(ana, o);
  CLI::App* cmp = app.add_subcommand(
      "compare", "compare robots on the task: the best value of each index per waypoint marked");
  cmp->add_option("project", o.project, "project file (JSON)")->required();
  cmp->add_option("--robots", o.robots,
                  "robots to compare, comma separated names or indices (default: all)");
  cmp->add_flag("--json", o.asJson, "print a JSON document instead of a table");
  cmp->add_option("-o,--out", o.out, "write the table to this file (atomically) instead of stdout");
  cmp->add_flag("--force", o.overwrite, "replace the --out file if it exists");
  addAnalysis(cmp, o);
  CLI::App* des = app.add_subcommand(
      "design", "optimise the robot's DH lengths and masses for the task with EvoNorm");
  des->add_option("project", o.project, "project file (JSON)")->required();
  des->add_option("--robot", o.robot, "template robot, name or 0-based index");
  des->add_option(
      "--algorithm", o.algorithm,
      "evonorm (default), nsga2 (Pareto front over QEP and the indices) or cmaes (thesis fitness)");
  des->add_option("--population", o.population, "individuals per generation (default 100)");
  des->add_option("--generations", o.generations, "generations (default 100)");
  des->add_option("--seed", o.seed,
                  "random seed (default 1); the result is the same at any thread count");
  des->add_option("--threads", o.threads, "threads (default: all cores)");
  des->add_option("--fitness", o.fitness, "thesis (Eq. 3.3.2, default) or weighted");
  des->add_flag("--seeded", o.seeded, "put the template robot into the first generation");
  des->add_flag("--jsonl", o.jsonLines, "print one JSON line per generation on stdout");
  des->add_option("--free", o.free,
                  "free quantities, comma separated, e.g. a2,a3,d1,mass2 (default: every DH "
                  "length and mass, as the thesis)");
  des->add_option("--bounds", o.bounds,
                  "bounds of free quantities, e.g. a2=0.1:0.9,mass3=0.5:2 (adds them if not free)");
  des->add_option("--indices", o.indices,
                  "indices in the fitness, e.g. CN,KM,DM or KM:lower to reverse a direction "
                  "(default: all six, in the thesis' directions)");
  o.designCommand = des;
  des->add_option("-o,--out", o.out,
                  "result project: the input plus the designed robot and the run")
      ->required();
  des->add_flag("--force", o.overwrite, "replace the --out file if it exists");
  des->add_flag(
      "--resume", o.resume,
      "continue the EvoNorm run stored in PROJECT (a design result) up to --generations in all");
#ifdef MS_HAVE_SYMBOLIC
  addSymbolicCommand(app);
#endif

#ifdef MS_HAVE_URDF
  addUrdfCommands(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (fk->parsed()) return runFk(o);
    if (jac->parsed()) return runJacobian(o);
    if (dyn->parsed()) return runDynamics(o);
    if (ind->parsed()) return runIndices(o);
    if (ana->parsed()) return runAnalyze(o);
    if (cmp->parsed()) return runCompare(o);
    if (des->parsed()) return runDesign(o);
  } catch (const std::exception& e) {
    std::cerr << "manipulator-cli: error: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
