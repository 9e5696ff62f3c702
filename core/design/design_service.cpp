#include "design/design_service.hpp"

#include "design/design_fields.hpp"
#include "design/design_request.hpp"

#include "analysis/task_analysis.hpp"
#include "drive/sizing.hpp"
#include "trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string_view>

#include <unistd.h>

namespace ms {

DesignSpace DesignSettings::space(const Robot& robot) const {
  DesignSpace s = DesignSpace::thesisDefault(robot);
  if (!parameters.empty()) s.parameters = parameters;
  s.choices = choices;
  s.prismaticLower = prismaticLower;
  s.prismaticUpper = prismaticUpper;
  s.revoluteLower = revoluteLower;
  s.revoluteUpper = revoluteUpper;
  s.driveCatalogue = drives.catalogue;
  return s;
}

DesignOptions DesignSettings::options() const {
  DesignOptions o;
  static_cast<FitnessSettings&>(o) = *this; // the fitness part, whole
  o.evonorm.population = population;
  o.evonorm.generations = generations;
  o.evonorm.seed = seed;
  o.seedWithTemplate = seeded;
  o.structureShare = structureShare;
  return o;
}

std::vector<Problem> validate(const DesignSettings& s) {
  std::vector<Problem> out;
  // What the algorithm supports, from the algorithms table: the thesis' scalar fitness has no
  // path, GCI or structure term, which a multi-objective algorithm takes as objectives.
  const AlgorithmInfo& algorithm = algorithmInfo(s.algorithm);
  const bool thesisScalar = s.fitness == FitnessForm::Thesis && !algorithm.multiObjective;
  const std::string objectives = algorithmTitlesWhere(&AlgorithmInfo::multiObjective);
  if (s.population < 2)
    out.push_back({"population", "is " + std::to_string(s.population) + "; it must be at least 2",
                   ProblemCode::TooSmall, {static_cast<double>(s.population), 2.0}});
  if (s.generations < 1)
    out.push_back({"generations",
                   "is " + std::to_string(s.generations) + "; it must be at least 1",
                   ProblemCode::TooSmall, {static_cast<double>(s.generations), 1.0}});
  for (std::size_t k = 0; k < kIndexCount; ++k)
    if (!std::isfinite(s.weights[k]) || s.weights[k] < 0.0)
      out.push_back({"indices[" + std::to_string(k) + "].weight",
                     "the weight must be finite and not negative", ProblemCode::NegativeWeight,
                     {s.weights[k]}});
  if (s.path.use) {
    if (!(s.path.timeStep > 0.0) || !std::isfinite(s.path.timeStep) || s.path.timeStep > 10.0)
      out.push_back({"path.time_step", "the time step must be positive (at most 10 s)",
                     ProblemCode::NotPositive, {s.path.timeStep}});
    if (thesisScalar)
      out.push_back({"path", "path mode needs the weighted fitness or " + objectives +
                                 "; the thesis' fitness (Eq. 3.3.2) has no path term",
                     ProblemCode::PathNeedsWeighted, {}});
  }
  if (s.drives.use) {
    if (!s.path.use)
      out.push_back({"drives", "drive sizing needs path mode: the drives are sized on the path",
                     ProblemCode::DrivesNeedPath, {}});
    if (!std::isfinite(s.drives.weight) || s.drives.weight < 0.0)
      out.push_back({"drives.weight", "the weight must be finite and not negative",
                     ProblemCode::NegativeWeight, {s.drives.weight}});
    if (!std::isfinite(s.drives.margin) || s.drives.margin < 0.0)
      out.push_back({"drives.margin", "the safety margin must be finite and not negative",
                     ProblemCode::Negative, {s.drives.margin}});
  }
  if (s.gci.use) {
    if (!std::isfinite(s.gci.weight) || s.gci.weight < 0.0)
      out.push_back({"gci.weight", "the weight must be finite and not negative",
                     ProblemCode::NegativeWeight, {s.gci.weight}});
    if (s.gci.samples < kMinGciSamples)
      out.push_back({"gci.samples",
                     "is " + std::to_string(s.gci.samples) + "; it must be at least " +
                         std::to_string(kMinGciSamples),
                     ProblemCode::TooSmall,
                     {static_cast<double>(s.gci.samples), static_cast<double>(kMinGciSamples)}});
    if (s.gci.samples > kMaxGciSamples)
      out.push_back({"gci.samples",
                     "is " + std::to_string(s.gci.samples) + "; at most " +
                         std::to_string(kMaxGciSamples) + " per design",
                     ProblemCode::TooLarge,
                     {static_cast<double>(s.gci.samples), static_cast<double>(kMaxGciSamples)}});
    if (thesisScalar)
      out.push_back({"gci", "the GCI is a term of the weighted fitness and an objective of " +
                                objectives + "; the thesis' fitness (Eq. 3.3.2) has none",
                     ProblemCode::GciNeedsWeighted, {}});
  }
  if (s.structure.any()) {
    for (double w : {s.structure.jointsWeight, s.structure.closedFormWeight})
      if (!std::isfinite(w) || w < 0.0)
        out.push_back({"structure.weight", "the weight must be finite and not negative",
                       ProblemCode::NegativeWeight, {w}});
    if (thesisScalar)
      out.push_back({"structure", "the structure's terms belong to the weighted fitness and " +
                                      objectives + "; the thesis' fitness (Eq. 3.3.2) has none",
                     ProblemCode::StructureNeedsWeighted, {}});
  }
  const bool driveGenes = std::any_of(s.choices.begin(), s.choices.end(), [](const DesignChoice& c) {
    return c.kind == ChoiceKind::Drive;
  });
  if (driveGenes && !s.drives.use)
    out.push_back({"choices", "drive choices need drive sizing in path mode (--drives): the "
                              "chosen drives are checked on the path",
                   ProblemCode::DrivesNeedPath, {}});
  if (!s.choices.empty()) {
    if (!algorithm.discrete)
      out.push_back({"choices", std::string(algorithm.title) +
                                    " has no discrete variables; choose the structure with " +
                                    algorithmTitlesWhere(&AlgorithmInfo::discrete),
                     ProblemCode::ChoicesNeedAlgorithm, {}});
    if (!(s.structureShare > 0.0 && s.structureShare <= 1.0))
      out.push_back({"structure.share", "the share per structure must be in (0, 1]",
                     ProblemCode::NotPositive, {s.structureShare}});
  }
  return out;
}

DesignParameter parseDesignParameter(const std::string& name, double lower, double upper) {
  static constexpr DesignQuantity kAll[] = {
      DesignQuantity::Theta, DesignQuantity::D,      DesignQuantity::A,
      DesignQuantity::Alpha, DesignQuantity::Offset, DesignQuantity::Mass,
      DesignQuantity::ComX,  DesignQuantity::ComY,   DesignQuantity::ComZ};
  // Longest quantity name first, so that "alpha2" is not read as "a" + "lpha2".
  std::size_t bestLength = 0;
  DesignQuantity quantity = DesignQuantity::A;
  for (DesignQuantity q : kAll) {
    const std::string_view n = designQuantityName(q);
    if (name.size() > n.size() && name.compare(0, n.size(), n) == 0 && n.size() > bestLength) {
      bestLength = n.size();
      quantity = q;
    }
  }
  const std::string digits = bestLength ? name.substr(bestLength) : "";
  if (bestLength == 0 || digits.empty() ||
      digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 3)
    throw std::invalid_argument(
        "'" + name +
        "' is not a design quantity: expected theta, d, a, alpha, offset, mass, com_x, com_y or "
        "com_z followed by the 1-based joint number, e.g. a2");
  const int joint = std::stoi(digits) - 1;
  if (joint < 0) throw std::invalid_argument("'" + name + "': joints are numbered from 1");
  return {joint, quantity, lower, upper};
}

DesignChoice parseDesignChoice(const std::string& name, std::vector<double> values) {
  DesignChoice c;
  c.values = std::move(values);
  // Each value is one option: a value given twice would silently double its share.
  for (std::size_t i = 0; i < c.values.size(); ++i)
    for (std::size_t j = i + 1; j < c.values.size(); ++j)
      if (c.values[i] == c.values[j] || (std::isnan(c.values[i]) && std::isnan(c.values[j]))) {
        char shown[32];
        std::snprintf(shown, sizeof shown, "%.6g", c.values[i]);
        throw std::invalid_argument("'" + name + "': the value " +
                                    (std::isnan(c.values[i]) ? std::string("free") : shown) +
                                    " is listed twice; each value is one option");
      }
  if (name == "joints") {
    c.kind = ChoiceKind::Joints;
    return c;
  }
  static constexpr std::pair<const char*, ChoiceKind> kKinds[] = {
      {"type", ChoiceKind::Type}, {"alpha", ChoiceKind::Alpha}, {"drive", ChoiceKind::Drive},
      {"a", ChoiceKind::A}, {"d", ChoiceKind::D}};
  for (const auto& [prefix, kind] : kKinds) {
    const std::string p = prefix;
    const std::string digits = name.size() > p.size() && name.compare(0, p.size(), p) == 0
                                   ? name.substr(p.size())
                                   : "";
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 3)
      continue;
    c.kind = kind;
    c.joint = std::stoi(digits) - 1;
    if (c.joint < 0) throw std::invalid_argument("'" + name + "': joints are numbered from 1");
    return c;
  }
  throw std::invalid_argument("'" + name +
                              "' is not a choice: expected joints, or type, alpha, a, d or drive "
                              "followed by the 1-based joint number, e.g. alpha2");
}

