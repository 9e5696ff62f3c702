#include "ik/ik_solver.hpp"

#include "ik/closed_form_ik.hpp"

#include "kinematics/pose_error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <numbers>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ms {
namespace {

using TaskRowsMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxJoints>;
using Residual = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

/// An upper bound of |p_tool - p_base| over every q within the limits: each DH step moves by
/// hypot(a, d) (d at its largest within the limits for a prismatic joint), then the tool's
/// offset. Infinite with an unbounded prismatic joint.
double reachBound(const Robot& robot) {
  double r = robot.tool.translation().norm();
  for (const Joint& j : robot.joints) {
    double d = std::abs(j.d);
    if (!j.isRevolute())
      d = std::max(std::abs(dhVariable(j, j.lower)), std::abs(dhVariable(j, j.upper)));
    r += std::hypot(j.a, d);
  }
  return r;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI); // in [-pi, pi]
  return a;
}

} // namespace

std::string_view ikStatusName(IkStatus status) {
  switch (status) {
  case IkStatus::Converged: return "converged";
  case IkStatus::Unreachable: return "unreachable";
  case IkStatus::JointLimit: return "joint limit";
  case IkStatus::Singular: return "singular";
  }
  return "?";
}

struct IkSolver::Rows {
  int position = 0;
  std::array<int, 3> positionIndex{};
  enum Orientation { None, Full, Partial } orientation = None;
  int angles = 0;
  std::array<int, 3> angleIndex{};
  double weight = 1.0; ///< on orientation rows
  int count() const { return position + (orientation == Full ? 3 : angles); }
};

struct IkSolver::Attempt {
  JointVector q;
  double cost = std::numeric_limits<double>::infinity();
  double positionError = 0.0, orientationError = 0.0;
  int iterations = 0;
  bool converged = false;
  bool stationary = false;         ///< J^T e ~ 0
  bool stationaryAtLimits = false; ///< ~ 0 once blocked directions are removed
  bool rankDeficient = false;
};

IkSolver::IkSolver(IkOptions options) : m_options(options), m_rng(options.seed) {
  m_result.solutions.reserve(static_cast<std::size_t>(std::max(options.maxSolutions, 8)));
  m_closed.reserve(8);
}

void IkSolver::setOptions(const IkOptions& options) {
  m_options = options;
  m_rng.seed(options.seed);
  m_result.solutions.reserve(static_cast<std::size_t>(std::max(options.maxSolutions, 8)));
}

bool IkSolver::beyondReach(const Robot& robot, const Waypoint& target) {
  const Eigen::Vector3d d = target.position - robot.base.translation();
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
    if (target.constrained.has(static_cast<ComponentMask::Component>(c))) d2 += d(c) * d(c);
  return std::sqrt(d2) > reachBound(robot) * (1.0 + 1e-12) + target.tolerance;
}

const IkFamily& IkSolver::familyOf(const Robot& robot) {
  // Everything detectIkFamily() reads: the convention, base, tool and each joint's geometry.
  std::array<double, 7 * kMaxJoints + 33> key;
  int n = 0;
  key[static_cast<std::size_t>(n++)] = robot.convention == DhConvention::Standard ? 0.0 : 1.0;
  for (const Eigen::Isometry3d* T : {&robot.base, &robot.tool})
    for (int i = 0; i < 16; ++i)
      key[static_cast<std::size_t>(n++)] = T->matrix().data()[i];
  for (const Joint& j : robot.joints)
    for (const double v : {j.isRevolute() ? 0.0 : 1.0, j.theta, j.d, j.a, j.alpha, j.sign, j.offset})
      key[static_cast<std::size_t>(n++)] = v;
  if (n != m_familyKeySize ||
      !std::equal(key.begin(), key.begin() + n, m_familyKey.begin())) {
    m_family = detectIkFamily(robot);
    m_familyKey = key;
    m_familyKeySize = n;
  }
  return m_family;
}

bool IkSolver::solveInClosedForm(const Robot& robot, const Waypoint& target,
                                 std::span<const JointVector> starts, bool& applies) {
  IkResult& r = m_result;
  const IkFamily& family = familyOf(robot);
  applies = closedFormApplies(family, robot, target);
  if (!applies) return false;
  const JointVector none;
  const JointVector& near = !starts.empty() && starts.front().size() == robot.dof()
                                ? starts.front()
                                : none;
  // Every branch when enumerating (up to maxSolutions), else the one nearest the start (the
  // others unchecked).
  const int most = m_options.enumerate ? std::clamp(m_options.maxSolutions, 1, 8) : 1;
  if (solveClosedForm(family, robot, target, near, m_closed, most) == 0) return false;
  for (const ClosedFormSolution& c : m_closed)
    r.solutions.push_back({c.q, c.positionError, c.orientationError, 0, c.singular});
  r.status = IkStatus::Converged;
  r.best = r.solutions.front();
  r.closedForm = true;
  r.closedFormApplies = true;
  r.reached = m_closed.front().tool; // its forward kinematics checked it
  return true;
}

