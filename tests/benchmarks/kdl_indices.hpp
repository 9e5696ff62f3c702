#pragma once
// The six indices computed the usual way on KDL's J and M with dynamic Eigen matrices: the
// peer of evaluateIndices() in the benchmarks. Returns a sum of the indices (to keep the
// compiler from dropping the work).

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>

namespace ms::bench {

inline double kdlSixIndices(KDL::ChainJntToJacSolver& jac, KDL::ChainDynParam& dynamics,
                            const KDL::JntArray& q, int rows, KDL::Jacobian& J,
                            KDL::JntSpaceInertiaMatrix& M) {
  const Eigen::Index n = q.data.size();
  jac.JntToJac(q, J);
  dynamics.JntToMass(q, M);
  Eigen::MatrixXd Jt = J.data.topRows(rows);
  if (rows == 6) Jt.topRows(3) /= 0.5;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jt);
  const Eigen::VectorXd sv = svd.singularValues();
  const double cn = sv(0) / sv(sv.size() - 1);
  const double km = sv.prod();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M.data);
  const Eigen::MatrixXd JMinv = ldlt.solve(Jt.transpose()).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd2(JMinv);
  const double dm = svd2.singularValues().prod();
  const double sc = M.data.squaredNorm() / M.data.trace();
  const Eigen::MatrixXd E = (M.data - sc * Eigen::MatrixXd::Identity(n, n)) / sc;
  const double di = 0.5 * E.triangularView<Eigen::Upper>().toDenseMatrix().squaredNorm();
  return cn + km + 1 / km + sv(sv.size() - 1) + dm + di;
}

} // namespace ms::bench
