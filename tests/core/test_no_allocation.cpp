// The hot paths (FK, Jacobian, RNEA, M, C, G, the six indices) must not allocate for robots of
// up to kMaxJoints joints: they run millions of times inside the optimiser. This executable
// interposes glibc's malloc family (which operator new and Eigen both use) to count heap
// allocations. Under AddressSanitizer, which owns malloc itself, the counting test is skipped.

#include "dynamics/dynamics.hpp"
#include "ik/ik_solver.hpp"
#include "indices/indices.hpp"
#include "io/project_file.hpp"
#include "kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCounting = false;
#else
constexpr bool kCounting = true;
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12; // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
}
#endif

namespace ms {
namespace {

std::vector<Robot> robotsToCheck() {
  std::vector<Robot> robots;
  for (const char* file : {"puma560.json", "thesis-c-angular-6dof.json", "thesis-b-scara.json",
                           "thesis-a-angular-3dof.json", "stanford.json"})
    robots.push_back(loadProject(std::string(MS_RESOURCE_DIR) + "/robots/" + file).robots.at(0));
  // A 7-joint arm: the Puma with an extra wrist roll.
  Robot seven = robots[0];
  seven.joints.push_back(seven.joints.back());
  seven.links.push_back(seven.links.back());
  robots.push_back(seven);
  return robots;
}

TEST(NoAllocation, HotPathsDoNotAllocate) {
  if (!kCounting) GTEST_SKIP() << "AddressSanitizer owns malloc; run the release or debug build";
  const std::vector<Robot> robots = robotsToCheck();
  for (const Robot& robot : robots) {
    SCOPED_TRACE(robot.name + " with " + std::to_string(robot.dof()) + " joints");
    const int n = robot.dof();
    // Inputs and workspaces are made before counting, as a caller in a loop would.
    JointVector q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      q(i) = 0.3 + 0.1 * i;
      qd(i) = 0.5 - 0.2 * i;
      qdd(i) = 0.1 * i;
    }
    auto data = std::make_unique<IndexData>();
    Jacobian J;
    Vector6d wrench = Vector6d::Constant(1.0);
    volatile double sink = 0.0;
    // IK at the pose of q and at its position: in closed form where the family allows it
    // (Puma, Stanford, the 3-DOF arm), numerically otherwise; solved once before counting.
    IkOptions ikOptions;
    ikOptions.enumerate = true;
    IkSolver solver(ikOptions);
    Waypoint pose, place;
    const Eigen::Isometry3d X = toolPose(robot, q);
    pose.position = place.position = X.translation();
    pose.rpy = rpyFromRotation(X.linear());
    pose.constrained = ComponentMask::fullPose();
    const JointVector starts[] = {q};
    for (const Waypoint* w : {&pose, &place})
      sink = sink + solver.solve(robot, *w, starts).best.q(0);

    const long before = g_allocations.load();
    for (int repeat = 0; repeat < 3; ++repeat) {
      forwardKinematics(robot, q, data->dyn.kin);
      geometricJacobian(robot, data->dyn.kin, J);
      sink = sink + rnea(robot, data->dyn, q, qd, qdd, &wrench)(0);
      sink = sink + massMatrix(robot, data->dyn, q)(0, 0);
      sink = sink + coriolisMatrix(robot, data->dyn, q, qd)(0, 0);
      sink = sink + gravityTorques(robot, data->dyn, q)(0);
      for (ComponentMask rows : {ComponentMask::position(), ComponentMask::fullPose()})
        sink = sink + evaluateIndices(robot, *data, q, {rows, 0.5}).cn;
      for (const Waypoint* w : {&pose, &place})
        sink = sink + solver.solve(robot, *w, starts).best.q(0);
    }
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

TEST(NoAllocation, CounterSeesAllocations) {
  if (!kCounting) GTEST_SKIP() << "AddressSanitizer owns malloc";
  // The counter works: a dynamic Eigen vector allocates.
  const long before = g_allocations.load();
  Eigen::VectorXd v(100);
  v.setZero();
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_EQ(v.sum(), 0.0);
}

} // namespace
} // namespace ms