namespace {

/// A checkpoint must be the state of a run of these settings over this space: its population
/// the settings' size, each individual the space's size and within its bounds, its generation
/// the number of reports it holds. A file edited or mixed up otherwise would run on nonsense.
std::vector<Problem> checkpointProblems(const DesignCheckpoint& c, const DesignSettings& s,
                                        const DesignSpace& space) {
  std::vector<Problem> out;
  auto bad = [&](const std::string& path, const std::string& why) {
    out.push_back({"checkpoint." + path, why, ProblemCode::BadCheckpoint, {}});
  };
  const auto& pop = c.evonorm.population;
  if (static_cast<int>(pop.size()) != s.population)
    bad("evonorm.population", "has " + std::to_string(pop.size()) +
                                  " individuals; the run's population is " +
                                  std::to_string(s.population));
  const Eigen::VectorXd lower = space.lower(), upper = space.upper();
  for (std::size_t i = 0; i < pop.size() && out.empty(); ++i) {
    const Eigen::VectorXd& x = pop[i];
    const std::string path = "evonorm.population[" + std::to_string(i) + "]";
    if (x.size() != space.size()) {
      bad(path, "has " + std::to_string(x.size()) + " values; the design space has " +
                    std::to_string(space.size()));
      break;
    }
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const bool discrete = k >= space.continuousSize();
      const std::string name =
          discrete ? space.choices[static_cast<std::size_t>(k - space.continuousSize())].name()
                   : space.parameters[static_cast<std::size_t>(k)].name();
      if (!(x(k) >= lower(k) && x(k) <= upper(k)) || (discrete && x(k) != std::round(x(k)))) {
        bad(path + "[" + std::to_string(k) + "]",
            discrete ? "is not a level of the choice " + name
                     : "is outside the bounds of " + name);
        break;
      }
    }
  }
  for (std::size_t i = 1; i < c.history.size() && out.empty(); ++i)
    if (c.history[i].generation <= c.history[i - 1].generation)
      bad("history[" + std::to_string(i) + "].generation",
          "is " + std::to_string(c.history[i].generation) +
              "; the generations must increase from report to report");
  if (c.evonorm.generation != generationsRun(c.history))
    bad("evonorm.generation", "is " + std::to_string(c.evonorm.generation) + " but the history ends at generation " +
                                  std::to_string(generationsRun(c.history) - 1));
  if (c.bestDesign.size() != 0 && c.bestDesign.size() != space.size())
    bad("best_design", "has " + std::to_string(c.bestDesign.size()) +
                           " values; the design space has " + std::to_string(space.size()));
  if (c.evonorm.rng.empty()) bad("evonorm.rng", "is empty");
  return out;
}

} // namespace

