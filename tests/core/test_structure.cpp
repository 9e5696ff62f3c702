// Structure-free design: the choices of a design space (joint count, types, twists, lengths
// from sets), EvoNorm's discrete genes against their exactly known update, the structure's
// validation, and design runs that must find a structure for a reason a test can state: a
// planar task that only a planar arm reaches, a stroke that only a prismatic joint reaches, a
// full-pose task solved by a spherical wrist; reproducible on 1 and 2 threads and resumed
// exactly.

#include "design/design_service.hpp"
#include "ik/closed_form_ik.hpp"
#include "io/design_json.hpp"
#include "indices/indices.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "search/evonorm.hpp"
#include "test_support.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace ms::test {
namespace {

const double kFreeValue = std::numeric_limits<double>::quiet_NaN();

constexpr double kFree = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = M_PI / 180.0;

// ---- EvoNorm's discrete genes ----------------------------------------------------------------

/// Level frequencies of discrete variable `d` over the children of many EvoNorm instances (one
/// per seed) that all start from `start` and are told `fitness` once.
std::vector<double> childLevels(const std::vector<Eigen::VectorXd>& start,
                                const std::vector<double>& fitness, const Eigen::VectorXd& lo,
                                const Eigen::VectorXd& hi, EvoNormOptions o, Eigen::Index d,
                                const std::vector<std::uint64_t>& groups = {}) {
  const int levels = static_cast<int>(hi(d) - lo(d)) + 1;
  std::vector<double> count(static_cast<std::size_t>(levels), 0.0);
  double total = 0.0;
  for (std::uint64_t seed = 1; seed <= 4000; ++seed) {
    o.seed = seed;
    EvoNorm e(lo, hi, o, start);
    e.tell(fitness, groups);
    for (const Eigen::VectorXd& x : e.population()) {
      count[static_cast<std::size_t>(x(d) - lo(d))] += 1.0;
      total += 1.0;
    }
  }
  for (double& c : count)
    c /= total;
  return count;
}

TEST(EvoNormDiscrete, ChildrenDrawFromTheSelectedFrequenciesOrTheBestWithTheFloor) {
  // Four individuals with levels 0, 1, 2, 2 of one 3-level variable, fitness 1..4, half
  // selected: the selected levels are {0, 1} (q = 1/2, 1/2, 0), the best's is 0. With floor 0.3
  // a child draws from (1 - 0.3) q + 0.1 = (0.45, 0.45, 0.1) or from (0.8, 0.1, 0.1), by a fair
  // coin: P = (0.625, 0.275, 0.1).
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(1), hi = Eigen::VectorXd::Constant(1, 2.0);
  EvoNormOptions o;
  o.population = 4;
  o.generations = 2;
  o.selectionFraction = 0.5;
  o.discrete = 1;
  o.discreteFloor = 0.3;
  std::vector<Eigen::VectorXd> start(4, Eigen::VectorXd(1));
  start[0] << 0;
  start[1] << 1;
  start[2] << 2;
  start[3] << 2;
  const std::vector<double> p = childLevels(start, {1, 2, 3, 4}, lo, hi, o, 0);
  // 16000 draws: a standard error of at most 0.004.
  EXPECT_NEAR(p[0], 0.625, 0.02);
  EXPECT_NEAR(p[1], 0.275, 0.02);
  EXPECT_NEAR(p[2], 0.1, 0.02);
}

TEST(EvoNormDiscrete, NoLevelDiesOutAndTheFirstGenerationIsUniform) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(1), hi = Eigen::VectorXd::Constant(1, 3.0);
  EvoNormOptions o;
  o.population = 4;
  o.generations = 2;
  o.selectionFraction = 0.5;
  o.discrete = 1;
  o.discreteFloor = 0.2;
  std::vector<Eigen::VectorXd> start(4, Eigen::VectorXd::Zero(1));
  // Every selected individual and the best at level 0: the others keep floor / L = 0.05 each.
  const std::vector<double> p = childLevels(start, {1, 2, 3, 4}, lo, hi, o, 0);
  for (int k = 1; k < 4; ++k)
    EXPECT_NEAR(p[k], 0.05, 0.01) << k;
  // Generation 0 without seeds: 1/4 each.
  std::vector<double> first(4, 0.0);
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    o.seed = seed;
    const EvoNorm e(lo, hi, o);
    for (const Eigen::VectorXd& x : e.population()) {
      ASSERT_EQ(x(0), std::round(x(0)));
      first[static_cast<std::size_t>(x(0))] += 1.0 / 8000.0;
    }
  }
  for (double f : first)
    EXPECT_NEAR(f, 0.25, 0.02);
}

