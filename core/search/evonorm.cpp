#include "search/evonorm.hpp"
#include "search/history.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ms {

EvoNorm::EvoNorm(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                 const EvoNormOptions& o, const std::vector<Eigen::VectorXd>& seeds)
    : m_lower(lower), m_upper(upper), m_options(o), m_rng(o.seed),
      m_bestValue(std::numeric_limits<double>::infinity()) {
  const Eigen::Index dim = lower.size();
  if (upper.size() != dim || dim == 0)
    throw std::invalid_argument("EvoNorm: bounds must be non-empty and of equal size");
  for (Eigen::Index i = 0; i < dim; ++i)
    if (!(lower(i) <= upper(i)) || !std::isfinite(lower(i)) || !std::isfinite(upper(i)))
      throw std::invalid_argument("EvoNorm: bound " + std::to_string(i) +
                                  " is not a finite interval");
  if (o.population < 2 || o.generations < 1 || !(o.selectionFraction > 0.0) ||
      o.selectionFraction > 1.0)
    throw std::invalid_argument(
        "EvoNorm: needs population >= 2, generations >= 1, 0 < selection <= 1");
  for (const Eigen::VectorXd& s : seeds)
    if (s.size() != dim) throw std::invalid_argument("EvoNorm: a seed has the wrong size");
  if (o.discrete < 0 || o.discrete > dim)
    throw std::invalid_argument("EvoNorm: more discrete variables than variables");
  for (Eigen::Index d = firstDiscrete(); d < dim; ++d)
    if (lower(d) != std::round(lower(d)) || upper(d) != std::round(upper(d)))
      throw std::invalid_argument("EvoNorm: discrete variable " + std::to_string(d) +
                                  " needs whole-number bounds");
  if (!(o.discreteFloor >= 0.0 && o.discreteFloor <= 1.0) ||
      !(o.maxGroupShare > 0.0 && o.maxGroupShare <= 1.0))
    throw std::invalid_argument("EvoNorm: needs 0 <= discrete floor <= 1, 0 < group share <= 1");

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  m_population.assign(static_cast<std::size_t>(o.population), Eigen::VectorXd(dim));
  for (int i = 0; i < o.population; ++i) {
    if (i < static_cast<int>(seeds.size())) {
      m_population[i] = seeds[i].cwiseMax(lower).cwiseMin(upper);
      for (Eigen::Index d = firstDiscrete(); d < dim; ++d)
        m_population[i](d) = std::round(m_population[i](d));
      continue;
    }
    for (Eigen::Index d = 0; d < firstDiscrete(); ++d)
      m_population[i](d) = lower(d) + (upper(d) - lower(d)) * unit(m_rng);
    for (Eigen::Index d = firstDiscrete(); d < dim; ++d)
      m_population[i](d) = drawLevel(std::vector<double>(levels(d), 1.0 / levels(d)), d);
  }
}

int EvoNorm::levels(Eigen::Index d) const {
  return static_cast<int>(m_upper(d) - m_lower(d)) + 1;
}

std::size_t EvoNorm::levelOf(double x, Eigen::Index d) const {
  // Rounded and clamped: a level read back from a file is whole and in range once validated,
  // and this keeps any other value from indexing out of the table.
  const long k = std::lround(x - m_lower(d));
  return static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(levels(d)) - 1));
}

double EvoNorm::drawLevel(const std::vector<double>& p, Eigen::Index d) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(m_rng);
  double cumulative = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    cumulative += p[k];
    if (u < cumulative) return m_lower(d) + static_cast<double>(k);
  }
  return m_upper(d);
}

EvoNorm::EvoNorm(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                 const EvoNormOptions& o, const EvoNormState& state)
    : EvoNorm(lower, upper, o) {
  if (static_cast<int>(state.population.size()) != o.population)
    throw std::invalid_argument("EvoNorm: the saved population has " +
                                std::to_string(state.population.size()) +
                                " individuals, the options " + std::to_string(o.population));
  for (const Eigen::VectorXd& x : state.population)
    if (x.size() != lower.size())
      throw std::invalid_argument("EvoNorm: a saved individual has the wrong size");
  std::istringstream in(state.rng);
  in >> m_rng;
  if (!in) throw std::invalid_argument("EvoNorm: the saved random generator state is unreadable");
  m_population = state.population;
  m_generation = state.generation;
  m_best = state.best;
  m_bestValue = state.bestValue;
  m_history = state.history;
}

EvoNormState EvoNorm::state() const {
  std::ostringstream rng;
  rng << m_rng;
  return {m_population, m_generation, rng.str(), m_best, m_bestValue, m_history};
}

