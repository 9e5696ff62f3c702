#pragma once
// Helpers shared by the core tests: matrix comparison that names the failing entry, seeded
// random robots, and the bundled resources.

#include "io/project_file.hpp"
#include "model/robot.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace ms::test {

/// |a - b| <= tol * max(1, max|b|) entry-wise; on failure names the worst entry.
template <typename A, typename B>
::testing::AssertionResult compareMatrices(const Eigen::MatrixBase<A>& a,
                                           const Eigen::MatrixBase<B>& b, double tol,
                                           bool relative = true) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  const double scale = relative ? std::max(1.0, b.cwiseAbs().maxCoeff()) : 1.0;
  double worst = -1.0;
  Eigen::Index wr = 0, wc = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double e = std::abs(a(r, c) - b(r, c));
      if (!(e <= worst) || std::isnan(e)) {
        worst = std::isnan(e) ? INFINITY : e;
        wr = r;
        wc = c;
      }
    }
  if (worst <= tol * scale) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s.precision(17);
  s << "entry (" << wr << ", " << wc << ") differs: " << a(wr, wc) << " vs " << b(wr, wc)
    << " (|diff| " << worst << " > " << tol * scale << ")\n a =\n"
    << a << "\n b =\n"
    << b;
  return ::testing::AssertionFailure() << s.str();
}

/// Two robots are the same model: every DH constant, limit, mass property, name and shape
/// exactly (base, tool and shape poses to the rounding of their roll-pitch-yaw form).
inline void expectSameRobot(const Robot& a, const Robot& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.convention, b.convention);
  EXPECT_EQ(a.baseName, b.baseName);
  EXPECT_EQ(a.toolName, b.toolName);
  auto sameShapes = [](const std::vector<Shape>& x, const std::vector<Shape>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      EXPECT_EQ(x[k].kind, y[k].kind);
      EXPECT_EQ(x[k].collision, y[k].collision);
      EXPECT_EQ(x[k].mesh, y[k].mesh);
      EXPECT_EQ(x[k].size, y[k].size);
      EXPECT_EQ(x[k].radius, y[k].radius);
      EXPECT_EQ(x[k].length, y[k].length);
      EXPECT_EQ(x[k].material, y[k].material);
      EXPECT_EQ(x[k].hasColor, y[k].hasColor);
      EXPECT_EQ(x[k].color, y[k].color);
      EXPECT_TRUE(compareMatrices(x[k].origin.matrix(), y[k].origin.matrix(), 1e-14)) << k;
    }
  };
  sameShapes(a.baseShapes, b.baseShapes);
  for (int i = 0; i < a.dof(); ++i) {
    const Joint &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.theta, y.theta);
    EXPECT_EQ(x.d, y.d);
    EXPECT_EQ(x.a, y.a);
    EXPECT_EQ(x.alpha, y.alpha);
    EXPECT_EQ(x.sign, y.sign);
    EXPECT_EQ(x.offset, y.offset);
    EXPECT_EQ(x.lower, y.lower);
    EXPECT_EQ(x.upper, y.upper);
    EXPECT_EQ(x.velocityLimit, y.velocityLimit);
    EXPECT_EQ(x.effortLimit, y.effortLimit);
    EXPECT_EQ(x.damping, y.damping);
    EXPECT_EQ(x.friction, y.friction);
    EXPECT_EQ(a.links[i].name, b.links[i].name);
    EXPECT_EQ(a.links[i].mass, b.links[i].mass);
    EXPECT_TRUE(compareMatrices(a.links[i].com, b.links[i].com, 0.0));
    EXPECT_TRUE(compareMatrices(a.links[i].inertia, b.links[i].inertia, 0.0));
    sameShapes(a.links[i].shapes, b.links[i].shapes);
  }
  // Base and tool are stored as xyz + roll-pitch-yaw: exact to rounding of the angle conversion.
  EXPECT_TRUE(compareMatrices(a.base.matrix(), b.base.matrix(), 1e-14));
  EXPECT_TRUE(compareMatrices(a.tool.matrix(), b.tool.matrix(), 1e-14));
  EXPECT_TRUE(compareMatrices(a.gravity, b.gravity, 0.0));
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A random rotation (uniform enough for tests).
inline Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  Eigen::Quaterniond q(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                       uniform(rng, -1, 1));
  return q.normalized().toRotationMatrix();
}