TEST(EvoNormDiscrete, OneGroupCannotTakeTheWholeSelection) {
  // Levels 0, 0, 1, 1 in groups A, A, B, B, fitness 1..4, half selected, no floor. Without
  // groups the selected are both of level 0 and so is every child. With a share of 1/2 the
  // selection is {0, 2}: q = (1/2, 1/2), best level 0, so P(level 1) = 1/4.
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(1), hi = Eigen::VectorXd::Constant(1, 1.0);
  EvoNormOptions o;
  o.population = 4;
  o.generations = 2;
  o.selectionFraction = 0.5;
  o.discrete = 1;
  o.discreteFloor = 0.0;
  std::vector<Eigen::VectorXd> start(4, Eigen::VectorXd::Zero(1));
  start[2] << 1;
  start[3] << 1;
  EXPECT_EQ(childLevels(start, {1, 2, 3, 4}, lo, hi, o, 0, {7, 7, 9, 9})[1], 0.0);
  o.maxGroupShare = 0.5;
  EXPECT_NEAR(childLevels(start, {1, 2, 3, 4}, lo, hi, o, 0, {7, 7, 9, 9})[1], 0.25, 0.02);
}

TEST(EvoNormDiscrete, AnInactiveGeneIsLeftOutOfTheEstimate) {
  // One continuous variable, values 0 and 10 on the two selected: the second's is inactive, so
  // mu = 0 and sigma = 0 and every child is exactly 0 (the best's value is 0 too).
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(1, -20.0),
                        hi = Eigen::VectorXd::Constant(1, 20.0);
  EvoNormOptions o;
  o.population = 4;
  o.generations = 2;
  o.selectionFraction = 0.5;
  std::vector<Eigen::VectorXd> start(4, Eigen::VectorXd(1));
  start[0] << 0;
  start[1] << 10;
  start[2] << 5;
  start[3] << 5;
  EvoNorm masked(lo, hi, o, start);
  masked.tell({1, 2, 3, 4}, {}, {{1}, {0}, {1}, {1}});
  for (const Eigen::VectorXd& x : masked.population())
    EXPECT_EQ(x(0), 0.0);
  EvoNorm plain(lo, hi, o, start);
  plain.tell({1, 2, 3, 4});
  int nonZero = 0;
  for (const Eigen::VectorXd& x : plain.population())
    nonZero += x(0) != 0.0;
  EXPECT_GT(nonZero, 0);
}

TEST(EvoNormDiscrete, RefusesBadDiscreteSettings) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd hi(2);
  hi << 1.0, 2.5;
  EvoNormOptions o;
  o.discrete = 1;
  EXPECT_THROW(EvoNorm(lo, hi, o), std::invalid_argument); // 2.5 is not a whole number
  hi(1) = 2.0;
  EXPECT_NO_THROW(EvoNorm(lo, hi, o));
  o.discrete = 3;
  EXPECT_THROW(EvoNorm(lo, hi, o), std::invalid_argument);
  o.discrete = 1;
  o.maxGroupShare = 0.0;
  EXPECT_THROW(EvoNorm(lo, hi, o), std::invalid_argument);
}

// ---- The design space with choices ----------------------------------------------------------