double estimatedRunBytes(const DesignSettings& s, const DesignSpace& space) {
  const MemoryCost& c = algorithmInfo(s.algorithm).memory;
  const double n = s.population;
  return n * (c.perIndividual + c.perGene * space.size()) + c.perPair * n * n;
}

double physicalMemoryBytes() {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && size > 0) return static_cast<double>(pages) * static_cast<double>(size);
#endif
  return 0.0;
}

std::optional<Problem> memoryProblem(double needed, double available) {
  if (!(available > 0.0) || needed <= available) return std::nullopt;
  const auto gib = [](double b) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GiB", b / (1024.0 * 1024.0 * 1024.0));
    return std::string(text);
  };
  return Problem{"population",
                 "the run needs about " + gib(needed) + " of memory and this machine has " +
                     gib(available) + "; choose a smaller population",
                 ProblemCode::TooMuchMemory,
                 {needed, available}};
}

std::vector<Problem> validate(const DesignJob& job) {
  std::vector<Problem> out = validate(job.settings);
  const DesignSpace checkedSpace = job.settings.space(job.templ);
  std::vector<Problem> spaceProblems = checkedSpace.problems();
  const bool spaceValid = spaceProblems.empty();
  for (Problem& p : spaceProblems)
    out.push_back(std::move(p));
  // What the result will need, checked before the run rather than when it is saved: the
  // designed robot's name ("<template>-designed" or "<template>-RRPR...", and a "-NN" to make it
  // unique) within the name limit, and the designs at the bounds robots a project can hold.
  constexpr std::size_t kNameRoom = 1 + kMaxJoints + 4; // "-" + the joint types + "-NNN"
  if (job.templ.name.size() + kNameRoom > kMaxNameLength)
    out.push_back({"template.name",
                   "is " + std::to_string(job.templ.name.size()) + " bytes; a design run names "
                   "its robots after the template with up to " + std::to_string(kNameRoom) +
                   " bytes more, so at most " + std::to_string(kMaxNameLength - kNameRoom) +
                   " bytes",
                   ProblemCode::TooLong,
                   {static_cast<double>(job.templ.name.size()),
                    static_cast<double>(kMaxNameLength - kNameRoom)}});
  if (spaceValid && checkedSpace.size() > 0)
    for (const auto& [bound, x] : {std::pair{"lower", checkedSpace.lower()},
                                   std::pair{"upper", checkedSpace.upper()}}) {
      Robot designed = checkedSpace.robotAt(x);
      designed.name = job.templ.name; // the name is checked above
      for (const Problem& p : validate(designed))
        out.push_back({"bounds", "the design at every " + std::string(bound) +
                                     " bound is not a robot a project can hold: " + p.toString(),
                       p.code, p.values});
    }
  if (spaceValid)
    if (auto p = memoryProblem(estimatedRunBytes(job.settings, checkedSpace), physicalMemoryBytes()))
      out.push_back(std::move(*p));
  for (Problem p : validate(job.task)) {
    p.path = "task" + (p.path.empty() ? "" : "." + p.path);
    out.push_back(std::move(p));
  }
  if (job.task.waypoints.empty())
    out.push_back({"task", "the task has no waypoints", ProblemCode::NoWaypoints, {}});
  if (!job.settings.choices.empty()) {
    // Fewer joints than constrained components leaves the task's rows without enough freedom.
    int rows = 0;
    for (const Waypoint& w : job.task.waypoints)
      rows = std::max(rows, w.constrained.count());
    const DesignSpace& space = checkedSpace;
    if (spaceValid && space.minJoints() < rows)
      out.push_back({"choices",
                     "a structure with " + std::to_string(space.minJoints()) +
                         " joints cannot meet the task's " + std::to_string(rows) +
                         " constrained components; allow at least " + std::to_string(rows) +
                         " joints",
                     ProblemCode::TooFewJoints,
                     {static_cast<double>(space.minJoints()), static_cast<double>(rows)}});
  }
  if (job.settings.path.use && !job.task.path)
    out.push_back({"path", "path mode needs the task's path: give its segments", ProblemCode::NoPath, {}});
  if (job.settings.drives.use) {
    const DriveCatalogue* c = job.settings.drives.catalogue.get();
    for (const Joint& j : job.templ.joints) {
      bool pair = false;
      if (c && !c->motors.empty())
        for (const Gearbox& g : c->gearboxes)
          pair = pair || g.linear() != j.isRevolute();
      if (!pair) {
        out.push_back({"drives.catalogue",
                       std::string("the drive catalogue has no motor with a ") +
                           (j.isRevolute() ? "rotary gearbox" : "screw") + " for joint '" +
                           j.name + "'",
                       ProblemCode::NoCatalogue, {}});
        break;
      }
    }
  }
  if (job.resume) {
    if (!canContinue(job.settings.algorithm))
      out.push_back({"algorithm",
                     "only " + algorithmTitlesWhere(&AlgorithmInfo::resumable) +
                         " runs can be continued, not " +
                         std::string(algorithmTitle(job.settings.algorithm)) + " runs",
                     ProblemCode::CannotContinue, {}});
    for (Problem& p : checkpointProblems(*job.resume, job.settings, checkedSpace))
      out.push_back(std::move(p));
    const int done = generationsRun(job.resume->history);
    if (job.settings.generations <= done)
      out.push_back({"generations",
                     std::to_string(job.settings.generations) + " generations are not more than the " +
                         std::to_string(done) + " already run",
                     ProblemCode::NothingToContinue,
                     {static_cast<double>(job.settings.generations), static_cast<double>(done)}});
  }
  return out;
}