/// A random physically realisable inertia: principal moments of a box, randomly rotated.
inline Eigen::Matrix3d randomInertia(std::mt19937_64& rng, double mass) {
  const double x = uniform(rng, 0.05, 0.5), y = uniform(rng, 0.05, 0.5),
               z = uniform(rng, 0.05, 0.5);
  const Eigen::Vector3d p(mass / 12 * (y * y + z * z), mass / 12 * (x * x + z * z),
                          mass / 12 * (x * x + y * y));
  const Eigen::Matrix3d R = randomRotation(rng);
  const Eigen::Matrix3d I = R * p.asDiagonal() * R.transpose();
  return 0.5 * (I + I.transpose()); // exactly symmetric, as a file stores it
}

struct RandomRobotOptions {
  int minDof = 1;
  int maxDof = 7;
  double prismaticProbability = 0.3;
  bool randomBaseAndTool = true;
  bool randomConvention = true;
};

/// A random valid robot with mixed joints, random DH constants, signs, offsets and inertias.
inline Robot randomRobot(std::mt19937_64& rng, const RandomRobotOptions& o = {}) {
  Robot r;
  r.name = "random";
  const int n = std::uniform_int_distribution<int>(o.minDof, o.maxDof)(rng);
  if (o.randomConvention && uniform(rng, 0, 1) < 0.5) r.convention = DhConvention::Modified;
  for (int i = 0; i < n; ++i) {
    Joint j;
    j.name = "q" + std::to_string(i + 1);
    j.type =
        uniform(rng, 0, 1) < o.prismaticProbability ? JointType::Prismatic : JointType::Revolute;
    j.a = uniform(rng, -1, 1);
    j.alpha = uniform(rng, -M_PI, M_PI);
    if (j.isRevolute())
      j.d = uniform(rng, -1, 1);
    else
      j.theta = uniform(rng, -M_PI, M_PI);
    j.sign = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
    j.offset = uniform(rng, -1, 1);
    r.joints.push_back(j);
    Link l;
    l.mass = uniform(rng, 0.1, 5.0);
    l.com =
        Eigen::Vector3d(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5));
    l.inertia = randomInertia(rng, l.mass);
    r.links.push_back(l);
  }
  if (o.randomBaseAndTool) {
    r.base.linear() = randomRotation(rng);
    r.base.translation() =
        Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    r.tool.linear() = randomRotation(rng);
    r.tool.translation() =
        Eigen::Vector3d(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
  }
  r.gravity = Eigen::Vector3d(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -12, -5));
  return r;
}

/// A massless planar arm of two revolute joints with link lengths l1, l2 (standard DH, a = l).
/// The rows x and y: a planar arm's position in its plane (z).
inline ComponentMask planeRows() {
  ComponentMask m;
  m.set(ComponentMask::X);
  m.set(ComponentMask::Y);
  return m;
}

inline Robot planar2R(double l1, double l2) {
  Robot r;
  r.name = "planar-2r";
  for (double l : {l1, l2}) {
    Joint j;
    j.a = l;
    r.joints.push_back(j);
    r.links.push_back(Link{});
  }
  return r;
}

inline Eigen::VectorXd randomVector(std::mt19937_64& rng, int n, double range) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i)
    v(i) = uniform(rng, -range, range);
  return v;
}

inline std::string resource(const std::string& relative) {
  return std::string(MS_RESOURCE_DIR) + "/" + relative;
}

inline Robot loadPreset(const std::string& file) {
  Project p = loadProject(resource("robots/" + file));
  return p.robots.at(0);
}

inline Eigen::VectorXd degrees(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double d : values)
    v(i++) = d * M_PI / 180.0;
  return v;
}

} // namespace ms::test
