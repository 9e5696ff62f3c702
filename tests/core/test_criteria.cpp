// The criteria table: its entries against independent computations and the names, directions
// and scopes written out here; the Frobenius condition number and 1/CN as design criteria; the
// thesis' fitness unchanged by a longer table; files written before the table grew.

#include "analysis/task_analysis.hpp"
#include "design/design_optimizer.hpp"
#include "design/design_space.hpp"
#include "design/fitness.hpp"
#include "indices/indices.hpp"
#include "io/design_json.hpp"
#include "io/project_file.hpp"
#include "kinematics/jacobian.hpp"
#include "workspace/workspace.hpp"
#include "test_support.hpp"

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace ms::test {
namespace {

TEST(Criteria, NamesDirectionsAndScopesAreTheDocumentedOnes) {
  // Written out from docs/conventions.md, not taken from the table under test.
  struct Expected {
    const char* name;
    Better better;
    bool thesis;
    bool workspace;
  };
  const Expected expected[] = {
      {"CN", Better::Lower, true, true},     {"KM", Better::Higher, true, true},
      {"FM", Better::Higher, true, true},    {"MSV", Better::Higher, true, true},
      {"DM", Better::Higher, true, true},    {"DI", Better::Lower, true, true},
      {"CN_F", Better::Lower, false, false}, {"1/CN", Better::Higher, false, true},
  };
  ASSERT_EQ(criteria().size(), std::size(expected));
  std::set<std::string_view> names;
  int thesis = 0;
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    const Criterion& c = criteria()[k];
    SCOPED_TRACE(std::string(c.name));
    EXPECT_EQ(c.id, kAllIndices[k]);
    EXPECT_EQ(c.name, expected[k].name);
    EXPECT_EQ(c.better, expected[k].better);
    EXPECT_EQ(c.thesis, expected[k].thesis);
    EXPECT_EQ((c.appliesTo & kOverWorkspace) != 0, expected[k].workspace);
    EXPECT_TRUE(c.appliesTo & kAtWaypoint);
    EXPECT_TRUE(c.appliesTo & kInDesign);
    EXPECT_FALSE(c.longName.empty());
    EXPECT_FALSE(c.unit.empty());
    EXPECT_EQ(indexFromName(c.name), c.id);
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name";
    thesis += c.thesis;
  }
  EXPECT_EQ(thesis, static_cast<int>(kThesisIndexCount));
  EXPECT_FALSE(indexFromName("ICN"));
  EXPECT_FALSE(indexFromName("cn"));
  EXPECT_EQ(indexNameList(), "CN, KM, FM, MSV, DM, DI, CN_F, 1/CN");
  // The defaults of a fitness: the thesis' six, in their own directions.
  const FitnessSettings f;
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    EXPECT_EQ(f.useIndex[k], expected[k].thesis) << k;
    EXPECT_EQ(f.directions[k], expected[k].better) << k;
    EXPECT_EQ(f.weights[k], 1.0) << k;
  }
  // The workspace's quantities are the criteria that apply there, 1/CN last.
  ASSERT_EQ(kWorkspaceQuantities, 7);
  EXPECT_EQ(workspaceQuantityName(kWorkspaceInverseCn), "1/CN");
  EXPECT_EQ(workspaceQuantityName(5), "DI");
}

