#include "trajectory/trajectory.hpp"

#include "analysis/task_analysis.hpp"
#include "dynamics/dynamics.hpp"
#include "model/validation.hpp"
#include "search/run_control.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>

namespace ms {
namespace {

using std::numbers::pi;
constexpr long kMaxSamples = 1'000'000;

std::string segmentName(int k) {
  return "segment " + std::to_string(k + 1) + " (waypoints " + std::to_string(k + 1) + " to " +
         std::to_string(k + 2) + ")";
}

/// One piece of a tool path: a straight line, or a circular arc from `start` with centre
/// `centre` in the plane of e1 (from the centre to the start) and e2 (the start's tangent).
struct PathPiece {
  bool arc = false;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), e1 = Eigen::Vector3d::UnitX(),
                  e2 = Eigen::Vector3d::UnitY();
  double radius = 0.0;
  double begin = 0.0, length = 0.0; ///< its span of the path's length [m]

  Eigen::Vector3d position(double l) const {
    if (!arc) return start + l * direction;
    const double phi = l / radius;
    return centre + radius * (std::cos(phi) * e1 + std::sin(phi) * e2);
  }
  Eigen::Vector3d tangent(double l) const {
    if (!arc) return direction;
    const double phi = l / radius;
    return -std::sin(phi) * e1 + std::cos(phi) * e2;
  }
};

/// Where the tool is on a LIN or CIRC segment, or on a chain of LIN segments joined by blends,
/// as a function of the travelled distance s: pieces along the length, and the orientation
/// turning from key to key (slerp) in proportion to s between them.
struct SegmentGeometry {
  std::vector<PathPiece> pieces;
  double length = 0.0; ///< of the position's path [m]
  bool orientation = false;
  std::vector<double> keyS{0.0};                               ///< where each key orientation is
  std::vector<Eigen::Matrix3d> keyR{Eigen::Matrix3d::Identity()};
  std::vector<Eigen::Vector3d> axis;                           ///< of each turn between two keys
  std::vector<double> angle;
  double distance = 0.0; ///< the profile's distance: the length, or the angle without one

  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();

