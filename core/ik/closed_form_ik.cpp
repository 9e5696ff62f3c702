#include "ik/closed_form_ik.hpp"

#include "ik/ik_solver.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms {
namespace {

using Eigen::Vector3d;
using std::numbers::pi;

constexpr double kParallel = 1e-9;  ///< |w_i x w_j| below this: parallel axes
constexpr double kDistance = 1e-9;  ///< of the robot's size: lines meet, a point is on a line
constexpr double kVerify = 1e-9;    ///< of the robot's size [m] and [rad]: FK check of a solution
/// A cosine within this of +-1 is a double root (the two branches 1e-5 rad apart or closer).
constexpr double kDoubleRoot = 1e-10;

/// A joint motion of one branch: the angle or stroke about the joint's home axis.
struct Motion {
  std::array<double, kMaxJoints> phi{};
  bool singular = false;
};

/// Up to 8 branches, without allocating.
struct Branches {
  std::array<Motion, 8> items;
  int size = 0;
  void push_back(const Motion& m) {
    if (size < static_cast<int>(items.size())) items[static_cast<std::size_t>(size++)] = m;
  }
  const Motion* begin() const { return items.data(); }
  const Motion* end() const { return items.data() + size; }
};

Vector3d rotated(const Vector3d& w, const Vector3d& r, double angle, const Vector3d& x) {
  const Vector3d v = x - r;
  const double c = std::cos(angle), s = std::sin(angle);
  return r + c * v + s * w.cross(v) + (1.0 - c) * w.dot(v) * w; // Rodrigues
}

/// The rigid motion of joint i by phi (rotation about, or translation along, its home axis).
Eigen::Isometry3d jointMotion(const IkFamily& f, const Robot& robot, int i, double phi) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (robot.joints[static_cast<std::size_t>(i)].isRevolute()) {
    m.linear() = Eigen::AngleAxisd(phi, f.axis[i]).toRotationMatrix();
    m.translation() = f.point[i] - m.linear() * f.point[i];
  } else {
    m.translation() = phi * f.axis[i];
  }
  return m;
}

bool parallel(const IkFamily& f, int i, int j) {
  return f.axis[i].cross(f.axis[j]).norm() < kParallel;
}

/// The point where the axes of joints i and j meet, if they do (and are not parallel).
bool meet(const IkFamily& f, int i, int j, Vector3d& at) {
  if (parallel(f, i, j)) return false;
  const Vector3d &wi = f.axis[i], &wj = f.axis[j], d = f.point[j] - f.point[i];
  const double b = wi.dot(wj), den = 1.0 - b * b;
  const double si = (wi.dot(d) - b * wj.dot(d)) / den, sj = (b * wi.dot(d) - wj.dot(d)) / den;
  const Vector3d pi_ = f.point[i] + si * wi, pj = f.point[j] + sj * wj;
  if ((pi_ - pj).norm() > kDistance * f.scale) return false;
  at = 0.5 * (pi_ + pj);
  return true;
}

bool onAxis(const IkFamily& f, int i, const Vector3d& x) {
  return (x - f.point[i]).cross(f.axis[i]).norm() < kDistance * f.scale;
}

/// Subproblem 1: the rotation about (w, r) that takes p to q (q is assumed reachable; the FK
/// check drops a wrong branch). With p on the axis every angle does: `free` is set.
double rotationTaking(const Vector3d& w, const Vector3d& r, const Vector3d& p, const Vector3d& q,
                      double scale, bool& free) {
  const Vector3d u = p - r, v = q - r;
  const Vector3d up = u - w * w.dot(u), vp = v - w * w.dot(v);
  if (up.norm() < kDistance * scale || vp.norm() < kDistance * scale) {
    free = true;
    return 0.0;
  }
  return std::atan2(w.dot(up.cross(vp)), up.dot(vp));
}

/// Solutions of a cos(x) + b sin(x) = c: 0, 1 (a double root, `singular`) or 2.
int cosSinRoots(double a, double b, double c, double tolerance, double out[2], bool& singular) {
  const double r = std::hypot(a, b);
  if (r < tolerance) return 0; // no information, handled by the caller
  double ratio = c / r;
  if (std::abs(ratio) > 1.0 + 1e-12) return 0;
  ratio = std::clamp(ratio, -1.0, 1.0);
  const double base = std::atan2(b, a), half = std::acos(ratio);
  out[0] = base + half;
  if (1.0 - std::abs(ratio) < kDoubleRoot) {
    singular = true;
    return 1;
  }
  out[1] = base - half;
  return 2;
}