TEST(StructureSpace, ChoicesSetTheRobotAndTheGenesTheyIgnoreAreInactive) {
  const DesignSettings s = structureSettings(3, 5, 1.0, true, {0.0, 90 * kDeg, -90 * kDeg});
  const Robot templ = genericArm(5, 1.0);
  const DesignSpace space = s.space(templ);
  ASSERT_TRUE(space.problems().empty()) << space.problems().front().toString();
  EXPECT_EQ(space.minJoints(), 3);
  EXPECT_EQ(space.maxJoints(), 5);
  // Every continuous value at its upper bound, then the choices.
  Eigen::VectorXd x = space.upper();
  const int nc = space.continuousSize();
  auto level = [&](const std::string& name, int l) {
    for (int k = 0; k < space.discreteSize(); ++k)
      if (space.choices[k].name() == name) x(nc + k) = l;
  };
  level("joints", 1); // 4 joints
  for (int j = 1; j <= 5; ++j) {
    level("type" + std::to_string(j), 0);
    level("alpha" + std::to_string(j), 0);
    level("a" + std::to_string(j), 0); // free
    level("d" + std::to_string(j), 0);
  }
  level("type2", 1);   // prismatic
  level("alpha3", 1);  // 90 deg
  level("a4", 1);      // a4 = 0
  const Robot r = space.robotAt(x);
  ASSERT_EQ(r.dof(), 4);
  EXPECT_TRUE(validate(r).empty()) << validate(r).front().toString();
  EXPECT_FALSE(r.joints[1].isRevolute());
  EXPECT_EQ(r.joints[1].d, 0.0); // d is its variable
  EXPECT_EQ(r.joints[1].lower, 0.0);
  EXPECT_EQ(r.joints[1].upper, 1.0);
  EXPECT_DOUBLE_EQ(r.joints[2].alpha, M_PI / 2);
  EXPECT_EQ(r.joints[3].a, 0.0);
  EXPECT_DOUBLE_EQ(r.joints[0].a, 0.5);
  EXPECT_DOUBLE_EQ(r.joints[0].d, 0.5);
  EXPECT_EQ(space.structureKey(x), "RPRR alpha 0,0,90,0 zero a4");
  // Inactive: d2 (prismatic), a4 (chosen 0), everything of joint 5.
  const std::vector<char> active = space.activeMask(x);
  for (int i = 0; i < nc; ++i) {
    const DesignParameter& p = space.parameters[i];
    const bool off = p.joint == 4 || (p.joint == 1 && p.quantity == DesignQuantity::D) ||
                     (p.joint == 3 && p.quantity == DesignQuantity::A);
    EXPECT_EQ(active[i], off ? 0 : 1) << p.name();
  }
  // Changing an inactive gene changes neither the robot nor the canonical vector.
  Eigen::VectorXd y = x;
  for (int i = 0; i < nc; ++i)
    if (!active[i]) y(i) = space.lower()(i) + 0.3 * (space.upper()(i) - space.lower()(i));
  EXPECT_EQ(space.canonical(x), space.canonical(y));
  expectSameRobot(space.robotAt(x), space.robotAt(y));
  // vectorOf finds the levels again.
  EXPECT_EQ(space.structureKey(space.vectorOf(r)), space.structureKey(x));
}

TEST(StructureSpace, ChoicesAreValidatedWithTheirNames) {
  const Robot templ = genericArm(3, 1.0);
  DesignSpace space = DesignSpace::thesisDefault(templ);
  space.choices = {{ChoiceKind::Joints, 0, {2, 4}},
                   {ChoiceKind::Type, 1, {0, 2}},
                   {ChoiceKind::Alpha, 2, {0.0, kFree}},
                   {ChoiceKind::A, 5, {0.0}},
                   {ChoiceKind::D, 0, {}},
                   {ChoiceKind::Type, 1, {0, 1}},
                   {ChoiceKind::A, 0, std::vector<double>(kMaxChoiceLevels + 1, 0.1)}};
  std::vector<std::pair<std::string, ProblemCode>> got;
  for (const Problem& p : space.problems())
    got.emplace_back(p.path, p.code);
  const std::vector<std::pair<std::string, ProblemCode>> want = {
      {"joints", ProblemCode::ChoiceValue},      // 4 joints of a 3-joint template
      {"type2", ProblemCode::ChoiceValue},       // 2 is no type
      {"alpha3", ProblemCode::ChoiceNeedsFree},  // alpha3 is not a free quantity
      {"a6", ProblemCode::NoSuchJoint},
      {"d1", ProblemCode::ChoiceEmpty},
      {"type2", ProblemCode::ChoiceTwice},
      {"a1", ProblemCode::TooManyLevels}}; // 65 values
  EXPECT_EQ(got, want);
  EXPECT_EQ(parseDesignChoice("alpha12", {0.0}).joint, 11);
  EXPECT_EQ(parseDesignChoice("type2", {0.0}).kind, ChoiceKind::Type);
  EXPECT_THROW(parseDesignChoice("beta2", {0.0}), std::invalid_argument);
  EXPECT_THROW(parseDesignChoice("a0", {0.0}), std::invalid_argument);
  // Each value is one option: one given twice (or "free" twice) is refused, not a doubled share.
  EXPECT_NO_THROW(parseDesignChoice("alpha2", {0.0, 1.5, -1.5, kFreeValue}));
  for (const std::vector<double>& twice :
       std::vector<std::vector<double>>{{0.0, 1.5, 0.0}, {kFreeValue, 1.0, kFreeValue}}) {
    try {
      parseDesignChoice("alpha2", twice);
      ADD_FAILURE() << "a value twice was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("listed twice"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parseDesignChoice("joints", {3.0, 4.0, 3.0}), std::invalid_argument);
}

Task positions(const std::vector<Eigen::Vector3d>& points, ComponentMask rows,
               const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero()) {
  Task t;
  for (const Eigen::Vector3d& p : points) {
    Waypoint w;
    w.position = p;
    w.rpy = rpy;
    w.constrained = rows;
    t.waypoints.push_back(w);
  }
  return t;
}

TEST(StructureSpace, TooFewJointsForTheTaskAndCmaesAreRefusedWithTheReason) {
  DesignJob job;
  job.templ = genericArm(6, 1.0);
  job.settings = structureSettings(3, 6, 1.0, false, {0.0, 90 * kDeg});
  job.task = positions({{0.5, 0.2, 0.1}}, ComponentMask::fullPose());
  std::vector<Problem> problems = validate(job);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].code, ProblemCode::TooFewJoints);
  EXPECT_EQ(problems[0].values, (std::vector<double>{3, 6}));
  EXPECT_NE(problems[0].message.find("at least 6 joints"), std::string::npos);
  // Exactly enough is allowed (an edge: 6 joints for 6 rows).
  job.settings = structureSettings(6, 6, 1.0, false, {0.0, 90 * kDeg});
  EXPECT_TRUE(validate(job).empty());
  job.settings.algorithm = Algorithm::Cmaes;
  problems = validate(job);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].code, ProblemCode::ChoicesNeedAlgorithm);
}