  /// The first piece that ends beyond l (the pieces end in increasing order: a binary search,
  /// as a chain of thousands of blended segments needs).
  const PathPiece* pieceAt(double l) const {
    if (pieces.empty()) return nullptr;
    const auto it = std::upper_bound(pieces.begin(), pieces.end(), l,
                                     [](double v, const PathPiece& p) { return v < p.begin + p.length; });
    return it == pieces.end() ? &pieces.back() : &*it;
  }
  /// The travelled length of the position at profile distance s.
  double along(double s) const { return length > 1e-12 ? s : 0.0; }
  Eigen::Vector3d position(double s) const {
    const double l = along(s);
    const PathPiece* p = pieceAt(l);
    return p ? p->position(std::clamp(l - p->begin, 0.0, p->length)) : p0;
  }
  /// Unit tangent of the position's path at s.
  Eigen::Vector3d tangent(double s) const {
    const double l = along(s);
    const PathPiece* p = pieceAt(l);
    return p ? p->tangent(std::clamp(l - p->begin, 0.0, p->length)) : Eigen::Vector3d::Zero();
  }
  /// The turn between keys i and i + 1 that holds s.
  std::size_t turnAt(double s) const {
    // The keys ascend: the count of inner keys at or before s.
    if (keyS.size() < 3) return 0;
    return static_cast<std::size_t>(std::upper_bound(keyS.begin() + 1, keyS.end() - 1, s) -
                                    (keyS.begin() + 1));
  }
  Eigen::Matrix3d rotation(double s) const {
    if (!orientation || angle.empty()) return keyR.front();
    const std::size_t i = turnAt(s);
    const double span = keyS[i + 1] - keyS[i];
    const double f = span > 0.0 ? std::clamp((s - keyS[i]) / span, 0.0, 1.0) : 1.0;
    return keyR[i] * Eigen::AngleAxisd(f * angle[i], axis[i]).toRotationMatrix();
  }
  /// Linear and angular velocity of the tool at speed sd along the profile.
  Eigen::Vector3d linearVelocity(double s, double sd) const {
    return length > 1e-12 ? Eigen::Vector3d(tangent(s) * sd) : Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d angularVelocity(double s, double sd) const {
    if (!orientation || angle.empty()) return Eigen::Vector3d::Zero();
    const std::size_t i = turnAt(s);
    const double span = keyS[i + 1] - keyS[i];
    return span > 0.0 ? Eigen::Vector3d(keyR[i] * axis[i] * (angle[i] * sd / span))
                      : Eigen::Vector3d::Zero();
  }
  /// Sets the key orientations (their rpy; all given) at the distances `at`.
  void setKeys(const std::vector<double>& at, const std::vector<Eigen::Vector3d>& rpy) {
    orientation = true;
    keyS = at;
    keyR.clear();
    axis.clear();
    angle.clear();
    for (const Eigen::Vector3d& r : rpy)
      keyR.push_back(rotationFromRpy(r));
    for (std::size_t i = 0; i + 1 < keyR.size(); ++i) {
      const Eigen::AngleAxisd turn(keyR[i].transpose() * keyR[i + 1]);
      angle.push_back(turn.angle());
      axis.push_back(turn.angle() > 0.0 ? Eigen::Vector3d(turn.axis()) : Eigen::Vector3d::UnitZ());
    }
  }
};

/// The components both waypoints constrain (orientation only when both give one).
ComponentMask commonRows(const Waypoint& a, const Waypoint& b) {
  ComponentMask m = ComponentMask::fromBits(a.constrained.bits() & b.constrained.bits());
  if (!a.rpy || !b.rpy)
    for (auto c : {ComponentMask::Roll, ComponentMask::Pitch, ComponentMask::Yaw})
      m.set(c, false);
  return m;
}

SegmentGeometry geometryOf(const PathSegment& seg, const Waypoint& a, const Waypoint& b, int k) {
  SegmentGeometry g;
  g.p0 = a.position;
  const Eigen::Vector3d chord = b.position - a.position;
  PathPiece piece;
  piece.start = a.position;
  if (seg.kind == SegmentKind::Circ) {
    const Eigen::Vector3d u = seg.via - a.position, w = chord;
    const Eigen::Vector3d n = u.cross(w);
    if (n.norm() <= 1e-9 * std::max(u.norm() * w.norm(), 1e-300))
      throw std::invalid_argument(segmentName(k) +
                                  ": a CIRC's via point must not lie on the line of its ends");
    piece.arc = true;
    piece.centre = a.position + (u.squaredNorm() * w - w.squaredNorm() * u).cross(n) /
                                    (2.0 * n.squaredNorm());
    piece.radius = (a.position - piece.centre).norm();
    piece.e1 = (a.position - piece.centre) / piece.radius;
    piece.e2 = n.normalized().cross(piece.e1);
    const auto angleOf = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d r = p - piece.centre;
      double phi = std::atan2(r.dot(piece.e2), r.dot(piece.e1));
      return phi < 0.0 ? phi + 2.0 * pi : phi;
    };
    double phiVia = angleOf(seg.via), phiEnd = angleOf(b.position);
    if (!(phiVia < phiEnd)) { // the arc through via runs the other way round
      piece.e2 = -piece.e2;
      phiVia = 2.0 * pi - phiVia;
      phiEnd = 2.0 * pi - phiEnd;
    }
    piece.length = piece.radius * phiEnd;
  } else {
    piece.length = chord.norm();
    if (piece.length > 0.0) piece.direction = chord / piece.length;
  }
  g.length = piece.length;
  g.pieces.push_back(piece);
  double angle = 0.0;
  if (a.rpy && b.rpy) {
    angle = Eigen::AngleAxisd(rotationFromRpy(*a.rpy).transpose() * rotationFromRpy(*b.rpy)).angle();
  }
  g.distance = g.length > 1e-12 ? g.length : angle;
  if (a.rpy && b.rpy) g.setKeys({0.0, g.distance}, {*a.rpy, *b.rpy});
  return g;
}

/// A chain of LIN segments from waypoint `first` to `last` whose inner waypoints are blended:
/// at each, the lines are joined by the circular arc tangent to both at the tangent length
/// min(blend, half of either line). The orientation's keys are the first waypoint, each arc's
/// middle and the last waypoint. `ends[j]` is where the sample at distance s leaves segment
/// first + j: the middle of the arc at its end waypoint.
SegmentGeometry blendedChain(const Task& task, std::size_t first, std::size_t last,
                             std::vector<double>& ends) {
  SegmentGeometry g;
  const auto& w = task.waypoints;
  const auto& seg = task.path->segments;
  g.p0 = w[first].position;
  Eigen::Vector3d cursor = w[first].position;
  double l = 0.0;
  std::vector<double> keys{0.0};
  bool orientation = w[first].rpy.has_value();
  ends.clear();
  const auto line = [&](const Eigen::Vector3d& to) {
    PathPiece p;
    p.start = cursor;
    p.begin = l;
    p.length = (to - cursor).norm();
    if (p.length > 0.0) p.direction = (to - cursor) / p.length;
    g.pieces.push_back(p);
    l += p.length;
    cursor = to;
  };
  for (std::size_t j = first + 1; j < last; ++j) {
    orientation = orientation && w[j].rpy.has_value();
    const Eigen::Vector3d in = w[j].position - w[j - 1].position, out = w[j + 1].position - w[j].position;
    const Eigen::Vector3d uin = in.normalized(), uout = out.normalized();
    const double turn = std::acos(std::clamp(uin.dot(uout), -1.0, 1.0));
    const double t = std::min({seg[j - 1].blend, 0.5 * in.norm(), 0.5 * out.norm()});
    if (!(turn > 1e-9) || turn > pi - 1e-9 || !(t > 0.0)) { // straight on (or back): no arc
      line(w[j].position);
      ends.push_back(l);
      keys.push_back(l);
      continue;
    }
    const Eigen::Vector3d A = w[j].position - t * uin;
    line(A);
    PathPiece arc;
    arc.arc = true;
    arc.start = A;
    arc.begin = l;
    arc.radius = t / std::tan(0.5 * turn);
    const Eigen::Vector3d normal = (uout - uout.dot(uin) * uin).normalized();
    arc.centre = A + arc.radius * normal;
    arc.e1 = -normal;
    arc.e2 = uin;
    arc.length = arc.radius * turn;
    g.pieces.push_back(arc);
    ends.push_back(l + 0.5 * arc.length);
    keys.push_back(l + 0.5 * arc.length);
    l += arc.length;
    cursor = w[j].position + t * uout;
  }
  line(w[last].position);
  ends.push_back(l);
  keys.push_back(l);
  g.length = l;
  g.distance = l;
  if (orientation && w[last].rpy) {
    std::vector<Eigen::Vector3d> rpy;
    for (std::size_t j = first; j <= last; ++j)
      rpy.push_back(*w[j].rpy);
    g.setKeys(keys, rpy);
  }
  return g;
}

/// How many samples a profile of duration T takes at time step dt (0, dt, 2 dt, ..., T), as a
/// double: it may be beyond any integer (T infinite, or T / dt beyond 2^63).
double sampleCount(double T, double dt) {
  if (!(T > 0.0)) return 1.0;
  return std::ceil(T / dt - 1e-9) + 1.0;
}

/// The sample times of a profile of duration T: 0, dt, 2 dt, ..., T (sampleCount() of them,
/// which the caller has checked).
std::vector<double> sampleTimes(double T, double dt) {
  std::vector<double> t{0.0};
  if (!(T > 0.0)) return t;
  const long steps = static_cast<long>(std::ceil(T / dt - 1e-9));
  for (long i = 1; i < steps; ++i)
    t.push_back(static_cast<double>(i) * dt);
  t.push_back(T);
  return t;
}

/// Shifts revolute joint values by whole turns towards `previous`, where the limits allow it:
/// the IK may return an angle wrapped into [-pi, pi) on the far side of the cut.
void unwrapTowards(const Robot& robot, const JointVector& previous, JointVector& q) {
  for (int j = 0; j < robot.dof(); ++j) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    if (!joint.isRevolute()) continue;
    const double turns = std::round((previous(j) - q(j)) / (2.0 * pi));
    const double shifted = q(j) + 2.0 * pi * turns;
    if (turns != 0.0 && shifted >= joint.lower && shifted <= joint.upper) q(j) = shifted;
  }
}

