#include "symbolic/symbolic_model.hpp"

#include "symbolic/exact.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

namespace ms::symbolic {
namespace {

using GiNaC::ex;
using Vec3 = std::array<ex, 3>;
using Mat3 = std::array<Vec3, 3>; // rows
using Mat4 = std::array<std::array<ex, 4>, 4>;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 plus(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 minus(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 scaled(const ex& k, const Vec3& a) {
  return {k * a[0], k * a[1], k * a[2]};
}
Vec3 times(const Mat3& R, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i)
    r[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
  return r;
}
Vec3 transposeTimes(const Mat3& R, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i)
    r[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
  return r;
}
Mat4 times(const Mat4& A, const Mat4& B) {
  Mat4 C;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] + A[i][3] * B[3][j];
  return C;
}
Mat4 identity4() {
  Mat4 m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      m[i][j] = i == j ? 1 : 0;
  return m;
}
Mat4 exactTransform(const Eigen::Isometry3d& X) {
  Mat4 m = identity4();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      m[i][j] = exactEntry(X.linear()(i, j));
    m[i][3] = exactNumber(X.translation()(i));
  }
  return m;
}
Mat3 rotationOf(const Mat4& m) {
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      R[i][j] = m[i][j];
  return R;
}
Vec3 translationOf(const Mat4& m) {
  return {m[0][3], m[1][3], m[2][3]};
}
Vec3 zAxisOf(const Mat4& m) {
  return {m[0][2], m[1][2], m[2][2]};
}

/// Rz(theta) Tz(d), Tx(a) Rx(alpha) and Rx(alpha) Tx(a) from cos/sin of the angles.
Mat4 rzTz(const ex& c, const ex& s, const ex& d) {
  Mat4 m = identity4();
  m[0][0] = c;
  m[0][1] = -s;
  m[1][0] = s;
  m[1][1] = c;
  m[2][3] = d;
  return m;
}
Mat4 txRx(const ex& a, const ex& c, const ex& s) {
  Mat4 m = identity4();
  m[0][3] = a;
  m[1][1] = c;
  m[1][2] = -s;
  m[2][1] = s;
  m[2][2] = c;
  return m;
}
Mat4 rxTx(const ex& c, const ex& s, const ex& a) {
  return txRx(a, c, s); // a rotation about x and a shift along x commute
}

/// One DH row with its joint variable in place.
struct Row {
  bool revolute = true;
  ex sign;
  ex a, d;   // d is the joint expression for a prismatic joint
  ex ct, st; // cos, sin of theta (the joint expression for a revolute joint)
  ex ca, sa; // cos, sin of alpha
  ex mass;
  Vec3 com;     // in {S_i}
  Mat3 inertia; // about the COM, in {S_i}
};

class Generator {
public:
  Generator(const Robot& robot, Quantity what, const Options& options)
      : m_robot(robot), m_what(what), m_options(options) {}

  Model run() {
    const auto start = std::chrono::steady_clock::now();
    const int n = m_robot.dof();
    if (n == 0)
      throw std::invalid_argument("symbolic model: robot '" + m_robot.name + "' has no joints");
    if (static_cast<int>(m_robot.links.size()) != n)
      throw std::invalid_argument("symbolic model: robot '" + m_robot.name +
                                  "' has a different number of links and joints");
    m_model.robotName = m_robot.name;
    m_model.what = m_what;
    m_model.dof = n;
    m_model.convention = m_robot.convention;
    makeVariables();
    makeRows();
    switch (m_what) {
    case Quantity::ForwardKinematics: forwardKinematicsOutputs(); break;
    case Quantity::Jacobian: jacobianOutput(); break;
    case Quantity::MassMatrix: massMatrixOutput(); break;
    case Quantity::Gravity: gravityOutput(); break;
    case Quantity::Torques: torqueOutput(); break;
    }
    report(1.0, "done");
    m_model.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(m_model);
  }

private:
  ex simp(const ex& e) const {
    return m_options.simplify ? simplifyTrig(e, m_options.cancel) : e.expand();
  }
  Vec3 simp(const Vec3& v) const { return {simp(v[0]), simp(v[1]), simp(v[2])}; }
  Mat4 simp(const Mat4& m) const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        r[i][j] = simp(m[i][j]);
    return r;
  }

  void report(double fraction, const std::string& step) const {
    throwIfCancelled(m_options.cancel);
    if (m_options.progress) m_options.progress(fraction, step);
  }

