#include "indices/indices.hpp"

#include "kinematics/jacobian.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A singular value below this fraction of the largest counts as zero (rank deficiency): a
// condition number above 1e10 is a singularity blurred by rounding, not a usable pose.
constexpr double kRankTolerance = 1e-10;

// The r = min(rows, cols) <= 6 singular values of A, descending. Fast path: square roots of the
// eigenvalues of the r x r Gram matrix (A A^T or A^T A). Squaring loses relative accuracy in the
// small singular values as sigma_max^2 / sigma_min^2 grows, so when the Gram matrix's condition
// number exceeds 1e8 (CN > 1e4) the values come from a Jacobi SVD of A itself.
using GramMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
constexpr double kGramConditionLimit = 1e-8;

template <typename Matrix, typename Vector> void singularValues(const Matrix& A, Vector& out) {
  GramMatrix G;
  if (A.rows() <= A.cols())
    G.noalias() = A * A.transpose();
  else
    G.noalias() = A.transpose() * A;
  Eigen::SelfAdjointEigenSolver<GramMatrix> eig;
  eig.compute(G, Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues(); // ascending
  const Eigen::Index r = ev.size();
  if (eig.info() == Eigen::Success && ev(r - 1) > 0.0 && ev(0) > kGramConditionLimit * ev(r - 1)) {
    out.resize(r);
    for (Eigen::Index i = 0; i < r; ++i)
      out(i) = std::sqrt(ev(r - 1 - i));
    return;
  }
  if (A.rows() == A.cols()) {
    Eigen::JacobiSVD<Matrix, Eigen::NoQRPreconditioner> svd(A, 0);
    out = svd.singularValues();
  } else {
    Eigen::JacobiSVD<Matrix> svd(A, 0);
    out = svd.singularValues();
  }
}

} // namespace

bool tiesWith(double a, double b) {
  return a == b || (std::isfinite(a) && std::isfinite(b) &&
                    std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)));
}

bool isBetter(Better better, double a, double b) {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  if (tiesWith(a, b)) return false;
  return better == Better::Lower ? a < b : a > b;
}

bool isBetter(Index index, double a, double b) {
  return isBetter(indexDirection(index), a, b);
}

double IndexValues::value(Index index) const { return criterion(index).value(*this); }

bool needsCharacteristicLength(ComponentMask rows) {
  return rows.anyPosition() && rows.anyOrientation();
}

void taskJacobian(const Jacobian& J, ComponentMask rows, double L, TaskJacobian& Jt) {
  const bool scale = needsCharacteristicLength(rows);
  int count = 0;
  std::array<int, 6> selected{};
  for (int r = 0; r < 3; ++r)
    if (rows.has(static_cast<ComponentMask::Component>(r))) selected[count++] = r;
  if (rows.anyOrientation())
    for (int r = 3; r < 6; ++r)
      selected[count++] = r;
  Jt.resize(count, J.cols());
  for (int k = 0; k < count; ++k) {
    const int r = selected[k];
    Jt.row(k) = (scale && r < 3) ? (J.row(r) / L).eval() : J.row(r).eval();
  }
}

double conditionNumber(IndexData& data, ComponentMask rows, double L) {
  taskJacobian(data.J, rows, L, data.Jt);
  singularValues(data.Jt, data.sigma);
  const double smax = data.sigma(0);
  const double smin = data.sigma(data.sigma.size() - 1);
  if (!(smax > 0.0) || smin <= kRankTolerance * smax) return kInf;
  return smax / smin;
}