void EvoNorm::tell(const std::vector<double>& fitness, const std::vector<std::uint64_t>& group,
                   const std::vector<std::vector<char>>& active) {
  if (done()) throw std::logic_error("EvoNorm::tell after the last generation");
  const int n = m_options.population;
  if (static_cast<int>(fitness.size()) != n)
    throw std::invalid_argument("EvoNorm::tell: one fitness per individual is needed");
  if (!group.empty() && static_cast<int>(group.size()) != n)
    throw std::invalid_argument("EvoNorm::tell: one group per individual is needed");
  const Eigen::Index dim = m_lower.size();
  if (!active.empty() && static_cast<int>(active.size()) != n)
    throw std::invalid_argument("EvoNorm::tell: one mask per individual is needed");
  for (const std::vector<char>& mask : active)
    if (static_cast<Eigen::Index>(mask.size()) != dim)
      throw std::invalid_argument("EvoNorm::tell: a mask has the wrong size");
  std::vector<double> value(fitness);
  double sum = 0.0;
  for (double& v : value) {
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
    sum += v;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return value[a] < value[b]; });
  const int bestIndex = order.front();
  if (value[bestIndex] < m_bestValue || m_best.size() == 0) {
    m_bestValue = value[bestIndex];
    m_best = m_population[bestIndex];
  }
  appendThinned(m_history, EvoNormGeneration{m_generation, m_bestValue, value[bestIndex], sum / n});
  ++m_generation;
  // The next generation is drawn even after the last one, so that a saved state can continue
  // a finished run with more generations exactly as a longer run would have gone on.

  const int selected = std::max(1, static_cast<int>(std::round(m_options.selectionFraction * n)));
  std::vector<int> chosen; // the selected individuals, best first
  if (group.empty() || m_options.maxGroupShare >= 1.0) {
    chosen.assign(order.begin(), order.begin() + selected);
  } else {
    const int cap =
        std::max(1, static_cast<int>(std::floor(m_options.maxGroupShare * selected)));
    std::map<std::uint64_t, int> taken;
    std::vector<int> skipped;
    for (int i : order) {
      if (static_cast<int>(chosen.size()) == selected) break;
      int& t = taken[group[static_cast<std::size_t>(i)]];
      if (t < cap) {
        ++t;
        chosen.push_back(i);
      } else {
        skipped.push_back(i);
      }
    }
    for (std::size_t k = 0; static_cast<int>(chosen.size()) < selected; ++k)
      chosen.push_back(skipped[k]);
  }
  // The selected individuals whose variable d is active (all of them when none is).
  std::vector<int> counted;
  auto countedFor = [&](Eigen::Index d) -> const std::vector<int>& {
    counted.clear();
    for (int i : chosen)
      if (active.empty() || active[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)])
        counted.push_back(i);
    if (counted.empty()) counted = chosen;
    return counted;
  };

  // Distribution of the selected individuals (Eqs. 3.2.2, 3.2.3), per variable over those for
  // which it is active.
  const Eigen::Index firstD = firstDiscrete();
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(dim), sigma = Eigen::VectorXd::Zero(dim);
  for (Eigen::Index d = 0; d < firstD; ++d) {
    const std::vector<int>& in = countedFor(d);
    for (int i : in)
      mu(d) += m_population[i](d);
    mu(d) /= static_cast<double>(in.size());
    for (int i : in)
      sigma(d) += (m_population[i](d) - mu(d)) * (m_population[i](d) - mu(d));
    if (m_options.sigmaForm == SigmaForm::StandardDeviation) sigma(d) /= static_cast<double>(in.size());
    sigma(d) = std::sqrt(sigma(d));
  }
  // Level frequencies of each discrete variable, mixed with the floor.
  std::vector<std::vector<double>> frequency, atBest;
  const double floor = m_options.discreteFloor;
  for (Eigen::Index d = firstD; d < dim; ++d) {
    const int L = levels(d);
    std::vector<double> q(static_cast<std::size_t>(L), 0.0);
    const std::vector<int>& in = countedFor(d);
    const double count = static_cast<double>(in.size());
    for (int i : in)
      q[levelOf(m_population[i](d), d)] += 1.0;
    std::vector<double> b(static_cast<std::size_t>(L), 0.0);
    b[levelOf(m_population[bestIndex](d), d)] = 1.0;
    for (int k = 0; k < L; ++k) {
      q[k] = (1.0 - floor) * q[k] / count + floor / L;
      b[k] = (1.0 - floor) * b[k] + floor / L;
    }
    frequency.push_back(std::move(q));
    atBest.push_back(std::move(b));
  }
  const Eigen::VectorXd muBest = m_population[bestIndex];

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto standardNormal = [&]() {
    if (m_options.sampler == NormalSampler::Gaussian) return normal(m_rng);
    double s = 0.0;
    for (int k = 0; k < 12; ++k)
      s += unit(m_rng);
    return s - 6.0;
  };
  for (Eigen::VectorXd& child : m_population) {
    for (Eigen::Index d = 0; d < firstD; ++d) {
      const double center = unit(m_rng) > 0.5 ? mu(d) : muBest(d);
      child(d) = std::clamp(center + sigma(d) * standardNormal(), m_lower(d), m_upper(d));
    }
    for (Eigen::Index d = firstD; d < dim; ++d) {
      const auto k = static_cast<std::size_t>(d - firstD);
      child(d) = drawLevel(unit(m_rng) > 0.5 ? frequency[k] : atBest[k], d);
    }
  }
}

EvoNormResult evoNormMinimize(const std::function<double(const Eigen::VectorXd&)>& f,
                              const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                              const EvoNormOptions& o, const std::vector<Eigen::VectorXd>& seeds,
                              const std::function<bool(const EvoNormGeneration&)>& onGeneration) {
  EvoNorm e(lower, upper, o, seeds);
  EvoNormResult result;
  std::vector<double> fitness(static_cast<std::size_t>(o.population));
  while (!e.done()) {
    const auto& pop = e.population();
    for (std::size_t i = 0; i < pop.size(); ++i)
      fitness[i] = f(pop[i]);
    result.evaluations += o.population;
    e.tell(fitness);
    if (onGeneration && !onGeneration(e.history().back())) break;
  }
  result.best = e.best();
  result.bestValue = e.bestValue();
  result.history = e.history();
  result.generations = e.generation();
  return result;
}

} // namespace ms
