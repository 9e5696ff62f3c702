// Every validation rule: feed the bad value, check the path and the reason.

#include "model/validation.hpp"
#include "test_support.hpp"

#include <cmath>
#include <limits>

namespace ms::test {
namespace {

Robot goodRobot() {
  std::mt19937_64 rng(41);
  return randomRobot(rng, {.minDof = 3, .maxDof = 3, .prismaticProbability = 0.0});
}

/// The problems must contain one at `path` whose message contains `words`.
::testing::AssertionResult hasProblem(const std::vector<Problem>& problems, const std::string& path,
                                      const std::string& words) {
  std::string all;
  for (const Problem& p : problems) {
    if (p.path == path && p.message.find(words) != std::string::npos)
      return ::testing::AssertionSuccess();
    all += "\n  " + p.toString();
  }
  return ::testing::AssertionFailure() << "no problem at '" << path << "' mentioning '" << words
                                       << "'; found:" << (all.empty() ? " none" : all);
}

TEST(Validation, GoodRobotHasNoProblems) {
  EXPECT_TRUE(validate(goodRobot()).empty());
  EXPECT_NO_THROW(requireValid(goodRobot()));
}

TEST(Validation, EmptyRobot) {
  Robot r;
  EXPECT_TRUE(hasProblem(validate(r), "joints", "no joints"));
  EXPECT_THROW(requireValid(r), ValidationError);
}

TEST(Validation, TooManyJoints) {
  std::mt19937_64 rng(1);
  Robot r = randomRobot(rng, {.minDof = kMaxJoints + 1, .maxDof = kMaxJoints + 1});
  EXPECT_TRUE(hasProblem(validate(r), "joints", "at most 12"));
}

TEST(Validation, LinkCountMustMatch) {
  Robot r = goodRobot();
  r.links.pop_back();
  EXPECT_TRUE(hasProblem(validate(r), "links", "2 links for 3 joints"));
}

TEST(Validation, NaNAndInfinity) {
  Robot r = goodRobot();
  r.joints[1].alpha = std::numeric_limits<double>::quiet_NaN();
  r.links[2].com.y() = std::numeric_limits<double>::infinity();
  r.gravity.z() = std::numeric_limits<double>::quiet_NaN();
  const auto problems = validate(r);
  EXPECT_TRUE(hasProblem(problems, "joints[1].alpha", "NaN"));
  EXPECT_TRUE(hasProblem(problems, "links[2].com[1]", "infinite"));
  EXPECT_TRUE(hasProblem(problems, "gravity[2]", "NaN"));
}

TEST(Validation, NegativeMass) {
  Robot r = goodRobot();
  r.links[0].mass = -1.5;
  const auto problems = validate(r);
  EXPECT_TRUE(hasProblem(problems, "links[0].mass", "negative"));
  // The same as a code with its number, for interfaces that translate.
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].code, ProblemCode::NegativeMass);
  EXPECT_EQ(problems[0].values, std::vector<double>{-1.5});
}

TEST(Validation, InertiaNotSymmetric) {
  Robot r = goodRobot();
  r.links[1].inertia(0, 1) += 0.1;
  EXPECT_TRUE(hasProblem(validate(r), "links[1].inertia", "not symmetric"));
}

TEST(Validation, InertiaNotPositiveSemiDefinite) {
  Robot r = goodRobot();
  r.links[1].inertia = Eigen::Vector3d(0.1, 0.1, -0.05).asDiagonal();
  EXPECT_TRUE(hasProblem(validate(r), "links[1].inertia", "not positive semi-definite"));
}

TEST(Validation, InertiaViolatesTriangleInequality) {
  Robot r = goodRobot();
  r.links[2].inertia = Eigen::Vector3d(0.0, 0.35, 0.0).asDiagonal(); // Corke's Puma link 1
  EXPECT_TRUE(hasProblem(validate(r), "links[2].inertia", "triangle inequality"));
  EXPECT_EQ(validate(r)[0].code, ProblemCode::TriangleInequality);
  EXPECT_EQ(validate(r)[0].values.size(), 3u);
  // A rotated violation is caught through the principal moments.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  r.links[2].inertia = R * Eigen::Vector3d(0.1, 0.1, 0.3).asDiagonal() * R.transpose();
  EXPECT_TRUE(hasProblem(validate(r), "links[2].inertia", "triangle inequality"));
  // A thin rod (equality) is fine.
  r.links[2].inertia = Eigen::Vector3d(0.0, 0.2, 0.2).asDiagonal();
  EXPECT_TRUE(validate(r).empty());
}

TEST(Validation, SignMustBePlusOrMinusOne) {
  Robot r = goodRobot();
  r.joints[0].sign = 0.5;
  EXPECT_TRUE(hasProblem(validate(r), "joints[0].sign", "+1 or -1"));
}

TEST(Validation, JointVariableColumnsMustStayZero) {
  Robot r = goodRobot();
  r.joints[0].theta = 0.3;
  EXPECT_TRUE(hasProblem(validate(r), "joints[0].theta", "offset"));
  r = goodRobot();
  r.joints[1].type = JointType::Prismatic;
  r.joints[1].d = 0.2;
  EXPECT_TRUE(hasProblem(validate(r), "joints[1].d", "offset"));
}

TEST(Validation, LimitsInOrder) {
  Robot r = goodRobot();
  r.joints[2].lower = 1.0;
  r.joints[2].upper = -1.0;
  EXPECT_TRUE(hasProblem(validate(r), "joints[2].limits", "above upper"));
  r.joints[2].lower = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(hasProblem(validate(r), "joints[2].limits[0]", "NaN"));
}