  void makeVariables() {
    const int n = m_robot.dof();
    InputGroup q{"q", {}}, qd{"qd", {}}, qdd{"qdd", {}};
    for (int i = 1; i <= n; ++i) {
      const std::string k = std::to_string(i);
      q.symbols.emplace_back("q" + k, "q_{" + k + "}");
      qd.symbols.emplace_back("qd" + k, "\\dot{q}_{" + k + "}");
      qdd.symbols.emplace_back("qdd" + k, "\\ddot{q}_{" + k + "}");
    }
    m_q = q.symbols;
    m_qd = qd.symbols;
    m_qdd = qdd.symbols;
    m_model.inputs.push_back(std::move(q));
    if (m_what == Quantity::Torques) {
      m_model.inputs.push_back(std::move(qd));
      m_model.inputs.push_back(std::move(qdd));
    }
  }

  /// A constant: a symbol when asked for and non-zero, else its exact value.
  ex constant(double value, const std::string& name, const std::string& tex,
              const std::string& meaning, bool angle) {
    const ex exact = angle ? exactAngle(value) : exactNumber(value);
    // Twists of 0, +-90 and 180 degrees fix the arm's structure: they stay numbers.
    const bool rightAngle = angle && (exact / (GiNaC::Pi / 2)).info(GiNaC::info_flags::integer);
    if (!m_options.symbolicConstants || value == 0.0 || rightAngle) return exact;
    Constant c{GiNaC::symbol(name, tex), value, meaning};
    m_model.constants.push_back(c);
    return c.symbol;
  }

  void makeRows() {
    const int n = m_robot.dof();
    const bool standard = m_robot.convention == DhConvention::Standard;
    for (int i = 0; i < n; ++i) {
      const Joint& j = m_robot.joints[i];
      const Link& l = m_robot.links[i];
      const std::string k = std::to_string(i + 1);
      const std::string ka = std::to_string(standard ? i + 1 : i); // a_{i-1} in modified DH
      const std::string of = " of joint " + k;
      Row r;
      r.revolute = j.isRevolute();
      if (j.sign != 1.0 && j.sign != -1.0)
        throw std::invalid_argument("symbolic model: joint " + k + " of robot '" + m_robot.name +
                                    "' has a sign other than +1 or -1");
      r.sign = j.sign > 0 ? 1 : -1;
      r.a = constant(j.a, "a" + ka, "a_{" + ka + "}", "a" + of + " [m]", false);
      const ex alpha =
          constant(j.alpha, "alpha" + ka, "\\alpha_{" + ka + "}", "alpha" + of + " [rad]", true);
      r.ca = GiNaC::cos(alpha);
      r.sa = GiNaC::sin(alpha);
      const ex q = m_q[i];
      if (r.revolute) {
        r.d = constant(j.d, "d" + k, "d_{" + k + "}", "d" + of + " [m]", false);
        // theta = sign q + offset, with cos/sin of the offset exact.
        const ex o = exactAngle(j.offset);
        const ex c = GiNaC::cos(q), s = r.sign * GiNaC::sin(q);
        r.ct = c * GiNaC::cos(o) - s * GiNaC::sin(o);
        r.st = s * GiNaC::cos(o) + c * GiNaC::sin(o);
      } else {
        r.d = r.sign * q + exactNumber(j.offset);
        const ex theta =
            constant(j.theta, "theta" + k, "\\theta_{" + k + "}", "theta" + of + " [rad]", true);
        r.ct = GiNaC::cos(theta);
        r.st = GiNaC::sin(theta);
      }
      r.mass = constant(l.mass, "m" + k, "m_{" + k + "}", "mass of link " + k + " [kg]", false);
      for (int a = 0; a < 3; ++a) {
        r.com[a] = exactNumber(l.com(a));
        for (int b = 0; b < 3; ++b)
          r.inertia[a][b] = exactNumber(l.inertia(a, b));
      }
      m_rows.push_back(r);
    }
  }

  /// A_i of row i (as dhTransform() computes it).
  Mat4 dhTransform(const Row& r) const {
    if (m_robot.convention == DhConvention::Standard) // Rz(theta) Tz(d) Tx(a) Rx(alpha)
      return times(rzTz(r.ct, r.st, r.d), txRx(r.a, r.ca, r.sa));
    return times(rxTx(r.ca, r.sa, r.a), rzTz(r.ct, r.st, r.d)); // Rx(alpha) Tx(a) Rz(theta) Tz(d)
  }

