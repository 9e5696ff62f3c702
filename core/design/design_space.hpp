#pragma once
/// \file
/// The design space of an optimisation: a robot template, which of its quantities are free,
/// with bounds, and which are chosen from a set (structure-free design: the number of joints,
/// a joint's type, a twist or a length from a few values). A design vector holds the continuous
/// quantities first, then one level (0, 1, ...) per choice, and maps to a robot and back.

#include "model/robot.hpp"
#include "model/validation.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ms {

enum class DesignQuantity { Theta, D, A, Alpha, Offset, Mass, ComX, ComY, ComZ };

/// "theta", "d", "a", "alpha", "offset", "mass", "com_x", "com_y", "com_z".
const char* designQuantityName(DesignQuantity q);

struct DesignParameter {
  int joint = 0; ///< 0-based joint (or link) index
  DesignQuantity quantity = DesignQuantity::A;
  double lower = 0.0, upper = 0.0;
  std::string name() const; ///< e.g. "a2", "mass3"
};

/// What a discrete gene chooses.
enum class ChoiceKind { Joints, Type, Alpha, A, D, Drive };

/// A discrete gene: the number of joints, or one joint's type, twist or length from a set.
struct DesignChoice {
  ChoiceKind kind = ChoiceKind::Alpha;
  int joint = 0; ///< 0-based joint (not used by Joints)
  /// Joints: the numbers of joints (the template's first ones are kept); Type: 0 revolute,
  /// 1 prismatic; Alpha [rad], A, D [m]: the values, where NaN stands for "free" (the continuous
  /// parameter of the same quantity and joint then decides); Drive: indices into the space's
  /// drivePairs() for the joint's type (taken modulo their number when a type choice changes
  /// the joint's kind).
  std::vector<double> values;
  int levels() const { return static_cast<int>(values.size()); }
  /// "joints", "type2", "alpha3", "a4", "d5", "drive2".
  std::string name() const;
};

/// Most values one choice may list (a larger set is a continuous quantity in disguise); a drive
/// choice lists the catalogue's pairs, at most kMaxDriveLevels.
inline constexpr int kMaxChoiceLevels = 64;
inline constexpr int kMaxDriveLevels = 100000;

/// The quantity a twist or length choice sets (Alpha, A, D); nullopt for Joints and Type.
std::optional<DesignQuantity> choiceQuantity(ChoiceKind kind);

struct DesignSpace {
  Robot robot; ///< template: every fixed quantity keeps its value
  std::vector<DesignParameter> parameters;
  std::vector<DesignChoice> choices;
  /// Joint limits of a joint whose type a choice turns into the other one (a joint that keeps
  /// the template's type keeps its limits): [m] for prismatic, [rad] for revolute. Such a joint
  /// also loses its velocity and effort limits and its drive (their units change).
  double prismaticLower = 0.0, prismaticUpper = 1.0;
  double revoluteLower = -M_PI, revoluteUpper = M_PI;
  /// When the task cannot tell the last joint's twist apart (forTask()): a choice or free
  /// quantity of the last joint's alpha is then inactive, and structures that differ only there
  /// are one structure.
  bool lastTwistIgnored = false;
  /// The catalogue of Drive choices (set by the front end with the run's drive catalogue).
  std::shared_ptr<const DriveCatalogue> driveCatalogue;

  /// This space for `task`: lastTwistIgnored set when, in the standard convention, the last
  /// twist only turns the tool frame about its own x axis and nothing the task or the indices
  /// see depends on that turn: no orientation row is constrained, there is no timed path (its
  /// payload turns with the tool), the tool point lies on that x axis, and the last link's
  /// centre of mass lies on it with an inertia symmetric about it (its y and z centre of mass
  /// not free). Then the position, the position rows of the Jacobian and the dynamics are the
  /// same for every value of that twist.
  DesignSpace forTask(const Task& task) const;

  /// Continuous quantities and choices.
  int size() const { return static_cast<int>(parameters.size() + choices.size()); }
  int continuousSize() const { return static_cast<int>(parameters.size()); }
  int discreteSize() const { return static_cast<int>(choices.size()); }
  bool hasChoices() const { return !choices.empty(); }
  /// Whether some choice picks a joint's drive (the run then checks drives, not sizes them).
  bool hasDriveChoices() const;
  /// The template with the free quantities set from x (size size()) and then the choices
  /// applied: types, twists and lengths, then the number of joints (the first ones are kept).
  Robot robotAt(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The free quantities of a robot, and the level of each choice whose value it has (else the
  /// "free" level, else 0).
  Eigen::VectorXd vectorOf(const Robot& robot) const;
  /// Bounds; a choice's are 0 and its levels - 1.
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;

  /// Which entries of x mean something for its structure: not a quantity or a choice of a joint
  /// that x leaves out, not d of a joint x makes prismatic (d is its variable), not a continuous
  /// quantity whose choice takes a fixed value.
  std::vector<char> activeMask(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// x with every inactive entry at its lower bound: equal robots, equal vectors.
  Eigen::VectorXd canonical(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The structure x chooses, e.g. "RRPR alpha 90,0,*,0 zero a3,d4": the joint types, the twist
  /// of each joint in degrees ("*": not chosen, "free": the free option), and the lengths chosen
  /// zero (a length chosen from other values: "a3=0.2"). Without choices: "" (one structure).
  std::string structureKey(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// Fewest and most joints a design of the space has.
  int minJoints() const;
  int maxJoints() const;

  /// Every problem of the space (invalid template, bounds, a quantity that is a joint variable,
  /// a choice without values or with a value it cannot take), with paths
  /// "template.joints[1].a" or the quantity's or choice's name ("a2", "type3").
  std::vector<Problem> problems() const;

  /// Every quantity of `robot` a design can free, in DH-table order: per joint d (revolute) or
  /// theta (prismatic), a, alpha and offset, then per link the mass and the centre of mass.
  static std::vector<DesignParameter> freeableQuantities(const Robot& robot);
  /// A quantity with its default bounds around the robot's value v: lengths (d, a, a
  /// prismatic offset, centre of mass) within [v - s, v + s], s = max(|v|, span), span a quarter
  /// of the robot's summed lengths; masses within [m / 4, 4 m] ([0, 1] kg for a massless link);
  /// angles within [v - pi/2, v + pi/2].
  static DesignParameter withDefaultBounds(const Robot& robot, int joint, DesignQuantity quantity);
  /// True for the quantities measured in metres.
  static bool isLength(const Robot& robot, const DesignParameter& p);
  /// The robot's value of one quantity.
  static double valueOf(const Robot& robot, const DesignParameter& p);

  /// The thesis' choice: every constant length of the DH table (d of revolute joints, a of all)
  /// and every link mass free, with withDefaultBounds().
  static DesignSpace thesisDefault(const Robot& robot);
};

} // namespace ms
