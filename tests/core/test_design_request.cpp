// The pieces of a design request that every front end shares: twist lists, joint ranges, the
// generic arm's reach, drive choices as genes, the designed robot of a design vector.

#include "design/design_request.hpp"
#include "design/fitness.hpp"
#include "io/drive_catalogue.hpp"
#include "io/project_file.hpp"
#include "test_support.hpp"

#include <cmath>

namespace ms::test {
namespace {

TEST(DesignRequest, TwistListsInDegreesWithFree) {
  const std::vector<double> t = parseTwistList(" 0, 90 ,-90,FREE,, 45.5 ");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], M_PI / 2);
  EXPECT_DOUBLE_EQ(t[2], -M_PI / 2);
  EXPECT_TRUE(std::isnan(t[3]));
  EXPECT_DOUBLE_EQ(t[4], 45.5 * M_PI / 180);
  EXPECT_TRUE(parseTwistList("").empty());
  // A twist twice (90 and 90.0 are one; free twice too) would double its share: refused.
  for (const char* twice : {"0, 90, 90.0", "free, 0, FREE"}) {
    try {
      parseTwistList(twice);
      ADD_FAILURE() << twice << " was read";
    } catch (const BadTwist& e) {
      ADD_FAILURE() << twice << ": " << e.what();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("is listed twice"), std::string::npos) << e.what();
    }
  }
  for (const char* bad : {"0, ninety", "90deg", "1e999", "nan", "fre", "0x10"}) {
    try {
      parseTwistList(bad);
      ADD_FAILURE() << bad << " was read";
    } catch (const BadTwist& e) {
      EXPECT_NE(std::string(bad).find(e.item), std::string::npos) << bad << ": " << e.item;
      EXPECT_NE(std::string(e.what()).find("is not a number of degrees"), std::string::npos);
    }
  }
}

TEST(DesignRequest, JointRanges) {
  EXPECT_EQ(parseJointRange("3..6"), std::make_pair(3, 6));
  EXPECT_EQ(parseJointRange("4"), std::make_pair(4, 4));
  EXPECT_EQ(parseJointRange(" 2 .. 3 "), std::make_pair(2, 3));
  EXPECT_EQ(parseJointRange("1.." + std::to_string(kMaxJoints)), std::make_pair(1, kMaxJoints));
  for (const std::string& bad : std::vector<std::string>{"", "..", "3..", "a..b", "3..6..7",
                                                          "3.5", "0..2", "4..3",
                                                          "1.." + std::to_string(kMaxJoints + 1)})
    EXPECT_THROW(parseJointRange(bad), std::invalid_argument) << bad;
}

TEST(DesignRequest, DefaultReachIsAQuarterBeyondTheFarthestWaypoint) {
  Task t;
  Waypoint w;
  w.position = {0.3, 0.4, 0.0}; // 0.5 m
  t.waypoints.push_back(w);
  w.position = {0.0, 0.0, -0.8}; // 0.8 m
  t.waypoints.push_back(w);
  EXPECT_DOUBLE_EQ(defaultReach(t), 1.0);
  t.waypoints.assign(1, Waypoint{});
  EXPECT_DOUBLE_EQ(defaultReach(t), 0.1); // a task at the base
}

TEST(DesignRequest, DriveChoicesReplaceEarlierOnes) {
  const Robot arm = loadPreset("thesis-a-angular-3dof.json");
  DesignSettings s;
  EXPECT_THROW(setDriveChoices(s, arm), std::invalid_argument); // no catalogue
  s.drives.use = true;
  loadRunCatalogue(s.drives);
  s.choices.push_back({ChoiceKind::Alpha, 1, {0.0, M_PI / 2}});
  setDriveChoices(s, arm);
  setDriveChoices(s, arm); // a second call does not add the joints twice
  int drives = 0;
  for (const DesignChoice& c : s.choices)
    if (c.kind == ChoiceKind::Drive) {
      EXPECT_EQ(c.joint, drives);
      EXPECT_EQ(c.values.size(), drivePairs(*s.drives.catalogue, true).size());
      ++drives;
    }
  EXPECT_EQ(drives, 3);
  ASSERT_EQ(s.choices.size(), 4u);
  EXPECT_EQ(s.choices[0].kind, ChoiceKind::Alpha);
}