  /// frames[0] = base, frames[i] = X_Wi, and the tool pose last.
  std::vector<Mat4> frames(double from, double to) {
    const int n = m_robot.dof();
    std::vector<Mat4> f;
    f.push_back(exactTransform(m_robot.base));
    for (int i = 0; i < n; ++i) {
      report(from + (to - from) * i / (n + 1),
             "forward kinematics: frame " + std::to_string(i + 1) + " of " + std::to_string(n));
      f.push_back(simp(times(f.back(), dhTransform(m_rows[i]))));
    }
    report(from + (to - from) * n / (n + 1), "forward kinematics: tool");
    f.push_back(simp(times(f.back(), exactTransform(m_robot.tool))));
    return f;
  }

  static GiNaC::matrix column(const std::vector<ex>& v) {
    GiNaC::matrix m(static_cast<unsigned>(v.size()), 1);
    for (std::size_t i = 0; i < v.size(); ++i)
      m(static_cast<unsigned>(i), 0) = v[i];
    return m;
  }

  void forwardKinematicsOutputs() {
    const std::vector<Mat4> f = frames(0.0, 0.8);
    const Mat4& T = f.back();
    GiNaC::matrix Tm(4, 4);
    for (unsigned i = 0; i < 4; ++i)
      for (unsigned j = 0; j < 4; ++j)
        Tm(i, j) = T[i][j];
    report(0.8, "roll-pitch-yaw angles");
    // As rpyFromRotation(): R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2].
    const ex roll = GiNaC::atan2(T[2][1], T[2][2]);
    const ex pitch =
        GiNaC::atan2(-T[2][0], GiNaC::sqrt(simp(T[0][0] * T[0][0] + T[1][0] * T[1][0])));
    const ex yaw = GiNaC::atan2(T[1][0], T[0][0]);
    m_model.outputs.push_back({"T", "T", Tm, false, {}, {}});
    m_model.outputs.push_back({"p",
                               "p",
                               column({T[0][3], T[1][3], T[2][3]}),
                               false,
                               {"px", "py", "pz"},
                               {"P_x", "P_y", "P_z"}});
    m_model.outputs.push_back(
        {"rpy",
         "\\mathrm{rpy}",
         column({roll, pitch, yaw}),
         false,
         {"roll", "pitch", "yaw"},
         {"\\mu_{\\mathrm{roll}}", "\\beta_{\\mathrm{pitch}}", "\\gamma_{\\mathrm{yaw}}"}});
  }

  void jacobianOutput() {
    const int n = m_robot.dof();
    const std::vector<Mat4> f = frames(0.0, 0.7);
    const bool standard = m_robot.convention == DhConvention::Standard;
    const Vec3 pE = translationOf(f.back());
    GiNaC::matrix J(6, static_cast<unsigned>(n));
    for (int i = 0; i < n; ++i) {
      report(0.7 + 0.3 * i / n, "Jacobian: column " + std::to_string(i + 1));
      const Mat4& carrier = standard ? f[i] : f[i + 1];
      const Vec3 z = zAxisOf(carrier);
      const Row& r = m_rows[i];
      Vec3 v, w;
      if (r.revolute) {
        v = simp(scaled(r.sign, cross(z, minus(pE, translationOf(carrier)))));
        w = scaled(r.sign, z);
      } else {
        v = scaled(r.sign, z);
        w = {0, 0, 0};
      }
      for (unsigned k = 0; k < 3; ++k) {
        J(k, static_cast<unsigned>(i)) = v[k].expand();
        J(k + 3, static_cast<unsigned>(i)) = w[k].expand();
      }
    }
    m_model.outputs.push_back({"J", "J", J, false, {}, {}});
  }

  /// The joint-to-joint transforms and link data of the body-frame Newton-Euler recursion.
  ///
  /// Every row is split as A_i = F_i Z_i P_i with Z_i = Rz(theta_i) Tz(d_i) the joint's motion
  /// about (along) its own z axis: standard DH has F = 1, P = Tx(a) Rx(alpha); modified DH has
  /// F = Rx(alpha) Tx(a), P = 1. Body frame {B_i} = {S_{i-1}} F_i Z_i carries link i and has the
  /// axis of joint i as its z axis through its origin; X_i = P_{i-1} F_i Z_i maps {B_i} into
  /// {B_{i-1}} ({B_0} = {S_0}).
  struct BodyChain {
    std::vector<Mat3> R; // rotation of {B_i} in {B_{i-1}}
    std::vector<Vec3> p; // origin of {B_i} in {B_{i-1}}
    std::vector<Vec3> com;
    std::vector<Mat3> inertia;
    Vec3 gravity; // in {B_0}
  };