double designCharacteristicLength(const Robot& templ, const Task& task) {
  for (const Waypoint& w : task.waypoints)
    if (needsCharacteristicLength(w.constrained))
      return analyzeTask(templ, task).characteristicLength;
  return 0.0;
}

DesignService::DesignService(DesignJob job) : m_job(std::move(job)) {
  std::vector<Problem> problems = validate(m_job);
  if (!problems.empty()) throw ValidationError(std::move(problems));
  m_space = m_job.settings.space(m_job.templ);
  m_control.keepCheckpoint = canContinue(m_job.settings.algorithm);
  if (m_job.resume) m_reports = m_job.resume->history;
}

namespace {

/// The drives of a design sized on its path as the run sized them (empty when its path cannot
/// be planned).
std::vector<std::optional<Drive>> bestDrivesOf(const Robot& robot, const Task& task,
                                               const DesignOptions& o) {
  try {
    TrajectoryOptions to;
    to.timeStep = o.path.timeStep;
    to.characteristicLength = o.characteristicLength;
    const TrajectoryResult plan = planTrajectory(robot, task, to);
    SizingOptions so;
    so.margin = o.drives.margin;
    return sizeDrives(robot, task.path->payload, plan.samples, *o.drives.catalogue, so).robot.drives;
  } catch (const std::exception&) {
    return {};
  }
}

} // namespace

