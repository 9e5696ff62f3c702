// Project file: round trips, error messages with JSON paths, atomic saves.

#include "io/limits.hpp"
#include "io/project_file.hpp"
#include "test_support.hpp"

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace ms::test {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class TempDir {
public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "ms-test-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp");
    m_path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(m_path, fs::perms::owner_all, ec);
    fs::remove_all(m_path, ec);
  }
  const fs::path& path() const { return m_path; }

private:
  fs::path m_path;
};

TEST(ProjectFile, RoundTripOfRandomRobotsAndTask) {
  std::mt19937_64 rng(51);
  Project p;
  for (int k = 0; k < 20; ++k) {
    Robot r = randomRobot(rng);
    r.name = "robot " + std::to_string(k);
    r.description = "random \"quoted\" robot";
    r.joints[0].lower = -1.25;
    r.joints[0].upper = 2.5;
    p.robots.push_back(r);
  }
  p.task.name = "task";
  Waypoint a;
  a.position = Eigen::Vector3d(0.1, 0.2, 0.3);
  Waypoint b;
  b.position = Eigen::Vector3d(1, 2, 3);
  b.rpy = Eigen::Vector3d(0.1, -0.2, 0.3);
  b.constrained = ComponentMask::fullPose();
  b.orientationTolerance = 0.02;
  Waypoint c = b;
  c.constrained = ComponentMask::position();
  c.constrained.set(ComponentMask::Yaw);
  c.tolerance = 5e-4;
  p.task.waypoints = {a, b, c};
  p.extra["optimisation"] = R"({"runs":[1,2,3]})";

  const std::string text = serializeProject(p);
  const Project q = parseProject(text);
  ASSERT_EQ(q.robots.size(), p.robots.size());
  for (std::size_t i = 0; i < p.robots.size(); ++i)
    expectSameRobot(p.robots[i], q.robots[i]);
  ASSERT_EQ(q.task.waypoints.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Waypoint &x = p.task.waypoints[i], &y = q.task.waypoints[i];
    EXPECT_TRUE(compareMatrices(x.position, y.position, 0.0));
    EXPECT_EQ(x.rpy.has_value(), y.rpy.has_value());
    if (x.rpy) {
      EXPECT_TRUE(compareMatrices(*x.rpy, *y.rpy, 0.0));
    }
    EXPECT_EQ(x.constrained, y.constrained)
        << x.constrained.toString() << " vs " << y.constrained.toString();
    EXPECT_EQ(x.tolerance, y.tolerance);
  }
  EXPECT_EQ(q.extra.at("optimisation"), p.extra.at("optimisation"));
}

TEST(ProjectFile, EveryBundledFileLoadsAndRoundTrips) {
  int files = 0;
  for (const char* dir : {"robots", "examples"})
    for (const auto& entry : fs::directory_iterator(resource(dir))) {
      if (entry.path().extension() != ".json") continue;
      SCOPED_TRACE(entry.path().string());
      const Project p = loadProject(entry.path());
      EXPECT_FALSE(p.robots.empty());
      const Project q = parseProject(serializeProject(p));
      ASSERT_EQ(p.robots.size(), q.robots.size());
      for (std::size_t i = 0; i < p.robots.size(); ++i)
        expectSameRobot(p.robots[i], q.robots[i]);
      // Saving what was loaded and loading it again changes nothing: the text is stable.
      EXPECT_TRUE(serializeProject(q) == serializeProject(p));
      ++files;
    }
  EXPECT_GE(files, 11);
}

/// parseProject(text) must throw a ProjectError whose path is `path` and whose message contains
/// `words`.
::testing::AssertionResult failsAt(const std::string& text, const std::string& path,
                                   const std::string& words) {
  try {
    parseProject(text, "test.json");
  } catch (const ProjectError& e) {
    const std::string what = e.what();
    if (e.path() == path && what.find(words) != std::string::npos &&
        what.rfind("test.json", 0) == 0)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "path '" << e.path() << "', message: " << what;
  }
  return ::testing::AssertionFailure() << "no error";
}