/// Collects events; a condition that holds at consecutive samples is one event, its span
/// growing.
class EventLog {
public:
  explicit EventLog(std::vector<PathEvent>& events) : m_events(events) {}
  void add(PathEvent::Kind kind, int joint, long sample, const TrajectorySample& s,
           double value, double limit, const std::string& message) {
    const auto key = std::make_pair(static_cast<int>(kind), joint);
    const auto open = m_open.find(key);
    if (open != m_open.end() && open->second.lastSample == sample - 1) {
      PathEvent& e = m_events[open->second.event];
      e.endTime = s.time;
      e.value = std::max(e.value, value);
      open->second.lastSample = sample;
      return;
    }
    PathEvent e;
    e.kind = kind;
    e.time = e.endTime = s.time;
    e.segment = s.segment;
    e.joint = joint;
    e.position = s.target;
    e.value = value;
    e.limit = limit;
    e.message = message;
    m_events.push_back(e);
    m_open[key] = {m_events.size() - 1, sample};
  }
  /// An event of one instant (not merged with others).
  void instant(PathEvent e) { m_events.push_back(std::move(e)); }

private:
  struct Open {
    std::size_t event;
    long lastSample;
  };
  std::vector<PathEvent>& m_events;
  std::map<std::pair<int, int>, Open> m_open;
};

std::string jointLabel(const Robot& robot, int j) {
  const std::string& name = robot.joints[static_cast<std::size_t>(j)].name;
  return "joint " + std::to_string(j + 1) + (name.empty() ? "" : " ('" + name + "')");
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

} // namespace

std::string_view segmentKindName(SegmentKind kind) {
  switch (kind) {
  case SegmentKind::Ptp: return "ptp";
  case SegmentKind::Circ: return "circ";
  default: return "lin";
  }
}

std::optional<SegmentKind> segmentKindFromName(std::string_view name) {
  if (name == "ptp") return SegmentKind::Ptp;
  if (name == "lin") return SegmentKind::Lin;
  if (name == "circ") return SegmentKind::Circ;
  return std::nullopt;
}

std::string_view pathEventName(PathEvent::Kind kind) {
  switch (kind) {
  case PathEvent::Kind::Unreachable: return "unreachable";
  case PathEvent::Kind::JointLimit: return "joint limit";
  case PathEvent::Kind::BranchJump: return "branch jump";
  case PathEvent::Kind::Singularity: return "singularity";
  case PathEvent::Kind::VelocityLimit: return "velocity limit";
  case PathEvent::Kind::EffortLimit: return "effort limit";
  }
  return "?";
}

Robot withPayload(const Robot& robot, const Payload& payload) {
  Robot out = robot;
  if (payload.mass <= 0.0 || out.links.empty()) return out;
  Link& last = out.links.back();
  // The payload in the last DH frame {S_n}: the tool frame is robot.tool from it.
  const Eigen::Vector3d c2 = robot.tool * payload.com;
  const Eigen::Matrix3d I2 = robot.tool.linear() * payload.inertia * robot.tool.linear().transpose();
  const double m1 = last.mass, m2 = payload.mass, m = m1 + m2;
  const Eigen::Vector3d c = (m1 * last.com + m2 * c2) / m;
  const auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  last.inertia = last.inertia + shift(m1, last.com - c) + I2 + shift(m2, c2 - c);
  last.com = c;
  last.mass = m;
  return out;
}

