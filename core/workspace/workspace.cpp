#include "workspace/workspace.hpp"

#include "ik/ik_solver.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/validation.hpp"
#include "search/worker_pool.hpp"

#include <boost/random/sobol.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace ms {
namespace {

using std::numbers::pi;
constexpr long kChunk = 1024;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kCellBias = std::int64_t{1} << 20; ///< cell coordinates in [-2^20, 2^20)

/// t(0.975, dof): the 95 % two-sided quantile of Student's t distribution.
double studentT975(int dof) {
  static constexpr double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                     2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                     2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                     2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof >= 1 && dof <= 30) return table[dof - 1];
  return 1.96 + 2.5 / dof; // within 0.002 of the quantile from 31 degrees of freedom on
}

/// The mean of the replica values and its 95 % interval; NaN if a replica has none.
Estimate fromReplicas(const std::vector<double>& values) {
  Estimate e;
  const int r = static_cast<int>(values.size());
  if (r < 2) return e;
  double sum = 0.0;
  for (double v : values)
    sum += v;
  const double mean = sum / r;
  if (!std::isfinite(mean)) {
    e.value = mean;
    return e;
  }
  double ss = 0.0;
  for (double v : values)
    ss += (v - mean) * (v - mean);
  e.value = mean;
  e.halfWidth = studentT975(r - 1) * std::sqrt(ss / (r - 1)) / std::sqrt(static_cast<double>(r));
  return e;
}

std::int64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k) {
  const auto bias = [](std::int64_t v) { return std::clamp(v, -kCellBias, kCellBias - 1) + kCellBias; };
  return (bias(i) << 42) | (bias(j) << 21) | bias(k);
}
std::array<std::int64_t, 3> cellOf(std::int64_t key) {
  const std::int64_t mask = (std::int64_t{1} << 21) - 1;
  return {((key >> 42) & mask) - kCellBias, ((key >> 21) & mask) - kCellBias, (key & mask) - kCellBias};
}

/// The face neighbours of a cell: the 4 in its plane first, then the 2 along the third axis
/// (a planar result uses the first 4).
std::array<std::int64_t, 6> faceNeighbours(std::int64_t key) {
  const auto [i, j, k] = cellOf(key);
  return {cellKey(i - 1, j, k), cellKey(i + 1, j, k), cellKey(i, j - 1, k),
          cellKey(i, j + 1, k), cellKey(i, j, k - 1), cellKey(i, j, k + 1)};
}

/// True when every face neighbour of `key` (4 of them for a planar result, else 6) is in the
/// sorted `cells`.
bool allNeighboursIn(const std::vector<std::int64_t>& cells, std::int64_t key, int dimensions) {
  const auto n = faceNeighbours(key);
  for (int f = 0; f < (dimensions == 2 ? 4 : 6); ++f)
    if (!std::binary_search(cells.begin(), cells.end(), n[static_cast<std::size_t>(f)]))
      return false;
  return true;
}

/// Partial sums of one chunk of one replica.
struct ChunkSums {
  std::array<double, kWorkspaceQuantities> sum{};
  std::array<long, kWorkspaceQuantities> count{};
  double weight = 0.0, weightedInverseCn = 0.0;
  long evaluated = 0, inRegion = 0;
  Eigen::AlignedBox3d bounds;
  bool done = false;
};

/// Reports progress(done, total) from the evaluation threads at most about every 1 % of
/// `total`, one report at a time.
class ProgressThrottle {
public:
  ProgressThrottle(const std::function<void(long, long)>& progress, long total)
      : m_progress(progress), m_total(total), m_step(std::max<long>(total / 100, 1)) {}
  /// `count` more items are done.
  void add(long count) {
    const long now = m_done += count;
    if (!m_progress || now - m_reported.load() < m_step) return;
    const std::lock_guard<std::mutex> lock(m_mutex);
    if (now - m_reported.load() < m_step) return;
    m_reported = now;
    m_progress(now, m_total);
  }

private:
  const std::function<void(long, long)>& m_progress;
  const long m_total, m_step;
  std::atomic<long> m_done{0}, m_reported{0};
  std::mutex m_mutex;
};

double parseNumber(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = kNaN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument("region: '" + text + "' is not a number (" + what + ")");
  return v;
}

std::vector<double> parseNumbers(const std::string& list, std::size_t count, const std::string& form) {
  std::vector<double> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    out.push_back(parseNumber(item, form));
  if (out.size() != count)
    throw std::invalid_argument("region: " + form + " takes " + std::to_string(count) +
                                " numbers, got " + std::to_string(out.size()));
  return out;
}

} // namespace

