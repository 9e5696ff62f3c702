#include "design/fitness.hpp"

#include <cmath>

namespace ms {

std::string_view fitnessName(FitnessForm form) {
  return form == FitnessForm::Weighted ? "weighted" : "thesis";
}

std::optional<FitnessForm> fitnessFromName(std::string_view name) {
  if (name == "thesis") return FitnessForm::Thesis;
  if (name == "weighted") return FitnessForm::Weighted;
  return std::nullopt;
}

double metDisc(double penalty, Better better, double bestSoFar, double current) {
  return isBetter(better, current, bestSoFar) ? 0.0 : penalty;
}

double metDisc(double penalty, Index index, double bestSoFar, double current) {
  return metDisc(penalty, indexDirection(index), bestSoFar, current);
}

std::string_view driveObjectiveName(DriveTerm::Objective objective) {
  return objective == DriveTerm::Objective::Mass ? "mass" : "utilisation";
}

std::optional<DriveTerm::Objective> driveObjectiveFromName(std::string_view name) {
  for (auto o : {DriveTerm::Objective::Mass, DriveTerm::Objective::Utilisation})
    if (name == driveObjectiveName(o)) return o;
  return std::nullopt;
}

namespace {

/// The drives' value that the DriveTerm minimises.
double driveValue(const DesignEvaluation& e, const DriveTerm& t) {
  if (!e.drives) return std::numeric_limits<double>::quiet_NaN();
  return t.objective == DriveTerm::Objective::Mass ? e.drives->mass : e.drives->utilisation;
}

/// How far a design without passing drives is from them: its worst utilisation (capped), or the
/// cap when they were not sized.
double driveShortfall(const DesignEvaluation& e) {
  constexpr double kCap = 1000.0;
  return e.drives && std::isfinite(e.drives->utilisation) ? std::min(e.drives->utilisation, kCap)
                                                          : kCap;
}

/// Drives were sized (or checked) and every joint has a passing one.
bool drivesPass(const DesignEvaluation& e) {
  return e.drives && e.drives->failures == 0;
}

/// The GCI as a score reads it (undefined when it was not computed).
double gciOf(const DesignEvaluation& e) {
  return e.gci.value_or(std::numeric_limits<double>::quiet_NaN());
}

} // namespace

PathEvaluationOptions pathOptions(const FitnessSettings& s, double L, bool driveGenes) {
  PathEvaluationOptions o;
  o.timeStep = s.path.timeStep;
  o.characteristicLength = L;
  if (s.drives.use && s.drives.catalogue) {
    o.drives = driveGenes ? PathDrives::Check : PathDrives::Size;
    o.catalogue = s.drives.catalogue.get();
    o.margin = s.drives.margin;
  }
  return o;
}

double thesisFitness(const DesignEvaluation& e, const PerIndex<double>* bestSoFar,
                     const FitnessSettings& s) {
  double fe = e.qep;
  if (!bestSoFar) return fe;
  constexpr double kPenaltyShare = static_cast<double>(kThesisIndexCount);
  for (std::size_t k = 0; k < kIndexCount; ++k)
    if (s.useIndex[k])
      fe += s.weights[k] * metDisc(e.qep / kPenaltyShare, s.directions[k], (*bestSoFar)[k], e.indices[k]);
  return fe;
}

double weightedFitness(const DesignEvaluation& e, const Task& task, const FitnessSettings& s) {
  double tol2 = 0.0;
  for (const Waypoint& w : task.waypoints)
    tol2 += 2.0 * w.tolerance * w.tolerance; // position + weighted orientation
  if (e.qep > tol2) return 1e6 + e.qep;
  // A path not planned counts as one event; drives not sized as no passing drive.
  if (s.path.use && e.pathEvents != 0) return 1e5 + std::max(e.pathEvents.value_or(1), 1);
  if (s.drives.use && !drivesPass(e)) return 1e4 + driveShortfall(e);
  double score = 0.0;
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    if (!s.useIndex[k]) continue;
    score += s.weights[k] * indexScore(s.directions[k], e.indices[k]);
  }
  if (s.gci.use) score += s.gci.weight * indexScore(Better::Higher, gciOf(e));
  if (s.drives.use) score += s.drives.weight * indexScore(Better::Lower, driveValue(e, s.drives));
  if (s.structure.joints) score += s.structure.jointsWeight * e.joints;
  if (s.structure.closedForm) score += s.structure.closedFormWeight * (e.closedForm ? 0.0 : 1.0);
  return score;
}

double indexScore(Better better, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 50.0;
  return better == Better::Lower ? std::log(v) : -std::log(v);
}

std::vector<double> paretoObjectives(const DesignEvaluation& e, const FitnessSettings& s) {
  std::vector<double> f{std::isfinite(e.qep) ? e.qep : 1e300};
  if (s.path.use) f.push_back(e.pathEvents.value_or(kUnplannablePath));
  if (s.drives.use)
    f.push_back(drivesPass(e) ? indexScore(Better::Lower, driveValue(e, s.drives))
                              : 50.0 + driveShortfall(e));
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    if (!s.useIndex[k]) continue;
    f.push_back(indexScore(s.directions[k], e.indices[k]));
  }
  if (s.gci.use) f.push_back(indexScore(Better::Higher, gciOf(e)));
  if (s.structure.joints) f.push_back(e.joints);
  if (s.structure.closedForm) f.push_back(e.closedForm ? 0.0 : 1.0);
  return f;
}

void updateBestSoFar(PerIndex<double>& bestSoFar, const DesignEvaluation& e,
                     const FitnessSettings& s) {
  for (std::size_t k = 0; k < kIndexCount; ++k)
    if (isBetter(s.directions[k], e.indices[k], bestSoFar[k])) bestSoFar[k] = e.indices[k];
}

} // namespace ms