/// Subproblem 3: angles about (w, r) that put p at distance delta from q.
int rotationsToDistance(const Vector3d& w, const Vector3d& r, const Vector3d& p, const Vector3d& q,
                        double delta, double scale, double out[2], bool& singular) {
  const Vector3d u = p - r, v = q - r;
  const Vector3d up = u - w * w.dot(u), vp = v - w * w.dot(v);
  const double h = w.dot(p - q);
  const double d2 = delta * delta - h * h;
  const double nu = up.norm(), nv = vp.norm();
  if (nu < kDistance * scale || nv < kDistance * scale) return 0; // not this family's case
  // |up|^2 + |vp|^2 - 2 |up||vp| cos(theta - theta0) = d2
  const double theta0 = std::atan2(w.dot(up.cross(vp)), up.dot(vp));
  double c = (nu * nu + nv * nv - d2) / (2.0 * nu * nv);
  if (std::abs(c) > 1.0 + 1e-9) return 0;
  c = std::clamp(c, -1.0, 1.0);
  const double half = std::acos(c);
  out[0] = theta0 + half;
  if (1.0 - std::abs(c) < kDoubleRoot) {
    singular = true;
    return 1;
  }
  out[1] = theta0 - half;
  return 2;
}

/// Subproblem 2: rotations about two axes meeting at r, e1(t1) e2(t2) p = q. Returns 0, 1
/// (singular) or 2 pairs.
int twoRotations(const Vector3d& w1, const Vector3d& w2, const Vector3d& r, const Vector3d& p,
                 const Vector3d& q, double scale, double t1[2], double t2[2], bool& singular) {
  const Vector3d u = p - r, v = q - r;
  const double a12 = w1.dot(w2), den = a12 * a12 - 1.0;
  const double alpha = (a12 * w2.dot(u) - w1.dot(v)) / den;
  const double beta = (a12 * w1.dot(v) - w2.dot(u)) / den;
  const Vector3d n = w1.cross(w2);
  double g2 = (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * a12) /
              n.squaredNorm();
  const double tiny = 1e-12 * (scale * scale);
  if (g2 < -tiny) return 0;
  const int count = g2 > tiny ? 2 : 1;
  if (count == 1) {
    singular = true;
    g2 = 0.0;
  }
  const double g = std::sqrt(g2);
  for (int k = 0; k < count; ++k) {
    const Vector3d z = alpha * w1 + beta * w2 + (k == 0 ? g : -g) * n + r;
    bool free = false;
    t2[k] = rotationTaking(w2, r, p, z, scale, free);
    t1[k] = rotationTaking(w1, r, z, q, scale, free);
    if (free) singular = true;
  }
  return count;
}

