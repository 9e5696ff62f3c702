#include "design/design_space.hpp"

#include "model/validation.hpp"

#include <cmath>

namespace ms {
namespace {

double& slot(Robot& r, const DesignParameter& p) {
  Joint& j = r.joints.at(p.joint);
  Link& l = r.links.at(p.joint);
  switch (p.quantity) {
  case DesignQuantity::Theta: return j.theta;
  case DesignQuantity::D: return j.d;
  case DesignQuantity::A: return j.a;
  case DesignQuantity::Alpha: return j.alpha;
  case DesignQuantity::Offset: return j.offset;
  case DesignQuantity::Mass: return l.mass;
  case DesignQuantity::ComX: return l.com.x();
  case DesignQuantity::ComY: return l.com.y();
  case DesignQuantity::ComZ: return l.com.z();
  }
  return j.a;
}

} // namespace

const char* designQuantityName(DesignQuantity q) {
  switch (q) {
  case DesignQuantity::Theta: return "theta";
  case DesignQuantity::D: return "d";
  case DesignQuantity::A: return "a";
  case DesignQuantity::Alpha: return "alpha";
  case DesignQuantity::Offset: return "offset";
  case DesignQuantity::Mass: return "mass";
  case DesignQuantity::ComX: return "com_x";
  case DesignQuantity::ComY: return "com_y";
  case DesignQuantity::ComZ: return "com_z";
  }
  return "?";
}

std::string DesignParameter::name() const {
  return designQuantityName(quantity) + std::to_string(joint + 1);
}

Robot DesignSpace::robotAt(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Robot r = robot;
  for (int i = 0; i < size(); ++i)
    slot(r, parameters[i]) = x(i);
  return r;
}

Eigen::VectorXd DesignSpace::vectorOf(const Robot& r) const {
  Eigen::VectorXd x(size());
  Robot copy = r;
  for (int i = 0; i < size(); ++i)
    x(i) = slot(copy, parameters[i]);
  return x;
}

Eigen::VectorXd DesignSpace::lower() const {
  Eigen::VectorXd v(size());
  for (int i = 0; i < size(); ++i)
    v(i) = parameters[i].lower;
  return v;
}

Eigen::VectorXd DesignSpace::upper() const {
  Eigen::VectorXd v(size());
  for (int i = 0; i < size(); ++i)
    v(i) = parameters[i].upper;
  return v;
}

std::vector<Problem> DesignSpace::problems() const {
  std::vector<Problem> out;
  for (Problem p : validate(robot)) {
    p.path = "template" + (p.path.empty() ? "" : "." + p.path);
    out.push_back(std::move(p));
  }
  if (parameters.empty())
    out.push_back({"", "no quantity is free", ProblemCode::NoFreeQuantity, {}});
  for (const DesignParameter& p : parameters) {
    const std::string n = p.name();
    if (p.joint < 0 || p.joint >= robot.dof()) {
      out.push_back({n, "there is no joint " + std::to_string(p.joint + 1),
                     ProblemCode::NoSuchJoint, {static_cast<double>(p.joint + 1)}});
      continue;
    }
    if (!(p.lower <= p.upper) || !std::isfinite(p.lower) || !std::isfinite(p.upper))
      out.push_back({n, "the bounds must be finite with lower <= upper", ProblemCode::BoundsOrder,
                     {p.lower, p.upper}});
    const Joint& j = robot.joints[p.joint];
    if (p.quantity == DesignQuantity::Theta && j.isRevolute())
      out.push_back({n, "theta is the variable of a revolute joint; free its offset instead",
                     ProblemCode::RevoluteTheta, {}});
    if (p.quantity == DesignQuantity::D && !j.isRevolute())
      out.push_back({n, "d is the variable of a prismatic joint; free its offset instead",
                     ProblemCode::PrismaticD, {}});
    if (p.quantity == DesignQuantity::Mass && p.lower < 0.0)
      out.push_back({n, "a mass cannot be negative", ProblemCode::NegativeMass, {p.lower}});
  }
  return out;
}

std::vector<DesignParameter> DesignSpace::freeableQuantities(const Robot& r) {
  std::vector<DesignParameter> out;
  for (int i = 0; i < r.dof(); ++i) {
    out.push_back({i, r.joints[i].isRevolute() ? DesignQuantity::D : DesignQuantity::Theta});
    for (DesignQuantity q : {DesignQuantity::A, DesignQuantity::Alpha, DesignQuantity::Offset})
      out.push_back({i, q});
  }
  for (int i = 0; i < r.dof(); ++i)
    for (DesignQuantity q :
         {DesignQuantity::Mass, DesignQuantity::ComX, DesignQuantity::ComY, DesignQuantity::ComZ})
      out.push_back({i, q});
  return out;
}

bool DesignSpace::isLength(const Robot& r, const DesignParameter& p) {
  switch (p.quantity) {
  case DesignQuantity::D:
  case DesignQuantity::A:
  case DesignQuantity::ComX:
  case DesignQuantity::ComY:
  case DesignQuantity::ComZ: return true;
  case DesignQuantity::Offset: return !r.joints.at(p.joint).isRevolute();
  default: return false;
  }
}

double DesignSpace::valueOf(const Robot& r, const DesignParameter& p) {
  Robot copy = r;
  return slot(copy, p);
}

DesignParameter DesignSpace::withDefaultBounds(const Robot& r, int joint, DesignQuantity quantity) {
  DesignParameter p{joint, quantity};
  double total = 0.0;
  for (const Joint& j : r.joints)
    total += std::abs(j.a) + std::abs(j.d);
  const double span = std::max(0.25 * total, 1e-3);
  const double v = valueOf(r, p);
  if (quantity == DesignQuantity::Mass) {
    p.lower = v > 0 ? v / 4 : 0.0;
    p.upper = v > 0 ? 4 * v : 1.0;
  } else if (isLength(r, p)) {
    const double w = std::max(std::abs(v), span);
    p.lower = v - w;
    p.upper = v + w;
  } else {
    p.lower = v - M_PI / 2;
    p.upper = v + M_PI / 2;
  }
  return p;
}

DesignSpace DesignSpace::thesisDefault(const Robot& robot) {
  DesignSpace s;
  s.robot = robot;
  for (int i = 0; i < robot.dof(); ++i) {
    if (robot.joints[i].isRevolute())
      s.parameters.push_back(withDefaultBounds(robot, i, DesignQuantity::D));
    s.parameters.push_back(withDefaultBounds(robot, i, DesignQuantity::A));
  }
  for (int i = 0; i < robot.dof(); ++i)
    s.parameters.push_back(withDefaultBounds(robot, i, DesignQuantity::Mass));
  return s;
}

} // namespace ms