IkSolver::Rows IkSolver::rowsFor(const Waypoint& target) const {
  Rows rows;
  for (int c = 0; c < 3; ++c)
    if (target.constrained.has(static_cast<ComponentMask::Component>(c)))
      rows.positionIndex[rows.position++] = c;
  for (int c = 3; c < 6; ++c)
    if (target.constrained.has(static_cast<ComponentMask::Component>(c)))
      rows.angleIndex[rows.angles++] = c - 3;
  if (rows.angles == 3)
    rows.orientation = Rows::Full;
  else if (rows.angles > 0)
    rows.orientation = Rows::Partial;
  rows.weight = target.tolerance / target.orientationTolerance;
  return rows;
}

double IkSolver::residual(const Robot&, const Waypoint& target, const Rows&,
                          const KinematicsData& kin, Residual& e, int& m, double& posErr,
                          double& oriErr) const {
  const PoseError pe = poseResidual(kin.tool, target, e);
  m = static_cast<int>(e.size());
  posErr = pe.position;
  oriErr = pe.orientation;
  return e.squaredNorm();
}

void IkSolver::taskJacobianRows(const Robot& robot, const Waypoint&, const Rows& rows,
                                const KinematicsData& kin, TaskRowsMatrix& Jt) const {
  (void)robot;
  const int n = static_cast<int>(m_J.cols());
  Jt.resize(rows.count(), n);
  int m = 0;
  for (int k = 0; k < rows.position; ++k)
    Jt.row(m++) = m_J.row(rows.positionIndex[k]);
  if (rows.orientation == Rows::Full) {
    for (int k = 0; k < 3; ++k)
      Jt.row(m++) = rows.weight * m_J.row(3 + k);
  } else if (rows.orientation == Rows::Partial) {
    // Rows of the roll-pitch-yaw Jacobian: E^-1 omega, with cos(pitch) kept away from zero.
    const Eigen::Matrix3d Einv = rpyRateMatrixInverse(rpyFromRotation(kin.tool.linear()), 1e-6);
    for (int k = 0; k < rows.angles; ++k)
      Jt.row(m++) = rows.weight * (Einv.row(rows.angleIndex[k]) * m_J.bottomRows<3>());
  }
}

void IkSolver::clampToLimits(const Robot& robot, JointVector& q) const {
  if (!m_limitsActive) return;
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = std::clamp(q(i), robot.joints[i].lower, robot.joints[i].upper);
}

void IkSolver::normalise(const Robot& robot, JointVector& q) const {
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[i];
    if (!j.isRevolute()) continue;
    const double w = wrapAngle(q(i));
    if (!m_options.respectLimits || (w >= j.lower && w <= j.upper)) q(i) = w;
  }
}

void IkSolver::randomStart(const Robot& robot, JointVector& q) {
  const double reach = std::max(lengthScale(robot), 1.0);
  q.resize(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[i];
    double lo = j.isRevolute() ? -M_PI : -reach, hi = j.isRevolute() ? M_PI : reach;
    if (m_options.respectLimits) {
      if (std::isfinite(j.lower)) lo = std::max(lo, j.lower);
      if (std::isfinite(j.upper)) hi = std::min(hi, j.upper);
      if (lo > hi) lo = hi = std::isfinite(j.lower) ? j.lower : j.upper;
    }
    q(i) = std::uniform_real_distribution<double>(lo, hi)(m_rng);
  }
}

bool IkSolver::sameSolution(const Robot& robot, const JointVector& a, const JointVector& b,
                            double tolerance) {
  for (int i = 0; i < robot.dof(); ++i) {
    double d = a(i) - b(i);
    if (robot.joints[i].isRevolute()) d = wrapAngle(d);
    if (std::abs(d) > tolerance) return false;
  }
  return true;
}