/// The branches of joints 0, 1, 2 that carry the home point p to x (up to 4).
void position(const IkFamily& f, const Robot& robot, const Vector3d& p, const Vector3d& x,
              const std::array<double, 3>& startPhi, Branches& out) {
  const double s = f.scale;
  switch (f.positioning) {
  case PositioningFamily::Elbow: {
    // Joints 2 and 3 move in planes normal to w2: joint 1 must bring x into p's plane.
    const Vector3d &w1 = f.axis[0], &r1 = f.point[0], &w2 = f.axis[1], &r2 = f.point[1];
    const Vector3d v = x - r1, vpar = w1 * w1.dot(v), vperp = v - vpar;
    const double a = w2.dot(vperp), b = w2.dot(w1.cross(vperp));
    const double c = w2.dot(p - r1) - w2.dot(vpar);
    double psi[2];
    bool sing1 = false;
    int n1 = cosSinRoots(a, b, c, kDistance * s, psi, sing1);
    if (std::hypot(a, b) < kDistance * s) { // x on axis 1: joint 1 is free
      if (std::abs(c) > kDistance * s) return;
      psi[0] = -startPhi[0];
      n1 = 1;
      sing1 = true;
    }
    for (int i = 0; i < n1; ++i) {
      const double phi1 = -psi[i];
      const Vector3d xl = rotated(w1, r1, -phi1, x); // x seen before joint 1 turns
      const Vector3d onAxis2 = r2 + w2 * w2.dot(p - r2);
      const Vector3d d = xl - r2;
      const double delta = (d - w2 * w2.dot(d)).norm();
      double phi3[2];
      bool sing3 = false;
      const int n3 = rotationsToDistance(f.axis[2], f.point[2], p, onAxis2, delta, s, phi3, sing3);
      for (int k = 0; k < n3; ++k) {
        const Vector3d p3 = rotated(f.axis[2], f.point[2], phi3[k], p);
        bool free = false;
        const double phi2 = rotationTaking(w2, r2, p3, xl, s, free);
        Motion m;
        m.phi[0] = phi1, m.phi[1] = phi2, m.phi[2] = phi3[k];
        m.singular = sing1 || sing3 || free;
        out.push_back(m);
      }
    }
    break;
  }
  case PositioningFamily::Shoulder: {
    Vector3d centre;
    meet(f, 0, 1, centre);
    const double delta = (x - centre).norm();
    double phi3[2];
    bool sing3 = false;
    int n3 = 0;
    if (robot.joints[2].isRevolute()) {
      n3 = rotationsToDistance(f.axis[2], f.point[2], p, centre, delta, s, phi3, sing3);
    } else {
      // |p + t w3 - c|^2 = delta^2
      const double b = f.axis[2].dot(p - centre);
      const double c0 = (p - centre).squaredNorm() - delta * delta;
      double disc = b * b - c0;
      if (disc < -1e-12 * s * s) return;
      if (disc <= 1e-12 * s * s) {
        disc = 0.0;
        sing3 = true;
      }
      phi3[0] = -b + std::sqrt(disc);
      phi3[1] = -b - std::sqrt(disc);
      n3 = disc > 0.0 ? 2 : 1;
    }
    for (int k = 0; k < n3; ++k) {
      const Vector3d p3 = jointMotion(f, robot, 2, phi3[k]) * p;
      double t1[2], t2[2];
      bool sing = sing3;
      const int n = twoRotations(f.axis[0], f.axis[1], centre, p3, x, s, t1, t2, sing);
      for (int i = 0; i < n; ++i) {
        Motion m;
        m.phi[0] = t1[i], m.phi[1] = t2[i], m.phi[2] = phi3[k];
        m.singular = sing;
        out.push_back(m);
      }
    }
    break;
  }
  case PositioningFamily::Scara: {
    const Vector3d &w1 = f.axis[0], &r1 = f.point[0];
    const double along = w1.dot(f.axis[2]);
    const double t = w1.dot(x - p) / along;
    const Vector3d p3 = p + t * f.axis[2];
    const Vector3d onAxis1 = r1 + w1 * w1.dot(p3 - r1);
    const Vector3d d = x - r1;
    const double delta = (d - w1 * w1.dot(d)).norm();
    double phi2[2];
    bool sing2 = false;
    const int n2 = rotationsToDistance(f.axis[1], f.point[1], p3, onAxis1, delta, s, phi2, sing2);
    for (int k = 0; k < n2; ++k) {
      const Vector3d p2 = rotated(f.axis[1], f.point[1], phi2[k], p3);
      bool free = false;
      const double phi1 = rotationTaking(w1, r1, p2, x, s, free);
      Motion m;
      m.phi[0] = phi1, m.phi[1] = phi2[k], m.phi[2] = t;
      m.singular = sing2 || free;
      out.push_back(m);
    }
    break;
  }
  case PositioningFamily::None: break;
  }
}

/// The wrist joints 3, 4, 5 for a branch of the first three: e4 e5 e6 = G.
void wrist(const IkFamily& f, const Robot& robot, const Eigen::Isometry3d& G, const Motion& arm,
           Branches& out) {
  const double s = f.scale;
  const Vector3d& c = f.wristCentre;
  const Vector3d on6 = c + f.axis[5]; // a point of axis 6: joint 6 does not move it
  double t4[2], t5[2];
  bool sing = arm.singular;
  const int n = twoRotations(f.axis[3], f.axis[4], c, on6, G * on6, s, t4, t5, sing);
  // A point off axis 6 fixes joint 6.
  Vector3d off = f.axis[5].cross(Vector3d::UnitX());
  if (off.norm() < 0.5) off = f.axis[5].cross(Vector3d::UnitY());
  const Vector3d p6 = c + off.normalized();
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d e45 =
        jointMotion(f, robot, 3, t4[i]) * jointMotion(f, robot, 4, t5[i]);
    bool free = false;
    const double t6 = rotationTaking(f.axis[5], c, p6, e45.inverse() * (G * p6), s, free);
    Motion m = arm;
    m.phi[3] = t4[i], m.phi[4] = t5[i], m.phi[5] = t6;
    m.singular = sing || free;
    out.push_back(m);
  }
}