std::string withRobot(const std::string& robotBody) {
  return R"({"schema_version": 1, "robots": [)" + robotBody + "]}";
}

const std::string kJoint = R"({"type": "revolute", "a": 1})";

TEST(ProjectFile, ErrorsNameTheJsonPath) {
  EXPECT_TRUE(failsAt(
      withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mass": "heavy"}]})"),
      "robots[0].links[0].mass", "expected a number, got a string"));
  EXPECT_TRUE(
      failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mass": -2}]})"),
              "robots[0].links[0].mass", "negative"));
  EXPECT_TRUE(
      failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint + "," + R"({"type": "sliding"}]})"),
              "robots[0].joints[1].type", "\"revolute\" or \"prismatic\""));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [{"type": "revolute", "theta": 1}]})"),
                      "robots[0].joints[0].theta", "offset"));
  EXPECT_TRUE(
      failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mas": 1}]})"),
              "robots[0].links[0].mas", "unknown key 'mas'"));
  EXPECT_TRUE(failsAt(
      withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"com": [1, 2]}]})"),
      "robots[0].links[0].com", "expected 3 numbers"));
  EXPECT_TRUE(
      failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mass": 1,
                      "inertia": {"ixx": 0, "iyy": 0.35, "izz": 0}}]})"),
              "robots[0].links[0].inertia", "triangle inequality"));
  EXPECT_TRUE(
      failsAt(withRobot(R"({"name": "r", "joints": []})"), "robots[0].joints", "no joints"));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint +
                                R"(]}, {"name": "r", "joints": [)" + kJoint + "]}"),
                      "robots[1].name", "two robots"));
  EXPECT_TRUE(failsAt(R"({"schema_version": 2})", "schema_version", "not supported"));
  EXPECT_TRUE(failsAt(R"({"robots": []})", "", "schema_version"));
  EXPECT_TRUE(failsAt(R"({"schema_version": 1, "task": {"waypoints": [{"position": [0, 0]}]}})",
                      "task.waypoints[0].position", "expected 3 numbers"));
  EXPECT_TRUE(failsAt(R"({"schema_version": 1, "task": {"waypoints": [{"position": [0, 0, 0],
                      "constrain": ["x", "w"]}]}})",
                      "task.waypoints[0].constrain[1]", "unknown component"));
  EXPECT_TRUE(failsAt(R"({"schema_version": 1, "task": {"waypoints": [{"position": [0, 0, 0],
                      "tolerance": 0}]}})",
                      "task.waypoints[0].tolerance", "positive"));
}

TEST(ProjectFile, TaskRegionRoundTripsAndIsChecked) {
  Project p;
  p.task.name = "boxed";
  WorkspaceRegion box;
  box.lower = {-0.5, 0.25, 0.0};
  box.upper = {0.5, 1.0 / 3.0, 2.0};
  p.task.region = box;
  Project q = parseProject(serializeProject(p));
  ASSERT_TRUE(q.task.region);
  EXPECT_EQ(q.task.region->shape, WorkspaceRegion::Shape::Box);
  EXPECT_TRUE(compareMatrices(q.task.region->lower, box.lower, 0.0));
  EXPECT_TRUE(compareMatrices(q.task.region->upper, box.upper, 0.0));
  WorkspaceRegion ball;
  ball.shape = WorkspaceRegion::Shape::Sphere;
  ball.centre = {0.1, -0.2, 0.3};
  ball.radius = 0.7;
  p.task.region = ball;
  q = parseProject(serializeProject(p));
  ASSERT_TRUE(q.task.region);
  EXPECT_EQ(q.task.region->shape, WorkspaceRegion::Shape::Sphere);
  EXPECT_TRUE(compareMatrices(q.task.region->centre, ball.centre, 0.0));
  EXPECT_EQ(q.task.region->radius, 0.7);
  p.task.region.reset();
  EXPECT_FALSE(parseProject(serializeProject(p)).task.region);

  const auto task = [](const std::string& region) {
    return R"({"schema_version": 1, "task": {"region": )" + region + "}}";
  };
  EXPECT_TRUE(failsAt(task(R"({"shape": "box", "min": [0, 0, 0], "max": [1, 0, 1]})"),
                      "task.region.max", "above its min corner"));
  EXPECT_TRUE(failsAt(task(R"({"shape": "box", "min": [0, 0, 0]})"), "task.region",
                      "needs \"min\" and \"max\""));
  EXPECT_TRUE(failsAt(task(R"({"shape": "sphere", "centre": [0, 0, 0], "radius": 0})"),
                      "task.region.radius", "positive"));
  EXPECT_TRUE(failsAt(task(R"({"shape": "sphere", "centre": [0, 0, 0], "radius": 1, "r": 2})"),
                      "task.region.r", "unknown key 'r'"));
  EXPECT_TRUE(failsAt(task(R"({"shape": "cone"})"), "task.region", "\"box\" or \"sphere\""));
  EXPECT_TRUE(failsAt(task(R"({"shape": "box", "min": [0, 0, 0], "max": [1, 1, 1e9]})"),
                      "task.region.max[2]", "not a physical"));
}