void IkSolver::attempt(const Robot& robot, const Waypoint& target, const Rows& rows, JointVector q,
                       Attempt& out) {
  const int n = robot.dof();
  clampToLimits(robot, q);
  KinematicsData* cur = &m_kin[0];
  KinematicsData* trial = &m_kin[1];
  forwardKinematics(robot, q, *cur);
  Residual e, eTrial;
  int m = 0, mTrial = 0;
  double posErr = 0, oriErr = 0;
  double cost = residual(robot, target, rows, *cur, e, m, posErr, oriErr);
  TaskRowsMatrix Jt;
  JointMatrix A(n, n);
  JointVector g(n), step(n), qTrial(n);
  double lambda = -1.0;
  out = Attempt{};
  // Damped Gauss-Newton steps until the errors are within (tolP, tolO), the iteration budget
  // is spent, or no step reduces the residual any more.
  auto iterate = [&](double tolP, double tolO, int budget) {
    bool reached = posErr <= tolP && oriErr <= tolO;
    for (int it = 0; it < budget && !reached; ++it) {
      geometricJacobian(robot, *cur, m_J);
      taskJacobianRows(robot, target, rows, *cur, Jt);
      A.noalias() = Jt.transpose() * Jt;
      g.noalias() = Jt.transpose() * e;
      // Joints held at a limit that the descent direction pushes against leave the system
      // (an active set), so the free joints take the best step they can on their own.
      for (int i = 0; i < n && m_limitsActive; ++i) {
        const Joint& j = robot.joints[i];
        if ((q(i) <= j.lower && g(i) < 0.0) || (q(i) >= j.upper && g(i) > 0.0)) {
          A.row(i).setZero();
          A.col(i).setZero();
          A(i, i) = 1.0;
          g(i) = 0.0;
        }
      }
      const double scale = std::max(A.diagonal().maxCoeff(), 1e-12);
      if (lambda < 0.0) lambda = m_options.initialDamping * scale;
      bool accepted = false;
      for (int tries = 0; tries < 30 && !accepted; ++tries) {
        JointMatrix H = A;
        H.diagonal().array() += lambda;
        step = H.llt().solve(g);
        qTrial = q + step;
        clampToLimits(robot, qTrial);
        forwardKinematics(robot, qTrial, *trial);
        double pe = 0, oe = 0;
        const double c = residual(robot, target, rows, *trial, eTrial, mTrial, pe, oe);
        if (c < cost) {
          accepted = true;
          std::swap(cur, trial);
          const double moved = (qTrial - q).cwiseAbs().maxCoeff();
          q = qTrial;
          e = eTrial;
          m = mTrial;
          cost = c;
          posErr = pe;
          oriErr = oe;
          lambda = std::max(lambda / 3.0, 1e-12 * scale);
          if (moved < 1e-14) accepted = false; // no progress left
        } else {
          lambda *= 4.0;
        }
      }
      ++out.iterations;
      reached = posErr <= tolP && oriErr <= tolO;
      if (!accepted) break;
    }
    return reached;
  };
  // First without limits: the unconstrained problem converges far more often from a poor start.
  // A solution that fits the limits modulo 2 pi is kept; otherwise the search goes on from its
  // projection onto the limits with the limits enforced.
  m_limitsActive = false;
  bool done = iterate(target.tolerance, target.orientationTolerance, m_options.maxIterations);
  if (m_options.respectLimits) {
    normalise(robot, q);
    bool inside = true;
    for (int i = 0; i < n; ++i)
      inside = inside && q(i) >= robot.joints[i].lower && q(i) <= robot.joints[i].upper;
    m_limitsActive = true;
    if (!inside || !done) {
      clampToLimits(robot, q);
      forwardKinematics(robot, q, *cur);
      cost = residual(robot, target, rows, *cur, e, m, posErr, oriErr);
      lambda = -1.0;
      done = iterate(target.tolerance, target.orientationTolerance, m_options.maxIterations);
    } else {
      forwardKinematics(robot, q, *cur); // q was wrapped: same pose, fresh frames
    }
  }
  // A converged solution is refined far below the tolerance (a few quadratic steps), so that
  // the indices computed at it do not depend on where inside the tolerance the search stopped.
  if (done && m_options.polish)
    iterate(1e-6 * target.tolerance, 1e-6 * target.orientationTolerance, 4);
  out.q = q;
  out.cost = cost;
  out.positionError = posErr;
  out.orientationError = oriErr;
  out.converged = done;
  if (done) return;

  // Why it stopped: stationarity of the residual and rank of the task Jacobian at the end.
  geometricJacobian(robot, *cur, m_J);
  taskJacobianRows(robot, target, rows, *cur, Jt);
  g.noalias() = Jt.transpose() * e;
  JointVector gProjected = g;
  bool blocked = false;
  for (int i = 0; i < n && m_limitsActive; ++i) {
    const Joint& j = robot.joints[i];
    const double room = 1e-9 * (1.0 + std::abs(q(i)));
    if ((q(i) <= j.lower + room && g(i) < 0.0) || (q(i) >= j.upper - room && g(i) > 0.0)) {
      gProjected(i) = 0.0;
      blocked = true;
    }
  }
  const double gScale = Jt.norm() * e.norm() + 1e-300;
  out.stationary = g.norm() <= 1e-6 * gScale;
  out.stationaryAtLimits = blocked && gProjected.norm() <= 1e-6 * gScale;
  Eigen::JacobiSVD<TaskRowsMatrix> svd(Jt, 0);
  const auto& s = svd.singularValues();
  out.rankDeficient = s.size() == 0 || s(s.size() - 1) <= 1e-6 * std::max(s(0), 1e-300);
}