/// q from a branch's motions: revolute values by whole turns into the limits, nearest the
/// start; false when a value cannot be within the limits.
bool jointValues(const IkFamily& f, const Robot& robot, const Motion& m, const JointVector& start,
                 JointVector& q) {
  const int n = robot.dof();
  q.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[static_cast<std::size_t>(i)];
    double v = m.phi[i] / f.sign[i];
    if (j.isRevolute()) {
      const double near = start.size() == n ? start(i) : 0.0;
      v += 2.0 * pi * std::round((near - v) / (2.0 * pi)); // the turn nearest the start
      if (v < j.lower) v += 2.0 * pi * std::ceil((j.lower - v) / (2.0 * pi));
      if (v > j.upper) v -= 2.0 * pi * std::ceil((v - j.upper) / (2.0 * pi));
      if (v < j.lower) return false;
    }
    if (!(v >= j.lower && v <= j.upper) || !std::isfinite(v)) return false;
    q(i) = v;
  }
  return true;
}

} // namespace

std::string IkFamily::description() const {
  std::string arm;
  switch (positioning) {
  case PositioningFamily::Elbow: arm = "elbow arm (axes 2 and 3 parallel)"; break;
  case PositioningFamily::Shoulder: arm = "shoulder arm (axes 1 and 2 meet)"; break;
  case PositioningFamily::Scara: arm = "SCARA-like arm (axes 1 and 2 parallel, a stroke along them)"; break;
  case PositioningFamily::None: return "";
  }
  return sphericalWrist ? arm + " with a spherical wrist" : arm;
}

IkFamily detectIkFamily(const Robot& robot) {
  IkFamily f;
  const int n = robot.dof();
  if (n != 3 && n != 6) return f;
  KinematicsData kin;
  const JointVector zero = JointVector::Zero(n); // a vector, not an expression: no allocation
  forwardKinematics(robot, zero, kin);
  f.home = kin.tool;
  f.scale = 1.0 + robot.tool.translation().norm();
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[static_cast<std::size_t>(i)];
    f.axis[i] = kin.jointAxis[i];
    f.point[i] = kin.jointOrigin[i];
    f.sign[i] = j.sign;
    f.scale += std::abs(j.a) + std::abs(j.d) + (j.isRevolute() ? 0.0 : std::abs(j.offset));
  }
  const auto revolute = [&](int i) { return robot.joints[static_cast<std::size_t>(i)].isRevolute(); };
  Vector3d at;
  if (revolute(0) && revolute(1)) {
    if (revolute(2)) {
      if (parallel(f, 1, 2) && !parallel(f, 0, 1))
        f.positioning = PositioningFamily::Elbow;
      else if (meet(f, 0, 1, at) && !onAxis(f, 2, at))
        f.positioning = PositioningFamily::Shoulder;
    } else if (meet(f, 0, 1, at)) {
      f.positioning = PositioningFamily::Shoulder;
    } else if (parallel(f, 0, 1) && parallel(f, 1, 2)) {
      f.positioning = PositioningFamily::Scara;
    }
  }
  if (n == 6 && f.positioning != PositioningFamily::None && revolute(3) && revolute(4) &&
      revolute(5) && meet(f, 3, 4, at) && onAxis(f, 5, at) && !parallel(f, 4, 5)) {
    f.sphericalWrist = true;
    f.wristCentre = at;
  }
  if (n == 6 && !f.sphericalWrist) f.positioning = PositioningFamily::None;
  return f;
}

bool closedFormApplies(const IkFamily& f, const Robot& robot, const Waypoint& target) {
  if (f.positioning == PositioningFamily::None) return false;
  if (target.constrained == ComponentMask::fullPose())
    return f.sphericalWrist && target.rpy.has_value();
  if (target.constrained != ComponentMask::position()) return false;
  if (robot.dof() == 3) return true;
  // A wrist that does not move the tool point: the point is the wrist centre.
  return f.sphericalWrist && (f.home.translation() - f.wristCentre).norm() < kDistance * f.scale;
}