TEST(StructureSpace, ALastTwistThatATaskCannotSeeIsOneStructure) {
  // A position task: the last twist only turns the tool frame about its x axis. The rule says
  // so, and the oracle agrees: at any pose the tool point, the position rows' indices and the
  // dynamic ones are the same for every value of it.
  DesignSettings s = structureSettings(3, 3, 0.9, false, {0.0, 90 * kDeg, -90 * kDeg});
  const Robot templ = genericArm(3, 0.9);
  const DesignSpace space = s.space(templ);
  Task task = positions({{0.4, 0.2, 0.1}}, ComponentMask::position());
  const DesignSpace seen = space.forTask(task);
  ASSERT_TRUE(seen.lastTwistIgnored);
  std::mt19937_64 rng(3);
  Eigen::VectorXd x = space.lower() + 0.5 * (space.upper() - space.lower());
  const int alpha3 = space.continuousSize() + [&] {
    for (int k = 0; k < space.discreteSize(); ++k)
      if (space.choices[k].name() == "alpha3") return k;
    return -1;
  }();
  for (int k = space.continuousSize(); k < space.size(); ++k)
    x(k) = std::round(x(k));
  IndexData data;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(3);
    for (int i = 0; i < 3; ++i)
      q(i) = uniform(rng, -3, 3);
    PerIndex<double> first{};
    Eigen::Vector3d p0;
    for (int level = 0; level < 3; ++level) {
      x(alpha3) = level;
      const Robot r = space.robotAt(x);
      const Eigen::Vector3d p = toolPose(r, q).translation();
      const IndexValues v = evaluateIndices(r, data, q, {ComponentMask::position(), 1.0});
      for (std::size_t k = 0; k < kIndexCount; ++k) {
        const double value = v.value(kAllIndices[k]);
        if (level == 0) first[k] = value;
        else if (!std::isfinite(first[k])) EXPECT_EQ(value, first[k]) << k;
        else EXPECT_NEAR(value, first[k], 1e-9 * std::max(1.0, std::abs(first[k]))) << k;
      }
      if (level == 0) p0 = p;
      else EXPECT_LT((p - p0).norm(), 1e-12);
    }
    // The structures are one: the same key, "*" for the last twist.
    x(alpha3) = 1;
    const std::string key = seen.structureKey(x);
    x(alpha3) = 2;
    EXPECT_EQ(seen.structureKey(x), key);
    EXPECT_NE(key.find(",*"), std::string::npos) << key;
    EXPECT_NE(space.structureKey(x), key); // without the task, they differ
  }
  // What makes the twist visible: an orientation row, a tool point off the x axis, a centre of
  // mass off it, a timed path, the modified convention.
  Task oriented = task;
  oriented.waypoints[0].constrained.set(ComponentMask::Yaw);
  EXPECT_FALSE(space.forTask(oriented).lastTwistIgnored);
  DesignSpace off = space;
  off.robot.tool.translation() = Eigen::Vector3d(0.1, 0.0, 0.05);
  EXPECT_FALSE(off.forTask(task).lastTwistIgnored);
  off = space;
  off.robot.links[2].com.y() = 0.01;
  EXPECT_FALSE(off.forTask(task).lastTwistIgnored);
  off = space;
  off.robot.convention = DhConvention::Modified;
  EXPECT_FALSE(off.forTask(task).lastTwistIgnored);
  Task timed = task;
  timed.path.emplace();
  EXPECT_FALSE(space.forTask(timed).lastTwistIgnored);
}

