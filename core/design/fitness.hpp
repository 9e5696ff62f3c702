#pragma once
/// \file
/// The fitness of a design (to minimise), from its evaluation.
///
/// - FitnessForm::Thesis, Eq. 3.3.2: fe = QEP + sum over the chosen indices k of
///   w_k MetDisc(QEP / 6, BV_k, AV_k) (6: the thesis' six indices, whatever criteria are chosen), where MetDisc (Eq. 3.3.1) adds QEP / 6 when the
///   individual's index value AV_k is not better than BV_k in that index's direction
///   (isBetter(), the program's one "better than" rule). Readings chosen where the thesis is
///   ambiguous: BV_k is, per index, the best value any individual has shown since generation 0,
///   updated after each generation (so the order of evaluation inside a generation cannot
///   matter); in generation 0 there is no BV and no penalty; an undefined index value (NaN) is
///   never better. Known blind spot: a design that reaches every waypoint exactly has fe = 0
///   whatever its indices.
/// - FitnessForm::Weighted keeps rewarding the indices: reachability as a constraint (a design
///   with QEP above the task's squared tolerances scores 1e6 + QEP) plus
///   sum_k w_k s_k, s_k = log(v_k) for "lower is better" and -log(v_k) for "higher is better"
///   (scale-free; an undefined or non-positive value scores +50).
/// - NSGA-II's objectives (paretoObjectives): QEP, then s_k of each chosen index.
/// - The GCI (GciTerm, off by default): a workspace-wide index next to the six waypoint ones.
///   The weighted fitness adds w_GCI indexScore(Higher, GCI) and NSGA-II gets -log(GCI) as its
///   last objective. The thesis' form has no GCI term (its MetDisc compares with best-so-far
///   values of the six indices only), and a run that asks for both is refused.

#include "design/evaluation.hpp"
#include "model/drive.hpp"
#include "model/task.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ms {

enum class FitnessForm { Thesis, Weighted };

/// "thesis", "weighted".
std::string_view fitnessName(FitnessForm form);
std::optional<FitnessForm> fitnessFromName(std::string_view name);

/// The GCI of each design (designGci() in design/evaluation.hpp) as a term of the fitness.
struct GciTerm {
  bool use = false;
  double weight = 1.0;
  long samples = 1024; ///< joint-space samples per design
};

/// Path mode: each design is judged on the task's timed path (evaluatePath() in
/// design/evaluation.hpp): the weighted fitness takes a feasible path as a second constraint
/// (a design that reaches every waypoint but whose path has events scores 1e5 + events, below
/// one that misses a waypoint, 1e6 + QEP) and the path's time means of the indices; NSGA-II gets
/// the number of events as its second objective. Like the GCI, not a term of the thesis' form.
struct PathTerm {
  bool use = false;
  double timeStep = 0.05; ///< [s]
};

/// Drive sizing in path mode: each design's drives are sized on its path (drive/sizing.hpp, the
/// lightest pairs of `catalogue` that pass with `margin`), and the total drive mass or the worst
/// utilisation becomes a term of the weighted fitness (w log(value)) and an objective of NSGA-II
/// (log(value)). A design for which some joint has no passing pair scores 1e4 + its worst
/// utilisation in the weighted fitness, below one whose path has events (1e5 + events); NSGA-II
/// gets 50 + that utilisation. The drive choices are not genes of the search: the sizing gives
/// every design its best drives.
struct DriveTerm {
  enum class Objective { Mass, Utilisation };
  bool use = false;
  Objective objective = Objective::Mass;
  double weight = 1.0;
  double margin = 0.2;
  /// Where the catalogue comes from, for the record ("": the bundled one); the front end loads
  /// it into `catalogue` before the run.
  std::string catalogueFile;
  std::shared_ptr<const DriveCatalogue> catalogue;
};
/// "mass", "utilisation".
std::string_view driveObjectiveName(DriveTerm::Objective objective);
std::optional<DriveTerm::Objective> driveObjectiveFromName(std::string_view name);

/// Structure-free design: the number of joints, and whether every waypoint of the task is one
/// the closed-form IK solves, as terms of the weighted fitness (w_joints * joints, and
/// w_closed * 1 for a design without closed-form IK, 0 with it) and as objectives of NSGA-II
/// (the same values). Like the GCI, not a term of the thesis' form.
struct StructureTerm {
  bool joints = false;
  double jointsWeight = 1.0;
  bool closedForm = false;
  double closedFormWeight = 1.0;
  bool any() const { return joints || closedForm; }
};

/// Which criteria a fitness uses, their weights and directions (in the criteria table's order,
/// indices/criteria.hpp); the defaults are the thesis' (its six indices, weight 1, each
/// criterion's own direction).
struct FitnessSettings {
  FitnessForm fitness = FitnessForm::Thesis;
  PerIndex<bool> useIndex = defaultUse();
  PerIndex<double> weights = [] {
    PerIndex<double> w{};
    w.fill(1.0);
    return w;
  }();
  PerIndex<Better> directions = defaultDirections();
  GciTerm gci;
  PathTerm path;
  DriveTerm drives;
  StructureTerm structure;
};

/// How a design run with these settings evaluates a design's path (path mode): its time step,
/// the drives sized from the run's catalogue, or checked when they are genes (`driveGenes`).
PathEvaluationOptions pathOptions(const FitnessSettings& settings, double characteristicLength,
                                  bool driveGenes);

/// MetDisc (thesis Eq. 3.3.1, direction-aware): `penalty` unless `current` is better than
/// `bestSoFar` in direction `better`.
double metDisc(double penalty, Better better, double bestSoFar, double current);
/// metDisc() in the index's own direction.
double metDisc(double penalty, Index index, double bestSoFar, double current);

/// Eq. 3.3.2 for one evaluation, given the best-so-far values (bestSoFar null: generation 0).
double thesisFitness(const DesignEvaluation& e, const PerIndex<double>* bestSoFar,
                     const FitnessSettings& settings);
/// The weighted fitness for one evaluation on `task` (its tolerances set the constraint).
double weightedFitness(const DesignEvaluation& e, const Task& task,
                       const FitnessSettings& settings);

/// s_k of the weighted fitness and of NSGA-II's objectives: log(v) when lower is better,
/// -log(v) when higher is; an undefined or non-positive value gives +50.
double indexScore(Better better, double value);

/// Objectives of NSGA-II, all minimised: QEP (1e300 when infinite), the path's events in path
/// mode, the drives' objective when they are sized, then indexScore() of each chosen index, then
/// indexScore(Higher, GCI) when the GCI is used, then the structure's joints and 0/1 for closed
/// form when they are asked (StructureTerm).
std::vector<double> paretoObjectives(const DesignEvaluation& e, const FitnessSettings& settings);

/// Raises each best-so-far index value (NaN: none yet) to the evaluation's where it is better
/// in the settings' directions.
void updateBestSoFar(PerIndex<double>& bestSoFar, const DesignEvaluation& e,
                     const FitnessSettings& settings);

} // namespace ms
