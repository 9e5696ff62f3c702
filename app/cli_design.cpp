// manipulator-cli's design verb: a design run of the core's design service on a project.

#include "cli_common.hpp"
#include "cli_output.hpp"

#include "design/design_service.hpp"
#include "drive/drive_check.hpp"
#include "io/design_json.hpp"
#include "io/drive_catalogue.hpp"
#include "model/validation.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace ms::cli {
namespace {

DesignService* g_service = nullptr;

extern "C" void onInterrupt(int) {
  if (g_service) g_service->stop(); // atomic stores: safe in a signal handler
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
  if (given("--algorithm")) {
    const auto algorithm = algorithmFromName(o.algorithm);
    if (!algorithm)
      throw std::invalid_argument("--algorithm must be evonorm, nsga2 or cmaes, not '" +
                                  o.algorithm + "'");
    s.algorithm = *algorithm;
  }
  if (given("--fitness")) {
    const auto fitness = fitnessFromName(o.fitness);
    if (!fitness) throw std::invalid_argument("--fitness must be thesis or weighted");
    s.fitness = *fitness;
  }
  if (given("--population")) s.population = o.population;
  if (given("--generations")) s.generations = o.generations;
  if (given("--seed")) s.seed = o.seed;
  if (given("--seeded")) s.seeded = o.seeded;
  if (given("--gci")) {
    s.gci.use = o.gciWeight > 0.0;
    s.gci.weight = o.gciWeight;
  }
  if (given("--gci-samples")) s.gci.samples = o.gciSamples;
  if (given("--path")) s.path.use = o.pathMode;
  if (given("--path-dt")) s.path.timeStep = o.pathStep;
  if (given("--drives")) {
    const auto objective = driveObjectiveFromName(o.drives);
    if (!objective) throw std::invalid_argument("--drives must be mass or utilisation");
    s.drives.use = true;
    s.drives.objective = *objective;
  }
  if (given("--drive-weight")) s.drives.weight = o.driveWeight;
  if (given("--drive-margin")) s.drives.margin = o.driveMargin;
  if (given("--catalogue")) s.drives.catalogueFile = o.catalogue;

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
      const auto index = indexFromName(name);
      if (!index)
        throw std::invalid_argument("--indices: '" + name +
                                    "' is not an index (CN, KM, FM, MSV, DM, DI)");
      const auto k = static_cast<std::size_t>(*index);
      s.useIndex[k] = true;
      if (colon != std::string::npos) {
        const auto better = betterFromName(item.substr(colon + 1));
        if (!better)
          throw std::invalid_argument("--indices " + item +
                                      ": the direction must be lower or higher");
        s.directions[k] = *better;
      }
    }
  }
  return s;
}

int runDesign(const Options& o) {
  // The project's latest run: the defaults of a new run, and the run --resume continues.
  const std::vector<DesignRun> runs = loadProject(o.project).designs;
  std::optional<DesignRun> stored;
  if (!runs.empty()) stored = runs.back();
  Options chosen = o;
  if (o.resume) {
    if (!stored)
      throw std::invalid_argument(o.project + ": there is no design run to resume (the project "
                                              "has no \"designs\" section)");
    if (!stored->checkpoint)
      throw std::invalid_argument(
          o.project + ": the design run has no checkpoint (only EvoNorm runs can be resumed)");
    if (o.designCommand->count("--generations") == 0)
      throw std::invalid_argument("--resume needs --generations, the number of generations in all");
    for (const char* option : {"--algorithm", "--fitness", "--population", "--seed", "--seeded",
                               "--free", "--bounds", "--indices", "--gci", "--gci-samples",
                               "--path", "--path-dt", "--drives", "--drive-weight",
                               "--drive-margin", "--catalogue"})
      if (o.designCommand->count(option) > 0)
        throw std::invalid_argument(std::string(option) +
                                    " cannot change a resumed run: it keeps its settings");
    // Continue the run stored in the project: its template, settings and state.
    chosen.robot = stored->settings.templateRobot;
  }
  Loaded l = load(chosen);
  requireTask(l, chosen);
  if (o.out.empty()) throw std::invalid_argument("design needs --out RESULT.json");
  requireOutput(o.out, o.overwrite);
  const Robot robot = *l.robot;

  DesignJob job;
  job.templ = robot;
  job.task = l.project.task;
  job.threads = o.threads;
  if (o.resume) {
    job.settings = stored->settings;
    job.settings.generations = o.generations;
    job.resume = stored->checkpoint;
  } else {
    job.settings = designSettings(o, stored, robot);
  }
  if (job.settings.drives.use) { // the bundled catalogue, and the run's own file on top
    DriveCatalogue catalogue = bundledDriveCatalogue();
    if (!job.settings.drives.catalogueFile.empty())
      catalogue = mergeCatalogues(std::move(catalogue),
                                  loadDriveCatalogue(job.settings.drives.catalogueFile));
    job.settings.drives.catalogue = std::make_shared<const DriveCatalogue>(std::move(catalogue));
  }
  DesignService service(std::move(job)); // throws ValidationError naming every problem

  // SIGINT (Ctrl-C), SIGTERM (kill, a batch system's time limit) and SIGHUP (a closed terminal)
  // stop the run; the finished generations are written as a stopped result.
  g_service = &service;
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, onInterrupt);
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
  DesignRun run = service.run(progress);
  g_service = nullptr;
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, SIG_DFL);
  if (tty) std::fprintf(stderr, "\n");

  Project out = l.project;
  // A resumed run replaces its earlier result robot, never the template it starts from.
  if (o.resume && stored->resultRobot != robot.name)
    std::erase_if(out.robots, [&](const Robot& r) { return r.name == stored->resultRobot; });
  std::string added;
  if (run.bestDesign.size() > 0) {
    const Robot designed = designedRobot(run, robot, out.robots);
    out.robots.push_back(designed);
    run.resultRobot = designed.name;
    added = " with robot '" + designed.name + "'";
  } else {
    added = " with the run's settings only (stopped before its first generation finished)";
  }
  // A new run joins the project's earlier runs; a resumed one replaces the run it continues.
  if (o.resume)
    out.designs.back() = run;
  else
    out.designs.push_back(run);
  saveProject(out, o.out, outputMode(o.overwrite));
  std::cerr << (run.stopped ? "stopped; " : "") << "best fitness " << text(run.bestFitness)
            << " (QEP " << text(run.best.qep) << ", " << run.best.reached << " of "
            << l.project.task.waypoints.size() << " waypoints reached"
            << (run.settings.gci.use ? ", GCI " + text(run.best.gci) : std::string())
            << (run.settings.path.use ? ", " + std::to_string(run.best.pathEvents) + " path events"
                                      : std::string())
            << (!run.settings.drives.use      ? std::string()
                : run.best.driveFailures == 0 ? ", drives " + text(run.best.driveMass, 4) +
                                                    " kg at worst " +
                                                    utilisationText(run.best.driveUtilisation)
                : run.best.driveFailures > 0
                    ? ", no passing drive for " + std::to_string(run.best.driveFailures) +
                          " joint" + (run.best.driveFailures == 1 ? "" : "s")
                    : ", drives not sized (the path has events)")
            << ") after "
            << generationsRun(run.history) << " generations; wrote " << o.out << added << "\n";
  return 0;
}

} // namespace