JointVector torquesWithPayload(const Robot& robot, DynamicsData& data, const Payload& payload,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd) {
  JointVector tau = rnea(robot, data, q, qd, qdd);
  if (payload.mass <= 0.0 || robot.dof() == 0) return tau;
  // The payload rides on the last link: its motion is the link's (v, a about the world origin,
  // a including gravity as the base's upward acceleration).
  const int n = robot.dof();
  const Eigen::Isometry3d& toolPose = data.kin.tool;
  const Eigen::Vector3d c = toolPose * payload.com;
  const Eigen::Matrix3d Ic = toolPose.linear() * payload.inertia * toolPose.linear().transpose();
  const spatial::Inertia I = spatial::Inertia::fromBody(payload.mass, c, Ic);
  const spatial::Vector6d& v = data.v[static_cast<std::size_t>(n - 1)];
  const spatial::Vector6d& a = data.a[static_cast<std::size_t>(n - 1)];
  const spatial::Vector6d f = I * a + spatial::crossForce(v, I * v); // [n_O; f] on the payload
  // As the wrench the tool exerts on its environment: [f; n about the tool point].
  Vector6d wrench;
  wrench.head<3>() = f.tail<3>();
  wrench.tail<3>() = f.head<3>() - toolPose.translation().cross(f.tail<3>());
  return rnea(robot, data, q, qd, qdd, &wrench);
}

PathComparison comparePaths(std::vector<const TrajectoryResult*> results) {
  PathComparison c;
  c.results = std::move(results);
  const std::size_t n = c.results.size();
  const auto usable = [&](std::size_t r) { return c.results[r] && c.results[r]->feasible(); };
  const auto mark = [&](std::vector<bool>& best, Better better, const auto& value) {
    best.assign(n, false);
    double top = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t r = 0; r < n; ++r)
      if (usable(r) && (std::isnan(top) || isBetter(better, value(r), top))) top = value(r);
    if (std::isnan(top)) return;
    for (std::size_t r = 0; r < n; ++r)
      best[r] = usable(r) && !isBetter(better, top, value(r)) && !std::isnan(value(r));
  };
  mark(c.bestDuration, Better::Lower, [&](std::size_t r) { return c.results[r]->duration; });
  for (std::size_t k = 0; k < kIndexCount; ++k)
    mark(c.bestMean[k], indexDirection(kAllIndices[k]),
         [&](std::size_t r) { return c.results[r]->indices[k].mean; });
  return c;
}

namespace {

/// Stage 0: what the request must be: a valid robot and task, one segment per pair of
/// waypoints, a positive time step, a start of the robot's size.
void checkRequest(const Robot& robot, const Task& task, const TrajectoryOptions& o) {
  requireValid(robot);
  requireValid(task);
  if (!task.path) throw std::invalid_argument("the task has no path: give its segments");
  const TaskPath& path = *task.path;
  const std::size_t W = task.waypoints.size();
  if (W < 2) throw std::invalid_argument("a path needs at least two waypoints");
  if (path.segments.size() != W - 1)
    throw std::invalid_argument("the path has " + std::to_string(path.segments.size()) +
                                " segments for " + std::to_string(W) +
                                " waypoints; it needs one per pair of consecutive waypoints (" +
                                std::to_string(W - 1) + ")");
  if (!(o.timeStep > 0.0) || !std::isfinite(o.timeStep))
    throw std::invalid_argument("the time step must be positive");
  const int n = robot.dof();
  if (path.start && path.start->size() != n)
    throw std::invalid_argument("the path's start has " + std::to_string(path.start->size()) +
                                " joint values; the robot has " + std::to_string(n) + " joints");
}

/// The part of a path planned at once: segment `first`, or a chain of LIN segments joined by
/// blends (the segments first to last - 1, the waypoints first to last).
struct PlanUnit {
  std::size_t first = 0, last = 0;
  bool chain() const { return last > first + 1; }
};

PlanUnit unitAt(const TaskPath& path, std::size_t k) {
  const std::size_t segments = path.segments.size();
  std::size_t last = k + 1;
  while (last < segments && path.segments[last - 1].kind == SegmentKind::Lin &&
         path.segments[last - 1].blend > 0.0 && path.segments[last].kind == SegmentKind::Lin)
    ++last;
  return {k, last};
}

/// A unit's motion: its tool path (LIN, CIRC, a chain) or joint travel (PTP) and the time law's
/// profile along it, with the IK target's rows and tolerances.
struct UnitMotion {
  SegmentGeometry geometry;
  MotionProfile profile;
  Waypoint target;          ///< rows and tolerances; the position and orientation vary
  std::vector<double> ends; ///< a chain: where each of its segments ends along the path
  JointVector qStart, dq;   ///< PTP: the joints at the start and their travel
  bool endReached = true;   ///< PTP: the IK reaches the end waypoint
};

/// The planning of one path: the stages share the robot, the task, the solvers and the result.
class Planner {
public:
  Planner(const Robot& robot, const Task& task, const TrajectoryOptions& o)
      : m_robot(robot), m_task(task), m_path(*task.path), m_o(o), m_n(robot.dof()),
        m_loaded(withPayload(robot, m_path.payload)),
        m_size(std::max(lengthScale(robot), 1e-9)), m_solver(o.ik),
        m_branchSolver(branchOptions(o.ik)), m_log(m_out.events) {}