TEST(ProjectFile, JointLimitsNamesAndShapesRoundTripAndAreChecked) {
  Robot r = planar2R(1.0, 0.5);
  r.joints[0].upper = 1.5; // the lower side unbounded
  r.joints[0].velocityLimit = 3.15;
  r.joints[0].effortLimit = 150.0;
  r.joints[1].damping = 0.2;
  r.joints[1].friction = 0.05;
  r.baseName = "world";
  r.toolName = "tool0";
  r.links[1].name = "forearm_link";
  Shape mesh;
  mesh.mesh = "package://arm/meshes/forearm.dae";
  mesh.size = Eigen::Vector3d(0.001, 0.001, 0.001);
  mesh.origin = transformFromXyzRpy(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.3, 1.2, -2));
  mesh.material = "grey";
  mesh.hasColor = true;
  mesh.color = {0.5, 0.5, 0.5, 1.0};
  Shape box;
  box.kind = Shape::Kind::Box;
  box.collision = true;
  box.size = Eigen::Vector3d(0.1, 0.2, 0.3);
  r.links[1].shapes = {mesh, box};
  Shape cylinder;
  cylinder.kind = Shape::Kind::Cylinder;
  cylinder.radius = 0.05;
  cylinder.length = 0.2;
  r.baseShapes = {cylinder};
  Project p;
  p.robots.push_back(r);
  const Robot back = parseProject(serializeProject(p)).robots.front();
  EXPECT_TRUE(std::isinf(back.joints[0].lower) && back.joints[0].lower < 0);
  EXPECT_EQ(back.joints[0].upper, 1.5);
  EXPECT_EQ(back.joints[0].velocityLimit, 3.15);
  EXPECT_EQ(back.joints[0].effortLimit, 150.0);
  EXPECT_TRUE(std::isinf(back.joints[1].velocityLimit)); // not known
  EXPECT_EQ(back.joints[1].damping, 0.2);
  EXPECT_EQ(back.joints[1].friction, 0.05);
  EXPECT_EQ(back.baseName, "world");
  EXPECT_EQ(back.toolName, "tool0");
  EXPECT_EQ(back.links[1].name, "forearm_link");
  ASSERT_EQ(back.links[1].shapes.size(), 2u);
  EXPECT_EQ(back.links[1].shapes[0].mesh, mesh.mesh);
  EXPECT_EQ(back.links[1].shapes[0].size, mesh.size);
  EXPECT_EQ(back.links[1].shapes[0].color, mesh.color);
  EXPECT_TRUE(compareMatrices(back.links[1].shapes[0].origin.matrix(), mesh.origin.matrix(), 1e-15));
  EXPECT_TRUE(back.links[1].shapes[1].collision);
  EXPECT_EQ(back.links[1].shapes[1].size, box.size);
  ASSERT_EQ(back.baseShapes.size(), 1u);
  EXPECT_EQ(back.baseShapes[0].length, 0.2);

  const std::string joint = R"({"type": "revolute", )";
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + joint + R"("velocity_limit": 0}]})"),
                      "robots[0].joints[0].velocity_limit", "positive"));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + joint + R"("damping": -1}]})"),
                      "robots[0].joints[0].damping", "negative"));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint +
                                R"(], "links": [{"shapes": [{"type": "cone"}]}]})"),
                      "robots[0].links[0].shapes[0].type", "\"mesh\", \"box\""));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint +
                                R"(], "links": [{"shapes": [{"type": "sphere", "radius": 0}]}]})"),
                      "robots[0].links[0].shapes[0].radius", "positive"));
  EXPECT_TRUE(failsAt(withRobot(R"({"name": "r", "joints": [)" + kJoint +
                                R"(], "base_shapes": [{"type": "box", "size": [1, 1, 1], "rgba": [1, 1, 2, 1]}]})"),
                      "robots[0].base_shapes[0].rgba[2]", "at most 1"));
}

