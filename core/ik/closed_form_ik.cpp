#include "ik/closed_form_ik.hpp"

#include "ik/ik_solver.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/jacobian.hpp"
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
constexpr double kVerify = 1e-10;   ///< of the robot's size [m] and [rad]: FK check of a solution
/// A cosine within this of +-1 is a double root, taken as exactly 0 or pi (within a few
/// rounding errors; the two roots closer than about 4e-8 rad).
constexpr double kDoubleRoot = 1e-15;
/// Within this of +-1 the two roots (closer than about 1.4e-6 rad) are both kept and marked
/// singular: the configuration is next to a singular one.
constexpr double kNearDoubleRoot = 1e-12;
/// A solution whose forward kinematics misses by less than this (of the robot's size, [rad])
/// is refined by Newton steps: a branch next to a singular configuration, whose root the
/// subproblems give only to about the square root of the rounding error.
constexpr double kPolish = 1e-5;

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
  const double base = std::atan2(b, a);
  if (1.0 - std::abs(ratio) < kDoubleRoot) {
    out[0] = base + (ratio > 0.0 ? 0.0 : pi);
    singular = true;
    return 1;
  }
  const double half = std::acos(ratio);
  out[0] = base + half;
  if (1.0 - std::abs(ratio) < kNearDoubleRoot) singular = true;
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
  if (1.0 - std::abs(c) < kDoubleRoot) {
    out[0] = theta0 + (c > 0.0 ? 0.0 : pi);
    singular = true;
    return 1;
  }
  const double half = std::acos(c);
  out[0] = theta0 + half;
  if (1.0 - std::abs(c) < kNearDoubleRoot) singular = true;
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
  // g2 is a difference of squares of the size of |u|^2: its rounding is about 1e-16 |u|^2.
  const double exact = 1e-15 * (scale * scale), near = 1e-12 * (scale * scale);
  if (g2 < -near) return 0;
  if (g2 < near) singular = true; // the two solutions closer than about 1e-6 of the size
  const int count = g2 > exact ? 2 : 1;
  if (count == 1) g2 = 0.0;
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

/// Rotations about the parallel axes i then j (i before j in the chain) that carry u to v, as
/// a planar two-link arm: joint j from the distance to axis i (subproblem 3), then joint i
/// (subproblem 1). Returns 0, 1 (singular: the arm stretched or folded) or 2 pairs.
int planarTwoLink(const IkFamily& f, int i, int j, const Vector3d& u, const Vector3d& v,
                  double ti[2], double tj[2], bool& singular) {
  const Vector3d &wi = f.axis[i], &ri = f.point[i];
  const Vector3d onAxisI = ri + wi * wi.dot(u - ri);
  const Vector3d d = v - ri;
  const double delta = (d - wi * wi.dot(d)).norm();
  const int n = rotationsToDistance(f.axis[j], f.point[j], u, onAxisI, delta, f.scale, tj, singular);
  for (int k = 0; k < n; ++k) {
    const Vector3d uj = rotated(f.axis[j], f.point[j], tj[k], u);
    bool free = false;
    ti[k] = rotationTaking(wi, ri, uj, v, f.scale, free);
    if (free) singular = true; // u carried onto axis i: joint i is free
  }
  return n;
}

/// Joint 0's turns that bring x into the plane, normal to `normal`, in which the home point p
/// moves under the joints after it (parallel axes along `normal`): a cos + b sin = c. With x
/// on axis 0 the joint is free: `free` (the start's value, singular).
int turnsIntoPlane(const IkFamily& f, const Vector3d& normal, const Vector3d& p, const Vector3d& x,
                   double free, double phi[2], bool& singular) {
  const double s = f.scale;
  const Vector3d &w1 = f.axis[0], &r1 = f.point[0];
  const Vector3d v = x - r1, vpar = w1 * w1.dot(v), vperp = v - vpar;
  const double a = normal.dot(vperp), b = normal.dot(w1.cross(vperp));
  const double c = normal.dot(p - r1) - normal.dot(vpar);
  if (std::hypot(a, b) < kDistance * s) { // x on axis 0: joint 0 is free
    if (std::abs(c) > kDistance * s) return 0;
    phi[0] = free;
    singular = true;
    return 1;
  }
  double psi[2];
  const int n = cosSinRoots(a, b, c, kDistance * s, psi, singular);
  for (int k = 0; k < n; ++k)
    phi[k] = -psi[k];
  return n;
}