TEST(Validation, BaseMustBeARotation) {
  Robot r = goodRobot();
  r.base.linear()(0, 0) = 2.0;
  EXPECT_TRUE(hasProblem(validate(r), "base", "rotation"));
}

TEST(Validation, AbsurdMagnitudesAreRefusedAtTheLimitNotBefore) {
  const auto beyond = [](double limit) { return std::nextafter(limit, 2 * limit); };
  Robot r = goodRobot();
  r.joints[0].a = kMaxLength;
  r.links[1].mass = kMaxMass;
  EXPECT_TRUE(validate(r).empty()); // at the limit: fine
  r.joints[0].a = beyond(kMaxLength);
  EXPECT_TRUE(hasProblem(validate(r), "joints[0].a", "not a physical robot"));
  EXPECT_EQ(validate(r).front().code, ProblemCode::TooLarge);
  r = goodRobot();
  r.joints[1].a = 1e200; // used to be called singular with KM = 0
  EXPECT_TRUE(hasProblem(validate(r), "joints[1].a", "not a physical robot"));
  r = goodRobot();
  r.links[2].mass = 1e308; // used to be reported as massless
  EXPECT_TRUE(hasProblem(validate(r), "links[2].mass", "not a physical robot"));
  r = goodRobot();
  r.links[0].inertia = Eigen::Matrix3d::Identity() * 2 * kMaxInertia;
  EXPECT_TRUE(hasProblem(validate(r), "links[0].inertia", "not a physical robot"));
  r = goodRobot();
  r.links[0].com = Eigen::Vector3d(0, -beyond(kMaxLength), 0);
  EXPECT_TRUE(hasProblem(validate(r), "links[0].com[1]", "not a physical robot"));
  r = goodRobot();
  r.joints[2].alpha = 1e9;
  EXPECT_TRUE(hasProblem(validate(r), "joints[2].alpha", "not a physical robot"));
  r = goodRobot();
  r.tool.translation() = Eigen::Vector3d(2e4, 0, 0);
  EXPECT_TRUE(hasProblem(validate(r), "tool.xyz[0]", "not a physical robot"));
  r = goodRobot();
  r.gravity = Eigen::Vector3d(0, 0, -1e5);
  EXPECT_TRUE(hasProblem(validate(r), "gravity[2]", "not a physical robot"));
  Task t;
  Waypoint w;
  w.position = Eigen::Vector3d(0, 1e5, 0);
  t.waypoints.push_back(w);
  EXPECT_TRUE(hasProblem(validate(t), "waypoints[0].position[1]", "not a physical robot"));
}

TEST(Validation, NamesAndTasksHaveLimits) {
  Robot r = goodRobot();
  r.name = std::string(kMaxNameLength, 'n');
  r.joints[1].name = std::string(kMaxNameLength, 'j');
  EXPECT_TRUE(validate(r).empty());
  r.name += "n";
  r.joints[1].name += "j";
  const auto problems = validate(r);
  EXPECT_TRUE(hasProblem(problems, "name", "at most 256"));
  EXPECT_TRUE(hasProblem(problems, "joints[1].name", "at most 256"));
  Task t;
  t.name = std::string(10'000'000, 'x'); // a 10 MB name made compare print 388 MB
  EXPECT_TRUE(hasProblem(validate(t), "name", "bytes long"));
  t.name.clear();
  t.waypoints.resize(kMaxWaypoints);
  EXPECT_TRUE(validate(t).empty());
  t.waypoints.emplace_back();
  EXPECT_TRUE(hasProblem(validate(t), "waypoints", "at most"));
}

TEST(Validation, TaskRules) {
  Task t;
  Waypoint w;
  w.position = Eigen::Vector3d(1, 2, std::numeric_limits<double>::quiet_NaN());
  t.waypoints.push_back(w);
  Waypoint o;
  o.constrained = ComponentMask::fullPose(); // but no rpy
  o.tolerance = 0.0;
  t.waypoints.push_back(o);
  Waypoint e;
  e.constrained = ComponentMask();
  e.orientationTolerance = -1.0;
  t.waypoints.push_back(e);
  const auto problems = validate(t);
  EXPECT_TRUE(hasProblem(problems, "waypoints[0].position[2]", "NaN"));
  EXPECT_TRUE(hasProblem(problems, "waypoints[1].constrain", "no rpy"));
  EXPECT_TRUE(hasProblem(problems, "waypoints[1].tolerance", "positive"));
  EXPECT_TRUE(hasProblem(problems, "waypoints[2].constrain", "no component"));
  EXPECT_TRUE(hasProblem(problems, "waypoints[2].orientation_tolerance", "positive"));
}

TEST(Validation, JointVectorLengthAndFiniteness) {
  const Robot r = goodRobot();
  Eigen::VectorXd q(4);
  q.setZero();
  try {
    requireJointVector(r, q, "q");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q has 4 values"), std::string::npos) << e.what();
  }
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(3);
  qd(1) = std::numeric_limits<double>::infinity();
  try {
    requireJointVector(r, qd, "qd");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("qd[1] is not finite"), std::string::npos) << e.what();
  }
}

TEST(Validation, ErrorListsEveryProblem) {
  Robot r = goodRobot();
  r.links[0].mass = -1;
  r.joints[2].sign = 3;
  try {
    requireValid(r);
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_NE(std::string(e.what()).find("links[0].mass"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("joints[2].sign"), std::string::npos);
  }
}

} // namespace
} // namespace ms::test