TEST(ProjectFile, SyntaxErrorsGiveLineAndColumn) {
  try {
    parseProject("{\n  \"schema_version\": 1,\n  \"robots\": [ oops ]\n}", "bad.json");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.where(), "bad.json:3:15") << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
  }
}

std::string nested(int depth) {
  return R"({"schema_version": 1, "notes": )" + std::string(static_cast<std::size_t>(depth), '[') +
         std::string(static_cast<std::size_t>(depth), ']') + "}";
}

TEST(ProjectFileLimits, NestingIsLimitedBeforeAnyParserRecurses) {
  // The root object is one level: 99 arrays inside it reach the limit exactly, 100 pass it.
  EXPECT_NO_THROW(parseProject(nested(kMaxNestingDepth - 1), "ok.json"));
  try {
    parseProject(nested(kMaxNestingDepth), "deep.json");
    FAIL() << "nesting beyond the limit was accepted";
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than 100 deep"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.where().rfind("deep.json:1:", 0), 0u) << e.where();
  }
  // 70,000 levels under an unknown key used to crash every verb.
  EXPECT_THROW(parseProject(nested(70000), "hostile.json"), ProjectError);
  // Brackets inside strings are text, not nesting.
  EXPECT_NO_THROW(parseProject(R"({"schema_version": 1, "notes": ")" +
                                   std::string(500, '[') + R"(\"]"})",
                               "strings.json"));
}

TEST(ProjectFileLimits, DuplicateKeysAreRefusedWithTheirPath) {
  EXPECT_TRUE(failsAt(
      withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mass": 1, "mass": 2}]})"),
      "robots[0].links[0].mass", "appears twice"));
  EXPECT_TRUE(failsAt(R"({"schema_version": 1, "schema_version": 1})", "schema_version",
                      "appears twice"));
  // The same key in two objects is fine.
  EXPECT_NO_THROW(parseProject(
      withRobot(R"({"name": "r", "joints": [)" + kJoint + "," + kJoint + R"(]})"), "two.json"));
}

TEST(ProjectFileLimits, NumbersBeyondADoubleNameThePath) {
  EXPECT_TRUE(failsAt(
      withRobot(R"({"name": "r", "joints": [)" + kJoint + R"(], "links": [{"mass": 1e309}]})"),
      "robots[0].links[0].mass", "beyond the range of a double"));
}