IndexValues evaluateIndices(const Robot& robot, IndexData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const IndexOptions& options) {
  if (options.rows.empty()) throw std::invalid_argument("evaluateIndices: no task rows selected");
  if (!(options.characteristicLength > 0.0) || !std::isfinite(options.characteristicLength))
    throw std::invalid_argument("evaluateIndices: the characteristic length must be positive");

  IndexValues out;
  const int n = robot.dof();
  // massMatrix() runs forward kinematics; the Jacobian reuses it.
  const JointMatrix& M = massMatrix(robot, data.dyn, q);
  geometricJacobian(robot, data.dyn.kin, data.J);

  const bool mixed = needsCharacteristicLength(options.rows);
  out.characteristicLength = mixed ? options.characteristicLength : 1.0;
  taskJacobian(data.J, options.rows, out.characteristicLength, data.Jt);
  out.rows = static_cast<int>(data.Jt.rows());
  const int r = std::min(out.rows, n);
  out.rank = r;

  // Kinematic indices.
  singularValues(data.Jt, data.sigma);
  const double smax = data.sigma(0);
  const double smin = data.sigma(r - 1);
  double product = 1.0, sumSq = 0.0, sumInvSq = 0.0;
  for (int i = 0; i < r; ++i) {
    product *= data.sigma(i);
    sumSq += data.sigma(i) * data.sigma(i);
  }
  if (!(smax > 0.0) || smin <= kRankTolerance * smax) {
    out.flags.jacobianSingular = true;
    out.cn = kInf;
    out.cnFrobenius = kInf;
    out.km = 0.0;
    out.fm = kInf;
    out.msv = 0.0;
  } else {
    for (int i = 0; i < r; ++i)
      sumInvSq += 1.0 / (data.sigma(i) * data.sigma(i));
    out.cn = smax / smin;
    out.cnFrobenius = std::sqrt(sumSq * sumInvSq) / r;
    out.km = product;
    out.fm = 1.0 / product;
    out.msv = smin;
  }

  // Dynamic manipulability, the product of the r singular values of J M^-1, from determinants:
  // with rows >= n it is KM / det(M); with rows < n it is sqrt(det(B B^T)), B = J M^-1, which is
  // the product of the diagonal of the Cholesky factor of B B^T.
  Eigen::LLT<JointMatrix> llt(M);
  const double trace = M.trace();
  double detM = 1.0, minPivot = kInf;
  for (int i = 0; i < n; ++i) {
    const double p = llt.matrixLLT()(i, i) * llt.matrixLLT()(i, i);
    detM *= p;
    minPivot = std::min(minPivot, p);
  }
  if (llt.info() != Eigen::Success || !(trace > 0.0) ||
      !(minPivot > 1e-13 * M.diagonal().maxCoeff())) {
    out.flags.massMatrixSingular = true;
    out.dm = kNaN;
  } else if (out.flags.jacobianSingular) {
    out.dm = 0.0;
  } else if (out.rows >= n) {
    out.dm = out.km / detM;
  } else {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, 6> X =
        data.Jt.transpose();
    llt.solveInPlace(X); // X = M^-1 J^T, so B B^T = X^T X
    GramMatrix G;
    G.noalias() = X.transpose() * X;
    Eigen::LLT<GramMatrix> gram(G);
    double dm = 1.0;
    for (int i = 0; i < G.rows(); ++i)
      dm *= gram.matrixLLT()(i, i);
    if (gram.info() == Eigen::Success) {
      out.dm = dm;
    } else {
      // B B^T lost definiteness to rounding (M nearly singular): take B's singular values.
      const TaskJacobian B = X.transpose();
      Eigen::JacobiSVD<TaskJacobian> svd(B, 0);
      out.dm = svd.singularValues().head(r).prod();
    }
  }

  // Dynamic isotropy.
  if (!(trace > 0.0)) {
    out.flags.massless = true;
    out.di = kNaN;
  } else {
    const double s = M.squaredNorm() / trace; // tr(M^2) = |M|_F^2 for symmetric M
    double sum = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= j; ++i) {
        const double e = (M(i, j) - (i == j ? s : 0.0)) / s;
        sum += e * e;
      }
    out.di = 0.5 * sum;
  }
  return out;
}

double optimalCharacteristicLength(const Robot& robot, IndexData& data,
                                   std::span<const Eigen::VectorXd> qs, ComponentMask rows) {
  if (!needsCharacteristicLength(rows) || qs.empty()) return 1.0;
  std::vector<Jacobian> jacobians;
  jacobians.reserve(qs.size());
  for (const Eigen::VectorXd& q : qs) {
    geometricJacobian(robot, q, data.dyn.kin, data.J);
    jacobians.push_back(data.J);
  }
  auto meanCn = [&](double logL) {
    const double L = std::exp(logL);
    double sum = 0.0;
    for (const Jacobian& J : jacobians) {
      data.J = J;
      const double cn = conditionNumber(data, rows, L);
      if (!std::isfinite(cn)) return kInf;
      sum += cn;
    }
    return sum / static_cast<double>(jacobians.size());
  };

  // Scale of the robot: the sum of its constant lengths (at least 1 mm).
  const double reach = std::max(lengthScale(robot), 1e-3);

  const double lo = std::log(reach * 1e-3), hi = std::log(reach * 1e3);
  constexpr int kScan = 121;
  int best = 0;
  double bestValue = kInf;
  for (int k = 0; k < kScan; ++k) {
    const double value = meanCn(lo + (hi - lo) * k / (kScan - 1));
    if (value < bestValue) {
      bestValue = value;
      best = k;
    }
  }
  if (!std::isfinite(bestValue)) return reach; // singular everywhere: any L is as bad
  const double step = (hi - lo) / (kScan - 1);
  double a = lo + step * std::max(best - 1, 0);
  double b = lo + step * std::min(best + 1, kScan - 1);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = meanCn(c), fd = meanCn(d);
  for (int it = 0; it < 60 && (b - a) > 1e-10; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - phi * (b - a);
      fc = meanCn(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + phi * (b - a);
      fd = meanCn(d);
    }
  }
  return std::exp(0.5 * (a + b));
}

} // namespace ms