DesignRun DesignService::run(const std::function<void(const GenerationReport&)>& onGeneration) {
  DesignOptions options = m_job.settings.options();
  options.threads = m_job.threads;
  options.characteristicLength = designCharacteristicLength(m_job.templ, m_job.task);
  auto report = [&](const GenerationReport& r) {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      appendToHistory(m_reports, r);
    }
    if (onGeneration) onGeneration(r);
  };
  const Task& task = m_job.task;
  const AlgorithmInfo& algorithm = algorithmInfo(m_job.settings.algorithm);
  const DesignResult result =
      algorithm.run(m_space, task, options, report, &m_control,
                    algorithm.resumable && m_job.resume ? &*m_job.resume : nullptr);
  DesignRun run;
  run.settings = m_job.settings;
  run.settings.parameters = m_space.parameters; // the space actually used, written out in full
  run.id = designRunId(run.settings);
  run.stopped = result.stopped;
  run.bestFitness = result.bestFitness;
  run.best = result.best;
  run.bestDesign = result.bestDesign;
  run.history = result.history;
  run.pareto = result.pareto;
  run.structures = result.structures;
  if (canContinue(m_job.settings.algorithm)) run.checkpoint = result.checkpoint;
  if (options.drives.use && run.best.pathEvents == 0 && run.bestDesign.size() == m_space.size() &&
      m_space.size() > 0)
    run.bestDrives = m_space.hasDriveChoices() // the drives it chose, else the sized ones
                         ? m_space.robotAt(run.bestDesign).drives
                         : bestDrivesOf(m_space.robotAt(run.bestDesign), task, options);
  std::lock_guard<std::mutex> lock(m_mutex);
  m_result = run;
  return run;
}

