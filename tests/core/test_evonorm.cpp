// EvoNorm as a minimiser: convergence on smooth functions, bounds, seeding, reproducibility;
// the bounded per-generation history.

#include "search/evonorm.hpp"
#include "search/history.hpp"

#include <set>

#include <gtest/gtest.h>

namespace ms {
namespace {

double sphere(const Eigen::VectorXd& x) {
  return (x.array() - 0.3).square().sum();
}

TEST(EvoNorm, MinimisesASphereWithinTheBounds) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(5, -2.0),
                        hi = Eigen::VectorXd::Constant(5, 2.0);
  EvoNormOptions o;
  o.population = 60;
  o.generations = 80;
  const EvoNormResult r = evoNormMinimize(sphere, lo, hi, o);
  EXPECT_LT(r.bestValue, 1e-6);
  EXPECT_EQ(r.evaluations, 60 * 80);
  EXPECT_EQ(r.history.size(), 80u);
  for (std::size_t g = 1; g < r.history.size(); ++g)
    EXPECT_LE(r.history[g].bestValue, r.history[g - 1].bestValue); // best ever never worsens
}

TEST(EvoNorm, RosenbrockInTenDimensions) {
  // Budget: 200 individuals x 600 generations. EvoNorm as the thesis defines it narrows its
  // spread faster than it walks Rosenbrock's curved valley: it ends near f = 6-8 (seen for seeds
  // 1-3 and populations 100-400), far below the random start (f ~ 300-900) but not at the
  // optimum 0. The test states that: at least 30 times better than the first generation, < 10.
  auto rosenbrock = [](const Eigen::VectorXd& x) {
    double f = 0.0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
      f += 100.0 * std::pow(x(i + 1) - x(i) * x(i), 2) + std::pow(1.0 - x(i), 2);
    return f;
  };
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(10, -2.0),
                        hi = Eigen::VectorXd::Constant(10, 2.0);
  EvoNormOptions o;
  o.population = 200;
  o.generations = 600;
  const EvoNormResult r = evoNormMinimize(rosenbrock, lo, hi, o);
  EXPECT_LT(r.bestValue, 10.0);
  EXPECT_LT(30.0 * r.bestValue, r.history.front().bestValue);
  EXPECT_TRUE((r.best.array() >= -2.0).all() && (r.best.array() <= 2.0).all());
}

TEST(EvoNorm, TheOptimumOnABoundIsFoundAndNeverLeftBehind) {
  // Minimum outside the box: the answer is the corner.
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(3), hi = Eigen::VectorXd::Constant(3, 1.0);
  auto f = [](const Eigen::VectorXd& x) {
    EXPECT_TRUE((x.array() >= 0.0).all() && (x.array() <= 1.0).all());
    return (x.array() + 1.0).square().sum();
  };
  const EvoNormResult r = evoNormMinimize(f, lo, hi, {});
  EXPECT_NEAR(r.best.norm(), 0.0, 1e-6);
}

TEST(EvoNorm, SameSeedSameResultOtherSeedOtherPath) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(4, -1.0),
                        hi = Eigen::VectorXd::Constant(4, 1.0);
  EvoNormOptions o;
  o.generations = 10;
  const EvoNormResult a = evoNormMinimize(sphere, lo, hi, o),
                      b = evoNormMinimize(sphere, lo, hi, o);
  EXPECT_EQ(a.best, b.best);
  o.seed = 2;
  const EvoNormResult c = evoNormMinimize(sphere, lo, hi, o);
  EXPECT_NE(a.best, c.best);
}

TEST(EvoNorm, SeedingPutsAKnownIndividualInTheFirstGeneration) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(6, -5.0),
                        hi = Eigen::VectorXd::Constant(6, 5.0);
  EvoNormOptions o;
  o.generations = 1;
  o.population = 10;
  const std::vector<Eigen::VectorXd> seeds{Eigen::VectorXd::Constant(6, 0.3)};
  const EvoNormResult r = evoNormMinimize(sphere, lo, hi, o, seeds);
  EXPECT_EQ(r.bestValue, 0.0);
}

TEST(EvoNorm, ThesisVariantsRunAndStopEarly) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -1.0),
                        hi = Eigen::VectorXd::Constant(3, 1.0);
  EvoNormOptions o;
  o.sigmaForm = SigmaForm::Literal;
  o.sampler = NormalSampler::SumOfUniforms;
  int calls = 0;
  const EvoNormResult r = evoNormMinimize(sphere, lo, hi, o, {}, [&](const EvoNormGeneration& g) {
    ++calls;
    return g.generation < 4;
  });
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(r.history.size(), 5u);
  EXPECT_LT(r.bestValue, 0.5);
}

TEST(EvoNorm, WithAQuarterOfFourSelectedEveryChildIsTheBest) {
  // 25 % of 4 individuals is one: the selected set's spread is 0, so both of the thesis'
  // sampling rules give the best individual itself. (Selecting 50 % would not.)
  EvoNormOptions o;
  o.population = 4;
  o.generations = 3;
  o.seed = 11;
  const Eigen::VectorXd lo = Eigen::Vector3d(-5, -5, -5), hi = Eigen::Vector3d(5, 5, 5);
  EvoNorm e(lo, hi, o);
  const std::vector<Eigen::VectorXd> first = e.population();
  std::vector<double> f{3.0, 1.0, 4.0, 2.0}; // individual 1 is the best
  e.tell(f);
  for (const Eigen::VectorXd& child : e.population())
    EXPECT_EQ(child, first[1]);
  EXPECT_EQ(e.best(), first[1]);
  EXPECT_EQ(e.bestValue(), 1.0);
}