/// The branches of joints 0, 1, 2 that carry the home point p to x (up to 4).
void position(const IkFamily& f, const Robot& robot, const Vector3d& p, const Vector3d& x,
              const std::array<double, 3>& startPhi, Branches& out) {
  const double s = f.scale;
  switch (f.positioning) {
  case PositioningFamily::Elbow: {
    // Joints 2 and 3 move in planes normal to w2: joint 1 must bring x into p's plane.
    double phi1[2];
    bool sing1 = false;
    const int n1 = turnsIntoPlane(f, f.axis[1], p, x, startPhi[0], phi1, sing1);
    for (int i = 0; i < n1; ++i) {
      const Vector3d xl = rotated(f.axis[0], f.point[0], -phi1[i], x); // x before joint 1 turns
      double phi2[2], phi3[2];
      bool sing = sing1;
      const int n = planarTwoLink(f, 1, 2, p, xl, phi2, phi3, sing);
      for (int k = 0; k < n; ++k) {
        Motion m;
        m.phi[0] = phi1[i], m.phi[1] = phi2[k], m.phi[2] = phi3[k];
        m.singular = sing;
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
    const double t = f.axis[0].dot(x - p) / f.axis[0].dot(f.axis[2]);
    double phi1[2], phi2[2];
    bool sing = false;
    const int n = planarTwoLink(f, 0, 1, p + t * f.axis[2], x, phi1, phi2, sing);
    for (int k = 0; k < n; ++k) {
      Motion m;
      m.phi[0] = phi1[k], m.phi[1] = phi2[k], m.phi[2] = t;
      m.singular = sing;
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

/// The joints of a Parallel arm: its turns in chain order and its stroke (or -1).
struct ParallelJoints {
  std::array<int, 3> turn{};
  int turns = 0;
  int stroke = -1;
};

ParallelJoints parallelJoints(const Robot& robot) {
  ParallelJoints j;
  for (int i = 0; i < robot.dof(); ++i) {
    if (robot.joints[static_cast<std::size_t>(i)].isRevolute()) {
      if (j.turns == 3) return {};
      j.turn[static_cast<std::size_t>(j.turns++)] = i;
    } else {
      if (j.stroke >= 0) return {};
      j.stroke = i;
    }
  }
  return j;
}

/// The world axis (0, 1, 2) the Parallel arm's axes are along, or -1 for oblique axes.
int parallelWorldAxis(const IkFamily& f, const ParallelJoints& j) {
  const Vector3d& w = f.axis[j.turn[0]];
  for (int c = 0; c < 3; ++c)
    if (std::abs(w(c)) > 1.0 - kParallel) return c;
  return -1;
}

/// Every branch of a Parallel arm (planar, SCARA-like; see the file comment).
void parallelArm(const IkFamily& f, const Robot& robot, const Waypoint& target,
                 const std::array<double, kMaxJoints>& startPhi, Branches& out) {
  const ParallelJoints j = parallelJoints(robot);
  const Vector3d& w = f.axis[j.turn[0]];
  const int along = parallelWorldAxis(f, j);
  const bool heightGiven =
      along < 0 || target.constrained.has(static_cast<ComponentMask::Component>(along));
  const Vector3d p = f.home.translation();
  // The stroke first: turns about the axes do not change the height along them.
  double t = 0.0;
  if (j.stroke >= 0)
    t = heightGiven ? w.dot(target.position - p) / w.dot(f.axis[j.stroke])
                    : startPhi[static_cast<std::size_t>(j.stroke)];
  const Vector3d shift = j.stroke >= 0 ? Vector3d(t * f.axis[j.stroke]) : Vector3d::Zero();
  // The target at the height the tool point moves in (an unconstrained height is not a miss).
  Vector3d x = target.position;
  if (!heightGiven) x += w * w.dot(p + shift - x);
  const int last = j.turn[static_cast<std::size_t>(j.turns - 1)];
  double total = 0.0; // the sum of the turns, when the yaw gives it
  Vector3d u = p + shift, v = x;
  const bool yaw = j.turns == 3 && target.constrained.anyOrientation();
  if (yaw) {
    // Turns about axes along +-z add to the yaw: R = Rz(+-sum) R_home.
    const double sigma = w(2) > 0.0 ? 1.0 : -1.0;
    total = sigma * ((*target.rpy)(2) - rpyFromRotation(f.home.linear())(2));
    // The last turning axis is fixed by its own turn: place a point of it.
    Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
    goal.linear() = Eigen::AngleAxisd(total, w).toRotationMatrix() * f.home.linear();
    goal.translation() = x;
    Eigen::Isometry3d strokeBack = Eigen::Isometry3d::Identity();
    strokeBack.translation() = -shift;
    u = f.point[last];
    v = goal * f.home.inverse() * strokeBack * u;
  }
  double t0[2], t1[2];
  bool sing = false;
  const int n = planarTwoLink(f, j.turn[0], j.turn[1], u, v, t0, t1, sing);
  for (int k = 0; k < n; ++k) {
    Motion m;
    m.phi[static_cast<std::size_t>(j.turn[0])] = t0[k];
    m.phi[static_cast<std::size_t>(j.turn[1])] = t1[k];
    if (j.turns == 3)
      m.phi[static_cast<std::size_t>(last)] = yaw ? total - t0[k] - t1[k] : startPhi[static_cast<std::size_t>(last)];
    if (j.stroke >= 0) m.phi[static_cast<std::size_t>(j.stroke)] = t;
    m.singular = sing;
    out.push_back(m);
  }
}

/// The two roots in the order of their distance to `near` (angles).
void nearestFirst(double roots[2], int n, double near) {
  const auto away = [near](double x) { return std::abs(std::remainder(x - near, 2.0 * pi)); };
  if (n == 2 && away(roots[1]) < away(roots[0])) std::swap(roots[0], roots[1]);
}

/// The branches of a UR-like arm for the motion H = T_goal T_home^-1 (see the file comment),
/// in groups of one joint-1 and one joint-5 root (two elbow branches each), the roots nearest
/// the start's first; `keep(group)` returns false when no more are wanted.
template <typename Keep>
void urArm(const IkFamily& f, const Robot& robot, const Eigen::Isometry3d& H,
           const std::array<double, kMaxJoints>& startPhi, Keep&& keep) {
  const double s = f.scale;
  const Vector3d& w = f.axis[1]; // the parallel axes 2 to 4
  const Vector3d &w5 = f.axis[4], &w6 = f.axis[5];
  const Vector3d& c = f.wristCentre; // axes 5 and 6 meet here
  double phi1[2];
  bool sing1 = false;
  const int n1 = turnsIntoPlane(f, w, c, H * c, startPhi[0], phi1, sing1);
  nearestFirst(phi1, n1, startPhi[0]);
  for (int a = 0; a < n1; ++a) {
    const Eigen::Isometry3d Q = jointMotion(f, robot, 0, phi1[a]).inverse() * H; // e2 ... e6
    // w . R5(phi5) w6 = w . (R_Q w6): the angle between axis 6 and the parallel axes.
    const Vector3d v = w6;
    const double h = w.dot(Q.linear() * w6);
    const double wv = w5.dot(v), ww = w.dot(w5);
    const double ca = w.dot(v) - wv * ww, sb = w.dot(w5.cross(v));
    double phi5[2];
    bool sing5 = sing1;
    const int n5 = cosSinRoots(ca, sb, h - wv * ww, 1e-12, phi5, sing5);
    nearestFirst(phi5, n5, startPhi[4]);
    for (int b = 0; b < n5; ++b) {
      Branches out;
      // Joint 6 turns R5^T w onto R_Q^T w (both about axis 6).
      const Eigen::Matrix3d R5 = Eigen::AngleAxisd(phi5[b], w5).toRotationMatrix();
      bool free = false;
      double phi6 = rotationTaking(w6, Vector3d::Zero(), Q.linear().transpose() * w,
                                   R5.transpose() * w, 1.0, free);
      bool sing = sing5;
      if (free) { // axis 6 along the parallel axes: joints 2-4 and 6 share one turn
        phi6 = startPhi[5];
        sing = true;
      }
      const Eigen::Isometry3d P = Q * (jointMotion(f, robot, 4, phi5[b]) *
                                       jointMotion(f, robot, 5, phi6)).inverse(); // e2 e3 e4
      // Joints 2 and 3 carry a point of axis 4 to where P puts it; joint 4 turns the rest.
      const Vector3d& r4 = f.point[3];
      double phi2[2], phi3[2];
      const int n23 = planarTwoLink(f, 1, 2, r4, P * r4, phi2, phi3, sing);
      Vector3d off = w.cross(Vector3d::UnitX());
      if (off.norm() < 0.5) off = w.cross(Vector3d::UnitY());
      const Vector3d x4 = r4 + off.normalized();
      for (int k = 0; k < n23; ++k) {
        const Eigen::Isometry3d e23 = jointMotion(f, robot, 1, phi2[k]) * jointMotion(f, robot, 2, phi3[k]);
        bool free4 = false;
        const double phi4 = rotationTaking(w, r4, x4, e23.inverse() * (P * x4), s, free4);
        Motion m;
        m.phi[0] = phi1[a], m.phi[1] = phi2[k], m.phi[2] = phi3[k], m.phi[3] = phi4;
        m.phi[4] = phi5[b], m.phi[5] = phi6;
        m.singular = sing;
        out.push_back(m);
      }
      if (!keep(out)) return;
    }
  }
}

bool withinLimits(const Robot& robot, const JointVector& q) {
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[static_cast<std::size_t>(i)];
    if (!(q(i) >= j.lower && q(i) <= j.upper)) return false;
  }
  return true;
}

/// Levenberg-Marquardt steps on a full pose, the rotation weighted by the robot's size:
/// a step is taken only when it lowers the error, the damping grows tenfold when it does not
/// (the Jacobian is nearly singular here). At most eight trials; `kin` holds the forward
/// kinematics of the final q.
void polish(const Robot& robot, const Waypoint& target, double scale, JointVector& q,
            KinematicsData& kin) {
  const Eigen::Matrix3d goal = rotationFromRpy(*target.rpy);
  const auto error = [&](const KinematicsData& k, Eigen::Matrix<double, 6, 1>& e) {
    e.head<3>() = target.position - k.tool.translation();
    const Eigen::AngleAxisd aa(goal * k.tool.linear().transpose());
    e.tail<3>() = scale * aa.angle() * aa.axis();
    return e.squaredNorm();
  };
  Jacobian J;
  KinematicsData trial;
  Eigen::Matrix<double, 6, 1> e, et;
  double cost = error(kin, e), lambda = 1e-12;
  for (int it = 0; it < 8 && cost > 0.0; ++it) {
    geometricJacobian(robot, kin, J);
    J.bottomRows<3>() *= scale;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints> A;
    A.resize(q.size(), q.size());
    A.noalias() = J.transpose() * J;
    const double top = A.diagonal().maxCoeff();
    A.diagonal().array() += lambda * top;
    const JointVector g = J.transpose() * e;
    const JointVector step = A.ldlt().solve(g);
    const JointVector next = q + step;
    if (!next.allFinite()) return;
    forwardKinematics(robot, next, trial);
    const double c = error(trial, et);
    if (c < cost) {
      q = next, kin = trial, e = et, cost = c;
      lambda = std::max(lambda * 0.1, 1e-15);
    } else {
      lambda *= 100.0;
    }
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
  if (parallel)
    return withStroke ? "SCARA-like arm (parallel axes, a stroke along them)"
                      : "planar arm (parallel axes)";
  if (urLike) return "UR-like arm (axes 2 to 4 parallel, axes 5 and 6 meet)";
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
  if (n < 2 || n == 5 || n > 6) return f;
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
  // Parallel lines that are not the same line.
  const auto distinct = [&](int i, int j) {
    return parallel(f, i, j) &&
           (f.point[j] - f.point[i]).cross(f.axis[i]).norm() > kDistance * f.scale;
  };
  if (n <= 4) {
    const ParallelJoints j = parallelJoints(robot);
    bool ok = j.turns >= 2 && j.turns + (j.stroke >= 0 ? 1 : 0) == n;
    for (int k = 1; ok && k < j.turns; ++k)
      ok = distinct(j.turn[static_cast<std::size_t>(k - 1)], j.turn[static_cast<std::size_t>(k)]);
    if (ok && j.stroke >= 0) ok = parallel(f, j.turn[0], j.stroke);
    f.parallel = ok;
    f.withStroke = ok && j.stroke >= 0;
    if (n != 3 || ok) return f;
  }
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
  if (n == 6 && !f.sphericalWrist) {
    f.positioning = PositioningFamily::None;
    bool all = true;
    for (int i = 0; i < 6; ++i)
      all = all && revolute(i);
    if (all && distinct(1, 2) && distinct(2, 3) && !parallel(f, 0, 1) && !parallel(f, 1, 4) &&
        meet(f, 4, 5, at)) {
      f.urLike = true;
      f.wristCentre = at;
    }
  }
  return f;
}

bool closedFormApplies(const IkFamily& f, const Robot& robot, const Waypoint& target) {
  if (f.parallel) {
    const ParallelJoints j = parallelJoints(robot);
    const int along = parallelWorldAxis(f, j);
    for (int c = 0; c < 3; ++c) // the position across the axes is given
      if (c != along && !target.constrained.has(static_cast<ComponentMask::Component>(c)))
        return false;
    if (!target.constrained.anyOrientation()) // no turn left free, or the free one keeps the point
      return j.turns == 2 || onAxis(f, j.turn[2], f.home.translation());
    return j.turns == 3 && along == 2 && target.rpy.has_value() &&
           target.constrained.has(ComponentMask::Yaw);
  }
  if (f.urLike) return target.constrained == ComponentMask::fullPose() && target.rpy.has_value();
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
  const bool haveStart = start.size() == n;
  const bool pose = target.constrained == ComponentMask::fullPose();
  std::array<double, kMaxJoints> startPhi{};
  for (int i = 0; i < n; ++i)
    startPhi[static_cast<std::size_t>(i)] = haveStart ? f.sign[i] * start(i) : 0.0;

  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = target.position;
  if (pose) goal.linear() = rotationFromRpy(*target.rpy);
  const Eigen::Isometry3d homeToGoal = goal * f.home.inverse();

  // The joints' travel from the start: each revolute value is already on its turn nearest the
  // start within the limits (jointValues()), so the plain difference is what the joint moves.
  // (Wrapped into [-pi, pi] it put first a branch whose joint the limits send the long way
  // round, and a PTP segment then ended on a branch that was not the nearest.)
  const auto distanceTo = [&](const JointVector& v, int joints) {
    double d = 0.0;
    for (int i = 0; i < joints; ++i) {
      const double e = v(i) - start(i);
      d += e * e;
    }
    return d;
  };
  // An arm's raw angles, not yet on their turns: wrapped into [-pi, pi] (an order to try them in).
  const auto wrappedDistanceTo = [&](const JointVector& v, int joints) {
    double d = 0.0;
    for (int i = 0; i < joints; ++i) {
      double e = v(i) - start(i);
      if (robot.joints[static_cast<std::size_t>(i)].isRevolute())
        e -= 2.0 * pi * std::nearbyint(e * (0.5 / pi));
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

  Waypoint exact = target;
  exact.tolerance = kVerify * f.scale;
  exact.orientationTolerance = kVerify;
  KinematicsData kin;
  std::array<JointVector, 8> q;
  std::array<double, 8> distance{};
  std::array<int, 8> order{};
  std::array<bool, 8> singular{};
  // Keeps the branches within the limits, nearest the start first, each checked by forward
  // kinematics, distinct from those already kept.
  const auto keep = [&](const Branches& branches) {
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
      PoseError e = poseError(kin.tool, target);
      if (pose && !(e.position <= exact.tolerance && e.orientation <= exact.orientationTolerance) &&
          e.position <= kPolish * f.scale && e.orientation <= kPolish) {
        polish(robot, target, f.scale, q[c], kin); // next to a singular configuration
        e = poseError(kin.tool, target);
        if (!withinLimits(robot, q[c])) continue;
      }
      if (!(e.position <= exact.tolerance && e.orientation <= exact.orientationTolerance)) continue;
      out.push_back({q[c], singular[c], e.position, e.orientation, kin.tool});
    }
  };

  if (f.parallel) {
    Branches all;
    parallelArm(f, robot, target, startPhi, all);
    keep(all);
  } else if (f.urLike) {
    urArm(f, robot, homeToGoal, startPhi, [&](const Branches& group) {
      keep(group);
      return static_cast<int>(out.size()) < most;
    });
  } else {
    // The point the first three joints place: the tool point, or the wrist centre.
    const Vector3d point = n == 6 ? f.wristCentre : f.home.translation();
    const Vector3d where = pose ? Vector3d(homeToGoal * f.wristCentre) : target.position;
    Branches arms;
    position(f, robot, point, where, {startPhi[0], startPhi[1], startPhi[2]}, arms);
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
      armDistance[static_cast<std::size_t>(a)] = wrappedDistanceTo(v, 3);
    }
    sortBy(armOrder, armDistance, arms.size);
    for (int a = 0; a < arms.size && static_cast<int>(out.size()) < most; ++a) {
      const Motion& arm = arms.items[static_cast<std::size_t>(armOrder[static_cast<std::size_t>(a)])];
      Branches branches;
      if (!pose) {
        Motion m = arm;
        for (int i = 3; i < n; ++i) // the wrist keeps the start's values
          m.phi[static_cast<std::size_t>(i)] = startPhi[static_cast<std::size_t>(i)];
        branches.push_back(m);
      } else {
        const Eigen::Isometry3d e123 = jointMotion(f, robot, 0, arm.phi[0]) *
                                       jointMotion(f, robot, 1, arm.phi[1]) *
                                       jointMotion(f, robot, 2, arm.phi[2]);
        wrist(f, robot, e123.inverse() * homeToGoal, arm, branches);
      }
      keep(branches);
    }
  }
  // All of them nearest the start first (each group came in its own order).
  if (haveStart && out.size() > 1) {
    std::array<double, 8> d{};
    for (std::size_t i = 0; i < out.size(); ++i)
      d[i] = distanceTo(out[i].q, n);
    for (std::size_t i = 1; i < out.size(); ++i) // insertion sort: no allocation
      for (std::size_t j = i; j > 0 && d[j] < d[j - 1]; --j) {
        std::swap(out[j], out[j - 1]);
        std::swap(d[j], d[j - 1]);
      }
  }
  return static_cast<int>(out.size());
}

} // namespace ms