TEST(Criteria, EachEntryReadsItsOwnQuantity) {
  // Against the singular values of the task Jacobian from a Jacobi SVD of our own.
  std::mt19937_64 rng(31);
  IndexData data;
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    RandomRobotOptions ro;
    ro.minDof = ro.maxDof = 3 + trial % 4;
    const Robot r = randomRobot(rng, ro);
    const Eigen::VectorXd q = randomVector(rng, r.dof(), 3.0);
    const ComponentMask rows = trial % 2 ? ComponentMask::fullPose() : ComponentMask::position();
    const IndexValues v = evaluateIndices(r, data, q, {rows, 0.7});
    if (v.flags.jacobianSingular) continue;
    Jacobian J;
    geometricJacobian(r, data.dyn.kin, J);
    TaskJacobian Jt;
    taskJacobian(J, rows, 0.7, Jt);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(Jt)).singularValues();
    const Eigen::Index rank = std::min(Jt.rows(), Jt.cols());
    const double smax = s(0), smin = s(rank - 1);
    double sum2 = 0, sumInv2 = 0, prod = 1;
    for (Eigen::Index i = 0; i < rank; ++i) {
      sum2 += s(i) * s(i);
      sumInv2 += 1 / (s(i) * s(i));
      prod *= s(i);
    }
    const double cn = smax / smin;
    if (cn > 1e6) continue; // the Gram path's relative accuracy is for well-conditioned J
    EXPECT_NEAR(v.value(Index::CN), cn, 1e-8 * cn);
    EXPECT_NEAR(v.value(Index::ICN), smin / smax, 1e-8);
    EXPECT_NEAR(v.value(Index::CNF), std::sqrt(sum2 * sumInv2) / static_cast<double>(rank),
                1e-8 * cn);
    EXPECT_NEAR(v.value(Index::KM), prod, 1e-8 * std::max(1.0, prod));
    EXPECT_NEAR(v.value(Index::FM), 1 / prod, 1e-8 / std::min(1.0, prod));
    EXPECT_NEAR(v.value(Index::MSV), smin, 1e-8 * smax);
    EXPECT_EQ(v.value(Index::DM), v.dm);
    EXPECT_EQ(v.value(Index::DI), v.di);
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(Criteria, InverseConditionNumberIsZeroAtASingularity) {
  const Robot r = planar2R(0.8, 0.5);
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.3, 0.0; // stretched out
  const IndexValues v = evaluateIndices(r, data, q, {planeRows(), 1.0});
  ASSERT_TRUE(v.flags.jacobianSingular);
  EXPECT_EQ(v.value(Index::CN), std::numeric_limits<double>::infinity());
  EXPECT_EQ(v.value(Index::ICN), 0.0);
}

TEST(Criteria, ThesisPenaltyStaysQepOverSixWithMoreCriteriaChosen) {
  // Eq. 3.3.2 divides QEP among the thesis' six indices. Choosing CN_F and 1/CN as well adds
  // their terms with the same share, QEP / 6, and not QEP / 8.
  DesignOptions o;
  o.useIndex.fill(true);
  DesignEvaluation e;
  e.qep = 0.6;
  e.indices.fill(1.0);
  PerIndex<double> best{};
  best.fill(1.0); // every value ties: no index is better, every term pays
  EXPECT_NEAR(thesisFitness(e, &best, o), 0.6 + 8 * 0.1, 1e-15);
  o.useIndex = defaultUse();
  EXPECT_NEAR(thesisFitness(e, &best, o), 0.6 + 6 * 0.1, 1e-15);
}

TEST(Criteria, FrobeniusConditionNumberIsADesignCriterion) {
  // The weighted fitness and NSGA-II's objectives with CN_F alone: log(CN_F), whatever the
  // other criteria's values.
  DesignOptions o;
  o.fitness = FitnessForm::Weighted;
  o.useIndex.fill(false);
  o.useIndex[slot(Index::CNF)] = true;
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  DesignEvaluation e;
  e.qep = 0.0;
  e.reached = 5;
  e.indices = {2.0, 3.0, 0.5, 0.1, 0.2, 0.4, 1.7, 0.5};
  EXPECT_DOUBLE_EQ(weightedFitness(e, p.task, o), std::log(1.7));
  const std::vector<double> f = paretoObjectives(e, o);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[1], std::log(1.7));
  // A run on it lowers the template's CN_F (the template is in the first generation), and its
  // best fitness is log of the best design's CN_F.
  const Robot& robot = p.robot("angular-3dof");
  const DesignSpace s = DesignSpace::thesisDefault(robot);
  o.evonorm.population = 16;
  o.evonorm.generations = 6;
  o.evonorm.seed = 3;
  o.threads = 1;
  o.seedWithTemplate = true;
  const DesignResult r = optimizeDesign(s, p.task, o);
  IkSolver solver(o.ik);
  IndexData data;
  const DesignEvaluation start = evaluateDesign(robot, p.task, solver, data, 1.0);
  ASSERT_EQ(start.reached, 5);
  ASSERT_EQ(r.best.reached, 5);
  EXPECT_LE(r.best.indices[slot(Index::CNF)], start.indices[slot(Index::CNF)]);
  EXPECT_DOUBLE_EQ(r.history.back().bestFitness, std::log(r.best.indices[slot(Index::CNF)]));
  // CN_F is not CN: the two runs' fitness values differ.
  EXPECT_NE(r.best.indices[slot(Index::CNF)], r.best.indices[slot(Index::CN)]);
}