TEST(EvoNorm, HalfTheChildrenAreCentredOnTheBest) {
  // Minimising x on [-10, 10]: the selected quarter lies in [-10, -5] (mean about -7.5, spread
  // about 1.44) and the best is near -10. By the fair coin of the thesis' rule, half the
  // children come from N(best, sigma) and half from N(mean of the selected, sigma): about half
  // fall below -8.75, against a fifth if no child were centred on the best.
  EvoNormOptions o;
  o.population = 4000;
  o.generations = 2;
  o.seed = 3;
  EvoNorm e(Eigen::VectorXd::Constant(1, -10), Eigen::VectorXd::Constant(1, 10), o);
  std::vector<double> f;
  for (const Eigen::VectorXd& x : e.population())
    f.push_back(x(0));
  e.tell(f);
  int low = 0;
  for (const Eigen::VectorXd& child : e.population())
    low += child(0) < -8.75;
  const double share = static_cast<double>(low) / o.population;
  EXPECT_GT(share, 0.4);
  EXPECT_LT(share, 0.6);
}

TEST(EvoNorm, BadArgumentsAreRefused) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(2), hi = Eigen::VectorXd::Ones(2);
  EvoNormOptions o;
  o.population = 1;
  EXPECT_THROW(evoNormMinimize(sphere, lo, hi, o), std::invalid_argument);
  EXPECT_THROW(evoNormMinimize(sphere, hi, lo, {}), std::invalid_argument);
  EXPECT_THROW(evoNormMinimize(sphere, lo, Eigen::VectorXd::Ones(3), {}), std::invalid_argument);
}

struct Entry {
  int generation = 0;
};

std::vector<int> generationsOf(const std::vector<Entry>& h) {
  std::vector<int> out;
  for (const Entry& e : h)
    out.push_back(e.generation);
  return out;
}

TEST(History, KeepsEveryGenerationUpToTheLimitThenAnEvenStride) {
  // Worked by hand from the rule, with room for 4 reports: 0..3 all kept; 0..4 needs stride 2
  // ({0, 2, 4}); 0..5 keeps the latest off the stride; 0..7 needs stride 4.
  std::vector<Entry> h;
  const std::vector<std::vector<int>> expected = {
      {0}, {0, 1}, {0, 1, 2}, {0, 1, 2, 3}, {0, 2, 4}, {0, 2, 4, 5}, {0, 2, 4, 6}, {0, 4, 7},
      {0, 4, 8}, {0, 4, 8, 9}, {0, 4, 8, 10}, {0, 4, 8, 11}, {0, 4, 8, 12}, {0, 8, 13}};
  for (int g = 0; g < static_cast<int>(expected.size()); ++g) {
    appendThinned(h, Entry{g}, 4);
    EXPECT_EQ(generationsOf(h), expected[static_cast<std::size_t>(g)]) << "after " << g;
    EXPECT_EQ(generationsRun(h), g + 1);
  }

  // Against the rule read literally (the smallest power-of-two stride whose multiples and the
  // latest fit), for many generations and limits: never more than the limit, the first and
  // the latest always there.
  for (std::size_t limit : {2u, 3u, 5u, 16u, 100u}) {
    std::vector<Entry> thinned;
    for (int g = 0; g < 1000; ++g) {
      appendThinned(thinned, Entry{g}, limit);
      long s = 1;
      auto count = [&](long stride) {
        std::set<int> kept;
        for (int k = 0; k <= g; k += static_cast<int>(stride))
          kept.insert(k);
        kept.insert(g);
        return kept;
      };
      while (count(s).size() > limit)
        s *= 2;
      const std::set<int> want = count(s);
      ASSERT_EQ(generationsOf(thinned), std::vector<int>(want.begin(), want.end()))
          << "limit " << limit << " after " << g;
      ASSERT_LE(thinned.size(), limit);
    }
  }
  EXPECT_EQ(historyStride(kMaxHistoryKept - 1), 1);
  EXPECT_EQ(historyStride(kMaxHistoryKept), 2);
}

TEST(EvoNorm, ALongRunKeepsABoundedHistory) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(2), hi = Eigen::VectorXd::Ones(2);
  EvoNormOptions o;
  o.population = 4;
  o.generations = static_cast<int>(kMaxHistoryKept) * 3 + 7;
  const EvoNormResult r = evoNormMinimize(sphere, lo, hi, o);
  EXPECT_EQ(r.generations, o.generations);
  EXPECT_LE(r.history.size(), kMaxHistoryKept);
  EXPECT_GT(r.history.size(), kMaxHistoryKept / 2);
  EXPECT_EQ(r.history.front().generation, 0);
  EXPECT_EQ(r.history.back().generation, o.generations - 1);
  EXPECT_EQ(r.history.back().bestValue, r.bestValue);
}

} // namespace
} // namespace ms
