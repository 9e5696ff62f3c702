// manipulator-cli's analysis verbs: analyze (one robot on the task), compare (several).

#include "cli_common.hpp"
#include "cli_output.hpp"

#include "trajectory/trajectory.hpp"

#include "analysis/task_analysis.hpp"
#include "io/atomic_file.hpp"
#include "io/table_export.hpp"

#include <filesystem>
#include <optional>
#include <iostream>

namespace ms::cli {
namespace {

using nlohmann::json;

AnalysisOptions analysisOptions(const Options& o, const Robot* robot) {
  AnalysisOptions a;
  if (o.method == "evonorm")
    a.method = IkMethod::EvoNorm;
  else if (o.method != "lm")
    throw std::invalid_argument("--method must be lm or evonorm, not '" + o.method + "'");
  if (o.restarts < 0) throw std::invalid_argument("--restarts must not be negative");
  a.ik.restarts = o.restarts;
  a.ik.closedForm = !o.numericIk;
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
          "--choose must be best, first, closest or a criterion (" + indexNameList() + "), not '" +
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
  out["ik_solver"] = {{"family", a.ikFamily},
                      {"closed_form_waypoints", a.closedFormCount},
                      {"summary", describeIkSolver(a)}};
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
                   {"closed_form", x.closedForm},
                   {"rows", x.rows.toString()},
                   {"indices", indicesJson(x.indices)},
                   {"flags",
                    {{"jacobian_singular", x.indices.flags.jacobianSingular},
                     {"mass_matrix_singular", x.indices.flags.massMatrixSingular},
                     {"massless", x.indices.flags.massless}}}});
  }
  out["waypoints"] = std::move(wps);
  json summary = json::object();
  for (std::size_t k = 0; k < kIndexCount; ++k) {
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
    better[std::string(indexName(i))] = std::string(betterName(indexDirection(i)));
  return better;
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
    return a.reachedCount == static_cast<int>(a.waypoints.size()) ? 0 : 3;
  }
  const TableFormat format = tableFormatFromName(o.format);
  if (format == TableFormat::Text) {
    std::cout << describe(r) << "\ntask '" << l.project.task.name << "': " << a.reachedCount
              << " of " << a.waypoints.size() << " waypoints reached\n"
              << describeIkSolver(a) << "\ncharacteristic length L: "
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
  // The task's timed path, when it has one: every robot's plan, for the path rows.
  std::vector<std::optional<TrajectoryResult>> plans(robots.size());
  std::vector<std::string> planErrors(robots.size());
  std::optional<PathComparison> paths;
  if (project.task.path) {
    std::vector<const TrajectoryResult*> pointers;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      try {
        plans[i] = planTrajectory(*robots[i], project.task);
      } catch (const std::exception& e) {
        planErrors[i] = e.what();
      }
      pointers.push_back(plans[i] ? &*plans[i] : nullptr);
    }
    paths = comparePaths(pointers);
  }
  std::string output;
  if (o.asJson) {
    json out = {{"verb", "compare"}, {"task", project.task.name}};
    json names = json::array(), list = json::array(), best = json::array();
    for (const TaskAnalysis& a : analyses) {
      names.push_back(a.robot);
      list.push_back(analysisJson(a, project.task));
    }
    for (int w = 0; w < c.waypoints; ++w)
      for (std::size_t k = 0; k < kIndexCount; ++k) {
        json who = json::array();
        for (std::size_t r = 0; r < analyses.size(); ++r)
          if (c.best[w][k][r]) who.push_back(analyses[r].robot);
        best.push_back({{"waypoint", w + 1},
                        {"index", std::string(indexName(kAllIndices[k]))},
                        {"robots", who}});
      }
    json bestMean = json::object();
    for (std::size_t k = 0; k < kIndexCount; ++k) {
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
    if (paths) {
      json planned = json::array();
      for (std::size_t i = 0; i < robots.size(); ++i) {
        const TrajectoryResult* t = paths->results[i];
        json p = {{"robot", robots[i]->name}};
        if (!t) {
          p["error"] = planErrors[i];
        } else {
          p["feasible"] = t->feasible();
          p["events"] = t->events.size();
          p["duration"] = t->duration;
          p["best_duration"] = static_cast<bool>(paths->bestDuration[i]);
          json means = json::object();
          for (std::size_t k = 0; k < kIndexCount; ++k)
            means[std::string(indexName(kAllIndices[k]))] = {
                {"mean", number(t->indices[k].mean)}, {"best", static_cast<bool>(paths->bestMean[k][i])}};
          p["indices"] = means;
        }
        planned.push_back(std::move(p));
      }
      out["paths"] = std::move(planned);
    }
    output = out.dump(2) + "\n";
  } else {
    output = comparisonTable(c, tableFormatFromName(o.format), paths ? &*paths : nullptr);
  }
  if (o.out.empty()) {
    std::cout << output;
  } else {
    requireOutput(o.out, o.overwrite);
    writeFileAtomically(o.out, output, outputMode(o.overwrite));
    std::cerr << "wrote " << o.out << '\n';
  }
  return 0;
}

void addAnalysis(CLI::App* cmd, Options& o) {
  cmd->add_option("--format", o.format, "table format: text (default), csv, md, tex");
  cmd->add_option("--choose", o.choose,
                  "which IK solution per waypoint: best (best on most indices, default), first, "
                  "closest, or a criterion (" + indexNameList() + ")");
  cmd->add_option("--method", o.method,
                  "IK method: lm (Levenberg-Marquardt, default) or evonorm (as the thesis)");
  cmd->add_flag("--numeric-ik", o.numericIk,
                "solve IK numerically even where the arm has a closed form");
  cmd->add_option("--restarts", o.restarts, "random IK restarts per waypoint (default 24)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--seed", o.seed, "seed of the random restarts (default 1)")
      ->check(kNotNegative);
  cmd->add_option("--length", o.length, "characteristic length L in metres, or auto (default)");
}


} // namespace

void addAnalysisCommands(CLI::App& app, Options& o) {
  CLI::App* ana =
      app.add_subcommand("analyze", "IK at every waypoint of the task and the six indices there");
  addCommonOptions(ana, o);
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
  ana->callback(verb([&o] { return runAnalyze(o); }));
  cmp->callback(verb([&o] { return runCompare(o); }));
}

} // namespace ms::cli