// ---- Design runs that must find a structure ---------------------------------------------------

DesignRun runJob(DesignJob job) {
  DesignService service(std::move(job));
  return service.run();
}

/// A planar task: points of the plane z = 0 with the tool's heading (rows x, y, yaw), from a
/// planar 3R arm of 0.3 m links, twists from {0, +-90 deg}.
/// The last twist only turns the tool frame about its own x axis, which changes neither the point
/// nor the heading: this task cannot tell its values apart.
/// A planar arm is not the only one that reaches such a task (an arm with a horizontal middle
/// axis reaches it through its height), but it is the one whose IK is closed form here (parallel
/// axes along z, rows x, y, yaw): with that preference as a fitness term, it is found.
TEST(StructureRun, APlanarTaskFindsAPlanarArm) {
  const Robot planar = [] {
    Robot r = genericArm(3, 0.9);
    return r;
  }();
  Task task;
  ComponentMask rows;
  rows.set(ComponentMask::X);
  rows.set(ComponentMask::Y);
  rows.set(ComponentMask::Yaw);
  const std::vector<Eigen::Vector3d> poses = {{0.3, 0.8, -0.9}, {-0.4, 1.1, 0.5}, {0.9, -0.7, 0.8},
                                              {1.4, 0.4, -0.6}};
  for (const Eigen::Vector3d& q : poses) {
    const Eigen::Isometry3d T = toolPose(planar, q);
    Waypoint w;
    w.position = T.translation();
    w.rpy = rpyFromRotation(T.linear());
    w.constrained = rows;
    task.waypoints.push_back(w);
  }
  DesignJob job;
  job.templ = genericArm(3, 0.9);
  job.task = task;
  job.threads = 2;
  DesignSettings& s = job.settings;
  s.templateRobot = job.templ.name;
  s.fitness = FitnessForm::Weighted;
  for (int i = 0; i < 3; ++i)
    s.parameters.push_back({i, DesignQuantity::A, 0.25, 0.4});
  for (int i = 0; i < 3; ++i)
    s.choices.push_back({ChoiceKind::Alpha, i, {0.0, 90 * kDeg, -90 * kDeg}});
  s.structure.closedForm = true;
  s.structure.closedFormWeight = 10.0;
  s.population = 40;
  s.generations = 20;
  s.seed = 5;
  const DesignRun run = runJob(job);
  ASSERT_FALSE(run.structures.empty());
  const StructureBest& best = run.structures.front();
  EXPECT_EQ(best.key.substr(0, 14), "RRR alpha 0,0,") << best.key;
  EXPECT_EQ(best.evaluation.reached, 4);
  EXPECT_LT(best.fitness, 1e6); // within the reach constraint
  const Robot robot = structureRobot(run, 0, job.templ, {job.templ});
  EXPECT_EQ(robot.joints[0].alpha, 0.0);
  EXPECT_EQ(robot.joints[1].alpha, 0.0);
  EXPECT_EQ(robot.name, "generic-3-RRR");
  // Structures are told apart: more were met, and only the planar ones are closed form.
  ASSERT_GT(run.structures.size(), 3u);
  int planarCount = 0;
  for (const StructureBest& b : run.structures) {
    const bool isPlanar = b.key.substr(0, 14) == "RRR alpha 0,0,";
    planarCount += isPlanar;
    EXPECT_EQ(b.evaluation.closedForm, isPlanar) << b.key;
  }
  EXPECT_EQ(planarCount, 3); // alpha3 = 0, 90, -90
}

