// Task analysis and the comparison table.

#include "fake_analysis.hpp"
#include "analysis/task_analysis.hpp"
#include "io/table_export.hpp"
#include "model/validation.hpp"
#include "search/run_control.hpp"
#include "trajectory/trajectory.hpp"
#include "test_support.hpp"

#include <atomic>

namespace ms::test {
namespace {

TEST(TaskAnalysis, ThesisPlateTaskAllRobotsReachEveryWaypoint) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  for (const Robot& robot : p.robots) {
    const TaskAnalysis a = analyzeTask(robot, p.task);
    EXPECT_EQ(a.reachedCount, 5) << robot.name;
    EXPECT_FALSE(a.lengthNeeded); // a position-only task needs no characteristic length
    for (const WaypointAnalysis& w : a.waypoints) {
      EXPECT_EQ(w.status, IkStatus::Converged);
      EXPECT_LE(w.positionError, 1e-3);
      EXPECT_GE(w.solutionsFound, 1);
      // The reported indices are those of the reported q.
      IndexData data;
      const IndexValues v = evaluateIndices(robot, data, w.q, {w.rows, a.characteristicLength});
      EXPECT_DOUBLE_EQ(v.km, w.indices.km);
    }
    for (std::size_t k = 0; k < 6; ++k) {
      const IndexSummary& s = a.summary[k];
      if (s.count == 0) continue;
      EXPECT_LE(s.min, s.mean);
      EXPECT_LE(s.mean, s.max);
    }
  }
}

// A raised cancel flag ends an analysis (and a plan) within a waypoint (a sample): a window
// closing on a task of 100,000 waypoints waited for all of them. Unraised, it changes nothing.
TEST(TaskAnalysis, ACancelFlagEndsTheAnalysisAndThePlan) {
  const Project p = loadProject(resource("examples/thesis-plate-path.json"));
  const Robot& robot = p.robots.front();
  std::atomic<bool> cancel{false};
  AnalysisOptions o;
  o.cancel = &cancel;
  const TaskAnalysis plain = analyzeTask(robot, p.task);
  const TaskAnalysis watched = analyzeTask(robot, p.task, o);
  EXPECT_EQ(watched.reachedCount, plain.reachedCount);
  EXPECT_EQ(watched.waypoints.back().q, plain.waypoints.back().q);
  TrajectoryOptions t;
  t.cancel = &cancel;
  const TrajectoryResult planned = planTrajectory(robot, p.task, t);
  EXPECT_EQ(planned.samples.size(), planTrajectory(robot, p.task).samples.size());
  cancel = true;
  EXPECT_THROW(analyzeTask(robot, p.task, o), Cancelled);
  EXPECT_THROW(planTrajectory(robot, p.task, t), Cancelled);
}

TEST(TaskAnalysis, SymmetricWaypointsGiveEqualIndicesForTheThreeDofArm) {
  // Waypoints 1 and 5, 2 and 4 are mirror images about x = y: the 3-DOF arm's indices match
  // (the thesis notes this; it is a consequence of joint 1 turning about z).
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  const TaskAnalysis a = analyzeTask(p.robot("angular-3dof"), p.task);
  for (auto [i, j] : {std::pair{0, 4}, std::pair{1, 3}})
    for (Index k : {Index::CN, Index::KM, Index::MSV, Index::DI}) {
      const double x = a.waypoints[i].indices.value(k), y = a.waypoints[j].indices.value(k);
      EXPECT_NEAR(x, y, 1e-6 * std::abs(x))
          << indexName(k) << " at waypoints " << i + 1 << ", " << j + 1;
    }
}

TEST(TaskAnalysis, BestIndicesChoiceIsNoWorseThanFirstFound) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  const Robot& robot = p.robot("angular-3dof");
  AnalysisOptions best, first;
  first.choice = SolutionChoice::FirstFound;
  const TaskAnalysis a = analyzeTask(robot, p.task, best), b = analyzeTask(robot, p.task, first);
  for (std::size_t w = 0; w < 5; ++w) {
    int wins = 0, losses = 0;
    for (Index k : kAllIndices) {
      const double x = a.waypoints[w].indices.value(k), y = b.waypoints[w].indices.value(k);
      if (std::isnan(x) || std::isnan(y) || std::abs(x - y) <= 1e-9 * std::abs(y)) continue;
      const bool xBetter = indexDirection(k) == Better::Lower ? x < y : x > y;
      (xBetter ? wins : losses) += 1;
    }
    EXPECT_GE(wins, losses) << "waypoint " << w + 1;
  }
}

TEST(TaskAnalysis, FullPoseTaskUsesAutomaticCharacteristicLength) {
  const Project p = loadProject(resource("examples/thesis-tube.json"));
  const TaskAnalysis a = analyzeTask(p.robot("fanuc-thesis"), p.task);
  EXPECT_TRUE(a.lengthNeeded);
  EXPECT_TRUE(a.lengthAutomatic);
  EXPECT_GT(a.characteristicLength, 0.0);
  AnalysisOptions fixed;
  fixed.characteristicLength = 0.25;
  EXPECT_EQ(analyzeTask(p.robot("fanuc-thesis"), p.task, fixed).characteristicLength, 0.25);
}

