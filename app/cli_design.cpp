// manipulator-cli's design verb: a design run of the core's design service on a project.

#include "cli_common.hpp"
#include "cli_output.hpp"

#include "design/design_fields.hpp"
#include "design/design_request.hpp"
#include "design/design_service.hpp"
#include "drive/drive_check.hpp"
#include "io/design_json.hpp"
#include "io/drive_catalogue.hpp"
#include "io/atomic_file.hpp"
#include "io/structure_export.hpp"
#include "model/validation.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <tuple>
#include <unistd.h>

namespace ms::cli {
namespace {

DesignService* g_service = nullptr;

extern "C" void onInterrupt(int) {
  if (g_service) g_service->stop(); // atomic stores: safe in a signal handler
}

/// The settings fields given on the command line (their options come from the field table), in
/// the table's order.
std::vector<FieldOverride> givenFields(const Options& o) {
  std::vector<FieldOverride> out;
  for (const SettingsField& f : settingsFields()) {
    if (f.flag.empty() || o.designCommand->count(std::string(f.flag)) == 0) continue;
    const std::string name(f.name);
    out.push_back({&f, f.kind == FieldKind::Flag ? (o.designFlags.at(name) ? "true" : "false")
                                                 : o.designFields.at(name)});
  }
  return out;
}

/// The options of a new run that are not settings fields: the lists of the design space,
/// choices and criteria, and the structure-free set-up (a resumed run refuses them too).
constexpr const char* kRequestOptions[] = {"--free",  "--bounds",        "--indices",
                                           "--structure", "--reach",     "--twists",
                                           "--revolute-only", "--choose", "--drive-genes"};

/// The design settings: those stored in the project's "design" section (when they are for this
/// template) or `base`, then the command line's fields (requestedSettings()), then its lists.
DesignSettings designSettings(const Options& o, const std::optional<DesignRun>& stored,
                              const Robot& robot, const DesignSettings* base) {
  DesignSettings s = requestedSettings(robot.name, stored, givenFields(o), base);
  const CLI::App& cmd = *o.designCommand;
  const auto given = [&](const char* option) { return cmd.count(option) > 0; };

  if (given("--free")) {
    const DesignSpace defaults = DesignSpace::thesisDefault(robot);
    std::vector<DesignParameter> chosen;
    for (const std::string& name : splitList(o.free)) {
      // The structure's discrete quantities: the number of joints (1 to the template's, or the
      // range of --bounds joints=MIN:MAX) and a joint's type.
      if (name == "joints" || (name.rfind("type", 0) == 0 && name.size() > 4)) {
        std::vector<double> values;
        if (name == "joints")
          for (int n = 1; n <= robot.dof(); ++n)
            values.push_back(n);
        else
          values = {0.0, 1.0};
        DesignChoice c = parseDesignChoice(name, values);
        std::erase_if(s.choices, [&](const DesignChoice& d) {
          return d.kind == c.kind && (c.kind == ChoiceKind::Joints || d.joint == c.joint);
        });
        s.choices.push_back(std::move(c));
        continue;
      }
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
    // With --free, the bounds set or add to its quantities; alone, they are the design space:
    // the run designs what they name and nothing else (they used to add to the default space,
    // so a SCARA given the bounds of its lengths came back with new twists' lengths too).
    if (!given("--free")) s.parameters.clear();

    for (const std::string& item : splitList(o.bounds)) {
      const auto eq = item.find('='), colon = item.find(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq)
        throw std::invalid_argument("--bounds " + item +
                                    ": expected NAME=LOWER:UPPER, e.g. a2=0.1:0.9");
      const std::vector<double> lo = parseList(item.substr(eq + 1, colon - eq - 1), "--bounds");
      const std::vector<double> hi = parseList(item.substr(colon + 1), "--bounds");
      if (lo.size() != 1 || hi.size() != 1)
        throw std::invalid_argument("--bounds " + item + ": expected NAME=LOWER:UPPER");
      if (item.substr(0, eq) == "joints") {
        // Checked before the choice is filled, value by value (1:1e9 would take 8 GB).
        if (lo[0] != std::round(lo[0]) || hi[0] != std::round(hi[0]) || lo[0] < 1 ||
            hi[0] < lo[0] || hi[0] > kMaxJoints)
          throw std::invalid_argument("--bounds " + item +
                                      ": the joints are whole numbers with 1 <= MIN <= MAX <= " +
                                      std::to_string(kMaxJoints));
        DesignChoice c{ChoiceKind::Joints, 0, {}};
        for (double n = lo[0]; n <= hi[0]; n += 1.0)
          c.values.push_back(n);
        std::erase_if(s.choices, [](const DesignChoice& d) { return d.kind == ChoiceKind::Joints; });
        s.choices.push_back(std::move(c));
        continue;
      }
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
  for (const std::string& item : o.choices) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--choose " + item +
                                  ": expected NAME=V1,V2,..., e.g. alpha2=0,1.5708,free");
    std::vector<double> values;
    for (const std::string& v : splitList(item.substr(eq + 1))) {
      if (v == "free") values.push_back(std::numeric_limits<double>::quiet_NaN());
      else if (v == "revolute" || v == "R") values.push_back(0.0);
      else if (v == "prismatic" || v == "P") values.push_back(1.0);
      else values.push_back(parseList(v, "--choose").at(0));
    }
    DesignChoice c = parseDesignChoice(item.substr(0, eq), values);
    std::erase_if(s.choices, [&](const DesignChoice& d) {
      return d.kind == c.kind && (c.kind == ChoiceKind::Joints || d.joint == c.joint);
    });
    s.choices.push_back(std::move(c));
  }
  if (given("--indices")) {
    s.useIndex.fill(false);
    for (const std::string& item : splitList(o.indices)) {
      const auto colon = item.find(':');
      const std::string name = item.substr(0, colon);
      const auto index = indexFromName(name);
      if (!index)
        throw std::invalid_argument("--indices: '" + name + "' is not a criterion (" +
                                    indexNameList() + ")");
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
    if (o.designCommand->count("--generations") == 0)
      throw std::invalid_argument("--resume needs --generations, the number of generations in all");
    // Continue the run stored in the project: its template, settings and state.
    chosen.robot = stored->settings.templateRobot;
  }
  // Structure-free design starts from a generic arm, which joins the result project as the
  // run's template (so the run can be resumed and its structures rebuilt).
  const bool structureFree = o.designCommand->count("--structure") > 0;
  if (structureFree && o.designCommand->count("--robot") > 0)
    throw std::invalid_argument("--structure starts from a generic arm: leave out --robot");
  Loaded l;
  Robot generic;
  std::optional<DesignSettings> base;
  if (structureFree) {
    l.project = loadProject(o.project);
    requireTask(l, chosen);
    int lo = 0, hi = 0;
    std::vector<double> twists;
    try {
      std::tie(lo, hi) = parseJointRange(o.structure);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--structure " + std::string(e.what()));
    }
    try {
      twists = parseTwistList(o.twists);
    } catch (const std::invalid_argument& e) { // not a twist, or one twice
      throw std::invalid_argument("--twists: " + std::string(e.what()));
    }
    const double reach = o.reach > 0.0 ? o.reach : defaultReach(l.project.task);
    base = structureSettings(lo, hi, reach, !o.revoluteOnly, twists);
    generic = genericArm(hi, reach);
    generic.name = uniqueRobotName(generic.name, l.project.robots);
  } else {
    l = load(chosen);
    requireTask(l, chosen);
  }
  if (o.out.empty()) throw std::invalid_argument("design needs --out RESULT.json");
  requireOutput(o.out, o.overwrite);
  const Robot robot = structureFree ? generic : *l.robot;

  DesignJob job;
  job.templ = robot;
  job.task = l.project.task;
  job.threads = o.threads;
  if (o.resume) {
    // The stored run's settings with the new total: any other setting given is refused.
    std::vector<std::string> changed;
    int generations = stored->settings.generations;
    for (const FieldOverride& f : givenFields(o)) {
      if (f.field->name != "generations") {
        changed.emplace_back(f.field->flag);
        continue;
      }
      DesignSettings total;
      applyOverrides(total, {f});
      generations = total.generations;
    }
    for (const char* option : kRequestOptions)
      if (o.designCommand->count(option) > 0) changed.emplace_back(option);
    try {
      job.settings = resumedSettings(*stored, generations, changed);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(o.project + ": " + e.what());
    }
    job.resume = stored->checkpoint;
  } else {
    job.settings = designSettings(o, stored, robot, base ? &*base : nullptr);
  }
  if (job.settings.drives.use) { // the bundled catalogue, and the run's own file on top
    loadRunCatalogue(job.settings.drives);
    if (o.driveGenes && !o.resume) setDriveChoices(job.settings, robot);
  } else if (o.driveGenes) {
    throw std::invalid_argument("--drive-genes needs --drives mass|utilisation (and --path)");
  }
  DesignService service(std::move(job)); // throws ValidationError naming every problem
  // What the run designs, before it starts: the free variables with their bounds, the choices
  // with their number of values, and the memory it will hold.
  {
    const DesignSpace& space = service.space();
    std::cerr << "designing " << space.size() << " variable" << (space.size() == 1 ? "" : "s")
              << " of '" << robot.name << "':";
    for (const DesignParameter& p : space.parameters)
      std::cerr << " " << p.name() << " in [" << text(p.lower, 4) << ", " << text(p.upper, 4)
                << "]";
    for (const DesignChoice& c : space.choices)
      std::cerr << " " << c.name() << " (" << c.levels() << " values)";
    std::cerr << "; " << service.job().settings.population << " x "
              << service.job().settings.generations << " evaluations, about "
              << text(estimatedRunBytes(service.job().settings, space) / (1024.0 * 1024.0), 3)
              << " MiB of memory\n";
  }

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
  if (structureFree) out.robots.push_back(robot);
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
  if (o.resume) {
    run.id = stored->id; // a resumed run keeps its id
    out.designs.back() = run;
  } else {
    run.id = uniqueRunId(run.id, out.designs);
    out.designs.push_back(run);
  }
  saveProject(out, o.out, outputMode(o.overwrite));
  const auto drivesText = [&]() -> std::string {
    if (!run.settings.drives.use) return {};
    const auto& d = run.best.drives;
    if (!d) return ", drives not sized (the path has events)";
    if (d->failures == 0)
      return ", drives " + text(d->mass, 4) + " kg at worst " + utilisationText(d->utilisation);
    return ", no passing drive for " + std::to_string(d->failures) + " joint" +
           (d->failures == 1 ? "" : "s");
  };
  std::cerr << (run.stopped ? "stopped; " : "") << "best fitness " << text(run.bestFitness)
            << " (QEP " << text(run.best.qep) << ", " << run.best.reached << " of "
            << l.project.task.waypoints.size() << " waypoints reached"
            << (run.settings.gci.use && run.best.gci ? ", GCI " + text(*run.best.gci)
                                                     : std::string())
            << (run.settings.path.use && run.best.pathEvents
                    ? ", " + std::to_string(*run.best.pathEvents) + " path events"
                    : std::string())
            << drivesText() << ") after "
            << generationsRun(run.history) << " generations; wrote " << o.out << added << "\n";
  if (run.bestDesign.size() == service.space().size() && run.bestDesign.size() > 0) {
    // The designed values, in the order announced before the run.
    const DesignSpace& space = service.space();
    std::cerr << "designed:";
    for (std::size_t k = 0; k < space.parameters.size(); ++k)
      std::cerr << " " << space.parameters[k].name() << " = "
                << text(run.bestDesign(static_cast<Eigen::Index>(k)), 6);
    for (std::size_t k = 0; k < space.choices.size(); ++k) {
      const DesignChoice& c = space.choices[k];
      const auto level = static_cast<std::size_t>(
          run.bestDesign(static_cast<Eigen::Index>(space.parameters.size() + k)));
      const double v = level < c.values.size() ? c.values[level] : std::nan("");
      std::cerr << " " << c.name() << " = "
                << (c.kind == ChoiceKind::Type      ? std::string(v == 0.0 ? "R" : "P")
                    : c.kind == ChoiceKind::Drive   ? "pair " + std::to_string(level + 1)
                    : std::isnan(v)                 ? std::string("free")
                                                    : text(v, 6));
    }
    std::cerr << "\n";
  }
  if (!run.structures.empty()) {
    std::cerr << run.structures.size() << " structures kept; the best:\n";
    for (std::size_t k = 0; k < std::min<std::size_t>(5, run.structures.size()); ++k) {
      const StructureBest& b = run.structures[k];
      std::cerr << "  " << k + 1 << ". " << b.key << ": fitness " << text(b.fitness) << ", "
                << b.evaluation.reached << " of " << l.project.task.waypoints.size()
                << " reached" << (b.family.empty() ? "" : ", " + b.family) << "\n";
    }
  }
  if (!o.structuresOut.empty()) {
    requireOutput(o.structuresOut, o.overwrite);
    const std::string suffix = std::filesystem::path(o.structuresOut).extension().string();
    const TableFormat format = suffix == ".csv"   ? TableFormat::Csv
                               : suffix == ".md"  ? TableFormat::Markdown
                               : suffix == ".tex" ? TableFormat::Latex
                                                  : TableFormat::Text;
    writeFileAtomically(o.structuresOut, structureTable(run, robot, format),
                        outputMode(o.overwrite));
    std::cerr << "wrote the structure table " << o.structuresOut << "\n";
  }
  return 0;
}

} // namespace

void addDesignCommand(CLI::App& app, Options& o) {
  CLI::App* des = app.add_subcommand(
      "design", "optimise the robot's DH parameters and masses for the task (EvoNorm, NSGA-II or CMA-ES)");
  des->add_option("project", o.project, "project file (JSON)")->required();
  des->add_option("--robot", o.robot, "template robot, name or 0-based index");
  // Every settings field with an option, from the field table (design/design_fields.hpp).
  const DesignSettings defaults;
  for (const SettingsField& f : settingsFields()) {
    if (f.flag.empty()) continue;
    std::string help(f.help);
    // A weight or word that switches its term on: off unless given.
    const bool off = !f.switchOf.empty() && !std::get<bool>(settingsField(f.switchOf)->get(defaults));
    if (f.kind == FieldKind::Word) {
      bool saysDefault = false;
      help += ": ";
      for (const FieldWord& w : f.words) {
        help += std::string(&w == &f.words.front() ? "" : &w == &f.words.back() ? " or " : ", ") +
                std::string(w.name) + (w.help.empty() ? "" : " " + std::string(w.help));
        saysDefault = saysDefault || w.help.find("default") != std::string_view::npos;
      }
      if (!saysDefault && !off) help += " (default " + fieldText(f, defaults) + ")";
    } else if (f.kind != FieldKind::Flag && f.kind != FieldKind::Text && !off) {
      help += " (default " + fieldText(f, defaults) + ")";
    }
    if (off) help += f.kind == FieldKind::Real ? " (0 or by default: off)" : " (by default: off)";
    const std::string flag(f.flag), name(f.name);
    if (f.kind == FieldKind::Flag) {
      des->add_flag(flag, o.designFlags[name], help);
      continue;
    }
    // Checked as the command line is read (a usage error, exit status 2), as the files are.
    const CLI::Validator inRange(
        [&f](std::string& value) -> std::string {
          try {
            parseField(f, value);
            return {};
          } catch (const std::invalid_argument& e) {
            return e.what();
          }
        },
        "");
    des->add_option(flag, o.designFields[name], help)
        ->check(inRange)
        ->type_name(f.kind == FieldKind::Integer ? "INT"
                    : f.kind == FieldKind::Real  ? "NUMBER"
                    : f.kind == FieldKind::Word  ? "WORD"
                                                 : "TEXT");
  }
  des->add_option("--threads", o.threads,
                  "threads (default: all cores; at most 4 per core are started)")
      ->check(CLI::Range(0, 1 << 16));
  des->add_flag("--jsonl", o.jsonLines, "print one JSON line per generation on stdout");
  des->add_option("--free", o.free,
                  "free quantities, comma separated, e.g. a2,a3,d1,mass2 (default: every DH "
                  "length and mass, as the thesis); joints and type2 free the number of joints "
                  "and a joint's type");
  des->add_option("--bounds", o.bounds,
                  "bounds of free quantities, e.g. a2=0.1:0.9,mass3=0.5:2: alone, exactly what the run designs; with --free, added to its quantities; "
                  "joints=3:6 the range of the number of joints");
  des->add_option("--indices", o.indices,
                  "criteria in the fitness, e.g. CN,KM,DM or KM:lower to reverse a direction, "
                  "from " + indexNameList() + " (default: the thesis' six, in their directions)");
  o.designCommand = des;
  des->add_option("--structure", o.structure,
                  "structure-free design from a generic arm of MIN..MAX joints (e.g. 3..6): the "
                  "number of joints, each joint's type and twist, and zero or free lengths are "
                  "chosen by the search (EvoNorm or NSGA-II)");
  des->add_option("--reach", o.reach,
                  "reach of the generic arm in m (default: 1.25 x the farthest waypoint)")
      ->check(kPositive);
  des->add_option("--twists", o.twists,
                  "the twists a joint may take, in degrees, \"free\" for any within +-90 "
                  "(default 0,90,-90)");
  des->add_flag("--revolute-only", o.revoluteOnly, "--structure: every joint revolute");
  des->add_option("--choose", o.choices,
                  "a choice on the template, NAME=V1,V2,...: joints=3,4, type2=R,P, "
                  "alpha3=0,1.5708,free (rad), a4=0,free (m); may be repeated");
  des->add_flag("--drive-genes", o.driveGenes,
                "with --drives: each joint's motor and gearbox are genes of the search (checked "
                "on the path) instead of sized for each design");
  des->add_option("--structures", o.structuresOut,
                  "write the table of structures met (.csv, .md, .tex or text)");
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