/// A vertical stroke of 1.2 m at a fixed heading (rows x, y, z, yaw) for four joints whose
/// links are at most 0.15 m long (a and d): four revolute joints reach at most 4 x 0.212 =
/// 0.85 m from the base, the top of the stroke is 1.52 m away; only a prismatic joint (stroke
/// up to 1.6 m) gets there.
TEST(StructureRun, AVerticalStrokeNeedsAPrismaticJoint) {
  DesignJob job;
  job.templ = genericArm(4, 0.6);
  ComponentMask rows = ComponentMask::position();
  rows.set(ComponentMask::Yaw);
  job.task = positions({{0.2, 0.1, 0.3}, {0.2, 0.1, 0.7}, {0.2, 0.1, 1.1}, {0.2, 0.1, 1.5}}, rows);
  job.threads = 2;
  DesignSettings& s = job.settings;
  s.templateRobot = job.templ.name;
  s.fitness = FitnessForm::Weighted;
  s.prismaticUpper = 1.6;
  for (int i = 0; i < 4; ++i) {
    s.parameters.push_back({i, DesignQuantity::A, 0.0, 0.15});
    s.parameters.push_back({i, DesignQuantity::D, 0.0, 0.15});
  }
  for (int i = 0; i < 4; ++i) {
    s.choices.push_back({ChoiceKind::Type, i, {0.0, 1.0}});
    s.choices.push_back({ChoiceKind::Alpha, i, {0.0, 90 * kDeg, -90 * kDeg}});
  }
  s.population = 60;
  s.generations = 25;
  s.seed = 2;
  const DesignRun run = runJob(job);
  ASSERT_FALSE(run.structures.empty());
  const StructureBest& best = run.structures.front();
  EXPECT_NE(best.key.substr(0, 4).find('P'), std::string::npos) << best.key;
  EXPECT_EQ(best.evaluation.reached, 4) << best.key;
  for (const StructureBest& b : run.structures)
    if (b.key.substr(0, 4) == "RRRR") {
      EXPECT_LT(b.evaluation.reached, 4) << b.key;
    }
}

/// Full-pose waypoints of a Puma 560 (a spherical wrist): a structure-free 6R search, twists
/// from {0, +-90 deg}, the lengths of joints 4 to 6 free or exactly 0, with the closed-form IK as
/// a term of the fitness (a designer's preference), has a spherical wrist among its best five in
/// most runs (two seeds of three: with seed 1 the best five are all UR-like arms, axes 2 to 4
/// parallel, closed form too and better by the indices), and its best five are closed-form arms
/// that reach every pose in every run.
TEST(StructureRun, AFullPoseTaskFindsASphericalWristAmongTheBest) {
  const Robot puma = loadPreset("puma560.json");
  Task task;
  std::mt19937_64 rng(11);
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i)
      q(i) = uniform(rng, -0.8, 0.8);
    const Eigen::Isometry3d T = toolPose(puma, q);
    Waypoint w;
    w.position = T.translation();
    w.rpy = rpyFromRotation(T.linear());
    w.constrained = ComponentMask::fullPose();
    task.waypoints.push_back(w);
  }
  DesignJob job;
  job.templ = genericArm(6, 1.2);
  job.task = task;
  job.threads = 2;
  DesignSettings& s = job.settings;
  s.templateRobot = job.templ.name;
  s.fitness = FitnessForm::Weighted;
  s.structure.closedForm = true;
  s.structure.closedFormWeight = 5.0;
  for (int i = 0; i < 6; ++i) {
    s.parameters.push_back({i, DesignQuantity::A, -0.6, 0.6});
    s.parameters.push_back({i, DesignQuantity::D, -0.6, 0.6});
  }
  for (int i = 0; i < 6; ++i) {
    s.choices.push_back({ChoiceKind::Alpha, i, {0.0, 90 * kDeg, -90 * kDeg}});
    if (i >= 3) {
      s.choices.push_back({ChoiceKind::A, i, {kFree, 0.0}});
      s.choices.push_back({ChoiceKind::D, i, {kFree, 0.0}});
    }
  }
  s.population = 80;
  s.generations = 30;
  int wrists = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    s.seed = seed;
    const DesignRun run = runJob(job);
    ASSERT_GE(run.structures.size(), 5u);
    bool wrist = false;
    const DesignSpace space = s.space(job.templ);
    for (std::size_t k = 0; k < 5; ++k) {
      const StructureBest& b = run.structures[k];
      // Each of the best five reaches every pose, in closed form.
      EXPECT_EQ(b.evaluation.reached, 4) << b.key << " seed " << seed;
      EXPECT_TRUE(b.evaluation.closedForm) << b.key << " seed " << seed;
      EXPECT_FALSE(b.family.empty()) << b.key << " seed " << seed;
      wrist = wrist || detectIkFamily(space.robotAt(b.design)).sphericalWrist;
    }
    wrists += wrist;
  }
  EXPECT_GE(wrists, 2);
}

