#pragma once
/// \file
/// Validation of robots, tasks and joint vectors, with messages that name the field and say why.

#include "model/robot.hpp"
#include "model/task.hpp"

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace ms {

/// What is wrong, as a code a user interface can translate; `Problem::values` holds the numbers
/// that the English message quotes, in the order the message names them.
enum class ProblemCode {
  NotANumber,
  Infinite,
  NotRotation,
  NotSymmetric,
  NotPositiveSemiDefinite, ///< values: smallest principal moment
  TriangleInequality,      ///< values: largest, the other two principal moments
  NoJoints,
  TooManyJoints, ///< values: joints, maximum
  LinkCount,     ///< values: links, joints
  BadSign,       ///< values: the sign
  RevoluteTheta,
  PrismaticD,
  LimitsOrder,  ///< values: lower, upper
  NegativeMass, ///< values: mass
  NoComponent,
  OrientationWithoutRpy,
  NotPositive,
  // Design runs (design/design_service.hpp) and design spaces:
  NoFreeQuantity,
  NoSuchJoint,      ///< values: the 1-based joint number
  BoundsOrder,      ///< values: lower, upper (not finite or lower > upper)
  TooSmall,         ///< values: the value, the smallest allowed
  NegativeWeight,   ///< values: the weight
  NoWaypoints,
  CannotContinue,   ///< the algorithm keeps no checkpoint (only EvoNorm runs continue)
  NothingToContinue, ///< values: generations asked, generations already run
  CsvCells,          ///< values: the line (a waypoint line needs 3 or 6 cells)
  TooLarge,          ///< values: the value, the largest magnitude allowed
  TooLong,           ///< values: the length, the longest allowed
  TooManyWaypoints,  ///< values: waypoints, the most allowed
  BadCheckpoint,     ///< a checkpoint that does not belong to the run it would continue
  Negative,          ///< values: the value (must not be negative)
  TooManyShapes,     ///< values: shapes, the most allowed
  RegionCorners,     ///< a box region whose max corner is not above its min corner
  GciNeedsWeighted,  ///< the GCI asked of the thesis' fitness, which has no GCI term
  SegmentCount,      ///< values: segments, the segments the waypoints need
  PathNeedsWeighted, ///< path mode asked of the thesis' fitness, which has no path term
  NoPath,            ///< path mode on a task without a path
  BlendNeedsLin,     ///< a blend on a segment that is not LIN, or not followed by one
  // Drives (model/drive.hpp):
  DriveCount,          ///< values: drives, joints
  PeakBelowRating,     ///< values: peak, continuous (or rated) torque
  Efficiency,          ///< values: the efficiency (must be in (0, 1])
  EnvelopeOrder,       ///< values: the point (0-based); speeds must increase from 0
  GearboxKind,         ///< a screw on a revolute joint, or a rotary gearbox on a prismatic one
  NoSuchFrame,         ///< values: the frame, the largest frame (the number of joints)
  DrivesNeedPath,      ///< drive sizing in a design run without path mode
  NoCatalogue,         ///< drive sizing without a motor-gearbox pair for some joint's kind
  // Structure choices (design/design_space.hpp):
  ChoiceEmpty,          ///< a choice without values
  ChoiceValue,          ///< values: the value (not one the choice can take)
  ChoiceNeedsFree,      ///< a "free" option without the continuous quantity it leaves free
  ChoiceTwice,          ///< two choices of the same quantity
  TooFewJoints,         ///< values: the fewest joints, the task's constrained components
  ChoicesNeedAlgorithm, ///< structure choices asked of CMA-ES, which has no discrete variables
  StructureNeedsWeighted, ///< structure terms asked of the thesis' fitness, which has none
  TooManyLevels,          ///< values: the values a choice lists, the most allowed
  TooMuchMemory,          ///< values: the bytes a run needs, the bytes the machine has
};

/// Magnitudes beyond which a model is refused as physically absurd (and beyond which double
/// arithmetic in the kinematics and indices would no longer be right, e.g. a mass of 1e308
/// overflowing M to infinity): lengths [m], angles [rad], masses [kg], inertias [kg m^2],
/// gravity [m/s^2].
inline constexpr double kMaxLength = 1e4;
inline constexpr double kMaxAngle = 1e4;
inline constexpr double kMaxMass = 1e6;
inline constexpr double kMaxInertia = 1e9;
inline constexpr double kMaxGravity = 1e3;
/// Most waypoints of a task.
inline constexpr std::size_t kMaxWaypoints = 100000;
/// Longest name of a robot, joint or task [bytes]; a description may have 64 times as many.
inline constexpr std::size_t kMaxNameLength = 256;
/// Longest file name of a mesh [bytes], and most shapes of one body.
inline constexpr std::size_t kMaxMeshNameLength = 4096;
inline constexpr std::size_t kMaxShapes = 1000;

/// One thing wrong with a model: where (a path such as "joints[2].alpha"), why (an English
/// message), and the same as a code with its numbers.
struct Problem {
  std::string path;
  std::string message;
  ProblemCode code = ProblemCode::NotANumber;
  std::vector<double> values;
  std::string toString() const { return path.empty() ? message : path + ": " + message; }
};

/// Thrown when a model is used that fails validation; what() lists every problem.
class ValidationError : public std::invalid_argument {
public:
  explicit ValidationError(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return m_problems; }

private:
  std::vector<Problem> m_problems;
};

/// Every problem of the robot; empty when it is usable.
std::vector<Problem> validate(const Robot& robot);
/// Every problem of the task; empty when it is usable.
std::vector<Problem> validate(const Task& task);

/// Throws ValidationError if validate() finds anything.
void requireValid(const Robot& robot);
void requireValid(const Task& task);

/// Problems of a single inertia tensor about the centre of mass (symmetry, positive
/// semi-definiteness, triangle inequality of the principal moments), with `path` as prefix.
std::vector<Problem> validateInertia(const Eigen::Matrix3d& inertia, const std::string& path);

/// Problems of a motor or a gearbox of a drive or a catalogue, with `path` as prefix.
std::vector<Problem> validateMotor(const Motor& motor, const std::string& path);
std::vector<Problem> validateGearbox(const Gearbox& gearbox, const std::string& path);

/// Throws std::invalid_argument unless `values` has one finite entry per joint of `robot`;
/// `what` names the vector in the message ("q", "qd", ...).
void requireJointVector(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& values,
                        const char* what);

} // namespace ms