  BodyChain bodyChain() {
    const int n = m_robot.dof();
    const bool standard = m_robot.convention == DhConvention::Standard;
    BodyChain c;
    for (int i = 0; i < n; ++i) {
      const Row& r = m_rows[i];
      Mat4 X = rzTz(r.ct, r.st, r.d);
      if (!standard) X = times(rxTx(r.ca, r.sa, r.a), X);
      if (standard && i > 0) {
        const Row& prev = m_rows[i - 1];
        X = times(txRx(prev.a, prev.ca, prev.sa), X);
      }
      X = simp(X);
      c.R.push_back(rotationOf(X));
      c.p.push_back(translationOf(X));
      if (standard) { // c_B = P c, I_B = Rx(alpha) I Rx(alpha)^T
        const Mat4 P = txRx(r.a, r.ca, r.sa);
        const Mat3 Rp = rotationOf(P);
        c.com.push_back(simp(plus(times(Rp, r.com), translationOf(P))));
        Mat3 I;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            ex s = 0;
            for (int k = 0; k < 3; ++k)
              for (int l = 0; l < 3; ++l)
                s += Rp[a][k] * r.inertia[k][l] * Rp[b][l];
            I[a][b] = simp(s);
          }
        c.inertia.push_back(I);
      } else {
        c.com.push_back(r.com);
        c.inertia.push_back(r.inertia);
      }
    }
    const Mat3 Rb = rotationOf(exactTransform(m_robot.base));
    const Vec3 g{exactNumber(m_robot.gravity.x()), exactNumber(m_robot.gravity.y()),
                 exactNumber(m_robot.gravity.z())};
    c.gravity = simp(transposeTimes(Rb, g));
    return c;
  }

  /// Newton-Euler in the body frames (Craig, Eqs. 6.45-6.53, with the joint sign).
  std::vector<ex> newtonEuler(const BodyChain& c, const std::vector<ex>& qd,
                              const std::vector<ex>& qdd, bool gravity, double from, double to,
                              const std::string& what) {
    const int n = m_robot.dof();
    const Vec3 zero{0, 0, 0}, zHat{0, 0, 1};
    Vec3 w = zero, wd = zero;
    Vec3 vd = gravity ? scaled(-1, c.gravity) : zero; // gravity as an upward base acceleration
    std::vector<Vec3> F(n), N(n);
    const double step = (to - from) / (2 * n);
    for (int i = 0; i < n; ++i) {
      report(from + step * i,
             what + ": forward pass, link " + std::to_string(i + 1) + " of " + std::to_string(n));
      const Row& r = m_rows[i];
      const ex rate = r.sign * qd[i], acc = r.sign * qdd[i];
      const Vec3 wIn = transposeTimes(c.R[i], w);
      const Vec3 vdNext = simp(
          transposeTimes(c.R[i], plus(plus(cross(wd, c.p[i]), cross(w, cross(w, c.p[i]))), vd)));
      Vec3 wNext, wdNext;
      if (r.revolute) {
        wNext = simp(plus(wIn, scaled(rate, zHat)));
        wdNext = simp(plus(plus(transposeTimes(c.R[i], wd), cross(wIn, scaled(rate, zHat))),
                           scaled(acc, zHat)));
        vd = vdNext;
      } else {
        wNext = simp(wIn);
        wdNext = simp(transposeTimes(c.R[i], wd));
        vd = simp(
            plus(plus(vdNext, cross(scaled(2, wNext), scaled(rate, zHat))), scaled(acc, zHat)));
      }
      w = wNext;
      wd = wdNext;
      const Vec3& com = c.com[i];
      const Vec3 vc = plus(plus(cross(wd, com), cross(w, cross(w, com))), vd);
      F[i] = simp(scaled(r.mass, vc));
      N[i] = simp(plus(times(c.inertia[i], wd), cross(w, times(c.inertia[i], w))));
    }
    std::vector<ex> tau(n);
    Vec3 f = zero, nn = zero;
    for (int i = n - 1; i >= 0; --i) {
      report(from + step * (2 * n - 1 - i),
             what + ": backward pass, link " + std::to_string(i + 1) + " of " + std::to_string(n));
      Vec3 fOut = zero, nOut = zero, pOut = zero; // from link i+1, in {B_i}
      if (i + 1 < n) {
        fOut = times(c.R[i + 1], f);
        nOut = times(c.R[i + 1], nn);
        pOut = c.p[i + 1];
      }
      const Vec3 fi = simp(plus(F[i], fOut));
      const Vec3 ni = simp(plus(plus(plus(N[i], nOut), cross(c.com[i], F[i])), cross(pOut, fOut)));
      f = fi;
      nn = ni;
      tau[i] = simp(m_rows[i].sign * (m_rows[i].revolute ? nn[2] : f[2]));
    }
    return tau;
  }