TEST(ProjectFileLimits, FilesAreReadOnlyUpToTheLimit) {
  // A device that never ends is read up to the limit, then refused.
  try {
    loadProject("/dev/zero");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  const std::string big(kMaxFileBytes + 1, ' ');
  EXPECT_THROW(parseProject(big, "big.json"), ProjectError);
}

TEST(ProjectFile, MissingFileSaysSo) {
  try {
    loadProject("/nonexistent/dir/project.json");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(ProjectFile, SaveIsAtomicAndNeverDamagesThePreviousFile) {
  TempDir dir;
  const fs::path file = dir.path() / "project.json";
  Project p = loadProject(resource("examples/thesis-plate.json"));
  saveProject(p, file);
  const std::string before = readText(file);
  EXPECT_EQ(loadProject(file).robots.size(), p.robots.size());

  // An invalid robot is refused before anything is written.
  Project bad = p;
  bad.robots[0].links[0].mass = -1;
  EXPECT_THROW(saveProject(bad, file), ProjectError);
  EXPECT_EQ(readText(file), before);

  // A folder that cannot be written to: the save fails, the old file stays, no temporary is left.
  if (::geteuid() != 0) { // root ignores permission bits
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    Project changed = p;
    changed.robots[0].name = "changed";
    EXPECT_THROW(saveProject(changed, file), ProjectError);
    fs::permissions(dir.path(), fs::perms::owner_all);
    EXPECT_EQ(readText(file), before);
  }
  // Renaming onto a directory fails after the temporary was written: it must be cleaned up.
  const fs::path blocker = dir.path() / "blocked.json";
  fs::create_directory(blocker);
  fs::create_directory(blocker / "keep"); // a non-empty directory cannot be replaced
  EXPECT_THROW(saveProject(p, blocker), ProjectError);
  EXPECT_TRUE(fs::is_directory(blocker / "keep"));
  int leftovers = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    leftovers += e.path().filename().string().rfind(".", 0) == 0;
  EXPECT_EQ(leftovers, 0);
}

} // namespace
} // namespace ms::test

#include "io/waypoint_csv.hpp"

namespace ms::test {
namespace {

TEST(WaypointCsv, RoundTripsExactlyAndNamesTheBadLineAndColumn) {
  const Project p = loadProject(resource("examples/thesis-tube.json"));
  std::vector<Waypoint> back;
  ASSERT_FALSE(waypointsFromCsv(waypointsToCsv(p.task), back).has_value());
  ASSERT_EQ(back.size(), p.task.waypoints.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].position, p.task.waypoints[i].position);
    ASSERT_TRUE(back[i].rpy.has_value());
    EXPECT_EQ(*back[i].rpy, *p.task.waypoints[i].rpy);
    EXPECT_EQ(back[i].constrained, ComponentMask::fullPose());
  }
  auto error = waypointsFromCsv("x,y,z\n1,2,3\n4,five,6\n", back);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "line 3, column 2");
  EXPECT_EQ(error->code, ProblemCode::NotANumber);
  EXPECT_NE(error->message.find("five"), std::string::npos);
  error = waypointsFromCsv("1,2\n", back);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->code, ProblemCode::CsvCells);
  EXPECT_EQ(waypointsFromCsv("", back)->code, ProblemCode::NoWaypoints);
  EXPECT_TRUE(waypointsFromCsv("1,2,3e999\n", back).has_value()); // not finite
  EXPECT_TRUE(waypointsFromCsv("1,2,3x\n", back).has_value());    // trailing garbage
  // Constraint masks and tolerances come back too (a position-plus-yaw task stays one).
  Task mixed;
  Waypoint pyaw;
  pyaw.position = Eigen::Vector3d(0.1, 0.2, 0.3);
  pyaw.rpy = Eigen::Vector3d(0.0, 0.0, 1.25);
  pyaw.constrained = ComponentMask::position();
  pyaw.constrained.set(ComponentMask::Yaw);
  pyaw.tolerance = 2.5e-4;
  pyaw.orientationTolerance = 0.01;
  mixed.waypoints = {pyaw};
  ASSERT_FALSE(waypointsFromCsv(waypointsToCsv(mixed), back).has_value());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].constrained, pyaw.constrained);
  EXPECT_EQ(back[0].tolerance, pyaw.tolerance);
  EXPECT_EQ(back[0].orientationTolerance, pyaw.orientationTolerance);
  error = waypointsFromCsv("1,2,3,,,,x y w,,\n", back);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "line 1, column 7");
  error = waypointsFromCsv("x\n1,2,3,,,,yaw,,\n", back); // an angle without rpy
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "line 2, constrain");
  EXPECT_EQ(error->code, ProblemCode::OrientationWithoutRpy);
  error = waypointsFromCsv("1,2,3,,,,,0,\n", back);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->path, "line 1, tolerance");
  // Position-only lines, a comment, and six cells with an empty orientation.
  ASSERT_FALSE(waypointsFromCsv("# plate\n0.5,-0.25,1e-3\n1,2,3,,,\n", back).has_value());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_FALSE(back[0].rpy.has_value());
  EXPECT_EQ(back[0].position, Eigen::Vector3d(0.5, -0.25, 1e-3));
  EXPECT_FALSE(back[1].rpy.has_value());
}

} // namespace
} // namespace ms::test