TEST(TaskAnalysis, InvalidInputIsRefused) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  Robot bad = p.robots[0];
  bad.links[1].mass = -1;
  EXPECT_THROW(analyzeTask(bad, p.task), ValidationError);
  AnalysisOptions o;
  o.initialGuess = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(analyzeTask(p.robots[0], p.task, o), std::invalid_argument);
}

/// A hand-built analysis: one waypoint, given index values.
TaskAnalysis fake(const std::string& name, IkStatus status, double cn, double km, double dm) {
  return fakeAnalysis(name, status, cn, km, dm);
}

TEST(Comparison, MarksTheKnownBestCells) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<TaskAnalysis> analyses = {
      fake("A", IkStatus::Converged, 2.0, 1.0, nan),  // best CN and DI (tie with C), DM undefined
      fake("B", IkStatus::Converged, 3.0, 4.0, 0.5),  // best KM, MSV, DM
      fake("C", IkStatus::Converged, 2.0, 0.5, 0.1),  // ties A on CN and DI; best FM (1/KM)
      fake("D", IkStatus::Unreachable, 1.0, 9.0, 9.0) // would win, but does not reach
  };
  const Comparison c = compareAnalyses(analyses);
  auto best = [&](Index k) {
    std::string s;
    for (std::size_t r = 0; r < analyses.size(); ++r)
      if (c.best[0][static_cast<std::size_t>(k)][r]) s += analyses[r].robot;
    return s;
  };
  EXPECT_EQ(best(Index::CN), "AC");
  EXPECT_EQ(best(Index::KM), "B");
  EXPECT_EQ(best(Index::FM), "C");
  EXPECT_EQ(best(Index::MSV), "B");
  EXPECT_EQ(best(Index::DM), "B");
  EXPECT_EQ(best(Index::DI), "AC");

  const std::string md = comparisonTable(c, TableFormat::Markdown);
  EXPECT_NE(md.find("| 1 | KM | higher | 1 | **4** | 0.5 | unreached |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | CN | lower | **2** | 3 | **2** | unreached |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | DM | higher | undefined | **0.5** | 0.1 | unreached |"),
            std::string::npos)
      << md;

  const std::string tex = comparisonTable(c, TableFormat::Latex);
  EXPECT_NE(tex.find("\\toprule"), std::string::npos);
  EXPECT_NE(tex.find("\\bottomrule"), std::string::npos);
  EXPECT_NE(tex.find("1 & KM & higher $\\uparrow$ & 1 & \\textbf{4} & 0.5 & unreached \\\\"),
            std::string::npos)
      << tex;

  const std::string csv = comparisonTable(c, TableFormat::Csv);
  EXPECT_NE(csv.find("Waypoint,Index,Better,A,B,C,D,best\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("1,CN,lower,2,3,2,,A;C\n"), std::string::npos) << csv;
  // Undefined (A's DM) and not reached (D) are different cells.
  EXPECT_NE(csv.find("1,DM,higher,NaN,0.5,0.1,,B\n"), std::string::npos) << csv;

  const std::string text = comparisonTable(c, TableFormat::Text);
  EXPECT_NE(text.find("4 *"), std::string::npos) << text;
}

TEST(Comparison, AFiniteValueBeatsAnInfiniteOne) {
  // A singular robot has CN = inf: any finite CN is better, and inf ties only with inf.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<TaskAnalysis> analyses = {fake("S", IkStatus::Converged, inf, 0.0, 0.0),
                                              fake("R", IkStatus::Converged, 3.7, 4.0, 10.0),
                                              fake("T", IkStatus::Converged, inf, 0.0, 0.0)};
  const Comparison c = compareAnalyses(analyses);
  const auto marked = [&](Index k) {
    std::string s;
    for (std::size_t r = 0; r < analyses.size(); ++r)
      if (c.best[0][static_cast<std::size_t>(k)][r]) s += analyses[r].robot;
    return s;
  };
  EXPECT_EQ(marked(Index::CN), "R");
  EXPECT_EQ(marked(Index::KM), "R");
  EXPECT_EQ(marked(Index::FM), "ST"); // 1/KM = inf: higher is better by the definition
  EXPECT_TRUE(c.bestMean[0][1]);
  EXPECT_FALSE(c.bestMean[0][0]);
}

TEST(Comparison, DifferentWaypointCountsAreRefused) {
  std::vector<TaskAnalysis> a = {fake("A", IkStatus::Converged, 1, 1, 1),
                                 fake("B", IkStatus::Converged, 1, 1, 1)};
  a[1].waypoints.push_back(a[1].waypoints[0]);
  EXPECT_THROW(compareAnalyses(a), std::invalid_argument);
}

TEST(TableExport, LatexEscapesRobotNames) {
  const std::vector<TaskAnalysis> a = {fake("arm_1 & co", IkStatus::Converged, 1, 1, 1)};
  const std::string tex = comparisonTable(compareAnalyses(a), TableFormat::Latex);
  EXPECT_NE(tex.find("arm\\_1 \\& co"), std::string::npos) << tex;
  EXPECT_THROW(tableFormatFromName("xls"), std::invalid_argument);
  EXPECT_EQ(tableFormatFromName("md"), TableFormat::Markdown);
}

} // namespace
} // namespace ms::test
