#pragma once
/// \file
/// Workspace analysis: the robot sampled over its joint space, with every estimate given with a
/// 95 % confidence interval.
///
/// Sampling. Joint values are drawn within the joint limits (a revolute joint without limits
/// over [-pi, pi); a prismatic joint needs finite limits) from a scrambled Sobol sequence
/// (Boost.Random's sobol, each replica with its own random digital shift: every coordinate's
/// 64-bit integer is XORed with a random word, which keeps the sequence's equidistribution) or
/// from plain pseudo-random numbers. The samples form R replicas of N / R points each; an
/// estimate is the mean of the R replica estimates and its 95 % interval is
/// mean +- t(0.975, R - 1) s / sqrt(R), s the replicas' standard deviation (randomised
/// quasi-Monte Carlo). The result depends on the seed alone, not on the thread count: every
/// sample has a fixed index, and partial sums are combined in a fixed order.
///
/// Global indices. At every sample the six indices (indices/indices.hpp, on the chosen rows,
/// with the characteristic length L for mixed rows: the given one, or the one that minimises the
/// mean condition number over the first 256 samples) and 1/CN. Per index: the mean over joint
/// space with its interval, and the minimum, maximum and 5/25/50/75/95th percentiles over every
/// sample (observed values, no interval). An undefined value (NaN: DM of a massless arm) is left
/// out of its index's statistics and counted. The mean of CN itself may not exist (CN grows as
/// 1/distance to a singularity, whose integral diverges): its median and the GCI are the robust
/// figures.
///
/// GCI (Gosselin and Angeles): the mean of 1/CN over the workspace, weighted two ways:
/// - joint space: the plain mean over the samples;
/// - workspace volume: weighted by |det J| when the task Jacobian is square (rows = joints),
///   the volume element that maps a joint-space cell onto the workspace; otherwise by
///   sqrt(det(J J^T)) (the kinematic manipulability KM), which is that volume element only for
///   square Jacobians, and `volumeWeighting` says so. Per replica a ratio sum(w / CN) / sum(w).
///
/// Region. Optionally only the samples whose tool point lies in a box or a sphere count, for
/// the indices, the GCI and the volume.
///
/// Reachable workspace. The tool points are binned into cubes of edge h (squares, in the arm's
/// plane, for an arm whose tool point stays in a plane: an area then). `occupied` cells hold a
/// sample, `interior` cells also have every face neighbour occupied. The volume (area) estimate
/// is the mean of the two, and [interior, occupied] h^3 is its resolution interval: with dense
/// sampling the true volume lies between the cells inside it and the cells that meet it.
/// `singleSampleCells` counts cells hit once: many of them mean that the sampling is too sparse
/// for h (the occupied count is then low).

#include "indices/indices.hpp"
#include "model/robot.hpp"
#include "model/task.hpp"
#include "search/run_control.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ms {

enum class SampleSequence { Sobol, Random };

/// "box:x0,y0,z0,x1,y1,z1", "sphere:x,y,z,r", or "task" / "task:margin" (the waypoints'
/// bounding box grown by the margin, 10 % of its diagonal by default; needs `task`), or
/// "project" (the task's own region, Task::region).
/// \throws std::invalid_argument saying what is wrong.
WorkspaceRegion parseWorkspaceRegion(const std::string& text, const Task* task = nullptr);
/// The text parseWorkspaceRegion() reads back into `region` ("box:..." or "sphere:...").
std::string regionSpec(const WorkspaceRegion& region);

struct WorkspaceOptions {
  long samples = 100000; ///< in all, over the replicas
  int replicas = 8;      ///< at least 2: the interval needs a spread
  SampleSequence sequence = SampleSequence::Sobol;
  ComponentMask rows = ComponentMask::position();
  double characteristicLength = 0.0; ///< L [m] for mixed rows; 0: the optimal one (see above)
  std::optional<WorkspaceRegion> region;
  /// Cell edge h [m]; 0: about 20 samples per cell over the box of 64 sampled tool points,
  /// within [size / 256, size / 16] (size: lengthScale(robot)).
  double resolution = 0.0;
  std::uint64_t seed = 1;
  int threads = 0; ///< 0: every hardware thread
  bool keepCloud = false;
  /// false: the reachable workspace alone (forward kinematics per sample; no index, no GCI).
  bool indices = true;
};

/// An estimate and its 95 % interval, value +- halfWidth.
struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double halfWidth = std::numeric_limits<double>::quiet_NaN();
};

/// The per-sample quantities: the criteria that apply over the workspace (kOverWorkspace in the
/// criteria table), in table order: the six indices, then 1/CN.
inline constexpr int kWorkspaceQuantities = [] {
  int n = 0;
  for (const Criterion& c : kCriteria)
    n += (c.appliesTo & kOverWorkspace) != 0;
  return n;
}();
inline constexpr std::array<Index, kWorkspaceQuantities> kWorkspaceCriteria = [] {
  std::array<Index, kWorkspaceQuantities> out{};
  std::size_t n = 0;
  for (const Criterion& c : kCriteria)
    if (c.appliesTo & kOverWorkspace) out[n++] = c.id;
  return out;
}();
/// The quantity that is 1/CN, whose means are the GCI.
inline constexpr int kWorkspaceInverseCn = [] {
  for (std::size_t k = 0; k < kWorkspaceCriteria.size(); ++k)
    if (kWorkspaceCriteria[k] == Index::ICN) return static_cast<int>(k);
  return -1;
}();
static_assert(kWorkspaceInverseCn >= 0, "the GCI needs 1/CN over the workspace");
/// The criterion's name ("CN", ..., "1/CN").
std::string_view workspaceQuantityName(int k);