  void massMatrixOutput() {
    const int n = m_robot.dof();
    const BodyChain c = bodyChain();
    GiNaC::matrix M(static_cast<unsigned>(n), static_cast<unsigned>(n));
    const std::vector<ex> zeros(n, ex(0));
    for (int j = 0; j < n; ++j) {
      // Column j: the torques of a unit acceleration of joint j, at rest and without gravity.
      std::vector<ex> unit = zeros;
      unit[j] = 1;
      const std::vector<ex> col =
          newtonEuler(c, zeros, unit, false, 0.05 + 0.95 * j / n, 0.05 + 0.95 * (j + 1) / n,
                      "M column " + std::to_string(j + 1));
      // The upper triangle from here; the lower one is its copy, so M is exactly symmetric.
      for (int i = 0; i <= j; ++i) {
        M(static_cast<unsigned>(i), static_cast<unsigned>(j)) = col[i];
        M(static_cast<unsigned>(j), static_cast<unsigned>(i)) = col[i];
      }
    }
    m_model.outputs.push_back({"M", "M", M, true, {}, {}});
  }

  void gravityOutput() {
    const int n = m_robot.dof();
    const std::vector<ex> zeros(n, ex(0));
    const std::vector<ex> G = newtonEuler(bodyChain(), zeros, zeros, true, 0.05, 1.0, "G");
    m_model.outputs.push_back({"G", "G", column(G), false, {}, {}});
  }

  void torqueOutput() {
    const std::vector<ex> qd(m_qd.begin(), m_qd.end()), qdd(m_qdd.begin(), m_qdd.end());
    const std::vector<ex> tau = newtonEuler(bodyChain(), qd, qdd, true, 0.05, 1.0, "tau");
    m_model.outputs.push_back({"tau", "\\tau", column(tau), false, {}, {}});
  }

  const Robot& m_robot;
  Quantity m_what;
  const Options& m_options;
  Model m_model;
  std::vector<GiNaC::symbol> m_q, m_qd, m_qdd;
  std::vector<Row> m_rows;
};

} // namespace

const char* quantityName(Quantity what) {
  switch (what) {
  case Quantity::ForwardKinematics: return "fk";
  case Quantity::Jacobian: return "jacobian";
  case Quantity::MassMatrix: return "mass";
  case Quantity::Gravity: return "gravity";
  case Quantity::Torques: return "tau";
  }
  return "?";
}

Quantity quantityFromName(const std::string& name) {
  for (Quantity q : {Quantity::ForwardKinematics, Quantity::Jacobian, Quantity::MassMatrix,
                     Quantity::Gravity, Quantity::Torques})
    if (name == quantityName(q)) return q;
  throw std::invalid_argument("'" + name +
                              "' is not a model: use fk, jacobian, mass, gravity or tau");
}

std::size_t Model::terms() const {
  std::size_t total = 0;
  for (const Output& o : outputs)
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j)
        total += termCount(o.value(i, j));
  return total;
}

GiNaC::exmap Model::substitution(const std::vector<std::vector<double>>& values) const {
  if (values.size() != inputs.size())
    throw std::invalid_argument("substitution: " + std::to_string(values.size()) +
                                " groups of values for " + std::to_string(inputs.size()) +
                                " input groups");
  GiNaC::exmap m;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    if (values[k].size() != inputs[k].symbols.size())
      throw std::invalid_argument("substitution: input '" + inputs[k].name + "' needs " +
                                  std::to_string(inputs[k].symbols.size()) + " values");
    for (std::size_t i = 0; i < values[k].size(); ++i)
      m[inputs[k].symbols[i]] = GiNaC::numeric(values[k][i]);
  }
  return m;
}

std::vector<double> Model::constantValues() const {
  std::vector<double> v;
  for (const Constant& c : constants)
    v.push_back(c.value);
  return v;
}

Model generate(const Robot& robot, Quantity what, const Options& options) {
  Generator g(robot, what, options);
  Model m = g.run();
  if (!m.constants.empty()) {
    InputGroup c{"c", {}};
    for (const Constant& k : m.constants)
      c.symbols.push_back(k.symbol);
    m.inputs.push_back(std::move(c));
  }
  return m;
}

} // namespace ms::symbolic

#if defined(__SANITIZE_ADDRESS__)
// CLN, GiNaC's number library, allocates 26 bytes during its static initialisation and never
// frees them; LeakSanitizer would fail every program that links GiNaC. The suppression names
// only that library, so a leak of ours is still reported.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libcln.so\n";
}
#endif
