#pragma once
/// \file
/// The one design-run service that every front end calls (the CLI's `design` verb, the GUI's
/// design controller): typed settings and their validation, the characteristic length, the
/// dispatch to EvoNorm / NSGA-II / CMA-ES, checkpoints and resume, pause and stop, a snapshot
/// of a running run, and the designed robot's unique name and description.
///
///     DesignService service(job);             // throws ValidationError naming every problem
///     DesignRun run = service.run(onReport);  // on a worker thread; pause(), stop() from others
///     Robot designed = designedRobot(run, job.templ, project.robots);

#include "design/algorithms.hpp"
#include "design/design_optimizer.hpp"
#include "model/validation.hpp"

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ms {

/// The settings of a run: what the user chose. Threads are not part of it (the result does not
/// depend on them). The fitness part (form, criteria with weights and directions, the GCI, path,
/// drive and structure terms) is the FitnessSettings it derives from, not a copy of its fields.
struct DesignSettings : FitnessSettings {
  Algorithm algorithm = Algorithm::EvoNorm;
  std::string templateRobot; ///< name of the robot the design starts from
  int population = 100;
  int generations = 100;
  std::uint64_t seed = 1;
  bool seeded = false;                     ///< template robot in the first generation
  std::vector<DesignParameter> parameters; ///< empty: DesignSpace::thesisDefault(template)
  /// Structure-free design: the choices (number of joints, joint types, twists and lengths from
  /// sets), the limits of a joint whose type changes and the selection's share per structure
  /// (the structure's terms, joints and closed-form IK, are FitnessSettings::structure).
  std::vector<DesignChoice> choices;
  double prismaticLower = 0.0, prismaticUpper = 1.0;
  double revoluteLower = -M_PI, revoluteUpper = M_PI;
  double structureShare = 0.5;

  /// The design space over `templateRobot` (which the caller looks up).
  DesignSpace space(const Robot& templateRobot) const;
  /// DesignOptions with these settings (threads and the characteristic length left default).
  DesignOptions options() const;
};

/// The GCI's samples per design: enough for a stable mean, few enough to keep a run fast.
inline constexpr long kMinGciSamples = 64;
inline constexpr long kMaxGciSamples = 1'000'000;

/// Problems of the settings alone: population below 2, generations below 1, a negative or
/// non-finite weight, drive sizing without path mode or with a negative margin, the GCI with the thesis' fitness (EvoNorm, CMA-ES) or with fewer than 64
/// or more than 1e6 samples; paths "population", "indices[2].weight", "gci".
std::vector<Problem> validate(const DesignSettings& settings);

/// Parses a parameter name of DesignParameter::name(), e.g. "a2", "mass3", "com_x1"; throws
/// std::invalid_argument saying what is wrong.
DesignParameter parseDesignParameter(const std::string& name, double lower, double upper);

/// Parses a choice's name ("joints", "type2", "alpha3", "a4", "d5") with its values (see
/// DesignChoice); throws std::invalid_argument saying what is wrong.
DesignChoice parseDesignChoice(const std::string& name, std::vector<double> values);

/// A design run as it is stored in the project's "design" section: settings, result and, for
/// EvoNorm, the checkpoint from which it continues.
struct DesignRun {
  /// Stable: designRunId() of its settings when it first runs (design/design_fields.hpp), kept
  /// by a resumed run and through files; made unique in a project with uniqueRunId().
  std::string id;
  DesignSettings settings;
  std::string resultRobot; ///< name of the designed robot in the project ("" before a run)
  bool stopped = false;
  double bestFitness = 0.0;
  DesignEvaluation best;
  Eigen::VectorXd bestDesign;
  std::vector<GenerationReport> history;
  std::vector<ParetoPoint> pareto;
  std::optional<DesignCheckpoint> checkpoint; ///< EvoNorm only
  /// The best design's drives, sized on its path when the run sizes drives (else empty).
  std::vector<std::optional<Drive>> bestDrives;
  /// Structure-free runs: the best design of each structure met, best first.
  std::vector<StructureBest> structures;
};

/// What a run needs: the settings, the template robot they name, the task, the threads and,
/// to continue an EvoNorm run, its checkpoint (settings.generations is then the new total).
struct DesignJob {
  DesignSettings settings;
  Robot templ;
  Task task;
  int threads = 0; ///< 0: every hardware thread
  std::optional<DesignCheckpoint> resume;
};

/// The memory a run of these settings over this space holds at its peak, about [bytes]: the
/// algorithm's MemoryCost (design/algorithms.hpp) for its population and genes.
double estimatedRunBytes(const DesignSettings& settings, const DesignSpace& space);

/// The machine's physical memory [bytes]; 0 where it cannot be read.
double physicalMemoryBytes();

/// A run that would need more than `available` bytes (0: unknown, no problem).
std::optional<Problem> memoryProblem(double needed, double available);

/// Every problem that keeps the job from running: the settings, the design space over the
/// template ("template.joints[0].a", "a2"), the task ("task.waypoints[1]..."), and a resume that
/// the algorithm cannot do or that adds no generation, and a run that needs more memory than the
/// machine has.
std::vector<Problem> validate(const DesignJob& job);

/// The characteristic length of a run: where a waypoint mixes translation and rotation rows,
/// the template's (the one its task analysis uses, so both agree); 0 (none needed) otherwise.
double designCharacteristicLength(const Robot& templ, const Task& task);

/// Runs one job. Thread-safe where it says so: run() on one thread, pause(), resume(), stop()
/// and snapshot() from any other, while it runs or after.
class DesignService {
public:
  /// Throws ValidationError listing every problem of validate(job).
  explicit DesignService(DesignJob job);
  DesignService(const DesignService&) = delete;
  DesignService& operator=(const DesignService&) = delete;

  /// Runs the job to its end or to a stop (once). `onGeneration` is called on this thread after
  /// each generation. The run's settings carry the design space in full.
  DesignRun run(const std::function<void(const GenerationReport&)>& onGeneration = {});

  /// Pause holds every algorithm between two evaluations; stop ends it within one evaluation,
  /// keeping the finished generations.
  void pause() { m_control.pause = true; }
  void resume() { m_control.pause = false; }
  void stop() {
    m_control.stop = true;
    m_control.pause = false;
  }
  bool paused() const { return m_control.pause.load(); }
  bool stopRequested() const { return m_control.stop.load(); }

  /// The run so far, as it would be saved now: after run() its result; during it, the reports
  /// so far and (EvoNorm) the checkpoint of the last finished generation, so that a project
  /// saved mid-run continues exactly; marked stopped while unfinished.
  DesignRun snapshot() const;

  const DesignJob& job() const { return m_job; }
  const DesignSpace& space() const { return m_space; }

private:
  DesignJob m_job;
  DesignSpace m_space;
  RunControl m_control;
  mutable std::mutex m_mutex; // guards m_reports, m_result
  std::vector<GenerationReport> m_reports; // the resumed run's and this run's (thinned)
  std::optional<DesignRun> m_result;
};

/// The designed robot of a run: the template with the run's best design, named
/// "<template>-designed" made unique among `existing` (uniqueRobotName()), with a description
/// of where it comes from, and without the template's link shapes (URDF meshes fit the
/// template's lengths, not the designed ones). Throws std::invalid_argument when the run has no
/// best design.
Robot designedRobot(const DesignRun& run, const Robot& templ, const std::vector<Robot>& existing);
/// The best design of one of a structure-free run's structures (run.structures[index]), named
/// "<template>-<joint types>" made unique, e.g. "arm-RRPR"; throws std::out_of_range for an
/// index the run does not have.
Robot structureRobot(const DesignRun& run, std::size_t index, const Robot& templ,
                     const std::vector<Robot>& existing);

/// Drive choices for every joint of `templ` over `catalogue` (DesignChoice Drive): each lists
/// every pair of drivePairs() for the joint's kind, or for either kind when `choices` changes
/// its type (the longer list; the shorter is taken modulo its length).
std::vector<DesignChoice> driveChoices(const Robot& templ, const DriveCatalogue& catalogue,
                                       const std::vector<DesignChoice>& choices);

/// A template for structure-free design, so a user can start from "some 3 to 6 joints": `joints`
/// revolute joints (standard DH), a = reach / joints, every twist 0, 1 kg links as slender rods
/// along x with their centre of mass mid-link, no tool; named "generic-<joints>".
Robot genericArm(int joints, double reach);
/// The design space over genericArm() that a structure-free run starts from: the joint count
/// from minJoints to maxJoints; per joint, its type (revolute or prismatic, when `types`), its
/// twist from `twists` [rad] (NaN: free within +-90 deg), a and d free in [0, reach / 2] each with
/// the option 0 (so that a wrist's axes can meet exactly), and the link masses free in
/// [0.25, 4] kg. Prismatic strokes get [0, reach].
DesignSettings structureSettings(int minJoints, int maxJoints, double reach, bool types,
                                 const std::vector<double>& twists);

} // namespace ms