void addDesignCommand(CLI::App& app, Options& o) {
  CLI::App* des = app.add_subcommand(
      "design", "optimise the robot's DH parameters and masses for the task (EvoNorm, NSGA-II or CMA-ES)");
  des->add_option("project", o.project, "project file (JSON)")->required();
  des->add_option("--robot", o.robot, "template robot, name or 0-based index");
  des->add_option(
      "--algorithm", o.algorithm,
      "evonorm (default), nsga2 (Pareto front over QEP and the indices) or cmaes (either fitness)");
  des->add_option("--population", o.population, "individuals per generation (default 100)")
      ->check(CLI::Range(2, 1 << 24));
  des->add_option("--generations", o.generations, "generations (default 100)")
      ->check(CLI::Range(1, 1 << 24));
  des->add_option("--seed", o.seed,
                  "random seed (default 1); the result is the same at any thread count")
      ->check(kNotNegative);
  des->add_option("--threads", o.threads,
                  "threads (default: all cores; at most 4 per core are started)")
      ->check(CLI::Range(0, 1 << 16));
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
  des->add_option("--gci", o.gciWeight,
                  "add the GCI over the workspace (or the task's region) with this weight: a "
                  "term of the weighted fitness, an objective of NSGA-II (0: off)")
      ->check(CLI::NonNegativeNumber);
  des->add_option("--gci-samples", o.gciSamples,
                  "joint-space samples of the GCI per design (default 1024)");
  des->add_flag("--path", o.pathMode,
                "path mode: judge each design on the task's timed path (feasibility as a "
                "constraint of the weighted fitness or an objective of NSGA-II, the path's "
                "index means)");
  des->add_option("--path-dt", o.pathStep, "time step of path mode in seconds (default 0.05)")
      ->check(CLI::PositiveNumber);
  des->add_option("--drives", o.drives,
                  "path mode: size each design's drives from the catalogue and minimise their "
                  "total mass or worst utilisation (mass|utilisation): a term of the weighted "
                  "fitness, an objective of NSGA-II");
  des->add_option("--drive-weight", o.driveWeight, "weight of the drives' term (default 1)")
      ->check(CLI::NonNegativeNumber);
  des->add_option("--drive-margin", o.driveMargin,
                  "safety margin of the drive sizing (default 0.2)")
      ->check(CLI::NonNegativeNumber);
  des->add_option("--catalogue", o.catalogue,
                  "a drive catalogue file added to the bundled one (for --drives)");
  des->add_option("-o,--out", o.out,
                  "result project: the input plus the designed robot and the run")
      ->required();
  des->add_flag("--force", o.overwrite, "replace the --out file if it exists");
  des->add_flag(
      "--resume", o.resume,
      "continue the EvoNorm run stored in PROJECT (a design result) up to --generations in all");
  des->callback(verb([&o] { return runDesign(o); }));
}

} // namespace ms::cli