std::string_view workspaceQuantityName(int k) {
  return k >= 0 && k < kWorkspaceQuantities ? indexName(kWorkspaceCriteria[static_cast<std::size_t>(k)])
                                             : "?";
}

WorkspaceRegion parseWorkspaceRegion(const std::string& text, const Task* task) {
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  WorkspaceRegion r;
  if (kind == "box") {
    const std::vector<double> v = parseNumbers(rest, 6, "box:x0,y0,z0,x1,y1,z1");
    r.lower = {v[0], v[1], v[2]};
    r.upper = {v[3], v[4], v[5]};
    if (!(r.lower.array() < r.upper.array()).all())
      throw std::invalid_argument("region: the box's first corner must be below its second in "
                                  "x, y and z");
  } else if (kind == "sphere") {
    const std::vector<double> v = parseNumbers(rest, 4, "sphere:x,y,z,r");
    r.shape = WorkspaceRegion::Shape::Sphere;
    r.centre = {v[0], v[1], v[2]};
    r.radius = v[3];
    if (!(r.radius > 0.0)) throw std::invalid_argument("region: the sphere's radius must be positive");
  } else if (kind == "project" && rest.empty()) {
    if (!task || !task->region)
      throw std::invalid_argument("region: 'project' needs a task with a region");
    r = *task->region;
  } else if (kind == "task") {
    if (!task || task->waypoints.empty())
      throw std::invalid_argument("region: 'task' needs a task with waypoints");
    Eigen::AlignedBox3d box;
    for (const Waypoint& w : task->waypoints)
      box.extend(w.position);
    const double margin =
        rest.empty() ? 0.1 * box.diagonal().norm() : parseNumber(rest, "task:margin in m");
    if (!(margin >= 0.0)) throw std::invalid_argument("region: the margin must not be negative");
    r.lower = box.min().array() - std::max(margin, 1e-9);
    r.upper = box.max().array() + std::max(margin, 1e-9);
  } else {
    throw std::invalid_argument("region: '" + text +
                                "' is not box:x0,y0,z0,x1,y1,z1, sphere:x,y,z,r, task[:margin] or project");
  }
  return r;
}

std::string regionSpec(const WorkspaceRegion& r) {
  std::ostringstream s;
  s.precision(17);
  if (r.shape == WorkspaceRegion::Shape::Sphere)
    s << "sphere:" << r.centre.x() << ',' << r.centre.y() << ',' << r.centre.z() << ',' << r.radius;
  else
    s << "box:" << r.lower.x() << ',' << r.lower.y() << ',' << r.lower.z() << ',' << r.upper.x()
      << ',' << r.upper.y() << ',' << r.upper.z();
  return s.str();
}

double workspaceSectionArea(const WorkspaceResult& result, int axis, double coordinate) {
  if (result.dimensions != 3 || axis < 0 || axis > 2 || !(result.resolution > 0.0)) return 0.0;
  const std::int64_t layer =
      static_cast<std::int64_t>(std::floor(coordinate / result.resolution));
  long count = 0;
  for (const std::int64_t key : result.cells)
    count += cellOf(key)[static_cast<std::size_t>(axis)] == layer ? 1 : 0;
  return static_cast<double>(count) * result.resolution * result.resolution;
}

