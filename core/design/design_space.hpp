#pragma once
/// \file
/// The design space of an optimisation: a robot template (joint types fixed) and which of its
/// quantities are free, with bounds. A design vector maps to a robot and back.

#include "model/robot.hpp"
#include "model/validation.hpp"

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

struct DesignSpace {
  Robot robot; ///< template: every fixed quantity keeps its value
  std::vector<DesignParameter> parameters;

  int size() const { return static_cast<int>(parameters.size()); }
  /// The template with the free quantities set from x (size size()).
  Robot robotAt(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// The free quantities of a robot with the template's structure.
  Eigen::VectorXd vectorOf(const Robot& robot) const;
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;

  /// Every problem of the space (invalid template, bounds, a quantity that is a joint variable),
  /// with paths "template.joints[1].a" or the quantity's name ("a2").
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
