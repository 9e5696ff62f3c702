#include "ik/evonorm_ik.hpp"

#include <cmath>

namespace ms {

IkResult solveIkEvoNorm(const Robot& robot, const Waypoint& target, const EvoNormOptions& options) {
  const int n = robot.dof();
  const double reach = std::max(lengthScale(robot), 1.0);
  Eigen::VectorXd lower(n), upper(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    const double span = j.isRevolute() ? M_PI : reach;
    lower(i) = std::isfinite(j.lower) ? j.lower : -span;
    upper(i) = std::isfinite(j.upper) ? j.upper : span;
  }
  KinematicsData kin;
  auto cost = [&](const Eigen::VectorXd& q) {
    forwardKinematics(robot, q, kin);
    return poseError(kin.tool, target).weightedSquared;
  };
  const EvoNormResult found = evoNormMinimize(cost, lower, upper, options);
  IkResult r;
  forwardKinematics(robot, found.best, kin);
  const PoseError e = poseError(kin.tool, target);
  r.best = {found.best, e.position, e.orientation, found.generations};
  r.reached = kin.tool;
  r.starts = found.evaluations;
  r.iterations = found.generations;
  r.status = e.within(target) ? IkStatus::Converged : IkStatus::Unreachable;
  if (r.status == IkStatus::Converged) r.solutions.push_back(r.best);
  return r;
}

} // namespace ms