  TrajectoryResult run() {
    start();
    const std::size_t W = m_task.waypoints.size();
    for (std::size_t k = 0; k < W - 1;) {
      const PlanUnit unit = unitAt(m_path, k);
      UnitMotion motion = motionOf(unit);
      recordProfiles(unit, motion);
      sample(unit, motion);
      m_t0 += motion.profile.duration;
      k = unit.last;
    }
    m_out.duration = m_t0;
    evaluateSamples();
    std::stable_sort(m_out.events.begin(), m_out.events.end(),
                     [](const PathEvent& a, const PathEvent& b) { return a.time < b.time; });
    return std::move(m_out);
  }

private:
  /// Stage 1: the start branch and the characteristic length (the task analysis', unless
  /// given), and the first waypoint solved from the start.
  void start() {
    AnalysisOptions analysisOptions;
    if (m_o.characteristicLength > 0.0) analysisOptions.characteristicLength = m_o.characteristicLength;
    Task first = m_task;
    first.waypoints.resize(1);
    first.path.reset();
    Eigen::VectorXd start;
    if (m_path.start) {
      start = *m_path.start;
      m_out.characteristicLength = m_o.characteristicLength > 0.0
                                       ? m_o.characteristicLength
                                       : analyzeTask(m_robot, first, analysisOptions).characteristicLength;
    } else {
      const TaskAnalysis a = analyzeTask(m_robot, first, analysisOptions);
      start = a.waypoints.front().q;
      m_out.characteristicLength = a.characteristicLength;
    }
    m_L = m_out.characteristicLength;
    m_q = start;
    const IkResult& r =
        m_solver.solve(m_robot, m_task.waypoints.front(), std::span<const JointVector>(&m_q, 1), 0);
    m_firstReached = r.status == IkStatus::Converged;
    if (m_firstReached) m_q = r.best.q;
  }

  /// Stage 2: path geometry and time law of a unit.
  UnitMotion motionOf(const PlanUnit& unit) {
    const std::size_t k = unit.first, last = unit.last;
    const PathSegment& seg = m_path.segments[k];
    const Waypoint& a = m_task.waypoints[k];
    const Waypoint& b = m_task.waypoints[last];
    const int ki = static_cast<int>(k);
    ComponentMask rows = commonRows(a, m_task.waypoints[k + 1]);
    for (std::size_t j = k + 1; j < last; ++j)
      rows = ComponentMask::fromBits(
          rows.bits() & commonRows(m_task.waypoints[j], m_task.waypoints[j + 1]).bits());
    if (rows.empty())
      throw std::invalid_argument(segmentName(ki) + ": its waypoints constrain no common component");
    if (seg.law.duration < 0.0 || !std::isfinite(seg.law.duration))
      throw std::invalid_argument(segmentName(ki) + ": the duration must not be negative");
    UnitMotion m;
    m.target.constrained = rows;
    m.target.tolerance = a.tolerance;
    m.target.orientationTolerance = a.orientationTolerance;
    for (std::size_t j = k + 1; j <= last; ++j) {
      m.target.tolerance = std::min(m.target.tolerance, m_task.waypoints[j].tolerance);
      m.target.orientationTolerance =
          std::min(m.target.orientationTolerance, m_task.waypoints[j].orientationTolerance);
    }
    m.qStart = m_q;
    m.dq = JointVector::Zero(m_n);
    if (seg.kind == SegmentKind::Ptp) {
      // The end on the branch nearest the start: every solution the closed form or the
      // restarts find, each unwrapped towards the start, the nearest in joint space (a warm
      // start alone can land on another branch, which the next segment then inherits).
      const IkResult& r =
          m_branchSolver.solve(m_robot, b, std::span<const JointVector>(&m.qStart, 1));
      JointVector qEnd = r.best.q;
      m.endReached = r.status == IkStatus::Converged;
      unwrapTowards(m_robot, m.qStart, qEnd);
      double nearest = jointDistance(qEnd - m.qStart);
      for (const IkSolution& solution : r.solutions) {
        JointVector q = solution.q;
        unwrapTowards(m_robot, m.qStart, q);
        const double d = jointDistance(q - m.qStart);
        if (d < nearest) nearest = d, qEnd = q;
      }
      m.dq = qEnd - m.qStart;
      // Normalised to [0, 1]: the tightest of each joint's bounds over its own travel.
      double v = std::numeric_limits<double>::infinity(), acc = v;
      for (int j = 0; j < m_n; ++j) {
        const double travel = std::abs(m.dq(j));
        if (travel <= 0.0) continue;
        const Joint& joint = m_robot.joints[static_cast<std::size_t>(j)];
        v = std::min(v, std::min(seg.law.speed, joint.velocityLimit) / travel);
        acc = std::min(acc, seg.law.acceleration / travel);
      }
      TimeLaw law = seg.law;
      if (std::isfinite(v)) {
        law.speed = v;
        law.acceleration = acc;
        m.profile = MotionProfile::of(law, 1.0);
      }
    } else if (unit.chain()) {
      m.geometry = blendedChain(m_task, k, last, m.ends);
      m.profile = MotionProfile::of(seg.law, m.geometry.distance);
    } else {
      m.geometry = geometryOf(seg, a, b, ki);
      m.profile = MotionProfile::of(seg.law, m.geometry.distance);
    }
    return m;
  }

  /// Every segment of a chain shares its profile; each starts where the path leaves the one
  /// before (the time found by bisection on the profile).
  void recordProfiles(const PlanUnit& unit, const UnitMotion& m) {
    for (std::size_t j = unit.first; j < unit.last; ++j) {
      double entered = m_t0;
      if (j > unit.first) {
        double lo = 0.0, hi = m.profile.duration;
        for (int it = 0; it < 60; ++it)
          (m.profile.position(0.5 * (lo + hi)) < m.ends[j - unit.first - 1] ? lo : hi) = 0.5 * (lo + hi);
        entered = m_t0 + hi;
      }
      m_out.profiles.push_back(m.profile);
      m_out.segmentStart.push_back(entered);
      m_unitStart.push_back(m_t0);
      m_unitOf.push_back(m_units.size());
    }
    m_units.push_back(m.geometry); // once per unit: a chain's is not copied for each segment
  }