DesignRun DesignService::snapshot() const {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_result) return *m_result;
  }
  DesignRun run;
  run.settings = m_job.settings;
  run.settings.parameters = m_space.parameters;
  run.id = designRunId(run.settings);
  run.stopped = true; // not finished (yet)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    run.history = m_reports;
  }
  if (!run.history.empty()) {
    const GenerationReport& last = run.history.back();
    run.bestFitness = last.bestFitness;
    run.best = last.best;
    run.bestDesign = last.bestDesign;
    run.pareto = last.pareto;
    run.structures = last.structures;
  }
  if (m_control.keepCheckpoint) {
    // The checkpoint may be a generation ahead of the reports: the run is written as the
    // checkpoint has it, so that it continues exactly.
    std::optional<DesignCheckpoint> latest = m_control.latestCheckpoint();
    if (!latest) latest = m_job.resume;
    if (latest) {
      run.history = latest->history;
      run.bestFitness = latest->bestFitness;
      run.best = latest->best;
      run.bestDesign = latest->bestDesign;
      run.structures = latest->structures;
      run.checkpoint = std::move(latest);
    }
  }
  return run;
}

Robot designedRobot(const DesignRun& run, const Robot& templ, const std::vector<Robot>& existing) {
  if (run.bestDesign.size() == 0) throw std::invalid_argument("the design run has no best design yet");
  return designedRobotAt(run.settings, run.bestDesign, templ, existing, run.bestDrives);
}

Robot structureRobot(const DesignRun& run, std::size_t index, const Robot& templ,
                     const std::vector<Robot>& existing) {
  if (index >= run.structures.size())
    throw std::out_of_range("the design run has no structure " + std::to_string(index + 1));
  const StructureBest& b = run.structures[index];
  const DesignSpace space = run.settings.space(templ);
  if (b.design.size() != space.size())
    throw std::invalid_argument("structure " + std::to_string(index + 1) +
                                " does not belong to this run's design space");
  Robot designed = space.robotAt(b.design);
  for (Link& l : designed.links)
    l.shapes.clear();
  std::string types;
  for (const Joint& j : designed.joints)
    types += j.isRevolute() ? 'R' : 'P';
  designed.name = uniqueRobotName(templ.name + "-" + types, existing);
  designed.description = "Best " + b.key + " structure of a " +
                         std::string(algorithmTitle(run.settings.algorithm)) + " run from '" +
                         templ.name + "' (seed " + std::to_string(run.settings.seed) + ")";
  return designed;
}