struct QuantityStatistics {
  Estimate mean;
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 5> percentiles{}; ///< 5, 25, 50, 75, 95
  long defined = 0;                    ///< samples where it is defined
};

/// Sampled points (only when keepCloud): positions, then the seven quantities per point.
struct WorkspaceCloud {
  std::vector<float> xyz;    ///< 3 per point [m]
  std::vector<float> values; ///< kWorkspaceQuantities per point
  long size() const { return static_cast<long>(xyz.size() / 3); }
};

struct WorkspaceResult {
  long samples = 0;  ///< evaluated
  long inRegion = 0; ///< of them, with the tool point in the region (all without one)
  int replicas = 0;
  bool complete = true; ///< false when stopped before every sample was evaluated
  double characteristicLength = 1.0;
  ComponentMask rows;
  std::array<QuantityStatistics, kWorkspaceQuantities> quantities;
  Estimate gciJoint, gciVolume;
  std::string volumeWeighting; ///< what weighted gciVolume
  // Reachable workspace.
  int dimensions = 3;     ///< 2 for an arm whose tool point stays in a plane
  double resolution = 0.0; ///< h [m]
  long occupiedCells = 0, interiorCells = 0, singleSampleCells = 0;
  double volume = 0.0;      ///< m^3, or m^2 when dimensions == 2
  double volumeLower = 0.0; ///< interior cells
  double volumeUpper = 0.0; ///< occupied cells
  Eigen::AlignedBox3d bounds; ///< of the tool points in the region
  /// The plane of a planar arm (origin and two orthonormal directions); cells are indexed on it.
  Eigen::Vector3d planeOrigin = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> planeAxes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  std::vector<std::int64_t> cells; ///< the occupied cells' keys, sorted
  WorkspaceCloud cloud;
};

/// The dexterous workspace: the cells of a reachable workspace whose centre the tool reaches in
/// every orientation of a set (by IK, closed form where the arm's family allows it).
struct DexterityOptions {
  std::vector<Eigen::Vector3d> orientations; ///< roll, pitch, yaw [rad] each
  /// The rows each IK constrains: the position components and the angles that matter (x, y, yaw
  /// for a planar arm along z; the full pose for a spatial one). Default: the full pose.
  ComponentMask rows = ComponentMask::fullPose();
  double tolerance = 1e-6;            ///< of the robot's size [m] and [rad]
  int restarts = 8;                   ///< numeric IK restarts per orientation (no closed form)
  int threads = 0;
};

/// Yaw angles 0, 2 pi / count, ...: the orientation set of a planar arm's full turn.
std::vector<Eigen::Vector3d> planarOrientations(int count);
/// Orientations whose tool z axis lies in the cone of half-angle `angle` about `axis`: the
/// axis itself and `count` directions on the cone's rim, each with the rotation that takes z
/// there by the shortest way (the roll about the tool axis is not varied: a subset of the cone's
/// orientations, so the dexterous set found is a superset of the cone's).
std::vector<Eigen::Vector3d> coneOrientations(const Eigen::Vector3d& axis, double angle, int count);

struct DexterityResult {
  long testedCells = 0, dexterousCells = 0;
  long erodedCells = 0;  ///< dexterous cells whose face neighbours are all dexterous
  long dilatedCells = 0; ///< dexterous cells and the tested cells next to one
  double volume = 0.0;   ///< dexterous cells h^d [m^3, or m^2 for a planar arm]
  double volumeLower = 0.0, volumeUpper = 0.0; ///< eroded and dilated cells h^d
  /// IK calls answered by the closed form (a solution, or the proof that there is none) and by
  /// the numeric solver.
  long closedFormSolves = 0, numericSolves = 0;
  bool complete = true;
  std::vector<std::int64_t> cells; ///< the dexterous cells' keys, sorted
};

/// Tests every occupied cell of `reachable` (see DexterityOptions); progress and stop as
/// analyzeWorkspace().
/// 	hrows std::invalid_argument without orientations or with rows that constrain no position.
DexterityResult dexterousWorkspace(const Robot& robot, const WorkspaceResult& reachable,
                                   const DexterityOptions& options,
                                   const std::function<void(long done, long total)>& progress = {},
                                   const StopPause* control = nullptr);

/// The centre of a cell of `result` in the base frame.
Eigen::Vector3d workspaceCellCentre(const WorkspaceResult& result, std::int64_t key);

/// The area [m^2] of the reachable workspace's section at `coordinate` along `axis` (0 x, 1 y,
/// 2 z) of a spatial result: the occupied cells of that layer times h^2.
double workspaceSectionArea(const WorkspaceResult& result, int axis, double coordinate);

/// Samples the robot's workspace (see the file comment). `progress(done, total)` is called from
/// the evaluation threads, at most about every 1 % of the samples; with `control`, stop ends
/// the analysis within one chunk of 1024 samples per thread (complete = false; the estimates use
/// the chunks finished, in order). With `snapshot`, the samples are taken in rounds (about the
/// first 1/64, doubling up to an eighth, then eighths) and after every round but the last
/// snapshot() receives the estimates so far (complete = false), from the calling thread; the
/// final result is the same as without it.
/// \throws std::invalid_argument for an invalid robot or options (a prismatic joint without
/// limits, fewer than 2 replicas or samples than replicas, no rows), with the reason.
WorkspaceResult analyzeWorkspace(const Robot& robot, const WorkspaceOptions& options,
                                 const std::function<void(long done, long total)>& progress = {},
                                 const StopPause* control = nullptr,
                                 const std::function<void(const WorkspaceResult&)>& snapshot = {});

} // namespace ms
