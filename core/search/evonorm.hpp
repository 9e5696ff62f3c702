#pragma once
/// \file
/// EvoNorm (Torres-Trevino), the estimation-of-distribution algorithm of the thesis (section
/// 3.2.2), as a box-bounded minimiser of a scalar function.
///
/// 1. Draw `population` (NTI) individuals uniformly within the bounds.
/// 2. Evaluate them; select the best `selectionFraction` (25 %).
/// 3. Per variable, the mean mu_sel and spread sigma_sel of the selected (Eqs. 3.2.2, 3.2.3).
/// 4. Each child variable is drawn, by a fair coin, from N(mu_sel, sigma_sel) or
///    N(mu_best, sigma_best); clamped to the bounds.
/// 5. Repeat for `generations` (NTG) generations; the best individual ever seen is returned.
///
/// Readings of the thesis where it is ambiguous (and what is chosen here):
/// - Eq. 3.2.3 prints sigma = sqrt(sum (PS - mu)^2) without 1/n, which is sqrt(n) times the
///   standard deviation. SigmaForm::StandardDeviation (the default) divides by n, the usual
///   meaning of "desviación estándar" that the text names; SigmaForm::Literal keeps the printed
///   form, which explores sqrt(n) times wider.
/// - Eq. 3.2.1 draws normals as mu + sigma * (a sum of uniforms). The default is a true normal
///   generator; NormalSampler::SumOfUniforms uses twelve U(0, 1) minus 6 (mean 0, variance 1).
/// - "mu and sigma of the best individual": one individual has no spread; mu_best is the best
///   individual's value and sigma_best the selected set's sigma.
/// - No elitism: each generation is drawn anew, as the thesis describes; the best individual
///   seen so far is kept apart and returned.
/// - Ties in fitness keep the order of evaluation (stable sort), so results are reproducible.
///
/// Mixed variables (structure-free design). The last `discrete` variables are categorical: their
/// bounds are whole numbers and each value between them is one choice (level). The thesis has
/// none; this is the natural reading of EvoNorm as an estimation-of-distribution algorithm:
/// - generation 0 draws each level with equal probability;
/// - step 3 estimates, per discrete variable, the frequency q_k of each level among the selected;
/// - step 4 draws each child level, by the same fair coin, from those frequencies or from the
///   best individual's level (q = 1 there), each mixed with a floor so that no level dies out:
///   p_k = (1 - floor) q_k + floor / L over the L levels (discreteFloor, 0.1 by default);
/// - tell() may say which variables mean something for each individual (`active`): a continuous
///   variable's mu and sigma, and a discrete one's frequencies, are estimated over the selected
///   individuals for which it is active (over all selected when none is);
/// - tell() may give each individual a group (its structure): then no group takes more than
///   maxGroupShare of the selected set while others are there to fill it (the best of each group
///   in fitness order), so that one structure cannot take over the population at once. The best
///   individual (mu_best) is the best of all.
/// With no discrete variable, no groups and no mask, the draws are exactly the continuous ones.

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace ms {

enum class SigmaForm { StandardDeviation, Literal };
enum class NormalSampler { Gaussian, SumOfUniforms };

struct EvoNormOptions {
  int population = 100;  ///< NTI
  int generations = 100; ///< NTG
  double selectionFraction = 0.25;
  SigmaForm sigmaForm = SigmaForm::StandardDeviation;
  NormalSampler sampler = NormalSampler::Gaussian;
  std::uint64_t seed = 1;
  int discrete = 0;           ///< the last `discrete` variables are categorical (see above)
  double discreteFloor = 0.1; ///< share of a uniform draw in each discrete level's probability
  double maxGroupShare = 1.0; ///< largest share of the selected set one group may take
};

struct EvoNormGeneration {
  int generation = 0;
  double bestValue = 0.0;      ///< best ever, after this generation
  double generationBest = 0.0; ///< best of this generation
  double generationMean = 0.0;
};

struct EvoNormResult {
  Eigen::VectorXd best;
  double bestValue = 0.0;
  int evaluations = 0;
  int generations = 0;                    ///< generations run
  std::vector<EvoNormGeneration> history; ///< thinned as search/history.hpp says
};

/// Everything EvoNorm needs to continue a run exactly: the current generation's individuals,
/// the random generator's state (as text), the best so far and the history.
struct EvoNormState {
  std::vector<Eigen::VectorXd> population;
  int generation = 0;
  std::string rng;
  Eigen::VectorXd best;
  double bestValue = 0.0;
  std::vector<EvoNormGeneration> history; ///< thinned as search/history.hpp says
};

/// EvoNorm with the evaluation left to the caller (ask / tell), so that a generation can be
/// evaluated in parallel and its fitness may depend on the whole generation (thesis Eq. 3.3.2).
///
///     EvoNorm e(lower, upper, options, seeds);
///     while (!e.done()) { const auto& pop = e.population(); ...; e.tell(fitness); }
class EvoNorm {
public:
  EvoNorm(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const EvoNormOptions& options,
          const std::vector<Eigen::VectorXd>& seeds = {});
  /// Continues a run from a saved state (same bounds and options; `generations` may be larger).
  EvoNorm(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const EvoNormOptions& options,
          const EvoNormState& state);
  EvoNormState state() const;

  /// The individuals of the current generation, to be evaluated.
  const std::vector<Eigen::VectorXd>& population() const { return m_population; }
  int generation() const { return m_generation; }
  bool done() const { return m_generation >= m_options.generations; }

  /// Fitness (lower is better; NaN counts as +inf) of each individual of population(); selects
  /// and draws the next generation. `group` (empty, or one per individual) and `active` (empty,
  /// or one mask of the dimension per individual, non-zero where the variable matters) as the
  /// file comment says.
  void tell(const std::vector<double>& fitness, const std::vector<std::uint64_t>& group = {},
            const std::vector<std::vector<char>>& active = {});

  /// Best individual ever told and its fitness (+inf before the first tell()).
  const Eigen::VectorXd& best() const { return m_best; }
  double bestValue() const { return m_bestValue; }
  const std::vector<EvoNormGeneration>& history() const { return m_history; }

private:
  Eigen::Index firstDiscrete() const { return m_lower.size() - m_options.discrete; }
  int levels(Eigen::Index d) const;
  std::size_t levelOf(double x, Eigen::Index d) const;
  /// A level of discrete variable d drawn with probabilities p (one per level).
  double drawLevel(const std::vector<double>& p, Eigen::Index d);

  Eigen::VectorXd m_lower, m_upper;
  EvoNormOptions m_options;
  std::mt19937_64 m_rng;
  std::vector<Eigen::VectorXd> m_population;
  int m_generation = 0;
  Eigen::VectorXd m_best;
  double m_bestValue;
  std::vector<EvoNormGeneration> m_history;
};

/// Minimises f over the box [lower, upper]. `seeds` are put into the initial population in
/// place of random individuals ("sembrado", thesis 3.3.1). `onGeneration`, if given, is called
/// after each generation and may return false to stop early.
EvoNormResult
evoNormMinimize(const std::function<double(const Eigen::VectorXd&)>& f,
                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                const EvoNormOptions& options, const std::vector<Eigen::VectorXd>& seeds = {},
                const std::function<bool(const EvoNormGeneration&)>& onGeneration = {});

} // namespace ms