  /// Stage 3: IK along the path. The unit's samples (PTP: the joints interpolated; LIN, CIRC:
  /// the IK at every time step, warm started from the sample before) with the reach and
  /// branch-jump events; then, for LIN and CIRC, the joint speeds and accelerations by
  /// differentiating q(t).
  void sample(const PlanUnit& unit, UnitMotion& m) {
    const std::size_t k = unit.first;
    const int ki = static_cast<int>(k);
    const PathSegment& seg = m_path.segments[k];
    // Counted before any is made: a tiny time step or speed (or one that makes the duration
    // infinite) is refused at once, not after filling the memory.
    const double count = sampleCount(m.profile.duration, m_o.timeStep);
    if (!(static_cast<double>(m_out.samples.size()) + count <= static_cast<double>(kMaxSamples)))
      throw std::invalid_argument(
          segmentName(static_cast<int>(k)) + " lasts " + fmt(m.profile.duration) + " s: the path "
          "takes more than " + std::to_string(kMaxSamples) + " samples at a time step of " +
          fmt(m_o.timeStep) + " s; take a larger step, or a faster segment");
    const std::vector<double> times = sampleTimes(m.profile.duration, m_o.timeStep);
    const std::size_t firstSample = m_out.samples.size();
    std::size_t inChain = 0; // a chain: the segment the path is in (the position only advances)
    // Segment k's first sample is segment k-1's last: the segment holds the others.
    for (std::size_t i = k == 0 ? 0 : 1; i < times.size(); ++i) {
      throwIfCancelled(m_o.cancel);
      const double t = times[i];
      TrajectorySample s;
      s.time = m_t0 + t;
      s.segment = ki;
      if (unit.chain()) {
        const double sPos = m.profile.position(t);
        while (inChain + 1 < m.ends.size() && sPos >= m.ends[inChain])
          ++inChain;
        s.segment = static_cast<int>(k + inChain);
      }
      const long index = static_cast<long>(m_out.samples.size());
      if (seg.kind == SegmentKind::Ptp) {
        const double f = m.profile.position(t);
        s.q = m.qStart + f * m.dq;
        s.qd = m.profile.speed(t) * m.dq;
        s.qdd = m.profile.accelerationAt(t) * m.dq;
        forwardKinematics(m_robot, s.q, m_dyn.kin);
        s.target = m_dyn.kin.tool.translation();
        s.reached = i == 0 ? m_firstReached : i + 1 < times.size() || m.endReached;
      } else {
        const double sPos = m.profile.position(t);
        m.target.position = m.geometry.position(sPos);
        if (m.geometry.orientation) m.target.rpy = rpyFromRotation(m.geometry.rotation(sPos));
        s.target = m.target.position;
        const IkResult& r = m_solver.solve(m_robot, m.target, std::span<const JointVector>(&m_q, 1), 0);
        s.q = r.best.q;
        unwrapTowards(m_robot, m_q, s.q);
        s.reached = r.status == IkStatus::Converged;
        if (!s.reached)
          m_log.add(r.status == IkStatus::JointLimit ? PathEvent::Kind::JointLimit
                                                     : PathEvent::Kind::Unreachable,
                    -1, index, s, 0.0, 0.0,
                    r.status == IkStatus::JointLimit
                        ? "the joint limits keep the tool from the path"
                        : "the tool cannot reach the path");
      }
      if (!s.reached && seg.kind == SegmentKind::Ptp)
        m_log.add(PathEvent::Kind::Unreachable, -1, index, s, 0.0, 0.0,
                  i == 0 ? "the IK does not reach the first waypoint"
                         : "the IK does not reach the segment's end waypoint");
      // A joint that moves too far in one step: the IK changed branch.
      if (index > 0) {
        const JointVector& before = m_out.samples.back().q;
        for (int j = 0; j < m_n; ++j) {
          const double limit = m_robot.joints[static_cast<std::size_t>(j)].isRevolute()
                                   ? m_o.maxJointStep
                                   : m_o.maxJointStep * m_size;
          const double step = std::abs(s.q(j) - before(j));
          if (step > limit)
            m_log.add(PathEvent::Kind::BranchJump, j, index, s, step, limit,
                      jointLabel(m_robot, j) + " moves " + fmt(step) + " in one time step: the IK "
                      "changed branch or the path crosses a singularity");
        }
      }
      m_q = s.q;
      m_out.samples.push_back(std::move(s));
    }
    if (seg.kind != SegmentKind::Ptp)
      differentiate(k == 0 ? firstSample : firstSample - 1, m_out.samples.size());
  }

