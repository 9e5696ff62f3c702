#pragma once
/// \file
/// The arm as it is drawn: straight segments along the DH table's d and a, one body per joint,
/// and the segment to the tool. The 3D view draws these, and the URDF export gives them to the
/// links as cylinder visuals, so both show the same arm.
///
/// Per joint i (frames {S_i} of forward kinematics at q):
/// - standard DH: from the origin of {S_{i-1}} along z_{i-1} by d_i, then along x_i by a_i to the
///   origin of {S_i}; both segments ride with link i;
/// - modified DH: from the origin of {S_{i-1}} along x_{i-1} by a, riding with link i - 1, then
///   along z_i by d to the origin of {S_i}, riding with link i;
/// and last from the origin of {S_n} to the tool point, riding with link n. A prismatic joint's d
/// is its variable: that segment is marked `travel` (its length changes with q).

#include "kinematics/forward_kinematics.hpp"

#include <vector>

namespace ms {

struct ArmSegment {
  Eigen::Vector3d from, to; ///< in the world, at q
  int link = 0;             ///< the link that carries it: 0 the base, i moved by joints 1..i
  bool travel = false;      ///< a prismatic joint's stroke, whose length is the joint variable
};

struct JointBody {
  Eigen::Vector3d origin; ///< a point on the joint's axis, in the world
  Eigen::Vector3d axis;   ///< unit axis (z of the frame that carries it)
  Eigen::Matrix3d frame;  ///< orientation of that frame (its z is the axis)
  bool revolute = true;
};

struct ArmGeometry {
  std::vector<ArmSegment> segments;
  std::vector<JointBody> joints; ///< one per joint, in order
};

/// The arm at the configuration `kinematics` holds (forwardKinematics() at q first); segments
/// shorter than `minLength` [m] are left out. Reuses `out`'s storage.
void armGeometry(const Robot& robot, const KinematicsData& kinematics,
                 const Eigen::Ref<const Eigen::VectorXd>& q, double minLength, ArmGeometry& out);

} // namespace ms