TEST(Criteria, TheSolutionChoiceCountsTheThesisSixOnly) {
  // Two IK solutions: on the six, A is best on CN and FM and ties DI (3), B best on KM, MSV and
  // DM and ties DI (4), so B. Counting CN_F and 1/CN too would give A 5 and pick it.
  const Robot r = planar2R(0.8, 0.5);
  std::vector<IkSolution> solutions(2);
  for (IkSolution& s : solutions)
    s.q = Eigen::VectorXd::Zero(2);
  std::vector<IndexValues> values(2);
  IndexValues& a = values[0];
  a.cn = 2.0, a.km = 1.0, a.fm = 1.0, a.msv = 1.0, a.dm = 1.0, a.di = 1.0, a.cnFrobenius = 1.0;
  IndexValues& b = values[1];
  b.cn = 3.0, b.km = 2.0, b.fm = 0.5, b.msv = 2.0, b.dm = 2.0, b.di = 1.0, b.cnFrobenius = 2.0;
  AnalysisOptions o;
  EXPECT_EQ(chooseSolution(r, solutions, values, nullptr, o), 1u);
  // One criterion as the choice may be any of the table's.
  o.choice = SolutionChoice::BestIndex;
  o.preferredIndex = Index::CNF;
  EXPECT_EQ(chooseSolution(r, solutions, values, nullptr, o), 0u);
  o.preferredIndex = Index::KM;
  EXPECT_EQ(chooseSolution(r, solutions, values, nullptr, o), 1u);
}

TEST(Criteria, FilesWrittenBeforeTheNewCriteriaStillRead) {
  // A design run as files held it with six indices: evaluations name the six, best-so-far
  // values are six numbers, the index list has six entries.
  DesignRun run;
  run.settings.generations = 1;
  run.best.qep = 0.25;
  run.best.reached = 1;
  run.best.indices = {2.0, 3.0, 0.5, 0.1, 0.2, 0.4, 1.5, 0.5};
  nlohmann::json j = nlohmann::json::parse(designRunToJson(run));
  ASSERT_TRUE(j.at("best").at("indices").contains("CN_F"));
  ASSERT_TRUE(j.at("best").at("indices").contains("1/CN"));
  ASSERT_EQ(j.at("indices").size(), kIndexCount);
  j["best"]["indices"].erase("CN_F");
  j["best"]["indices"].erase("1/CN");
  j["indices"].erase(j["indices"].end() - 2, j["indices"].end());
  const DesignRun back = designRunFromJson(j.dump());
  for (std::size_t k = 0; k < kThesisIndexCount; ++k)
    EXPECT_EQ(back.best.indices[k], run.best.indices[k]) << k;
  EXPECT_TRUE(std::isnan(back.best.indices[slot(Index::CNF)]));
  EXPECT_TRUE(std::isnan(back.best.indices[slot(Index::ICN)]));
  EXPECT_EQ(back.settings.useIndex, defaultUse());
  // The thesis' six are always there; a criterion that does not exist is refused by name.
  nlohmann::json missing = j;
  missing["best"]["indices"].erase("DM");
  EXPECT_THROW(designRunFromJson(missing.dump()), std::invalid_argument);
  nlohmann::json unknown = j;
  unknown["indices"][0]["index"] = "XX";
  try {
    designRunFromJson(unknown.dump());
    ADD_FAILURE() << "an unknown criterion was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CN_F, 1/CN"), std::string::npos) << e.what();
  }
  // A checkpoint's best-so-far values: six (before) or all of them; nothing else.
  DesignCheckpoint c;
  c.bestSoFar.fill(0.5);
  nlohmann::json cj = nlohmann::json::parse(checkpointToJson(c));
  ASSERT_EQ(cj.at("best_so_far").size(), kIndexCount);
  cj["best_so_far"] = {1, 2, 3, 4, 5, 6};
  cj.erase("checksum"); // as files written before checkpoints had one
  const DesignCheckpoint old = checkpointFromJson(cj.dump());
  EXPECT_EQ(old.bestSoFar[5], 6.0);
  EXPECT_TRUE(std::isnan(old.bestSoFar[slot(Index::CNF)]));
  cj["best_so_far"] = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_THROW(checkpointFromJson(cj.dump()), std::invalid_argument);
}

} // namespace
} // namespace ms::test