#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ms::test {
namespace {

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, NoReplaceLetsExactlyOneOfManyWritersWin) {
  const auto dir = freshFolder("ms-atomic-race");
  const auto file = dir / "result.json";
  constexpr int kWriters = 8;
  constexpr std::size_t kSize = 4 << 20; // long enough to write that all pass the first check
  int gate[2];
  ASSERT_EQ(::pipe(gate), 0);
  std::vector<pid_t> children;
  for (int i = 0; i < kWriters; ++i) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(gate[1]);
      char go = 0;
      if (::read(gate[0], &go, 1) < 0) ::_exit(5); // all start together
      int status = 0;
      try {
        writeFileAtomically(file, "writer " + std::to_string(i) + "\n" + std::string(kSize, 'x'),
                            WriteMode::NoReplace);
      } catch (const FileExistsError&) {
        status = 3;
      } catch (...) {
        status = 4;
      }
      ::_exit(status);
    }
    children.push_back(pid);
  }
  ::close(gate[0]);
  ::close(gate[1]); // every child's read returns: go
  int won = 0, refused = 0;
  for (pid_t pid : children) {
    int st = 0;
    ::waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFEXITED(st));
    won += WEXITSTATUS(st) == 0;
    refused += WEXITSTATUS(st) == 3;
  }
  EXPECT_EQ(won, 1);
  EXPECT_EQ(refused, kWriters - 1);
  const std::string text = readAll(file);
  EXPECT_EQ(text.rfind("writer ", 0), 0u);
  EXPECT_EQ(text.size(), text.find('\n') + 1 + kSize); // one writer's complete text
  // No temporary is left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(writeFileAtomically(file, "late", WriteMode::NoReplace), FileExistsError);
  EXPECT_NO_THROW(writeFileAtomically(file, "forced", WriteMode::Replace));
  EXPECT_EQ(readAll(file), "forced");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, ReplacingKeepsThePermissionsAndNewFilesFollowTheUmask) {
  const auto dir = freshFolder("ms-atomic-mode");
  const auto secret = dir / "secret.json";
  writeFileAtomically(secret, "1");
  ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);
  writeFileAtomically(secret, "2");
  struct stat st {};
  ASSERT_EQ(::stat(secret.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u); // --force used to widen it to 0644
  const mode_t old = ::umask(027);
  writeFileAtomically(dir / "new.json", "3");
  ::umask(old);
  ASSERT_EQ(::stat((dir / "new.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, TemporariesOfDeadProcessesAreRemovedAndOthersKept) {
  const auto dir = freshFolder("ms-atomic-stale");
  const pid_t dead = ::fork();
  ASSERT_GE(dead, 0);
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0); // reaped: that pid runs no more
  const auto stale = dir / ("p.json.partial-" + std::to_string(dead) + "-abc123");
  const auto live = dir / ("p.json.partial-" + std::to_string(::getpid()) + "-def456");
  const auto other = dir / ("q.json.partial-" + std::to_string(dead) + "-ghi789");
  for (const auto& f : {stale, live, other})
    std::ofstream(f) << "partial";
  writeFileAtomically(dir / "p.json", "done");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_TRUE(std::filesystem::exists(live));  // a running writer's (here: our own)
  EXPECT_TRUE(std::filesystem::exists(other)); // another file's
  EXPECT_EQ(readAll(dir / "p.json"), "done");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, TheFolderIsCheckedBeforeAnyWork) {
  const auto dir = freshFolder("ms-atomic-folder");
  EXPECT_NO_THROW(requireWritableFolder(dir / "out.json"));
  try {
    requireWritableFolder(dir / "missing" / "out.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(requireWritableFolder(dir / "file" / "out.json"), std::runtime_error);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 1); // the probe left nothing
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace ms::test