std::vector<DesignChoice> driveChoices(const Robot& templ, const DriveCatalogue& catalogue,
                                       const std::vector<DesignChoice>& choices) {
  std::vector<DesignChoice> out;
  const std::size_t revolute = drivePairs(catalogue, true).size(),
                    prismatic = drivePairs(catalogue, false).size();
  for (int i = 0; i < templ.dof(); ++i) {
    const bool typeChosen = std::any_of(choices.begin(), choices.end(), [&](const DesignChoice& c) {
      return c.kind == ChoiceKind::Type && c.joint == i;
    });
    const std::size_t n = typeChosen ? std::max(revolute, prismatic)
                          : templ.joints[static_cast<std::size_t>(i)].isRevolute() ? revolute
                                                                                    : prismatic;
    DesignChoice c{ChoiceKind::Drive, i, {}};
    for (std::size_t k = 0; k < n; ++k)
      c.values.push_back(static_cast<double>(k));
    out.push_back(std::move(c));
  }
  return out;
}

Robot genericArm(int joints, double reach) {
  if (joints < 1 || joints > kMaxJoints)
    throw std::invalid_argument("a generic arm has 1 to " + std::to_string(kMaxJoints) +
                                " joints, not " + std::to_string(joints));
  if (!(reach > 0.0) || reach > kMaxLength)
    throw std::invalid_argument("a generic arm needs a positive reach");
  Robot r;
  r.name = "generic-" + std::to_string(joints);
  r.description = "Template for structure-free design: " + std::to_string(joints) +
                  " revolute joints, reach " + std::to_string(reach) + " m";
  const double a = reach / joints;
  for (int i = 0; i < joints; ++i) {
    Joint j;
    j.name = "q" + std::to_string(i + 1);
    j.a = a;
    j.lower = -M_PI;
    j.upper = M_PI;
    r.joints.push_back(j);
    Link l;
    l.mass = 1.0;
    l.com = Eigen::Vector3d(-a / 2, 0, 0);
    // A slender rod of length a along x: I = m a^2 / 12 about y and z.
    l.inertia = Eigen::Vector3d(1e-4, a * a / 12, a * a / 12).asDiagonal();
    r.links.push_back(l);
  }
  return r;
}

DesignSettings structureSettings(int minJoints, int maxJoints, double reach, bool types,
                                 const std::vector<double>& twists) {
  const Robot r = genericArm(maxJoints, reach);
  DesignSettings s;
  s.templateRobot = r.name;
  s.fitness = FitnessForm::Weighted;
  s.prismaticLower = 0.0;
  s.prismaticUpper = reach;
  const double half = reach / 2;
  const bool freeTwist = std::any_of(twists.begin(), twists.end(), [](double v) { return std::isnan(v); });
  for (int i = 0; i < maxJoints; ++i) {
    s.parameters.push_back({i, DesignQuantity::D, 0.0, half});
    s.parameters.push_back({i, DesignQuantity::A, 0.0, half});
    if (freeTwist) s.parameters.push_back({i, DesignQuantity::Alpha, -M_PI / 2, M_PI / 2});
  }
  for (int i = 0; i < maxJoints; ++i)
    s.parameters.push_back({i, DesignQuantity::Mass, 0.25, 4.0});
  if (minJoints < maxJoints) {
    DesignChoice c{ChoiceKind::Joints, 0, {}};
    for (int n = minJoints; n <= maxJoints; ++n)
      c.values.push_back(n);
    s.choices.push_back(c);
  }
  constexpr double kFree = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < maxJoints; ++i) {
    if (types) s.choices.push_back({ChoiceKind::Type, i, {0.0, 1.0}});
    if (!twists.empty()) s.choices.push_back({ChoiceKind::Alpha, i, twists});
    s.choices.push_back({ChoiceKind::A, i, {kFree, 0.0}});
    s.choices.push_back({ChoiceKind::D, i, {kFree, 0.0}});
  }
  return s;
}

} // namespace ms
