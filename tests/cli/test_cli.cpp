// manipulator-cli end to end: runs the program, reads its output and exit status, and checks the
// numbers against the core library (the CLI must only parse, convert units and print).

#include "drive/sizing.hpp"
#include "dynamics/dynamics.hpp"
#include "io/drive_catalogue.hpp"
#include "indices/indices.hpp"
#include "io/design_json.hpp"
#include "io/project_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "trajectory/trajectory.hpp"
#include "workspace/workspace.hpp"

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

using ms::test::capture;
using ms::test::Result;
using ms::test::run;
using ms::test::shell;

const std::string kPlate = std::string("'") + MS_RESOURCE_DIR + "/examples/thesis-plate.json'";
const std::string kPuma = std::string("'") + MS_RESOURCE_DIR + "/robots/puma560.json'";

TEST(Cli, FkJsonInDegreesReachesTheThesisWaypoint) {
  const Result r =
      run("fk " + kPlate + " --robot angular-3dof --deg --q 18.435,321.1057,112.8854 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], "angular-3dof");
  EXPECT_EQ(j["frames"].size(), 4u);
  const auto p = j["tool"]["position"];
  EXPECT_NEAR(p[0].get<double>(), 3.0, 1e-3);
  EXPECT_NEAR(p[1].get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(p[2].get<double>(), -1.0, 1e-3);
  EXPECT_NEAR(j["q"][0].get<double>(), 18.435 * M_PI / 180, 1e-12); // JSON is SI
}

TEST(Cli, FkTableIsReadable) {
  const Result r = run("fk " + kPlate + " --robot 0 --deg --q 45,319.47,120");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("robot 'angular-3dof': 3 joints (RRR), standard DH"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("tool"), std::string::npos);
  EXPECT_NE(r.out.find("x [m]"), std::string::npos);
}

TEST(Cli, JacobianJsonMatchesCore) {
  const Result r = run("jacobian " + kPuma + " --q 0.1,0.2,0.3,0.4,0.5,0.6 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["geometric"].size(), 6u);
  ASSERT_EQ(j["geometric"][0].size(), 6u);
  const ms::Robot robot = ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots[0];
  Eigen::VectorXd q(6);
  q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  // Column 0 of a revolute joint about the world z axis through the origin: (-y, x, 0, 0, 0, 1).
  const Eigen::Vector3d p = ms::toolPose(robot, q).translation();
  EXPECT_NEAR(j["geometric"][0][0].get<double>(), -p.y(), 1e-12);
  EXPECT_NEAR(j["geometric"][1][0].get<double>(), p.x(), 1e-12);
  EXPECT_NEAR(j["geometric"][5][0].get<double>(), 1.0, 1e-12);
  EXPECT_TRUE(j["analytic_rpy"].is_array());
}

TEST(Cli, DynamicsJsonMatchesCore) {
  const Result r = run("dynamics " + kPuma +
                       " --q 0.1,0.2,0.3,0.4,0.5,0.6 --qd 1,1,1,1,1,1 --qdd 0,1,0,1,0,1 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const ms::Robot robot = ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots[0];
  Eigen::VectorXd q(6), qd(6), qdd(6);
  q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  qd.setOnes();
  qdd << 0, 1, 0, 1, 0, 1;
  ms::DynamicsData data;
  const Eigen::VectorXd tau = ms::rnea(robot, data, q, qd, qdd);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(j["tau"][i].get<double>(), tau(i), 1e-9 * (1 + std::abs(tau(i))));
  EXPECT_EQ(j["mass_matrix"].size(), 6u);
  EXPECT_EQ(j["coriolis_matrix"].size(), 6u);
  EXPECT_EQ(j["gravity_torques"].size(), 6u);
}

TEST(Cli, IndicesJsonHasEveryIndexAndDirection) {
  const Result r =
      run("indices " + kPlate +
          " --robot angular-6dof --deg --q 237.071,337.103,20.412,16.82,136.49,0 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"], "x,y,z"); // from the position-only task
  EXPECT_EQ(j["rows_source"], "task");
  for (const char* k : {"CN", "KM", "FM", "MSV", "DM", "DI", "CN_F", "1/CN"}) {
    EXPECT_TRUE(j["indices"].contains(k)) << k;
    EXPECT_TRUE(j["better"].contains(k)) << k;
  }
  EXPECT_EQ(j["better"]["CN"], "lower");
  EXPECT_EQ(j["better"]["CN_F"], "lower");
  EXPECT_EQ(j["better"]["1/CN"], "higher");
  EXPECT_DOUBLE_EQ(j["indices"]["1/CN"].get<double>(), 1.0 / j["indices"]["CN"].get<double>());
  EXPECT_GE(j["indices"]["CN_F"].get<double>(), 1.0);
  EXPECT_EQ(j["better"]["KM"], "higher");
  EXPECT_NEAR(j["indices"]["FM"].get<double>() * j["indices"]["KM"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(j["characteristic_length_source"], "unused");
  // Robot C's link 6 is a point mass on joint 6's axis: M is singular and the CLI says so.
  EXPECT_TRUE(j["flags"]["mass_matrix_singular"].get<bool>());
  EXPECT_TRUE(j["indices"]["DM"].is_null());
  EXPECT_FALSE(j["notes"].empty());
}

TEST(Cli, IndicesFullPoseUsesAutomaticLength) {
  const Result r = run("indices " + kPuma + " --q 0.1,0.7,-0.4,0.3,0.9,0.2 --rows pose --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["characteristic_length_source"], "auto");
  const double L = j["characteristic_length"].get<double>();
  const ms::Robot robot = ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots[0];
  Eigen::VectorXd q(6);
  q << 0.1, 0.7, -0.4, 0.3, 0.9, 0.2;
  ms::IndexData data;
  const double cn = ms::evaluateIndices(robot, data, q, {ms::ComponentMask::fullPose(), L}).cn;
  EXPECT_NEAR(j["indices"]["CN"].get<double>(), cn, 1e-9 * cn);
  for (double f : {0.8, 1.25})
    EXPECT_LE(cn, ms::evaluateIndices(robot, data, q, {ms::ComponentMask::fullPose(), f * L}).cn);
}

TEST(Cli, AnalyzeSaysWhichIkSolverItUsed) {
  // The 3-DOF arm solves the plate's positions in closed form; the 6-DOF arm with a tool
  // offset is redundant on positions and solves them numerically.
  Result r = run("analyze " + kPlate + " --robot angular-3dof --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ik_solver"]["closed_form_waypoints"], 5);
  EXPECT_EQ(j["waypoints"][0]["closed_form"], true);
  EXPECT_EQ(j["waypoints"][0]["solutions_found"], 4); // elbow up and down, front and back
  r = run("analyze " + kPlate + " --robot angular-6dof --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ik_solver"]["closed_form_waypoints"], 0);
  EXPECT_EQ(j["waypoints"][0]["closed_form"], false);
  EXPECT_EQ(j["ik_solver"]["summary"].get<std::string>().rfind("numeric IK", 0), 0u);
  r = run("analyze " + kPlate + " --robot angular-3dof --numeric-ik --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["ik_solver"]["closed_form_waypoints"], 0);
  r = run("analyze " + kPlate + " --robot angular-3dof");
  EXPECT_NE(r.out.find("IK in closed form (elbow arm (axes 2 and 3 parallel)) at every waypoint"),
            std::string::npos)
      << r.out;
}

TEST(Cli, AnalyzeJsonReachesEveryPlateWaypoint) {
  const Result r = run("analyze " + kPlate + " --robot scara-4dof --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reached"], 5);
  ASSERT_EQ(j["waypoints"].size(), 5u);
  const ms::Project p = ms::loadProject(MS_RESOURCE_DIR "/examples/thesis-plate.json");
  for (std::size_t w = 0; w < 5; ++w) {
    const auto& x = j["waypoints"][w];
    EXPECT_EQ(x["status"], "converged");
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i)
      q(i) = x["q"][i].get<double>();
    // The printed q really reaches the waypoint (FK here, not the CLI's own numbers).
    EXPECT_LT((ms::toolPose(p.robot("scara-4dof"), q).translation() - p.task.waypoints[w].position)
                  .norm(),
              1e-3);
    EXPECT_TRUE(x["indices"]["DM"].is_null()); // the thesis' SCARA has a massless wrist
    EXPECT_TRUE(x["flags"]["mass_matrix_singular"].get<bool>());
  }
  EXPECT_EQ(j["summary"]["KM"]["count"], 5);
}

TEST(Cli, CompareFormatsAndOutputFile) {
  Result r = run("compare " + kPlate + " --format md");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("| Waypoint | Index | Better | angular-3dof | scara-4dof | angular-6dof |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("**"), std::string::npos);
  r = run("compare " + kPlate + " --format tex --robots angular-3dof,2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\\toprule"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("scara"), std::string::npos) << r.out;
  r = run("compare " + kPlate + " --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robots"].size(), 3u);
  EXPECT_EQ(j["best"].size(), 40u); // 5 waypoints x 8 criteria

  const std::string file = ::testing::TempDir() + "/ms-compare.csv";
  std::remove(file.c_str());
  r = run("compare " + kPlate + " --format csv -o '" + file + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  r = run("compare " + kPlate + " --format csv -o '" + file + "'", true);
  EXPECT_NE(r.status, 0); // an existing file is not overwritten without --force
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  r = run("compare " + kPlate + " --format csv --force -o '" + file + "'", true);
  EXPECT_EQ(r.status, 0) << r.out;
  std::remove(file.c_str());
}

TEST(Cli, DesignWritesTheDesignedRobotAndItsRun) {
  const std::string file = ::testing::TempDir() + "/ms-design.json";
  std::remove(file.c_str());
  Result r = run("design " + kPlate +
                 " --robot angular-3dof --population 12 --generations 3 --seed 5 --threads 2 "
                 "--jsonl -o '" +
                 file + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  // One JSON line per generation on stdout.
  std::istringstream lines(r.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["generation"], count++);
  }
  EXPECT_EQ(count, 3);
  const ms::Project p = ms::loadProject(file);
  ASSERT_EQ(p.robots.size(), 4u);
  EXPECT_EQ(p.robots.back().name, "angular-3dof-designed");
  const auto design = nlohmann::json::parse(ms::designRunToJson(p.designs.back()));
  EXPECT_EQ(design["history"].size(), 3u);
  EXPECT_EQ(design["template"], "angular-3dof");
  EXPECT_EQ(design["best_design"].size(), 9u);
  // The designed robot really is the best design vector applied to the template.
  EXPECT_EQ(p.robots.back().joints[1].a, design["best_design"][3].get<double>());
  // The run continues from its checkpoint to 5 generations, as one run of 5 would have gone.
  const std::string more = ::testing::TempDir() + "/ms-design-more.json";
  const std::string once = ::testing::TempDir() + "/ms-design-once.json";
  r = run("design '" + file + "' --resume --generations 5 --threads 1 --force -o '" + more + "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  r = run("design " + kPlate +
              " --robot angular-3dof --population 12 --generations 5 --seed 5 --force -o '" + once +
              "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  // It says what it designs before the run and the designed values after it.
  EXPECT_NE(r.out.find("designing 9 variables of 'angular-3dof': d1 in ["), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("12 x 5 evaluations, about "), std::string::npos) << r.out;
  const auto onceRun = nlohmann::json::parse(ms::designRunToJson(ms::loadProject(once).designs.back()));
  const std::size_t designed = r.out.find("designed: d1 = ");
  ASSERT_NE(designed, std::string::npos) << r.out;
  const double d1 = std::stod(r.out.substr(designed + 15));
  EXPECT_NEAR(d1, onceRun["best_design"][0].get<double>(), 1e-5 * std::abs(d1) + 1e-12) << r.out;
  const auto resumed = nlohmann::json::parse(ms::designRunToJson(ms::loadProject(more).designs.back()));
  const auto straight = nlohmann::json::parse(ms::designRunToJson(ms::loadProject(once).designs.back()));
  ASSERT_EQ(resumed["history"].size(), 5u);
  for (std::size_t g = 0; g < 5; ++g)
    EXPECT_EQ(resumed["history"][g]["best_fitness"], straight["history"][g]["best_fitness"]) << g;
  EXPECT_EQ(resumed["best_design"], straight["best_design"]);
  // The resumed run keeps its id, which is the id of the same run made at once.
  EXPECT_EQ(resumed["id"], design["id"]);
  EXPECT_EQ(resumed["id"], straight["id"]);
  EXPECT_EQ(ms::loadProject(more).robots.size(), 4u); // the earlier result was replaced
  EXPECT_EQ(ms::loadProject(more).designs.size(), 1u); // and so was the run it continued
  r = run("design '" + more + "' --resume --generations 5 -o /tmp/never.json", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("not more than"), std::string::npos) << r.out;
  std::remove(more.c_str());
  std::remove(once.c_str());
  // An existing result is not overwritten without --force.
  r = run("design " + kPlate + " --robot 0 --population 4 --generations 1 -o '" + file + "'", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  std::remove(file.c_str());
}

TEST(Cli, StructureFreeDesignFromAGenericArm) {
  const std::string file = ::testing::TempDir() + "/ms-structure.json";
  const std::string table = ::testing::TempDir() + "/ms-structures.csv";
  std::remove(file.c_str());
  std::remove(table.c_str());
  const std::string base = "design " + kPlate +
                           " --structure 3..4 --population 16 --generations 3 --seed 2 "
                           "--threads 2 --joints-weight 1 ";
  Result r = run(base + "--structures '" + table + "' -o '" + file + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("structures kept; the best:"), std::string::npos) << r.out;
  const ms::Project p = ms::loadProject(file);
  // The generic template joined the project, then the designed robot.
  ASSERT_EQ(p.robots.size(), 5u);
  EXPECT_EQ(p.robots[3].name, "generic-4");
  const ms::DesignRun& run0 = p.designs.back();
  EXPECT_EQ(run0.settings.templateRobot, "generic-4");
  ASSERT_FALSE(run0.structures.empty());
  EXPECT_TRUE(run0.settings.structure.joints);
  // The designed robot is the run's best design on the template, with its structure.
  const ms::DesignSpace space = run0.settings.space(p.robots[3]);
  const ms::Robot best = space.robotAt(run0.bestDesign);
  ASSERT_EQ(best.dof(), p.robots[4].dof());
  for (int i = 0; i < best.dof(); ++i) {
    EXPECT_EQ(best.joints[i].type, p.robots[4].joints[i].type) << i;
    EXPECT_EQ(best.joints[i].alpha, p.robots[4].joints[i].alpha) << i;
    EXPECT_EQ(best.joints[i].a, p.robots[4].joints[i].a) << i;
    EXPECT_EQ(best.joints[i].d, p.robots[4].joints[i].d) << i;
    EXPECT_EQ(best.links[i].mass, p.robots[4].links[i].mass) << i;
  }
  // The table: a header and one CSV line per structure kept.
  std::ifstream in(table);
  std::string line;
  int lines = 0;
  while (std::getline(in, line))
    ++lines;
  EXPECT_EQ(lines, 1 + static_cast<int>(run0.structures.size()));
  // --resume continues it; a bad structure, a robot with --structure and CMA-ES are refused.
  r = run("design '" + file + "' --resume --generations 4 --force -o '" + file + "'", true);
  EXPECT_EQ(r.status, 0) << r.out;
  r = run("design " + kPlate + " --structure 4..3 -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("MIN <= MAX"), std::string::npos) << r.out;
  r = run("design " + kPlate + " --structure 3..4 --robot 0 -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("leave out --robot"), std::string::npos) << r.out;
  r = run("design " + kPlate + " --structure 3..4 --algorithm cmaes -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("CMA-ES has no discrete variables"), std::string::npos) << r.out;
  // --free and --bounds take the number of joints and the types on a template robot.
  const std::string freed = ::testing::TempDir() + "/ms-structure-free.json";
  r = run("design " + kPlate +
              " --robot angular-6dof --free joints,type3,a2,a3 --bounds joints=3:5 "
              "--population 8 --generations 2 --fitness weighted --force -o '" + freed + "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  {
    const ms::Project freedProject = ms::loadProject(freed);
    const ms::DesignRun& f = freedProject.designs.back();
    ASSERT_EQ(f.settings.choices.size(), 2u);
    EXPECT_EQ(f.settings.choices[0].name(), "type3");
    EXPECT_EQ(f.settings.choices[0].values, (std::vector<double>{0, 1}));
    EXPECT_EQ(f.settings.choices[1].name(), "joints");
    EXPECT_EQ(f.settings.choices[1].values, (std::vector<double>{3, 4, 5}));
    EXPECT_EQ(f.settings.parameters.size(), 2u);
  }
  std::remove(freed.c_str());
  r = run("design " + kPlate + " --robot angular-6dof --free joints --bounds joints=0:2 -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("1 <= MIN <= MAX"), std::string::npos) << r.out;
  // --drive-genes: each joint's drive is a gene over the bundled catalogue's pairs.
  const std::string genes = ::testing::TempDir() + "/ms-drive-genes.json";
  const std::string platePath =
      std::string("'") + MS_RESOURCE_DIR + "/examples/thesis-plate-path.json'";
  r = run("design " + platePath +
              " --robot angular-3dof --path --drives mass --drive-genes --fitness weighted "
              "--population 8 --generations 2 --force -o '" + genes + "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  {
    const ms::Project gp = ms::loadProject(genes);
    const ms::DesignRun& g = gp.designs.back();
    ASSERT_EQ(g.settings.choices.size(), 3u);
    EXPECT_EQ(g.settings.choices[2].name(), "drive3");
    EXPECT_EQ(g.settings.choices[2].values.size(),
              ms::drivePairs(ms::bundledDriveCatalogue(), true).size());
  }
  std::remove(genes.c_str());
  r = run("design " + platePath + " --robot angular-3dof --drive-genes -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("--drive-genes needs --drives"), std::string::npos) << r.out;
  r = run("design " + kPlate + " --robot 0 --choose type9=R,P -o /tmp/never.json", true);
  EXPECT_NE(r.out.find("type9: there is no joint 9"), std::string::npos) << r.out;
  std::remove(file.c_str());
  std::remove(table.c_str());
}

TEST(Cli, DesignWithTheGciAsATermOrAnObjective) {
  const std::string file = ::testing::TempDir() + "/ms-design-gci.json";
  std::remove(file.c_str());
  const std::string base = "design " + kPlate +
                           " --robot angular-3dof --population 8 --generations 2 --threads 2 "
                           "--gci 0.5 --gci-samples 256 ";
  // The thesis' fitness has no GCI term: refused, naming it.
  Result r = run(base + "-o '" + file + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("gci: the GCI is a term of the weighted fitness"), std::string::npos)
      << r.out;
  r = run(base + "--fitness weighted -o '" + file + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(", GCI "), std::string::npos) << r.out;
  ms::Project p = ms::loadProject(file);
  auto design = nlohmann::json::parse(ms::designRunToJson(p.designs.back()));
  EXPECT_EQ(design["gci"]["weight"], 0.5);
  EXPECT_EQ(design["gci"]["samples"], 256);
  const double gci = design["best"]["gci"].get<double>();
  EXPECT_GT(gci, 0.0);
  EXPECT_LT(gci, 1.0);
  // NSGA-II: the GCI is one more objective of every front point.
  std::remove(file.c_str());
  r = run(base + "--algorithm nsga2 --indices KM -o '" + file + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  p = ms::loadProject(file);
  design = nlohmann::json::parse(ms::designRunToJson(p.designs.back()));
  ASSERT_FALSE(design["pareto_front"].empty());
  for (const auto& point : design["pareto_front"]) {
    ASSERT_EQ(point["objectives"].size(), 3u); // QEP, KM, GCI
    if (point["evaluation"]["gci"].is_number()) {
      EXPECT_DOUBLE_EQ(point["objectives"][2].get<double>(),
                       -std::log(point["evaluation"]["gci"].get<double>()));
    }
  }
  std::remove(file.c_str());
}

TEST(Cli, DesignSpaceAndIndicesFromTheCommandLineAndTheProject) {
  const std::string file = ::testing::TempDir() + "/ms-design-space.json";
  std::remove(file.c_str());
  Result r = run("design " + kPlate +
                     " --robot angular-3dof --population 8 --generations 2 --threads 1 "
                     "--free a2,a3 --bounds a3=0.2:0.6,mass2=1:3 --indices CN,KM:lower -o '" +
                     file + "'",
                 true);
  ASSERT_EQ(r.status, 0) << r.out;
  const ms::Project p = ms::loadProject(file);
  const auto design = nlohmann::json::parse(ms::designRunToJson(p.designs.back()));
  ASSERT_EQ(design["parameters"].size(), 3u);
  EXPECT_EQ(design["parameters"][0]["name"], "a2");
  EXPECT_EQ(design["parameters"][1]["name"], "a3");
  EXPECT_EQ(design["parameters"][1]["lower"], 0.2);
  EXPECT_EQ(design["parameters"][2]["name"], "mass2");
  EXPECT_EQ(design["indices"][0]["use"], true);
  EXPECT_EQ(design["indices"][1]["better"], "lower");
  EXPECT_EQ(design["indices"][2]["use"], false);
  // Only the free quantities moved, within their bounds.
  const ms::Project input =
      ms::loadProject(std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json");
  const ms::Robot& before = input.robot("angular-3dof");
  const ms::Robot& after = p.robots.back();
  EXPECT_EQ(after.joints[0].a, before.joints[0].a);
  EXPECT_EQ(after.joints[0].d, before.joints[0].d);
  EXPECT_EQ(after.links[0].mass, before.links[0].mass);
  EXPECT_GE(after.joints[2].a, 0.2);
  EXPECT_LE(after.joints[2].a, 0.6);
  EXPECT_GE(after.links[1].mass, 1.0);
  // --bounds alone designs what it names and nothing else (it added to the default space).
  {
    const std::string only = ::testing::TempDir() + "/ms-design-bounds-only.json";
    std::remove(only.c_str());
    r = run("design " + kPlate +
                " --robot angular-3dof --population 4 --generations 1 --threads 1 "
                "--bounds a3=0.2:0.6 -o '" + only + "'",
            true);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto run1 = nlohmann::json::parse(ms::designRunToJson(ms::loadProject(only).designs.back()));
    ASSERT_EQ(run1["parameters"].size(), 1u) << run1["parameters"].dump();
    EXPECT_EQ(run1["parameters"][0]["name"], "a3");
    EXPECT_NE(r.out.find("designing 1 variable of 'angular-3dof': a3 in [0.2, 0.6]"),
              std::string::npos) << r.out;
    std::remove(only.c_str());
  }
  // The result project's settings are the defaults of the next run on it.
  const std::string again = ::testing::TempDir() + "/ms-design-again.json";
  r = run("design '" + file + "' --robot angular-3dof --generations 1 --force -o '" + again + "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  const ms::Project both = ms::loadProject(again);
  ASSERT_EQ(both.designs.size(), 2u); // the earlier run is kept, the new one follows it
  // The same settings but for the generations: the same id, made unique in the project.
  EXPECT_EQ(both.designs.back().id, both.designs.front().id + "-2");
  EXPECT_EQ(ms::designRunToJson(both.designs.front()), ms::designRunToJson(p.designs.back()));
  const auto next = nlohmann::json::parse(ms::designRunToJson(both.designs.back()));
  EXPECT_EQ(next["parameters"], design["parameters"]);
  EXPECT_EQ(next["population"], 8);
  EXPECT_EQ(next["generations"], 1);
  std::remove(again.c_str());
  // Mistakes are named.
  r = run("design '" + file + "' --robot angular-3dof --free b2 --force -o '" + again + "'", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("'b2' is not a design quantity"), std::string::npos) << r.out;
  r = run("design '" + file + "' --robot angular-3dof --free theta1 --force -o '" + again + "'",
          true);
  EXPECT_NE(r.out.find("--bounds theta1=LOWER:UPPER"), std::string::npos) << r.out;
  r = run("design '" + file + "' --robot angular-3dof --indices CN:up --force -o '" + again + "'",
          true);
  EXPECT_NE(r.out.find("lower or higher"), std::string::npos) << r.out;
  r = run("design '" + file + "' --resume --generations 9 --seed 3 -o '" + again + "'", true);
  EXPECT_NE(r.out.find("cannot change a resumed run"), std::string::npos) << r.out;
  std::remove(file.c_str());
}

TEST(Cli, ExitStatusesAreTheDocumentedOnes) {
  const std::string tube = std::string("'") + MS_RESOURCE_DIR + "/examples/thesis-tube.json'";
  // The thesis' FANUC reaches every tube waypoint; tube-welder-star does not reach them all.
  EXPECT_EQ(run("analyze " + tube + " --robot 0").status, 0);
  EXPECT_EQ(run("analyze " + tube + " --robot 1").status, 3);
  EXPECT_EQ(run("analyze " + tube + " --robot 1 --format csv").status, 3);
  EXPECT_EQ(run("analyze " + tube + " --robot 1 --json").status, 3); // JSON as the text does
  EXPECT_EQ(run("fk " + kPlate + " --robot 0").status, 0);
  EXPECT_EQ(run("fk " + kPlate + " --robot nope").status, 1); // an error of the verb
  EXPECT_EQ(run("fk " + kPlate + " --bogus").status, 2);      // a bad command line
  EXPECT_EQ(run("fk").status, 2);                             // a missing argument
  EXPECT_EQ(run("frobnicate " + kPlate).status, 2);           // no such verb
  EXPECT_EQ(run("fk " + kPlate + " --robot 0 --restarts x").status, 2);
  EXPECT_EQ(run("--help").status, 0);
}

TEST(Cli, VersionIsTheProjectVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string("manipulator-cli ") + MS_VERSION + "\n");
}

TEST(Cli, ResumeNeverDeletesTheTemplate) {
  const std::string dir = ::testing::TempDir() + "/ms-resume-template";
  std::filesystem::create_directories(dir);
  const std::string first = dir + "/first.json", edited = dir + "/edited.json",
                    out = dir + "/out.json";
  Result r = run("design " + kPlate + " --robot angular-3dof --population 8 --generations 2 " +
                     "--threads 1 --force -o '" + first + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  // A design section whose result names the template (hand-edited, or a careless tool).
  ms::Project p = ms::loadProject(first);
  ASSERT_FALSE(p.designs.empty());
  p.designs.back().resultRobot = "angular-3dof";
  ms::saveProject(p, edited);
  r = run("design '" + edited + "' --resume --generations 3 --threads 1 --force -o '" + out + "'",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  const ms::Project after = ms::loadProject(out);
  EXPECT_NO_THROW(after.robot("angular-3dof"));
  EXPECT_EQ(after.designs.back().history.size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(CliFaults, SigtermAndSighupStopADesignRunAndWriteItsResult) {
  const std::string dir = ::testing::TempDir() + "/ms-sigterm";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string plate = std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json";
  for (const char* signal : {"TERM", "HUP", "INT"}) {
    SCOPED_TRACE(signal);
    const std::string out = dir + "/" + signal + ".json", log = dir + "/" + signal + ".log";
    // Waits for the first generation's report, then signals the run.
    const Result r = shell("\"$CLI\" design " + plate + " --robot angular-3dof --population 8 " +
                           "--generations 1000000 --threads 1 --jsonl -o " + out + " > " + log +
                           " & pid=$!; while [ ! -s " + log + " ]; do sleep 0.02; done; kill -" +
                           signal + " $pid; wait $pid; echo status=$?");
    EXPECT_NE(r.out.find("status=0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("stopped;"), std::string::npos) << r.out;
    const ms::Project p = ms::loadProject(out);
    ASSERT_FALSE(p.designs.empty());
    EXPECT_TRUE(p.designs.back().stopped);
    EXPECT_GE(p.designs.back().history.size(), 1u);
    EXPECT_NO_THROW(p.robot(p.designs.back().resultRobot));
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFaults, TwoRunsToOneNewFileNeverReplaceEachOther) {
  const std::string dir = ::testing::TempDir() + "/ms-two-runs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string plate = std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json";
  const std::string out = dir + "/same.json";
  const std::string run = "\"$CLI\" design " + plate +
                          " --robot angular-3dof --population 8 --generations 30 --threads 1 -o " +
                          out;
  const Result r = shell(run + " --seed 1 & a=$!; " + run + " --seed 2 & b=$!; wait $a; " +
                         "echo a=$?; wait $b; echo b=$?");
  const bool aWon = r.out.find("a=0") != std::string::npos;
  const bool bWon = r.out.find("b=0") != std::string::npos;
  EXPECT_NE(aWon, bWon) << r.out; // exactly one wins
  EXPECT_NE(r.out.find("exists"), std::string::npos) << r.out; // the other says why
  const ms::Project p = ms::loadProject(out);
  ASSERT_FALSE(p.designs.empty());
  EXPECT_EQ(p.designs.back().settings.seed, aWon ? 1u : 2u); // the winner's result is the file
  std::filesystem::remove_all(dir);
}

TEST(CliFaults, ThreadsThatCannotBeCreatedShrinkThePool) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no address limit fits";
#endif
  if (std::system("command -v prlimit > /dev/null 2>&1") != 0) GTEST_SKIP() << "no prlimit";
  const std::string dir = ::testing::TempDir() + "/ms-threads";
  std::filesystem::create_directories(dir);
  const std::string plate = std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json";
  // 1000 threads of 8 MiB stacks do not fit into 1 GiB of address space: most cannot start.
  for (const char* algorithm : {"evonorm", "nsga2", "cmaes"}) {
    const std::string out = dir + "/" + algorithm + ".json";
    const Result r =
        shell("prlimit --as=1073741824 \"$CLI\" design " + plate + " --robot angular-3dof " +
              "--algorithm " + algorithm + " --population 8 --generations 3 --threads 1000 " +
              "--force -o " + out + "; echo status=$?");
    EXPECT_NE(r.out.find("status=0"), std::string::npos) << algorithm << ": " << r.out;
    EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFaults, AMissingOutputFolderIsFoundBeforeTheRun) {
  const Result r = run("design " + kPlate +
                           " --robot angular-3dof --population 8 --generations 1000000 -o "
                           "/nonexistent-folder/out.json",
                       true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("does not exist"), std::string::npos) << r.out;
  for (const std::string& verb : {"compare " + kPlate, "export-urdf " + kPlate + " --robot 0",
                                 "symbolic " + kPlate + " --robot 0 --what fk"}) {
    const Result v = run(verb + " -o /nonexistent-folder/out", true);
    EXPECT_EQ(v.status, 1) << verb;
    EXPECT_NE(v.out.find("does not exist"), std::string::npos) << verb << ": " << v.out;
  }
}

TEST(Cli, NumbersOnTheCommandLineAreReadStrictly) {
  const std::string fk = "fk " + kPlate + " --robot 0 --q ";
  Result r = run(fk + "0x1p3,0,0", true); // a hex float is not a decimal number
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("'0x1p3' is not a finite decimal number"), std::string::npos) << r.out;
  r = run(fk + "1,1,1e309", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("'1e309' is beyond the range of a double"), std::string::npos) << r.out;
  r = run(fk + "1e-320,+1,0 --json"); // a subnormal and a plus sign are fine numbers
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["q"][0].get<double>(), 0.0);
  EXPECT_EQ(j["q"][1].get<double>(), 1.0);
  for (const std::string bad : {"--seed -1", "--population 1", "--generations 0", "--threads -3"}) {
    r = run("design " + kPlate + " --robot 0 " + bad + " -o /tmp/never.json", true);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
  }
  r = run("fk " + kPlate + " --robot 99999999999999999999999", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no robot \"99999999999999999999999\""), std::string::npos) << r.out;
}

TEST(Cli, ErrorsGoToStderrWithNonZeroExit) {
  Result r = run("fk " + kPlate + " --robot angular-3dof --q 1,2", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--q has 2 values; robot 'angular-3dof' has 3 joints"), std::string::npos)
      << r.out;
  EXPECT_TRUE(
      run("fk " + kPlate + " --robot angular-3dof --q 1,2").out.empty()); // nothing on stdout

  r = run("fk " + kPlate + " --q 1,2,3", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("choose one with --robot"), std::string::npos) << r.out;

  r = run("fk " + kPlate + " --robot nope", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no robot \"nope\""), std::string::npos) << r.out;

  r = run("fk " + kPlate + " --robot 0 --q 1,x,3", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("'x' is not a finite decimal number"), std::string::npos) << r.out;

  r = run("fk /nonexistent.json", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("cannot open"), std::string::npos) << r.out;

  r = run("indices " + kPuma + " --rows xyz", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--rows"), std::string::npos) << r.out;

  r = run("dynamics " + kPuma + " --wrench 1,2,3", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--wrench needs 6 values"), std::string::npos) << r.out;

  r = run("analyze " + kPuma, true); // a preset file has no task
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no task waypoints"), std::string::npos) << r.out;

  r = run("compare " + kPlate + " --format xls", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("unknown table format"), std::string::npos) << r.out;

  r = run("analyze " + kPlate + " --robot 0 --choose cheapest", true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--choose"), std::string::npos) << r.out;

  r = run("frobnicate " + kPuma, true);
  EXPECT_NE(r.status, 0);
}

} // namespace

// URDF verbs (core/urdf); skipped when the build has no URDF support.
namespace {

bool haveUrdfVerbs() {
  return run("export-urdf --help").status == 0;
}

TEST(CliUrdf, ExportThenImportKeepsTheRobot) {
  if (!haveUrdfVerbs()) GTEST_SKIP() << "built without URDF support";
  const std::string urdf = ::testing::TempDir() + "/ms-cli-puma.urdf";
  const std::string project = ::testing::TempDir() + "/ms-cli-puma.json";
  std::remove(urdf.c_str());
  std::remove(project.c_str());
  Result r = run("export-urdf " + kPuma + " -o '" + urdf + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wrote"), std::string::npos) << r.out;
  r = run("import-urdf '" + urdf + "' -o '" + project + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  const ms::Robot original = ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots[0];
  const ms::Project imported = ms::loadProject(project);
  ASSERT_EQ(imported.robots.size(), 1u);
  EXPECT_TRUE(imported.task.waypoints.empty());
  const ms::Robot& robot = imported.robots[0];
  EXPECT_EQ(robot.name, "puma560");
  ASSERT_EQ(robot.dof(), 6);
  Eigen::VectorXd q(6);
  q << 0.3, -0.4, 0.5, 1.0, -0.7, 2.0;
  const Eigen::Isometry3d a = ms::toolPose(original, q), b = ms::toolPose(robot, q);
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  // Existing files are not replaced without --force.
  r = run("export-urdf " + kPuma + " -o '" + urdf + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  r = run("import-urdf '" + urdf + "' -o '" + project + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_EQ(run("export-urdf " + kPuma + " --force -o '" + urdf + "'").status, 0);
  EXPECT_EQ(run("import-urdf '" + urdf + "' --force -o '" + project + "'").status, 0);
  std::remove(urdf.c_str());
  std::remove(project.c_str());
}

TEST(CliUrdf, ErrorsNameTheProblem) {
  if (!haveUrdfVerbs()) GTEST_SKIP() << "built without URDF support";
  const std::string out = ::testing::TempDir() + "/ms-cli-never.urdf";
  Result r = run("export-urdf " + kPlate + " -o '" + out + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("choose one with --robot"), std::string::npos) << r.out;
  r = run("export-urdf " + kPlate + " --robot nope -o '" + out + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no robot \"nope\""), std::string::npos) << r.out;

  const std::string bad = ::testing::TempDir() + "/ms-cli-bad.urdf";
  std::FILE* f = std::fopen(bad.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("<robot name=\"r\">\n<link name=\"a\"></robot>\n", f);
  std::fclose(f);
  r = run("import-urdf '" + bad + "' -o '" + out + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("manipulator-cli: error: " + bad + ": malformed XML at line 2"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(run("import-urdf '" + bad + "' -o '" + out + "'").out.empty()); // nothing on stdout
  std::remove(bad.c_str());
  EXPECT_NE(run("import-urdf", true).status, 0); // a bad command line
}

TEST(CliUrdf, RealFilesChainChoiceListAndBranches) {
  if (!haveUrdfVerbs()) GTEST_SKIP() << "built without URDF support";
  const std::string panda = std::string(MS_SOURCE_DIR) + "/tests/urdf/real/panda.urdf";
  const std::string out = ::testing::TempDir() + "/ms-cli-panda.json";
  std::remove(out.c_str());
  // --list: the tree, and nothing written.
  Result r = run("import-urdf '" + panda + "' --list");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("panda_leftfinger  <- prismatic 'panda_finger_joint1'"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("<- prismatic 'panda_finger_joint2' (mimic)"), std::string::npos) << r.out;
  // Chosen chain, with its notes on stderr.
  r = run("import-urdf '" + panda + "' -o '" + out + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("note: left out the moving side branch(es)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from link 'panda_link0' to link 'panda_hand_tcp'"), std::string::npos)
      << r.out;
  const double plainMass = ms::loadProject(out).robots[0].links.back().mass;
  // A chosen tip and carried fingers.
  r = run("import-urdf '" + panda + "' --force -o '" + out +
              "' --tip panda_hand --branch-q panda_finger_joint1=0.03 --branch-q "
              "panda_finger_joint2=0.03",
          true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("'panda_finger_joint1' at 0.03"), std::string::npos) << r.out;
  EXPECT_NEAR(ms::loadProject(out).robots[0].links.back().mass, plainMass + 2 * 0.015, 1e-12);
  // Errors: an ambiguous tip names the arms and the option; a bad --branch-q; no -o.
  const std::string twoArms = ::testing::TempDir() + "/ms-cli-two-arms.urdf";
  std::FILE* f = std::fopen(twoArms.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
             "<joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>"
             "</joint><joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/>"
             "<child link=\"c\"/></joint></robot>",
             f);
  std::fclose(f);
  r = run("import-urdf '" + twoArms + "' --force -o '" + out + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("ambiguous"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass --tip LINK"), std::string::npos) << r.out;
  EXPECT_EQ(run("import-urdf '" + twoArms + "' --force -o '" + out + "' --tip c").status, 0);
  r = run("import-urdf '" + panda + "' --force -o '" + out + "' --branch-q finger", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("is not JOINT=VALUE"), std::string::npos) << r.out;
  r = run("import-urdf '" + panda + "'", true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  std::remove(twoArms.c_str());
  std::remove(out.c_str());
}

// manipulator-cli symbolic (the models themselves are checked in tests/symbolic).

TEST(CliFaults, SymbolicHonoursItsTimeLimitAndCtrlC) {
  // A 12-joint arm with general DH constants: its symbolic FK takes far longer than a second.
  const std::string dir = ::testing::TempDir() + "/ms-symbolic-limit";
  std::filesystem::create_directories(dir);
  ms::Project p;
  ms::Robot r;
  r.name = "long";
  for (int i = 0; i < 12; ++i) {
    ms::Joint j;
    j.d = 0.1 + 0.01 * i;
    j.a = 0.2 + 0.03 * i;
    j.alpha = 0.3 + 0.1 * i;
    j.offset = 0.05 * i;
    r.joints.push_back(j);
    r.links.emplace_back();
  }
  p.robots.push_back(r);
  const std::string project = dir + "/long.json", out = dir + "/fk.txt";
  ms::saveProject(p, project);
  Result res = run("symbolic '" + project + "' --what fk --time-limit 1 -o '" + out + "'", true);
  EXPECT_EQ(res.status, 1) << res.out;
  EXPECT_NE(res.out.find("stopped at the time limit after"), std::string::npos) << res.out;
  EXPECT_FALSE(std::filesystem::exists(out)); // nothing written
  res = shell("\"$CLI\" symbolic " + project + " --what fk --time-limit 0 > /dev/null & pid=$!; " +
              "sleep 2; kill -INT $pid; wait $pid; echo status=$?");
  EXPECT_NE(res.out.find("cancelled after"), std::string::npos) << res.out;
  EXPECT_NE(res.out.find("status=1"), std::string::npos) << res.out;
  // SIGTERM (a batch system's time limit) ends it within about a second, wherever GiNaC is (it
  // took 13 s inside one long operation); the bound leaves a loaded machine room.
  res = shell("\"$CLI\" symbolic " + project + " --what fk --time-limit 0 > /dev/null & pid=$!; " +
              "sleep 3; kill -TERM $pid; t0=$(date +%s%N); wait $pid; s=$?; " +
              "echo status=$s ms=$(( ($(date +%s%N) - t0) / 1000000 ))");
  EXPECT_NE(res.out.find("status=1"), std::string::npos) << res.out;
  const auto ms = res.out.find("ms=");
  ASSERT_NE(ms, std::string::npos) << res.out;
  EXPECT_LT(std::stol(res.out.substr(ms + 3)), 5000) << res.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, SymbolicTextOfTheThesisArm) {
  const Result r = run("symbolic " + kPlate + " --robot angular-3dof --what fk --format text");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("# fk of robot 'angular-3dof'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\npx = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("T(4,4) = 1\n"), std::string::npos) << r.out;
  const Result tex = run("symbolic " + kPuma + " --what mass --format latex --symbolic-constants");
  ASSERT_EQ(tex.status, 0) << tex.out;
  EXPECT_NE(tex.out.find("\\begin{align*}"), std::string::npos) << tex.out;
  EXPECT_NE(tex.out.find("a_{2}"), std::string::npos) << tex.out;
}

TEST(Cli, SymbolicCToAFileRefusesToOverwriteWithoutForce) {
  const std::string file = ::testing::TempDir() + "/ms-symbolic-puma-mass.c";
  std::remove(file.c_str());
  Result r = run("symbolic " + kPuma + " --what mass --format c -o '" + file + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(file);
  const std::string c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(c.find("void ms_puma560_mass(const double q[6], double out[36])"), std::string::npos)
      << c.substr(0, 2000);
  r = run("symbolic " + kPuma + " --what mass --format c -o '" + file + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("exists; pass --force to replace it"), std::string::npos) << r.out;
  r = run("symbolic " + kPuma + " --what tau --format c --force -o '" + file + "'", true);
  EXPECT_EQ(r.status, 0) << r.out;
  std::remove(file.c_str());
}

TEST(Cli, SymbolicErrorsNameTheProblem) {
  Result r = run("symbolic " + kPlate + " --robot nosuch --what fk", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("manipulator-cli: error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nosuch"), std::string::npos) << r.out;
  r = run("symbolic " + kPlate + " --what fk", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("choose one with --robot"), std::string::npos) << r.out;
  r = run("symbolic " + kPuma + " --what inertia", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("use fk, jacobian, mass, gravity or tau"), std::string::npos) << r.out;
  r = run("symbolic " + kPuma + " --what fk --format pdf", true);
  EXPECT_NE(r.out.find("use latex, c or text"), std::string::npos) << r.out;
  r = run("symbolic " + kPuma, true); // a command-line error, reported by CLI11
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--what is required"), std::string::npos) << r.out;
}

TEST(Cli, WorkspaceJsonEqualsTheCore) {
  const Result r = run("workspace " + kPuma + " --samples 20000 --seed 3 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ms::WorkspaceOptions o;
  o.samples = 20000;
  o.seed = 3;
  const ms::WorkspaceResult core =
      ms::analyzeWorkspace(ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots.at(0), o);
  EXPECT_EQ(j.at("verb"), "workspace");
  EXPECT_EQ(j.at("samples"), 20000);
  EXPECT_EQ(j.at("gci").at("joint_space").at("value").get<double>(), core.gciJoint.value);
  EXPECT_EQ(j.at("gci").at("joint_space").at("half_width").get<double>(), core.gciJoint.halfWidth);
  EXPECT_EQ(j.at("gci").at("workspace_volume").at("value").get<double>(), core.gciVolume.value);
  EXPECT_EQ(j.at("reachable").at("volume").get<double>(), core.volume);
  EXPECT_EQ(j.at("reachable").at("unit"), "m^3");
  EXPECT_EQ(j.at("quantities").at("MSV").at("percentiles").at("50").get<double>(),
            core.quantities[3].percentiles[2]);
  EXPECT_EQ(j.count("dexterous"), 0u);
  // The dexterous volume with the tool pointing down, +-30 degrees: the core's, in closed form.
  const Result d = run("workspace " + kPuma + " --samples 20000 --seed 3 --json --dexterous "
                       "cone:0,0,-1,30,6");
  ASSERT_EQ(d.status, 0) << d.out;
  const nlohmann::json dj = nlohmann::json::parse(d.out).at("dexterous");
  ms::DexterityOptions dopt;
  dopt.orientations = ms::coneOrientations({0, 0, -1}, 30 * 3.14159265358979323846 / 180, 6);
  const ms::DexterityResult dcore = ms::dexterousWorkspace(
      ms::loadProject(MS_RESOURCE_DIR "/robots/puma560.json").robots.at(0), core, dopt);
  EXPECT_EQ(dj.at("volume").get<double>(), dcore.volume);
  EXPECT_EQ(dj.at("orientations"), 7);
  EXPECT_EQ(dj.at("numeric_solves"), 0);
  EXPECT_LT(dcore.volume, core.volume);
}

TEST(Cli, WorkspaceCloudToCsvAndVtpNeverOverwritesWithoutForce) {
  const std::string csv = ::testing::TempDir() + "/ms-workspace.csv";
  const std::string vtp = ::testing::TempDir() + "/ms-workspace.vtp";
  std::remove(csv.c_str());
  std::remove(vtp.c_str());
  Result r = run("workspace " + kPlate + " --robot angular-3dof --samples 1000 --region task -o '" +
                 csv + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("region: box"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,z,CN,KM,FM,MSV,DM,DI,inverse_CN");
  int rows = 0;
  while (std::getline(in, line))
    ++rows;
  EXPECT_GT(rows, 0);
  EXPECT_LT(rows, 1000); // only the samples in the region around the plate
  r = run("workspace " + kPlate + " --robot angular-3dof --samples 1000 -o '" + csv + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("exists; pass --force to replace it"), std::string::npos) << r.out;
  r = run("workspace " + kPlate + " --robot angular-3dof --samples 1000 -o '" + vtp + "'", true);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream v(vtp);
  const std::string xml((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"1000\" NumberOfVerts=\"1000\""), std::string::npos);
  EXPECT_NE(xml.find("Name=\"inverse_CN\""), std::string::npos);
  std::remove(csv.c_str());
  std::remove(vtp.c_str());
}

TEST(Cli, WorkspaceUsesTheProjectsTaskRegionUnlessToldNone) {
  ms::Project p = ms::loadProject(MS_RESOURCE_DIR "/examples/thesis-plate.json");
  ms::WorkspaceRegion ball;
  ball.shape = ms::WorkspaceRegion::Shape::Sphere;
  ball.centre = p.task.waypoints.at(0).position;
  ball.radius = 0.3;
  p.task.region = ball;
  const std::string file = ::testing::TempDir() + "/ms-workspace-region.json";
  std::remove(file.c_str());
  ms::saveProject(p, file);
  const std::string base = "workspace '" + file + "' --robot angular-3dof --samples 2000 --json";
  Result r = run(base);
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("region"), ball.description());
  EXPECT_LT(j.at("in_region").get<long>(), 2000);
  EXPECT_GT(j.at("in_region").get<long>(), 0);
  r = run(base + " --region project");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("in_region"), j.at("in_region"));
  r = run(base + " --region none");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("region").is_null());
  EXPECT_EQ(j.at("in_region"), 2000);
  r = run("workspace " + kPuma + " --samples 100 --region project", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("'project' needs a task with a region"), std::string::npos) << r.out;
  std::remove(file.c_str());
}

TEST(Cli, TrajectoryJsonEqualsTheCoreAndAnInfeasiblePathExitsWith3) {
  const std::string plate = std::string("'") + MS_RESOURCE_DIR + "/examples/thesis-plate-path.json'";
  Result r = run("trajectory " + plate + " --robot angular-3dof --dt 0.02 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  const ms::Project p = ms::loadProject(MS_RESOURCE_DIR "/examples/thesis-plate-path.json");
  ms::TrajectoryOptions o;
  o.timeStep = 0.02;
  const ms::TrajectoryResult core = ms::planTrajectory(p.robot("angular-3dof"), p.task, o);
  EXPECT_EQ(j.at("verb"), "trajectory");
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_EQ(j.at("samples"), core.samples.size());
  EXPECT_EQ(j.at("duration").get<double>(), core.duration);
  EXPECT_EQ(j.at("joints").at(1).at("peak_effort").get<double>(), core.joints[1].peakEffort);
  EXPECT_EQ(j.at("indices").at("CN").at("mean").get<double>(), core.indices[0].mean);
  EXPECT_EQ(j.at("segments").size(), 4u);
  EXPECT_EQ(j.at("segments").at(0).at("kind"), "lin");

  // compare gets the path rows: feasibility, duration and the index means of each robot.
  r = run("compare " + plate + " --format csv");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("path,feasible,,yes,yes,yes"), std::string::npos) << r.out;
  r = run("compare " + plate + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("paths").size(), 3u);
  EXPECT_EQ(j.at("paths").at(0).at("indices").at("CN").at("mean").get<double>(), 
            ms::planTrajectory(p.robot("angular-3dof"), p.task).indices[0].mean);
  EXPECT_TRUE(j.at("paths").at(0).at("indices").at("CN").at("best").get<bool>());

  // The 2R arm whose first joint's limit forces an elbow flip on the line x = 1.
  ms::Project flip;
  ms::Robot arm;
  arm.name = "planar-2r";
  for (int k = 0; k < 2; ++k) {
    ms::Joint joint;
    joint.a = 1.0;
    joint.lower = k == 0 ? -0.5 : -3.0;
    joint.upper = k == 0 ? 2.0 : 3.0;
    arm.joints.push_back(joint);
    arm.links.push_back(ms::Link{});
  }
  flip.robots = {arm};
  for (double y : {1.0, -1.0}) {
    ms::Waypoint w;
    w.position = {1.0, y, 0.0};
    w.constrained = ms::ComponentMask::fromBits(0b011);
    flip.task.waypoints.push_back(w);
  }
  ms::TaskPath path;
  path.segments.resize(1);
  path.start = Eigen::Vector2d(0.0, 1.5707963267948966);
  flip.task.path = path;
  const std::string file = ::testing::TempDir() + "/ms-trajectory-flip.json";
  const std::string csv = ::testing::TempDir() + "/ms-trajectory-flip.csv";
  std::remove(file.c_str());
  std::remove(csv.c_str());
  ms::saveProject(flip, file);
  r = run("trajectory '" + file + "' -o '" + csv + "'", true);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("branch jump: joint 2"), std::string::npos) << r.out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,segment,reached,x,y,z,q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2,CN,KM,FM,MSV,DM,DI,CN_F,1/CN");
  r = run("trajectory '" + file + "' -o '" + csv + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("exists; pass --force to replace it"), std::string::npos) << r.out;
  // A task without a path says how to give one; --segments does.
  r = run("trajectory " + kPlate + " --robot angular-3dof", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the task has no path"), std::string::npos) << r.out;
  r = run("trajectory " + kPlate + " --robot angular-3dof --segments ptp --json");
  EXPECT_EQ(r.status, 0) << r.out;
  r = run("trajectory " + kPlate + " --robot angular-3dof --segments ptp,lin", true);
  EXPECT_NE(r.out.find("--segments: give one kind for every segment or 4"), std::string::npos) << r.out;
  // Distances and speeds with units: PTP its farthest joint's travel (it printed "distance 1").
  r = run("trajectory " + kPlate + " --robot angular-3dof --segments ptp,lin,ptp,lin");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(" rad (joint "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" rad/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.7071 m"), std::string::npos) << r.out;
  // No option that does nothing: trajectory, size and workspace read no joint values.
  for (const char* verb : {"trajectory", "size", "workspace"}) {
    r = run(std::string(verb) + " --help");
    EXPECT_EQ(r.out.find("--q"), std::string::npos) << verb;
    EXPECT_EQ(r.out.find("--deg"), std::string::npos) << verb;
  }
  EXPECT_NE(run("fk --help").out.find("--q"), std::string::npos);
  std::remove(file.c_str());
  std::remove(csv.c_str());
}

TEST(Cli, WorkspaceErrorsNameTheProblem) {
  Result r = run("workspace " + kPuma + " --region cube:1", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("is not box:"), std::string::npos) << r.out;
  r = run("workspace " + kPuma + " --samples 100 -o cloud.txt", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(".csv or .vtp"), std::string::npos) << r.out;
  r = run("workspace " + kPuma + " --samples 100 --dexterous yaw:0", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("yaw:N takes a whole number"), std::string::npos) << r.out;
  r = run("workspace " + kPuma + " --samples 100 --dexterous tilt:3", true);
  EXPECT_NE(r.out.find("is not yaw:N, cone:"), std::string::npos) << r.out;
  r = run("workspace " + kPuma + " --replicas 1", true);
  EXPECT_EQ(r.status, 2) << r.out; // a command-line error
}


TEST(Cli, SizeChoosesTheCoresDrivesWritesThemAndNamesTheFailingJointAndCheck) {
  const std::string plate = std::string("'") + MS_RESOURCE_DIR + "/examples/thesis-plate-path.json'";
  Result r = run("size " + plate + " --robot angular-3dof --dt 0.02 --margin 0.3 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  const ms::Project p = ms::loadProject(MS_RESOURCE_DIR "/examples/thesis-plate-path.json");
  ms::TrajectoryOptions o;
  o.timeStep = 0.02;
  const ms::Robot& robot = p.robot("angular-3dof");
  const ms::TrajectoryResult plan = ms::planTrajectory(robot, p.task, o);
  ms::SizingOptions so;
  so.margin = 0.3;
  const ms::SizingResult core = ms::sizeDrives(robot, p.task.path->payload, plan.samples,
                                               ms::bundledDriveCatalogue(), so);
  ASSERT_TRUE(core.feasible) << core.message;
  EXPECT_EQ(j.at("verb"), "size");
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_EQ(j.at("iterations").get<int>(), core.iterations);
  EXPECT_EQ(j.at("drive_mass").get<double>(), core.report.driveMass);
  ASSERT_EQ(j.at("joints").size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(j.at("joints").at(k).at("motor"), core.robot.drive(k)->motor.name);
    EXPECT_EQ(j.at("joints").at(k).at("gearbox"), core.robot.drive(k)->gearbox.name);
    EXPECT_EQ(j.at("joints").at(k).at("worst_utilisation").get<double>(),
              core.report.joints[k]->worstUtilisation());
  }

  // -o writes the project with the drives; --check then checks them, and a tighter margin fails.
  const std::string out = ::testing::TempDir() + "/ms-sized.json";
  std::remove(out.c_str());
  r = run("size " + plate + " --robot angular-3dof --dt 0.02 --margin 0.3 -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("motor-rms [%]"), std::string::npos) << r.out;
  const ms::Project sized = ms::loadProject(out);
  ASSERT_TRUE(sized.robot("angular-3dof").hasDrives());
  EXPECT_EQ(sized.robot("angular-3dof").drive(1)->motor.name, core.robot.drive(1)->motor.name);
  r = run("size '" + out + "' --robot angular-3dof --dt 0.02 --margin 0.3 --check --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("joints").at(1).at("worst_utilisation").get<double>(),
            core.report.joints[1]->worstUtilisation());
  const double worst = core.report.worstUtilisation;
  const std::string tight = std::to_string(1.0 / worst - 1.0 + 0.01);
  r = run("size '" + out + "' --robot angular-3dof --dt 0.02 --check --margin " + tight, true);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("not feasible: joint " + std::to_string(core.report.worstJoint + 1)),
            std::string::npos) << r.out;
  // Kept drives are checked too: keeping all three at that margin fails.
  r = run("size '" + out + "' --robot angular-3dof --dt 0.02 --keep 1,2,3 --margin " + tight, true);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("not feasible: a kept drive fails: joint"), std::string::npos) << r.out;
  r = run("size " + plate + " --robot angular-3dof -o '" + out + "'", true);
  EXPECT_EQ(r.status, 1) << r.out; // never over an existing file without --force

  // The bundled example with every robot's drives sized for the plate: each passes its checks.
  for (const char* name : {"angular-3dof", "scara-4dof", "angular-6dof"}) {
    r = run(std::string("size '") + MS_RESOURCE_DIR + "/examples/thesis-plate-drives.json' --robot " +
            name + " --check");
    EXPECT_EQ(r.status, 0) << name << "\n" << r.out;
    EXPECT_NE(r.out.find("every drive passes"), std::string::npos) << r.out;
  }

  // A catalogue of drives too small for the arm: exit 3, naming the joint, the pair and the check.
  ms::DriveCatalogue small;
  small.motors.push_back(ms::bundledDriveCatalogue().motors.front());
  for (const ms::Gearbox& g : ms::bundledDriveCatalogue().gearboxes)
    if (g.name.find("CSF-8") != std::string::npos) small.gearboxes.push_back(g);
  ASSERT_EQ(small.gearboxes.size(), 1u);
  const std::string cat = ::testing::TempDir() + "/ms-small-drives.json";
  std::ofstream(cat) << ms::serializeDriveCatalogue(small);
  r = run("size " + plate + " --robot angular-3dof --dt 0.02 --only-catalogue --catalogue '" +
              cat + "'",
          true);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("joint 2 (q2): no motor-gearbox pair passes"), std::string::npos) << r.out;
  // A bad catalogue file is refused with its path.
  std::ofstream(cat) << R"({"format": "manipulator-studio-drives", "version": 1, "gearboxes":
    [{"name": "x", "ratio": 0, "rated_torque": 1, "peak_torque": 2}]})";
  r = run("size " + plate + " --robot angular-3dof --catalogue '" + cat + "'", true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("gearboxes[0].ratio: must be positive"), std::string::npos) << r.out;
}

} // namespace