int solveClosedForm(const IkFamily& f, const Robot& robot, const Waypoint& target,
                    const JointVector& start, std::vector<ClosedFormSolution>& out, int most) {
  out.clear(); // the caller reserves 8: no allocation here
  if (!closedFormApplies(f, robot, target)) return 0;
  const int n = robot.dof();
  const bool pose = target.constrained == ComponentMask::fullPose();
  std::array<double, 3> startPhi{};
  for (int i = 0; i < 3; ++i)
    startPhi[static_cast<std::size_t>(i)] = start.size() == n ? f.sign[i] * start(i) : 0.0;

  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = target.position;
  if (pose) goal.linear() = rotationFromRpy(*target.rpy);
  // The point the first three joints place: the tool point, or the wrist centre.
  const Eigen::Isometry3d homeToGoal = goal * f.home.inverse();
  const Vector3d point = n == 6 ? f.wristCentre : f.home.translation();
  const Vector3d where = pose ? Vector3d(homeToGoal * f.wristCentre) : target.position;

  Branches arms;
  position(f, robot, point, where, startPhi, arms);
  const bool haveStart = start.size() == n;
  const auto distanceTo = [&](const JointVector& v, int joints) {
    double d = 0.0;
    for (int i = 0; i < joints; ++i) {
      const double e = robot.joints[static_cast<std::size_t>(i)].isRevolute()
                           ? std::remainder(v(i) - start(i), 2.0 * pi)
                           : v(i) - start(i);
      d += e * e;
    }
    return d;
  };
  // Insertion sort of at most 8 indices by a key.
  const auto sortBy = [](std::array<int, 8>& order, const std::array<double, 8>& key, int count) {
    for (int i = 1; i < count; ++i)
      for (int j = i; j > 0 && key[static_cast<std::size_t>(order[static_cast<std::size_t>(j)])] <
                                   key[static_cast<std::size_t>(order[static_cast<std::size_t>(j - 1)])];
           --j)
        std::swap(order[static_cast<std::size_t>(j)], order[static_cast<std::size_t>(j - 1)]);
  };

  // The arms nearest the start first: when only the nearest solution is wanted, the wrist of
  // the nearest arm is usually all that is computed.
  std::array<int, 8> armOrder{};
  std::array<double, 8> armDistance{};
  for (int a = 0; a < arms.size; ++a) {
    armOrder[static_cast<std::size_t>(a)] = a;
    if (!haveStart) continue;
    JointVector v(3);
    for (int i = 0; i < 3; ++i)
      v(i) = arms.items[static_cast<std::size_t>(a)].phi[static_cast<std::size_t>(i)] / f.sign[i];
    armDistance[static_cast<std::size_t>(a)] = distanceTo(v, 3);
  }
  sortBy(armOrder, armDistance, arms.size);

  Waypoint exact = target;
  exact.tolerance = kVerify * f.scale;
  exact.orientationTolerance = kVerify;
  KinematicsData kin;
  std::array<JointVector, 8> q;
  std::array<double, 8> distance{};
  std::array<int, 8> order{};
  std::array<bool, 8> singular{};
  for (int a = 0; a < arms.size && static_cast<int>(out.size()) < most; ++a) {
    const Motion& arm = arms.items[static_cast<std::size_t>(armOrder[static_cast<std::size_t>(a)])];
    Branches branches;
    if (!pose) {
      Motion m = arm;
      for (int i = 3; i < n; ++i) // the wrist keeps the start's values
        m.phi[static_cast<std::size_t>(i)] = haveStart ? f.sign[i] * start(i) : 0.0;
      branches.push_back(m);
    } else {
      const Eigen::Isometry3d e123 = jointMotion(f, robot, 0, arm.phi[0]) *
                                     jointMotion(f, robot, 1, arm.phi[1]) *
                                     jointMotion(f, robot, 2, arm.phi[2]);
      wrist(f, robot, e123.inverse() * homeToGoal, arm, branches);
    }
    // Within the limits, nearest the start first, each checked by forward kinematics, distinct.
    int candidates = 0;
    for (const Motion& m : branches) {
      JointVector& v = q[static_cast<std::size_t>(candidates)];
      if (!jointValues(f, robot, m, start, v)) continue;
      distance[static_cast<std::size_t>(candidates)] = haveStart ? distanceTo(v, n) : 0.0;
      order[static_cast<std::size_t>(candidates)] = candidates;
      singular[static_cast<std::size_t>(candidates)] = m.singular;
      ++candidates;
    }
    sortBy(order, distance, candidates);
    for (int k = 0; k < candidates && static_cast<int>(out.size()) < most; ++k) {
      const std::size_t c = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
      const bool seen = std::any_of(out.begin(), out.end(), [&](const ClosedFormSolution& s) {
        return IkSolver::sameSolution(robot, s.q, q[c], 1e-9);
      });
      if (seen) continue;
      forwardKinematics(robot, q[c], kin);
      const PoseError e = poseError(kin.tool, target);
      if (!(e.position <= exact.tolerance && e.orientation <= exact.orientationTolerance)) continue;
      out.push_back({q[c], singular[c], e.position, e.orientation, kin.tool});
    }
  }
  // All of them nearest the start first (each arm's came in its own order).
  if (haveStart)
    for (std::size_t i = 1; i < out.size(); ++i) // insertion sort: no allocation
      for (std::size_t j = i; j > 0 && distanceTo(out[j].q, n) < distanceTo(out[j - 1].q, n); --j)
        std::swap(out[j], out[j - 1]);
  return static_cast<int>(out.size());
}

} // namespace ms