DesignJob smallStructureJob(int threads) {
  DesignJob job;
  job.templ = genericArm(4, 1.0);
  job.settings = structureSettings(3, 4, 1.0, true, {0.0, 90 * kDeg, -90 * kDeg});
  job.settings.templateRobot = job.templ.name;
  job.settings.population = 16;
  job.settings.generations = 6;
  job.settings.seed = 9;
  job.settings.structure.joints = true;
  job.task = positions({{0.5, 0.2, 0.1}, {0.3, -0.4, 0.3}, {0.1, 0.6, -0.2}},
                       ComponentMask::position());
  job.threads = threads;
  return job;
}

TEST(StructureRun, TheSameSeedGivesTheSameRunOnOneAndTwoThreads) {
  for (Algorithm a : {Algorithm::EvoNorm, Algorithm::Nsga2}) {
    DesignJob one = smallStructureJob(1), two = smallStructureJob(2);
    one.settings.algorithm = two.settings.algorithm = a;
    const DesignRun r1 = runJob(one), r2 = runJob(two);
    EXPECT_EQ(r1.bestDesign, r2.bestDesign) << algorithmName(a);
    ASSERT_EQ(r1.structures.size(), r2.structures.size()) << algorithmName(a);
    for (std::size_t k = 0; k < r1.structures.size(); ++k) {
      EXPECT_EQ(r1.structures[k].key, r2.structures[k].key);
      EXPECT_EQ(r1.structures[k].design, r2.structures[k].design);
    }
    // The discrete part of every design is whole levels.
    const DesignSpace space = one.settings.space(one.templ);
    for (int k = space.continuousSize(); k < space.size(); ++k)
      EXPECT_EQ(r1.bestDesign(k), std::round(r1.bestDesign(k)));
    EXPECT_GT(r1.structures.size(), 1u) << algorithmName(a);
  }
}

TEST(StructureRun, AResumedRunEqualsAnUninterruptedOneThroughTheProjectFile) {
  const DesignRun whole = runJob(smallStructureJob(2));
  DesignJob first = smallStructureJob(2);
  first.settings.generations = 3;
  const DesignRun part = runJob(first);
  // Through JSON, as a saved project would carry it.
  const DesignRun saved = designRunFromJson(designRunToJson(part));
  ASSERT_TRUE(saved.checkpoint);
  EXPECT_EQ(saved.settings.choices.size(), first.settings.choices.size());
  EXPECT_EQ(saved.structures.size(), part.structures.size());
  DesignJob rest = smallStructureJob(2);
  rest.settings = saved.settings;
  rest.settings.generations = 6;
  rest.resume = saved.checkpoint;
  const DesignRun resumed = runJob(rest);
  EXPECT_EQ(resumed.bestDesign, whole.bestDesign);
  EXPECT_EQ(resumed.bestFitness, whole.bestFitness);
  ASSERT_EQ(resumed.structures.size(), whole.structures.size());
  for (std::size_t k = 0; k < whole.structures.size(); ++k) {
    EXPECT_EQ(resumed.structures[k].key, whole.structures[k].key);
    EXPECT_EQ(resumed.structures[k].evaluations, whole.structures[k].evaluations);
  }
}

TEST(StructureRun, TheJointsTermPrefersFewerJoints) {
  // Positions only, 3 to 4 joints, the number of joints a term with a large weight: the best
  // structure that reaches has 3 joints.
  DesignJob job = smallStructureJob(2);
  job.settings.structure.jointsWeight = 100.0;
  job.settings.population = 30;
  job.settings.generations = 10;
  const DesignRun run = runJob(job);
  ASSERT_FALSE(run.structures.empty());
  EXPECT_EQ(run.structures.front().joints, 3) << run.structures.front().key;
  EXPECT_EQ(run.best.joints, 3);
}

} // namespace
} // namespace ms::test