TEST(DesignRequest, TheDesignedRobotDropsMeshesAndTakesFittingDrives) {
  Robot templ = loadPreset("thesis-a-angular-3dof.json");
  Shape mesh;
  mesh.kind = Shape::Kind::Mesh;
  mesh.mesh = "package://arm/link1.stl";
  templ.links[0].shapes.push_back(mesh);
  DesignSettings s;
  s.templateRobot = templ.name;
  s.algorithm = Algorithm::Nsga2;
  s.seed = 9;
  const DesignSpace space = s.space(templ);
  Eigen::VectorXd x = space.vectorOf(templ);
  x(0) = 0.5 * (space.lower()(0) + space.upper()(0));
  std::vector<std::optional<Drive>> drives(3);
  drives[1] = Drive{};
  drives[1]->motor.name = "m";
  const Robot r = designedRobotAt(s, x, templ, {templ}, drives);
  EXPECT_TRUE(compareMatrices(space.vectorOf(r), x, 0.0));
  EXPECT_EQ(r.name, templ.name + "-designed");
  EXPECT_EQ(r.description, "Designed by NSGA-II from '" + templ.name + "' (seed 9)");
  for (const Link& l : r.links)
    EXPECT_TRUE(l.shapes.empty());
  ASSERT_EQ(r.drives.size(), 3u);
  EXPECT_EQ(r.drives[1]->motor.name, "m");
  EXPECT_NE(designedRobotAt(s, x, templ, {templ, r}).name, r.name); // unique in the project
  // Drives that do not fit the joints are not taken.
  const Robot unfit = designedRobotAt(s, x, templ, {}, std::vector<std::optional<Drive>>(2, drives[1]));
  EXPECT_EQ(unfit.drives.size(), templ.drives.size());
  EXPECT_THROW(designedRobotAt(s, Eigen::VectorXd::Zero(2), templ, {}), std::invalid_argument);
}

TEST(DesignRequest, WhatTheResultNeedsIsCheckedBeforeTheRun) {
  // A run whose result could not be saved is refused before it starts, not lost at its end.
  DesignJob job;
  job.templ = loadPreset("thesis-a-angular-3dof.json");
  job.settings.templateRobot = job.templ.name;
  Waypoint w;
  w.position = {1.0, 1.0, 0.5};
  job.task.waypoints = {w};
  const auto has = [](const std::vector<Problem>& problems, const std::string& path) {
    return std::any_of(problems.begin(), problems.end(),
                       [&](const Problem& p) { return p.path == path; });
  };
  ASSERT_TRUE(validate(job).empty()) << validate(job).front().toString();
  // The longest template name that leaves room for "-designed" or "-RRRRRRRRRRRR" and "-NNN".
  job.templ.name = std::string(256 - 17, 'n');
  job.settings.templateRobot = job.templ.name;
  EXPECT_FALSE(has(validate(job), "template.name"));
  job.templ.name += "n";
  job.settings.templateRobot = job.templ.name;
  EXPECT_TRUE(has(validate(job), "template.name"));
  job.templ.name = "arm";
  job.settings.templateRobot = "arm";
  // Bounds a project cannot hold: a length beyond 10 km, at the upper bound.
  job.settings.parameters = {parseDesignParameter("a2", 0.1, 9999.0)};
  EXPECT_FALSE(has(validate(job), "bounds"));
  job.settings.parameters = {parseDesignParameter("a2", 0.1, 20000.0)};
  const std::vector<Problem> problems = validate(job);
  ASSERT_TRUE(has(problems, "bounds"));
  EXPECT_NE(problems.back().message.find("upper bound"), std::string::npos) << problems.back().message;
}

TEST(DesignRequest, PathModeOptionsFollowTheRunsDriveSettings) {
  DesignSettings s;
  s.path.use = true;
  s.path.timeStep = 0.02;
  EXPECT_EQ(pathOptions(s.options(), 0.7, false).drives, PathDrives::None);
  EXPECT_EQ(pathOptions(s.options(), 0.7, false).timeStep, 0.02);
  EXPECT_EQ(pathOptions(s.options(), 0.7, false).characteristicLength, 0.7);
  s.drives.use = true;
  s.drives.margin = 0.3;
  EXPECT_EQ(pathOptions(s.options(), 0.7, false).drives, PathDrives::None) << "no catalogue yet";
  loadRunCatalogue(s.drives);
  const PathEvaluationOptions sized = pathOptions(s.options(), 0.7, false);
  EXPECT_EQ(sized.drives, PathDrives::Size);
  EXPECT_EQ(sized.catalogue, s.drives.catalogue.get());
  EXPECT_EQ(sized.margin, 0.3);
  EXPECT_EQ(pathOptions(s.options(), 0.7, true).drives, PathDrives::Check); // drives as genes
}

} // namespace
} // namespace ms::test