  /// The joint speeds and accelerations of samples [begin, end) by differentiating q(t): at
  /// rest at both ends (qd = 0, qdd one-sided), second-order differences between.
  void differentiate(std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      TrajectorySample& s = m_out.samples[i];
      s.qd = JointVector::Zero(m_n);
      s.qdd = JointVector::Zero(m_n);
      if (end - begin < 2) continue;
      if (i == begin || i + 1 == end) {
        const TrajectorySample& other = m_out.samples[i == begin ? i + 1 : i - 1];
        const double h = std::abs(other.time - s.time);
        s.qdd = 2.0 * (other.q - s.q) / (h * h);
        continue;
      }
      const TrajectorySample& p = m_out.samples[i - 1];
      const TrajectorySample& nx = m_out.samples[i + 1];
      const double h1 = s.time - p.time, h2 = nx.time - s.time;
      s.qd = (-h2 / (h1 * (h1 + h2))) * p.q + ((h2 - h1) / (h1 * h2)) * s.q +
             (h1 / (h2 * (h1 + h2))) * nx.q;
      s.qdd = 2.0 * (h1 * nx.q - (h1 + h2) * s.q + h2 * p.q) / (h1 * h2 * (h1 + h2));
    }
  }

  /// Stage 4: torques, indices, singularities, limits and statistics, sample by sample.
  void evaluateSamples() {
    const int n = m_n;
    TrajectoryResult& out = m_out;
    out.joints.assign(static_cast<std::size_t>(n), {});
    for (int j = 0; j < n; ++j) {
      out.joints[static_cast<std::size_t>(j)].velocityLimit = m_robot.joints[static_cast<std::size_t>(j)].velocityLimit;
      out.joints[static_cast<std::size_t>(j)].effortLimit = m_robot.joints[static_cast<std::size_t>(j)].effortLimit;
    }
    std::vector<double> effortSquared(static_cast<std::size_t>(n), 0.0);
    PerIndex<double> indexSum{}, indexWeight{};
    for (auto& x : out.indices) {
      x.min = std::numeric_limits<double>::infinity();
      x.max = -std::numeric_limits<double>::infinity();
    }
    double previousDet = 0.0, previousTime = 0.0;
    double worstResidual = 0.0, fastest = 0.0;
    const std::size_t N = out.samples.size();
    for (std::size_t i = 0; i < N; ++i) {
      throwIfCancelled(m_o.cancel);
      TrajectorySample& s = out.samples[i];
      const long index = static_cast<long>(i);
      const std::size_t k = static_cast<std::size_t>(s.segment);
      const ComponentMask rows = commonRows(m_task.waypoints[k], m_task.waypoints[k + 1]);
      s.tau = torquesWithPayload(m_robot, m_dyn, m_path.payload, s.q, s.qd, s.qdd);
      s.indices = evaluateIndices(m_loaded, m_indexData, s.q, {rows, m_L});
      // Trapezoidal weights over time for the means and the RMS.
      const double w = 0.5 * ((i + 1 < N ? out.samples[i + 1].time : s.time) -
                              (i > 0 ? out.samples[i - 1].time : s.time));
      for (std::size_t x = 0; x < kIndexCount; ++x) {
        const double v = s.indices.value(kAllIndices[x]);
        if (std::isnan(v)) continue;
        IndexPathStatistics& st = out.indices[x];
        st.min = std::min(st.min, v);
        st.max = std::max(st.max, v);
        ++st.defined;
        if (std::isfinite(v)) {
          indexSum[x] += w * v;
          indexWeight[x] += w;
        }
      }
      const double inverseCn = s.indices.flags.jacobianSingular ? 0.0 : 1.0 / s.indices.cn;
      // A joint-space (PTP) move interpolates the joints directly: a singular pose on the way
      // asks nothing of them, so it is no event (nor at its end waypoint: a LIN or CIRC leaving
      // a singular waypoint is checked from its next sample on).
      const bool cartesian = m_path.segments[k].kind != SegmentKind::Ptp;
      if (cartesian && inverseCn < m_o.singularInverseCn)
        m_log.add(PathEvent::Kind::Singularity, -1, index, s, inverseCn, m_o.singularInverseCn,
                  "1/CN falls to " + fmt(inverseCn) + ": the arm is at a singularity");
      if (m_indexData.Jt.rows() == m_indexData.Jt.cols() && m_indexData.Jt.rows() > 0) {
        const double det = m_indexData.Jt.determinant();
        if (cartesian && i > 0 && det * previousDet < 0.0 &&
            out.samples[i - 1].segment == s.segment && inverseCn >= m_o.singularInverseCn) {
          // det J changes sign between two samples: a crossing, at the linear interpolation.
          PathEvent e;
          e.kind = PathEvent::Kind::Singularity;
          e.time = e.endTime = previousTime + (s.time - previousTime) * previousDet / (previousDet - det);
          e.segment = s.segment;
          e.position = s.target;
          e.limit = m_o.singularInverseCn;
          e.message = "det J changes sign: the path crosses a singularity";
          m_log.instant(e);
        }
        previousDet = det;
      }
      previousTime = s.time;
      // The tool's velocity from the time law against J qd (LIN and CIRC).
      const PathSegment& seg = m_path.segments[k];
      if (seg.kind != SegmentKind::Ptp && i > 0) {
        const SegmentGeometry& g = m_units[m_unitOf[k]];
        const MotionProfile& profile = out.profiles[k];
        const double local = s.time - m_unitStart[k];
        const double sPos = profile.position(local), sd = profile.speed(local);
        const Eigen::Vector3d v = g.linearVelocity(sPos, sd);
        const Eigen::Vector3d wv = g.angularVelocity(sPos, sd);
        const Eigen::Matrix<double, 6, 1> Jqd = m_indexData.J * s.qd;
        double residual = 0.0, norm = 0.0;
        for (int c = 0; c < 3; ++c)
          if (rows.has(static_cast<ComponentMask::Component>(c))) {
            residual += std::pow(Jqd(c) - v(c), 2);
            norm += v(c) * v(c);
          }
        if (rows.has(ComponentMask::Roll) && rows.has(ComponentMask::Pitch) && rows.has(ComponentMask::Yaw)) {
          residual += (Jqd.tail<3>() - wv).squaredNorm();
          norm += wv.squaredNorm();
        }
        worstResidual = std::max(worstResidual, std::sqrt(residual));
        fastest = std::max(fastest, std::sqrt(norm));
      }
      for (int j = 0; j < n; ++j) {
        JointPathStatistics& js = out.joints[static_cast<std::size_t>(j)];
        const double speed = std::abs(s.qd(j)), effort = std::abs(s.tau(j));
        js.peakSpeed = std::max(js.peakSpeed, speed);
        js.peakEffort = std::max(js.peakEffort, effort);
        effortSquared[static_cast<std::size_t>(j)] += w * s.tau(j) * s.tau(j);
        if (speed > js.velocityLimit)
          m_log.add(PathEvent::Kind::VelocityLimit, j, index, s, speed, js.velocityLimit,
                    jointLabel(m_robot, j) + " moves faster than its velocity limit");
        if (effort > js.effortLimit)
          m_log.add(PathEvent::Kind::EffortLimit, j, index, s, effort, js.effortLimit,
                    jointLabel(m_robot, j) + " needs more than its effort limit");
        const auto margin = [](double peak, double limit) {
          return std::isfinite(limit) && limit > 0.0 ? 1.0 - peak / limit : 1.0;
        };
        const double sm = margin(speed, js.velocityLimit), em = margin(effort, js.effortLimit);
        if (sm < out.worstMargin) {
          out.worstMargin = sm, out.worstJoint = j, out.worstTime = s.time, out.worstIsEffort = false;
        }
        if (em < out.worstMargin) {
          out.worstMargin = em, out.worstJoint = j, out.worstTime = s.time, out.worstIsEffort = true;
        }
      }
    }
    for (int j = 0; j < n; ++j) {
      JointPathStatistics& js = out.joints[static_cast<std::size_t>(j)];
      js.rmsEffort = out.duration > 0.0 ? std::sqrt(effortSquared[static_cast<std::size_t>(j)] / out.duration)
                                        : (N ? std::abs(out.samples.front().tau(j)) : 0.0);
      js.speedMargin = std::isfinite(js.velocityLimit) ? 1.0 - js.peakSpeed / js.velocityLimit : 1.0;
      js.effortMargin = std::isfinite(js.effortLimit) ? 1.0 - js.peakEffort / js.effortLimit : 1.0;
    }
    for (std::size_t x = 0; x < kIndexCount; ++x) {
      IndexPathStatistics& st = out.indices[x];
      if (st.defined == 0) {
        st.min = st.max = st.mean = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      st.mean = indexWeight[x] > 0.0 ? indexSum[x] / indexWeight[x] : st.max;
    }
    out.velocityConsistency = fastest > 0.0 ? worstResidual / fastest : 0.0;
  }

  const Robot& m_robot;
  const Task& m_task;
  const TaskPath& m_path;
  const TrajectoryOptions& m_o;
  const int m_n;
  const Robot m_loaded;  ///< the robot carrying the payload, for the dynamic indices
  const double m_size;   ///< the robot's length scale: a prismatic joint's step limit
  IkSolver m_solver;
  IkSolver m_branchSolver; // PTP ends: every branch it finds

  /// The solver options of a PTP end: enumerating, with restarts where there is no closed form
  /// (a general 6R has up to 16 branches).
  static IkOptions branchOptions(IkOptions o) {
    o.enumerate = true;
    o.maxSolutions = std::max(o.maxSolutions, 16);
    o.restarts = std::max(o.restarts, 48);
    return o;
  }

  /// A joint-space distance: radians, and a prismatic joint's metres over the robot's size (as
  /// the branch-jump check counts them).
  double jointDistance(const JointVector& dq) const {
    double sum = 0.0;
    for (int j = 0; j < m_n; ++j) {
      const double v = m_robot.joints[static_cast<std::size_t>(j)].isRevolute() ? dq(j) : dq(j) / m_size;
      sum += v * v;
    }
    return std::sqrt(sum);
  }
  IndexData m_indexData;
  DynamicsData m_dyn;
  TrajectoryResult m_out;
  EventLog m_log;
  double m_L = 0.0;
  JointVector m_q;            ///< the joints at the last sample (the IK's warm start)
  bool m_firstReached = true; ///< the IK reaches the first waypoint
  double m_t0 = 0.0;          ///< when the unit being planned starts
  std::vector<SegmentGeometry> m_units; ///< per unit: its geometry
  std::vector<std::size_t> m_unitOf;    ///< per segment: its unit
  std::vector<double> m_unitStart;      ///< per segment: when its unit starts
};

} // namespace

TrajectoryResult planTrajectory(const Robot& robot, const Task& task, const TrajectoryOptions& o) {
  // In stages (Planner): the start, then per unit (a segment or a blended chain) its geometry
  // and time law, the IK along it with its events, then the dynamics, indices and events of
  // every sample and the statistics.
  checkRequest(robot, task, o);
  return Planner(robot, task, o).run();
}

} // namespace ms
