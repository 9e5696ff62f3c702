#pragma once
// Helpers of the URDF tests: kdl_parser chains and poses, random joint values, commands.

#include "kdl_oracle.hpp"
#include "test_support.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace ms::test {

inline constexpr double kTol = 1e-9;

inline KDL::JntArray toKdl(const Eigen::VectorXd& q) {
  KDL::JntArray k(static_cast<unsigned>(q.size()));
  k.data = q;
  return k;
}

/// The chain from `root` to `tip` of a URDF document, through kdl_parser.
inline KDL::Chain kdlChain(const std::string& xml, const std::string& root, const std::string& tip) {
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromString(xml, tree));
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(root, tip, chain)) << root << " -> " << tip;
  return chain;
}

/// Pose of the chain's segment called `segment` (or the tip when empty) at q.
inline Eigen::Isometry3d kdlPose(const KDL::Chain& chain, const Eigen::VectorXd& q,
                          const std::string& segment = "") {
  int count = static_cast<int>(chain.getNrOfSegments());
  if (!segment.empty())
    for (unsigned s = 0; s < chain.getNrOfSegments(); ++s)
      if (chain.getSegment(s).getName() == segment) count = static_cast<int>(s) + 1;
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame f;
  EXPECT_GE(fk.JntToCart(toKdl(q), f, count), 0);
  return fromKdl(f);
}

inline Eigen::VectorXd randomQ(std::mt19937_64& rng, const Robot& robot) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    q(i) = robot.joints[i].isRevolute() ? uniform(rng, -M_PI, M_PI) : uniform(rng, -0.5, 0.5);
  return q;
}

inline ::testing::AssertionResult samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                    double tol = kTol) {
  return compareMatrices(a.matrix(), b.matrix(), tol);
}

/// Runs a command and returns its exit status and output.
inline std::pair<int, std::string> runCommand(const std::string& cmd) {
  std::string out;
  FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, out};
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    out.append(buf.data(), n);
  const int st = ::pclose(pipe);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

} // namespace ms::test