const IkResult& IkSolver::solve(const Robot& robot, const Waypoint& target,
                                std::span<const JointVector> starts, int restarts) {
  IkResult& r = m_result;
  r.solutions.clear();
  r.starts = 0;
  r.iterations = 0;
  r.closedForm = false;
  r.closedFormApplies = false;
  r.beyondReach = false;
  for (std::size_t k = 0; k < starts.size(); ++k)
    if (starts[k].size() != robot.dof())
      throw std::invalid_argument("IkSolver::solve: start " + std::to_string(k) + " has " +
                                  std::to_string(starts[k].size()) + " values; robot '" +
                                  robot.name + "' has " + std::to_string(robot.dof()) + " joints");
  if (restarts < 0) restarts = m_options.restarts;
  // Every branch exactly where the structure allows it; the numeric solver otherwise, and for
  // a target the closed form does not reach (it reports the closest pose and why, and may
  // still reach it within the waypoint's tolerance: a few restarts then).
  bool closedFormApplied = false;
  if (m_options.closedForm && m_options.respectLimits &&
      solveInClosedForm(robot, target, starts, closedFormApplied))
    return r;
  r.closedFormApplies = closedFormApplied;
  if (closedFormApplied && !m_options.numericAfterClosedForm) {
    r.status = IkStatus::Unreachable;
    r.best = {};
    r.reached = Eigen::Isometry3d::Identity();
    return r;
  }
  if (closedFormApplied) restarts = std::min(restarts, kRestartsAfterClosedForm);
  // Farther than the arm reaches: restarts cannot help; the starts give the closest pose.
  r.beyondReach = beyondReach(robot, target);
  if (r.beyondReach) restarts = 0;
  const Rows rows = rowsFor(target);
  Attempt a, best;
  bool haveBest = false;
  const int total = std::max(1, static_cast<int>(starts.size()) + restarts);
  JointVector q;
  for (int k = 0; k < total; ++k) {
    if (k < static_cast<int>(starts.size())) {
      q = starts[k];
    } else {
      randomStart(robot, q);
    }
    attempt(robot, target, rows, q, a);
    ++r.starts;
    r.iterations += a.iterations;
    if (a.converged) {
      normalise(robot, a.q);
      bool known = false;
      for (const IkSolution& s : r.solutions)
        known = known || sameSolution(robot, s.q, a.q, m_options.distinctTolerance);
      if (!known && static_cast<int>(r.solutions.size()) < std::max(m_options.maxSolutions, 1))
        r.solutions.push_back({a.q, a.positionError, a.orientationError, a.iterations, false});
      if (!m_options.enumerate || static_cast<int>(r.solutions.size()) >= m_options.maxSolutions)
        break;
    } else if (!haveBest || a.cost < best.cost) {
      best = a;
      haveBest = true;
    }
  }
  if (!r.solutions.empty()) {
    r.status = IkStatus::Converged;
    r.best = r.solutions.front();
  } else {
    if (best.stationaryAtLimits)
      r.status = IkStatus::JointLimit;
    else if (best.stationary)
      r.status = IkStatus::Unreachable;
    else if (best.rankDeficient)
      r.status = IkStatus::Singular;
    else
      r.status = IkStatus::Unreachable;
    r.best = {best.q, best.positionError, best.orientationError, best.iterations};
  }
  if (r.best.q.size() == robot.dof()) {
    forwardKinematics(robot, r.best.q, m_kin[0]);
    r.reached = m_kin[0].tool;
  }
  return r;
}

} // namespace ms