namespace {

/// The joint ranges sampled: [lo, lo + span] per joint (a revolute joint without limits: a turn).
struct JointRanges {
  std::array<double, kMaxJoints> lo{}, span{};
};

/// A length for a message.
std::string show(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

/// Stage 0: what the request must be; the joint ranges it samples.
JointRanges checkRequest(const Robot& robot, const WorkspaceOptions& o) {
  if (const auto problems = validate(robot); !problems.empty())
    throw std::invalid_argument("workspace: robot '" + robot.name + "' is not valid: " +
                                problems.front().toString());
  if (o.replicas < 2) throw std::invalid_argument("workspace: at least 2 replicas are needed");
  if (o.samples < o.replicas)
    throw std::invalid_argument("workspace: fewer samples (" + std::to_string(o.samples) +
                                ") than replicas (" + std::to_string(o.replicas) + ")");
  if (o.samples > 50'000'000)
    throw std::invalid_argument("workspace: at most 50,000,000 samples (about 50 bytes each)");
  if (o.rows.empty()) throw std::invalid_argument("workspace: no rows selected");
  if (!(o.resolution >= 0.0) || !std::isfinite(o.resolution))
    throw std::invalid_argument("workspace: the resolution must be positive (or 0: automatic)");
  JointRanges r;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[static_cast<std::size_t>(i)];
    const bool finite = std::isfinite(j.lower) && std::isfinite(j.upper);
    if (!finite && !j.isRevolute())
      throw std::invalid_argument("workspace: joint " + std::to_string(i + 1) + " ('" + j.name +
                                  "') is prismatic without limits; give it a stroke");
    r.lo[static_cast<std::size_t>(i)] = finite ? j.lower : -pi;
    r.span[static_cast<std::size_t>(i)] = finite ? j.upper - j.lower : 2.0 * pi;
  }
  return r;
}

/// Stage 1: the workspace's shape from 64 pseudo-random configurations: whether the tool point
/// is in a plane (a planar arm: its origin and axes), and the cell size (the given one, or about
/// 20 samples per cell over the box of these points, within [size / 256, size / 16]).
void findShape(const Robot& robot, const WorkspaceOptions& o, const JointRanges& ranges,
               double scale, WorkspaceResult& out) {
  const int n = robot.dof();
  std::mt19937_64 rng(o.seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  KinematicsData kin;
  JointVector q(n);
  for (int k = 0; k < 64; ++k) {
    for (int i = 0; i < n; ++i)
      q(i) = ranges.lo[static_cast<std::size_t>(i)] + unit(rng) * ranges.span[static_cast<std::size_t>(i)];
    forwardKinematics(robot, q, kin);
    p.push_back(kin.tool.translation());
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : p)
    mean += x;
  mean /= static_cast<double>(p.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : p)
    cov += (x - mean) * (x - mean).transpose();
  cov /= static_cast<double>(p.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const double tiny = 1e-18 * scale * scale;
  if (eig.eigenvalues()(0) < tiny && eig.eigenvalues()(1) > tiny) {
    out.dimensions = 2;
    out.planeOrigin = mean;
    out.planeAxes = {eig.eigenvectors().col(2).normalized(), eig.eigenvectors().col(1).normalized()};
  }
  Eigen::AlignedBox3d box;
  for (const auto& x : p) {
    const Eigen::Vector3d r = x - mean;
    box.extend(out.dimensions == 2
                   ? Eigen::Vector3d(out.planeAxes[0].dot(r), out.planeAxes[1].dot(r), 0.0)
                   : r);
  }
  double measure = 1.0;
  for (int c = 0; c < out.dimensions; ++c)
    measure *= std::max(box.sizes()(c), scale / 256.0);
  const double automatic = std::clamp(
      std::pow(measure * 20.0 / static_cast<double>(o.samples), 1.0 / out.dimensions),
      scale / 256.0, scale / 16.0);
  out.resolution = o.resolution > 0.0 ? o.resolution : automatic;
  // A given cell must fit the cell index and the workspace: every tool point is within
  // |base| + lengthScale of the world origin (and of a plane's origin twice that), so a cell
  // finer than that over 2^20 would overflow the index, and one coarser than the whole span
  // says nothing (and its volume may not be a number).
  const double reach = robot.base.translation().norm() + scale;
  const double finest = 2.0 * reach / static_cast<double>(kCellBias - 1), coarsest = 4.0 * reach;
  if (o.resolution > 0.0 && o.resolution < finest)
    throw std::invalid_argument("workspace: the resolution " + show(o.resolution) +
                                " m is finer than the cell index allows for this robot (at "
                                "least " + show(finest) + " m)");
  if (o.resolution > coarsest)
    throw std::invalid_argument("workspace: the resolution " + show(o.resolution) +
                                " m is coarser than the whole workspace (at most " +
                                show(coarsest) + " m)");
}

/// The joint-space samples: `replicas` scrambled Sobol sequences (or pseudo-random ones) of
/// one seed, in chunks.
class SampleSource {
public:
  SampleSource(const WorkspaceOptions& o, int joints) : m_o(o), m_n(joints) {
    m_shift.resize(static_cast<std::size_t>(o.replicas));
    std::mt19937_64 rng(o.seed);
    for (auto& s : m_shift)
      for (auto& v : s)
        v = rng();
  }
  /// Samples first .. first + count - 1 of replica `replica` as unit-cube coordinates into u.
  void fill(int replica, long first, long count, std::vector<double>& u) const {
    u.resize(static_cast<std::size_t>(count * m_n));
    if (m_o.sequence == SampleSequence::Sobol) {
      boost::random::sobol gen(static_cast<std::size_t>(m_n));
      gen.seed(static_cast<std::uint64_t>(first));
      for (long k = 0; k < count; ++k)
        for (int i = 0; i < m_n; ++i) {
          const std::uint64_t x = gen() ^ m_shift[static_cast<std::size_t>(replica)][static_cast<std::size_t>(i)];
          u[static_cast<std::size_t>(k * m_n + i)] = static_cast<double>(x >> 11) * 0x1.0p-53;
        }
    } else {
      std::seed_seq seq{m_o.seed, static_cast<std::uint64_t>(replica), static_cast<std::uint64_t>(first)};
      std::mt19937_64 rng(seq);
      for (auto& v : u)
        v = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    }
  }

private:
  const WorkspaceOptions& m_o;
  const int m_n;
  std::vector<std::array<std::uint64_t, kMaxJoints>> m_shift;
};

/// One analysis: sampling in chunks on a worker pool, then the statistics and the cells.
class WorkspaceRun {
public:
  WorkspaceRun(const Robot& robot, const WorkspaceOptions& o, const JointRanges& ranges,
               WorkspaceResult header)
      : m_robot(robot), m_o(o), m_ranges(ranges), m_n(robot.dof()), m_source(o, robot.dof()),
        m_header(std::move(header)), m_h(m_header.resolution), m_perReplica(o.samples / o.replicas),
        m_chunks((m_perReplica + kChunk - 1) / kChunk * o.replicas),
        m_total(m_perReplica * o.replicas) {}

  /// Stage 2: the characteristic length for mixed rows: the given one, or the best over 256
  /// samples (1 when the rows do not mix).
  void chooseCharacteristicLength() {
    const bool mixed = m_o.indices && needsCharacteristicLength(m_o.rows);
    m_header.characteristicLength = 1.0;
    if (!mixed) return;
    if (m_o.characteristicLength > 0.0) {
      m_header.characteristicLength = m_o.characteristicLength;
      return;
    }
    std::vector<double> u;
    m_source.fill(0, 0, 256, u);
    std::vector<Eigen::VectorXd> qs;
    for (long k = 0; k < 256; ++k)
      qs.push_back(configuration(u, k));
    IndexData data;
    m_header.characteristicLength = optimalCharacteristicLength(m_robot, data, qs, m_o.rows);
  }

  /// Stages 3 and 4: samples every chunk (in rounds with a snapshot after each when asked),
  /// and combines them.
  WorkspaceResult run(const std::function<void(long, long)>& progress, const StopPause* control,
                      const std::function<void(const WorkspaceResult&)>& snapshot) {
    m_indexOptions = {m_o.rows, m_header.characteristicLength};
    m_values.assign(static_cast<std::size_t>(m_total * kWorkspaceQuantities), 0.0f);
    m_keys.assign(static_cast<std::size_t>(m_total), -1);
    m_points.assign(m_o.keepCloud ? static_cast<std::size_t>(m_total * 3) : 0u, 0.0f);
    m_sums.assign(static_cast<std::size_t>(m_chunks), {});
    WorkerPool pool(m_o.threads);
    m_data.assign(static_cast<std::size_t>(pool.size()), {});
    m_unit.assign(static_cast<std::size_t>(pool.size()), {});
    ProgressThrottle report(progress, m_total);
    const auto sample = [&](int worker, int item) { sampleItem(worker, item, report); };
    if (!snapshot) {
      pool.run(static_cast<int>(m_chunks), sample, control);
      return combine();
    }
    // In rounds: the first about 1/64 of the chunks, doubling up to an eighth, then eighths.
    long begin = 0;
    while (begin < m_chunks) {
      const long step = std::max({std::min(begin, (m_chunks + 7) / 8), m_chunks / 64,
                                  static_cast<long>(pool.size()), 1L});
      const long end = std::min(m_chunks, begin + step);
      const bool finished = pool.run(
          static_cast<int>(end - begin),
          [&](int worker, int item) { sample(worker, static_cast<int>(begin) + item); }, control);
      begin = end;
      if (!finished || begin == m_chunks) break;
      snapshot(combine());
    }
    return combine();
  }

private:
  /// Sample k of unit-cube coordinates u as joint values within the ranges.
  JointVector configuration(const std::vector<double>& u, long k) const {
    JointVector q(m_n);
    for (int i = 0; i < m_n; ++i)
      q(i) = m_ranges.lo[static_cast<std::size_t>(i)] +
             u[static_cast<std::size_t>(k * m_n + i)] * m_ranges.span[static_cast<std::size_t>(i)];
    return q;
  }

  /// The cell of tool point p (in the plane's coordinates for a planar arm).
  std::int64_t cellAt(const Eigen::Vector3d& p) const {
    if (m_header.dimensions == 2) {
      const Eigen::Vector3d r = p - m_header.planeOrigin;
      return cellKey(static_cast<std::int64_t>(std::floor(m_header.planeAxes[0].dot(r) / m_h)),
                     static_cast<std::int64_t>(std::floor(m_header.planeAxes[1].dot(r) / m_h)), 0);
    }
    return cellKey(static_cast<std::int64_t>(std::floor(p.x() / m_h)),
                   static_cast<std::int64_t>(std::floor(p.y() / m_h)),
                   static_cast<std::int64_t>(std::floor(p.z() / m_h)));
  }

  /// Stage 3: one work item, a chunk of one replica. Items run chunk-major (item = chunk *
  /// replicas + replica): every prefix of the items holds about as many samples of each
  /// replica, so a snapshot's intervals mean something.
  void sampleItem(int worker, int item, ProgressThrottle& report) {
    const int replica = static_cast<int>(item % m_o.replicas);
    const long chunk = item / m_o.replicas;
    const long first = chunk * kChunk, count = std::min(kChunk, m_perReplica - first);
    std::vector<double>& u = m_unit[static_cast<std::size_t>(worker)];
    m_source.fill(replica, first, count, u);
    IndexData& d = m_data[static_cast<std::size_t>(worker)];
    ChunkSums& s = m_sums[static_cast<std::size_t>(item)];
    for (long k = 0; k < count; ++k) {
      const JointVector q = configuration(u, k);
      IndexValues v;
      if (m_o.indices) {
        v = evaluateIndices(m_robot, d, q, m_indexOptions);
      } else {
        forwardKinematics(m_robot, q, d.dyn.kin); // the reachable workspace alone
        v.cn = v.cnFrobenius = v.km = v.fm = v.msv = v.dm = v.di = kNaN;
      }
      const Eigen::Vector3d p = d.dyn.kin.tool.translation();
      const long index = static_cast<long>(replica) * m_perReplica + first + k;
      ++s.evaluated;
      float* row = m_values.data() + index * kWorkspaceQuantities;
      if (m_o.keepCloud)
        for (int c = 0; c < 3; ++c)
          m_points[static_cast<std::size_t>(index * 3 + c)] = static_cast<float>(p(c));
      if (m_o.region && !m_o.region->contains(p)) {
        for (int c = 0; c < kWorkspaceQuantities; ++c)
          row[c] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      ++s.inRegion;
      s.bounds.extend(p);
      std::array<double, kWorkspaceQuantities> x;
      for (std::size_t c = 0; c < x.size(); ++c)
        x[c] = v.value(kWorkspaceCriteria[c]);
      for (int c = 0; c < kWorkspaceQuantities; ++c) {
        row[c] = static_cast<float>(x[static_cast<std::size_t>(c)]);
        if (std::isnan(x[static_cast<std::size_t>(c)])) continue;
        s.sum[static_cast<std::size_t>(c)] += x[static_cast<std::size_t>(c)];
        ++s.count[static_cast<std::size_t>(c)];
      }
      // KM is |det J| for a square task Jacobian, sqrt(det(J J^T)) otherwise.
      if (m_o.indices) {
        s.weight += v.km;
        s.weightedInverseCn += v.km * x[kWorkspaceInverseCn];
      }
      m_keys[static_cast<std::size_t>(index)] = cellAt(p);
    }
    s.done = true;
    report.add(count);
  }

  /// Stage 4: the result of the chunks sampled so far, combined in a fixed order (it does not
  /// depend on which thread did what); chunks not sampled (stopped, or beyond a snapshot) are
  /// left out.
  WorkspaceResult combine() const {
    WorkspaceResult res = m_header;
    statistics(res);
    cells(res);
    if (m_o.keepCloud) cloud(res);
    return res;
  }

  /// The quantities' means with their intervals over the replicas, their observed range and
  /// percentiles, and the two GCIs.
  void statistics(WorkspaceResult& res) const {
    const std::size_t replicas = static_cast<std::size_t>(m_o.replicas);
    std::vector<std::array<double, kWorkspaceQuantities>> replicaSum(replicas);
    std::vector<std::array<long, kWorkspaceQuantities>> replicaCount(replicas);
    std::vector<double> replicaWeight(replicas), replicaWeighted(replicas);
    std::vector<long> replicaInRegion(replicas);
    for (long c = 0; c < m_chunks; ++c) {
      const ChunkSums& s = m_sums[static_cast<std::size_t>(c)];
      if (!s.done) {
        res.complete = false;
        continue;
      }
      const std::size_t r = static_cast<std::size_t>(c % m_o.replicas);
      for (int k = 0; k < kWorkspaceQuantities; ++k) {
        replicaSum[r][static_cast<std::size_t>(k)] += s.sum[static_cast<std::size_t>(k)];
        replicaCount[r][static_cast<std::size_t>(k)] += s.count[static_cast<std::size_t>(k)];
      }
      replicaWeight[r] += s.weight;
      replicaWeighted[r] += s.weightedInverseCn;
      replicaInRegion[r] += s.inRegion;
      res.samples += s.evaluated;
      res.inRegion += s.inRegion;
      if (!s.bounds.isEmpty()) res.bounds.extend(s.bounds);
    }
    std::vector<double> perReplicaValue(replicas);
    for (int k = 0; k < kWorkspaceQuantities; ++k) {
      QuantityStatistics& q = res.quantities[static_cast<std::size_t>(k)];
      for (std::size_t r = 0; r < perReplicaValue.size(); ++r) {
        const long count = replicaCount[r][static_cast<std::size_t>(k)];
        perReplicaValue[r] = count ? replicaSum[r][static_cast<std::size_t>(k)] / static_cast<double>(count) : kNaN;
      }
      q.mean = fromReplicas(perReplicaValue);
      // Observed minimum, maximum and percentiles over every sample where it is defined.
      std::vector<float> all;
      all.reserve(static_cast<std::size_t>(res.inRegion));
      for (long i = 0; i < m_total; ++i) {
        const float v = m_values[static_cast<std::size_t>(i * kWorkspaceQuantities + k)];
        if (!std::isnan(v) && m_keys[static_cast<std::size_t>(i)] >= 0) all.push_back(v);
      }
      q.defined = static_cast<long>(all.size());
      if (all.empty()) continue;
      const auto [mn, mx] = std::minmax_element(all.begin(), all.end());
      q.min = *mn;
      q.max = *mx;
      constexpr std::array<double, 5> at{0.05, 0.25, 0.50, 0.75, 0.95};
      for (std::size_t p = 0; p < at.size(); ++p) {
        const auto nth = all.begin() + static_cast<long>(at[p] * static_cast<double>(all.size() - 1));
        std::nth_element(all.begin(), nth, all.end());
        q.percentiles[p] = *nth;
      }
    }
    for (std::size_t r = 0; r < perReplicaValue.size(); ++r) {
      const long count = replicaCount[r][kWorkspaceInverseCn];
      perReplicaValue[r] = count ? replicaSum[r][kWorkspaceInverseCn] / static_cast<double>(count) : kNaN;
    }
    res.gciJoint = fromReplicas(perReplicaValue);
    for (std::size_t r = 0; r < perReplicaValue.size(); ++r)
      perReplicaValue[r] = replicaWeight[r] > 0.0 ? replicaWeighted[r] / replicaWeight[r] : kNaN;
    res.gciVolume = fromReplicas(perReplicaValue);
    const int taskRows = static_cast<int>(m_o.rows.anyOrientation() ? 3 : 0) + [&] {
      int c = 0;
      for (int i = 0; i < 3; ++i)
        c += m_o.rows.has(static_cast<ComponentMask::Component>(i)) ? 1 : 0;
      return c;
    }();
    res.volumeWeighting = taskRows == m_n ? "|det J| (square task Jacobian)"
                                          : "sqrt(det(J J^T)) = KM (the task Jacobian is not square: "
                                            "a weight, not the volume element)";
  }

  /// The reachable workspace: the occupied cells, those whose neighbours are all occupied, and
  /// the volume between the two.
  void cells(WorkspaceResult& res) const {
    std::vector<std::int64_t> all;
    all.reserve(static_cast<std::size_t>(res.inRegion));
    for (const std::int64_t key : m_keys)
      if (key >= 0) all.push_back(key);
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size();) {
      std::size_t j = i;
      while (j < all.size() && all[j] == all[i])
        ++j;
      res.cells.push_back(all[i]);
      res.singleSampleCells += j - i == 1 ? 1 : 0;
      i = j;
    }
    res.occupiedCells = static_cast<long>(res.cells.size());
    for (const std::int64_t key : res.cells)
      res.interiorCells += allNeighboursIn(res.cells, key, res.dimensions) ? 1 : 0;
    const double cell = res.dimensions == 2 ? m_h * m_h : m_h * m_h * m_h;
    res.volumeUpper = static_cast<double>(res.occupiedCells) * cell;
    res.volumeLower = static_cast<double>(res.interiorCells) * cell;
    res.volume = 0.5 * (res.volumeLower + res.volumeUpper);
  }

  /// The sampled points in the region with their quantities.
  void cloud(WorkspaceResult& res) const {
    for (long i = 0; i < m_total; ++i) {
      if (m_keys[static_cast<std::size_t>(i)] < 0) continue;
      for (int c = 0; c < 3; ++c)
        res.cloud.xyz.push_back(m_points[static_cast<std::size_t>(i * 3 + c)]);
      for (int k = 0; k < kWorkspaceQuantities; ++k)
        res.cloud.values.push_back(m_values[static_cast<std::size_t>(i * kWorkspaceQuantities + k)]);
    }
  }

  const Robot& m_robot;
  const WorkspaceOptions& m_o;
  const JointRanges m_ranges;
  const int m_n;
  const SampleSource m_source;
  WorkspaceResult m_header; ///< what every result starts from: shape, cell, L
  const double m_h;         ///< the cell size
  const long m_perReplica, m_chunks, m_total;
  IndexOptions m_indexOptions;
  // Per-sample storage, by sample index: the quantities (NaN when undefined or outside the
  // region), the cell key (-1 outside), the point; per item, its sums.
  std::vector<float> m_values;
  std::vector<std::int64_t> m_keys;
  std::vector<float> m_points;
  std::vector<ChunkSums> m_sums;
  std::vector<IndexData> m_data;          ///< per worker
  std::vector<std::vector<double>> m_unit; ///< per worker: its chunk's unit-cube samples
};

} // namespace

WorkspaceResult analyzeWorkspace(const Robot& robot, const WorkspaceOptions& o,
                                 const std::function<void(long, long)>& progress,
                                 const StopPause* control,
                                 const std::function<void(const WorkspaceResult&)>& snapshot) {
  // In stages: the request's checks and joint ranges; the workspace's shape and cell; the
  // characteristic length; the sampling in chunks; the statistics, cells and cloud.
  const JointRanges ranges = checkRequest(robot, o);
  WorkspaceResult header;
  header.replicas = o.replicas;
  header.rows = o.rows;
  findShape(robot, o, ranges, std::max(lengthScale(robot), 1e-9), header);
  WorkspaceRun run(robot, o, ranges, std::move(header));
  run.chooseCharacteristicLength();
  return run.run(progress, control, snapshot);
}

std::vector<Eigen::Vector3d> planarOrientations(int count) {
  if (count < 1) throw std::invalid_argument("planarOrientations: at least one orientation");
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < count; ++k)
    out.emplace_back(0.0, 0.0, -pi + 2.0 * pi * k / count);
  return out;
}

std::vector<Eigen::Vector3d> coneOrientations(const Eigen::Vector3d& axis, double angle, int count) {
  if (!(axis.norm() > 0.0) || !(angle >= 0.0) || angle > pi || count < 0)
    throw std::invalid_argument("coneOrientations: a nonzero axis, a half-angle in [0, pi] and a "
                                "count of rim directions >= 0");
  const Eigen::Vector3d a = axis.normalized();
  Eigen::Vector3d u = a.cross(Eigen::Vector3d::UnitX());
  if (u.norm() < 0.5) u = a.cross(Eigen::Vector3d::UnitY());
  u.normalize();
  const Eigen::Vector3d v = a.cross(u);
  std::vector<Eigen::Vector3d> out;
  const auto add = [&](const Eigen::Vector3d& d) {
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
    out.push_back(rpyFromRotation(turn.toRotationMatrix()));
  };
  add(a);
  for (int k = 0; k < count; ++k) {
    const double phi = 2.0 * pi * k / count;
    add(std::cos(angle) * a + std::sin(angle) * (std::cos(phi) * u + std::sin(phi) * v));
  }
  return out;
}

Eigen::Vector3d workspaceCellCentre(const WorkspaceResult& r, std::int64_t key) {
  const auto [i, j, k] = cellOf(key);
  const double h = r.resolution;
  if (r.dimensions == 2)
    return r.planeOrigin + (static_cast<double>(i) + 0.5) * h * r.planeAxes[0] +
           (static_cast<double>(j) + 0.5) * h * r.planeAxes[1];
  return {(static_cast<double>(i) + 0.5) * h, (static_cast<double>(j) + 0.5) * h,
          (static_cast<double>(k) + 0.5) * h};
}

DexterityResult dexterousWorkspace(const Robot& robot, const WorkspaceResult& reachable,
                                   const DexterityOptions& o,
                                   const std::function<void(long, long)>& progress,
                                   const StopPause* control) {
  if (o.orientations.empty())
    throw std::invalid_argument("dexterous workspace: no orientations to test");
  if (!o.rows.anyPosition())
    throw std::invalid_argument("dexterous workspace: the rows constrain no position");
  if (!(o.tolerance > 0.0)) throw std::invalid_argument("dexterous workspace: tolerance must be positive");
  const double scale = std::max(lengthScale(robot), 1e-9);
  const long cells = static_cast<long>(reachable.cells.size());
  constexpr long kCells = 16; // cells per work item
  const long items = (cells + kCells - 1) / kCells;
  std::vector<unsigned char> dexterous(static_cast<std::size_t>(cells), 0);
  std::vector<unsigned char> tested(static_cast<std::size_t>(cells), 0);
  IkOptions ik;
  ik.restarts = o.restarts;
  ik.numericAfterClosedForm = false; // a closed form without a solution is the answer
  WorkerPool pool(o.threads);
  std::vector<IkSolver> solvers(static_cast<std::size_t>(pool.size()), IkSolver(ik));
  std::atomic<long> closed{0}, numeric{0};
  ProgressThrottle report(progress, cells);
  const bool finished = pool.run(static_cast<int>(items), [&](int worker, int item) {
    IkSolver& solver = solvers[static_cast<std::size_t>(worker)];
    long closedHere = 0, numericHere = 0;
    const long first = item * kCells, last = std::min(cells, first + kCells);
    for (long c = first; c < last; ++c) {
      Waypoint w;
      w.position = workspaceCellCentre(reachable, reachable.cells[static_cast<std::size_t>(c)]);
      w.constrained = o.rows;
      w.tolerance = o.tolerance * scale;
      w.orientationTolerance = o.tolerance;
      JointVector previous;
      bool all = true;
      for (const Eigen::Vector3d& rpy : o.orientations) {
        w.rpy = rpy;
        const IkResult& r = previous.size() == robot.dof()
                                ? solver.solve(robot, w, std::span<const JointVector>(&previous, 1))
                                : solver.solve(robot, w, {});
        (r.closedFormApplies ? closedHere : numericHere) += 1;
        if (r.status != IkStatus::Converged) {
          all = false;
          break;
        }
        previous = r.best.q;
      }
      dexterous[static_cast<std::size_t>(c)] = all ? 1 : 0;
      tested[static_cast<std::size_t>(c)] = 1;
    }
    closed += closedHere;
    numeric += numericHere;
    report.add(last - first);
  }, control);

  DexterityResult out;
  out.complete = finished;
  out.closedFormSolves = closed;
  out.numericSolves = numeric;
  for (long c = 0; c < cells; ++c) {
    out.testedCells += tested[static_cast<std::size_t>(c)];
    if (dexterous[static_cast<std::size_t>(c)])
      out.cells.push_back(reachable.cells[static_cast<std::size_t>(c)]); // sorted, as the input
  }
  out.dexterousCells = static_cast<long>(out.cells.size());
  const int faces = reachable.dimensions == 2 ? 4 : 6;
  for (long c = 0; c < cells; ++c) {
    if (!tested[static_cast<std::size_t>(c)]) continue;
    const std::int64_t key = reachable.cells[static_cast<std::size_t>(c)];
    if (dexterous[static_cast<std::size_t>(c)]) {
      out.erodedCells += allNeighboursIn(out.cells, key, reachable.dimensions) ? 1 : 0;
      ++out.dilatedCells;
      continue;
    }
    const auto n = faceNeighbours(key);
    bool next = false;
    for (int f = 0; f < faces && !next; ++f)
      next = std::binary_search(out.cells.begin(), out.cells.end(), n[static_cast<std::size_t>(f)]);
    out.dilatedCells += next ? 1 : 0;
  }
  const double h = reachable.resolution;
  const double cell = reachable.dimensions == 2 ? h * h : h * h * h;
  out.volume = static_cast<double>(out.dexterousCells) * cell;
  out.volumeLower = static_cast<double>(out.erodedCells) * cell;
  out.volumeUpper = static_cast<double>(out.dilatedCells) * cell;
  return out;
}

} // namespace ms
