#include "design/design_space.hpp"

#include "model/task.hpp"
#include "model/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

std::optional<DesignQuantity> choiceQuantity(ChoiceKind kind) {
  switch (kind) {
  case ChoiceKind::Alpha: return DesignQuantity::Alpha;
  case ChoiceKind::A: return DesignQuantity::A;
  case ChoiceKind::D: return DesignQuantity::D;
  default: return std::nullopt;
  }
}

std::string DesignChoice::name() const {
  if (kind == ChoiceKind::Joints) return "joints";
  if (kind == ChoiceKind::Type) return "type" + std::to_string(joint + 1);
  if (kind == ChoiceKind::Drive) return "drive" + std::to_string(joint + 1);
  return designQuantityName(*choiceQuantity(kind)) + std::to_string(joint + 1);
}

namespace {

/// The value a choice takes at level x (rounded and clamped: a design vector may come from a
/// file or from an algorithm that does not keep integers).
double choiceValue(const DesignChoice& c, double x) {
  const long k = std::clamp(std::lround(x), 0L, static_cast<long>(c.values.size()) - 1);
  return c.values[static_cast<std::size_t>(k)];
}

std::string formatted(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

} // namespace

Robot DesignSpace::robotAt(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Robot r = robot;
  const int nc = continuousSize();
  for (int i = 0; i < nc; ++i)
    slot(r, parameters[i]) = x(i);
  int joints = r.dof();
  // Types first: whether d is a constant of the row depends on them.
  for (int k = 0; k < discreteSize(); ++k) {
    const DesignChoice& c = choices[k];
    if (c.kind != ChoiceKind::Type) continue;
    const JointType type = choiceValue(c, x(nc + k)) > 0.5 ? JointType::Prismatic
                                                           : JointType::Revolute;
    Joint& j = r.joints.at(c.joint);
    // The joint variable's slot holds no constant (a free d or theta there is ignored).
    (type == JointType::Prismatic ? j.d : j.theta) = 0.0;
    if (type == j.type) continue;
    j.type = type;
    j.offset = 0.0;
    j.velocityLimit = j.effortLimit = std::numeric_limits<double>::infinity();
    j.lower = type == JointType::Prismatic ? prismaticLower : revoluteLower;
    j.upper = type == JointType::Prismatic ? prismaticUpper : revoluteUpper;
    if (c.joint < static_cast<int>(r.drives.size())) r.drives[c.joint].reset();
  }
  for (int k = 0; k < discreteSize(); ++k) {
    const DesignChoice& c = choices[k];
    const double v = choiceValue(c, x(nc + k));
    if (c.kind == ChoiceKind::Joints) {
      joints = static_cast<int>(v);
      continue;
    }
    if (c.kind == ChoiceKind::Drive) {
      if (!driveCatalogue) continue;
      const auto pairs = drivePairs(*driveCatalogue, r.joints.at(c.joint).isRevolute());
      if (pairs.empty()) continue;
      const auto& [m, g] = pairs[static_cast<std::size_t>(v) % pairs.size()];
      if (r.drives.empty()) r.drives.resize(r.joints.size());
      Drive d;
      d.motor = driveCatalogue->motors[m];
      d.gearbox = driveCatalogue->gearboxes[g];
      r.drives[static_cast<std::size_t>(c.joint)] = d;
      continue;
    }
    if (c.kind == ChoiceKind::Type || std::isnan(v)) continue;
    Joint& j = r.joints.at(c.joint);
    if (c.kind == ChoiceKind::D && !j.isRevolute()) continue; // d is the variable
    slot(r, {c.joint, *choiceQuantity(c.kind)}) = v;
  }
  if (joints < r.dof()) {
    r.joints.resize(static_cast<std::size_t>(joints));
    r.links.resize(static_cast<std::size_t>(joints));
    if (!r.drives.empty()) r.drives.resize(static_cast<std::size_t>(joints));
  }
  return r;
}

Eigen::VectorXd DesignSpace::vectorOf(const Robot& r) const {
  Eigen::VectorXd x(size());
  Robot copy = r;
  const int nc = continuousSize();
  for (int i = 0; i < nc; ++i)
    x(i) = parameters[i].joint < copy.dof() ? slot(copy, parameters[i]) : parameters[i].lower;
  for (int k = 0; k < discreteSize(); ++k) {
    const DesignChoice& c = choices[k];
    double v = 0.0;
    if (c.kind == ChoiceKind::Joints) v = r.dof();
    else if (c.joint >= r.dof()) v = std::numeric_limits<double>::quiet_NaN();
    else if (c.kind == ChoiceKind::Type) v = r.joints[c.joint].isRevolute() ? 0.0 : 1.0;
    else if (c.kind == ChoiceKind::Drive) v = 0.0; // (a robot's drive is not looked up)
    else v = slot(copy, {c.joint, *choiceQuantity(c.kind)});
    int level = -1;
    for (int l = 0; l < c.levels() && level < 0; ++l)
      if (std::abs(c.values[l] - v) <= 1e-12 * std::max(1.0, std::abs(v))) level = l;
    for (int l = 0; l < c.levels() && level < 0; ++l)
      if (std::isnan(c.values[l])) level = l;
    x(nc + k) = std::max(level, 0);
  }
  return x;
}

Eigen::VectorXd DesignSpace::lower() const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(size());
  for (int i = 0; i < continuousSize(); ++i)
    v(i) = parameters[i].lower;
  return v;
}

Eigen::VectorXd DesignSpace::upper() const {
  Eigen::VectorXd v(size());
  for (int i = 0; i < continuousSize(); ++i)
    v(i) = parameters[i].upper;
  for (int k = 0; k < discreteSize(); ++k)
    v(continuousSize() + k) = std::max(choices[k].levels() - 1, 0);
  return v;
}

std::vector<char> DesignSpace::activeMask(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<char> active(static_cast<std::size_t>(size()), 1);
  if (!hasChoices()) return active;
  const int nc = continuousSize();
  const Robot r = robotAt(x);
  auto choiceOf = [&](ChoiceKind kind, int joint) -> int {
    for (int k = 0; k < discreteSize(); ++k)
      if (choices[k].kind == kind && choices[k].joint == joint) return k;
    return -1;
  };
  const auto lastTwist = [&](int joint) { return lastTwistIgnored && joint == r.dof() - 1; };
  for (int i = 0; i < nc; ++i) {
    const DesignParameter& p = parameters[i];
    if (p.joint >= r.dof() || (p.quantity == DesignQuantity::Alpha && lastTwist(p.joint))) {
      active[i] = 0;
      continue;
    }
    const bool revolute = r.joints[p.joint].isRevolute();
    if ((p.quantity == DesignQuantity::D && !revolute) ||
        (p.quantity == DesignQuantity::Theta && revolute) ||
        (p.quantity == DesignQuantity::Offset && r.joints[p.joint].type != robot.joints[p.joint].type))
      active[i] = 0;
    for (ChoiceKind kind : {ChoiceKind::Alpha, ChoiceKind::A, ChoiceKind::D}) {
      const int k = choiceOf(kind, p.joint);
      if (k >= 0 && *choiceQuantity(kind) == p.quantity && !std::isnan(choiceValue(choices[k], x(nc + k))))
        active[i] = 0;
    }
  }
  for (int k = 0; k < discreteSize(); ++k) {
    const DesignChoice& c = choices[k];
    if (c.kind == ChoiceKind::Joints) continue;
    if (c.joint >= r.dof() || (c.kind == ChoiceKind::D && !r.joints[c.joint].isRevolute()) ||
        (c.kind == ChoiceKind::Alpha && lastTwist(c.joint)))
      active[nc + k] = 0;
  }
  return active;
}

Eigen::VectorXd DesignSpace::canonical(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Eigen::VectorXd c = x;
  const std::vector<char> active = activeMask(x);
  const Eigen::VectorXd lo = lower();
  for (int i = 0; i < size(); ++i)
    if (!active[i]) c(i) = lo(i);
  for (int k = 0; k < discreteSize(); ++k)
    c(continuousSize() + k) = std::round(c(continuousSize() + k));
  return c;
}

std::string DesignSpace::structureKey(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (!hasChoices()) return "";
  const Robot r = robotAt(x);
  const std::vector<char> active = activeMask(x);
  std::string key;
  for (const Joint& j : r.joints)
    key += j.isRevolute() ? 'R' : 'P';
  const int nc = continuousSize();
  std::vector<std::string> twist(static_cast<std::size_t>(r.dof()), "*");
  bool anyTwist = false;
  std::string zero;
  for (int k = 0; k < discreteSize(); ++k) {
    const DesignChoice& c = choices[k];
    if (c.kind == ChoiceKind::Joints || c.kind == ChoiceKind::Type ||
        c.kind == ChoiceKind::Drive || !active[nc + k])
      continue; // a drive is a component of the structure, not the structure
    const double v = choiceValue(c, x(nc + k));
    if (c.kind == ChoiceKind::Alpha) {
      twist[static_cast<std::size_t>(c.joint)] =
          std::isnan(v) ? "free" : formatted(v * 180.0 / M_PI);
      anyTwist = true;
    } else if (v == 0.0) {
      zero += (zero.empty() ? " zero " : ",") + c.name();
    } else if (!std::isnan(v)) {
      zero += (zero.empty() ? " " : ",") + c.name() + "=" + formatted(v);
    }
  }
  if (anyTwist) {
    key += " alpha ";
    for (std::size_t i = 0; i < twist.size(); ++i)
      key += (i ? "," : "") + twist[i];
  }
  return key + zero;
}

bool DesignSpace::hasDriveChoices() const {
  return std::any_of(choices.begin(), choices.end(),
                     [](const DesignChoice& c) { return c.kind == ChoiceKind::Drive; });
}

DesignSpace DesignSpace::forTask(const Task& task) const {
  DesignSpace s = *this;
  s.lastTwistIgnored = false;
  if (robot.convention != DhConvention::Standard || task.path) return s;
  for (const Waypoint& w : task.waypoints)
    if (w.constrained.anyOrientation()) return s;
  const Eigen::Vector3d t = robot.tool.translation();
  if (t.y() != 0.0 || t.z() != 0.0) return s;
  // Every number of joints the space allows ends at some link: each must be symmetric.
  for (int n = minJoints(); n <= maxJoints(); ++n) {
    const Link& l = robot.links.at(static_cast<std::size_t>(n - 1));
    const Eigen::Matrix3d& I = l.inertia;
    if (l.com.y() != 0.0 || l.com.z() != 0.0 || I(1, 1) != I(2, 2) || I(0, 1) != 0.0 ||
        I(0, 2) != 0.0 || I(1, 2) != 0.0)
      return s;
    for (const DesignParameter& p : parameters)
      if (p.joint == n - 1 && (p.quantity == DesignQuantity::ComY || p.quantity == DesignQuantity::ComZ))
        return s;
  }
  s.lastTwistIgnored = true;
  return s;
}

int DesignSpace::minJoints() const {
  int n = robot.dof();
  for (const DesignChoice& c : choices)
    if (c.kind == ChoiceKind::Joints && !c.values.empty())
      n = static_cast<int>(*std::min_element(c.values.begin(), c.values.end()));
  return n;
}

int DesignSpace::maxJoints() const {
  int n = robot.dof();
  for (const DesignChoice& c : choices)
    if (c.kind == ChoiceKind::Joints && !c.values.empty())
      n = static_cast<int>(*std::max_element(c.values.begin(), c.values.end()));
  return std::min(n, robot.dof());
}

std::vector<Problem> DesignSpace::problems() const {
  std::vector<Problem> out;
  for (Problem p : validate(robot)) {
    p.path = "template" + (p.path.empty() ? "" : "." + p.path);
    out.push_back(std::move(p));
  }
  if (parameters.empty() && choices.empty())
    out.push_back({"", "no quantity is free", ProblemCode::NoFreeQuantity, {}});
  auto typeChosen = [&](int joint) {
    for (const DesignChoice& c : choices)
      if (c.kind == ChoiceKind::Type && c.joint == joint) return true;
    return false;
  };
  for (std::size_t k = 0; k < choices.size(); ++k) {
    const DesignChoice& c = choices[k];
    const std::string n = c.name();
    for (std::size_t m = 0; m < k; ++m)
      if (choices[m].kind == c.kind && (c.kind == ChoiceKind::Joints || choices[m].joint == c.joint))
        out.push_back({n, "is chosen twice", ProblemCode::ChoiceTwice, {}});
    if (c.kind != ChoiceKind::Joints && (c.joint < 0 || c.joint >= robot.dof())) {
      out.push_back({n, "there is no joint " + std::to_string(c.joint + 1),
                     ProblemCode::NoSuchJoint, {static_cast<double>(c.joint + 1)}});
      continue;
    }
    if (c.values.empty()) {
      out.push_back({n, "a choice needs at least one value", ProblemCode::ChoiceEmpty, {}});
      continue;
    }
    const int most = c.kind == ChoiceKind::Drive ? kMaxDriveLevels : kMaxChoiceLevels;
    if (c.levels() > most) {
      out.push_back({n,
                     "has " + std::to_string(c.levels()) + " values; at most " +
                         std::to_string(most) + " are allowed",
                     ProblemCode::TooManyLevels,
                     {static_cast<double>(c.levels()), static_cast<double>(most)}});
      continue;
    }
    for (double v : c.values) {
      bool ok = true;
      switch (c.kind) {
      case ChoiceKind::Joints: ok = v == std::round(v) && v >= 1 && v <= robot.dof(); break;
      case ChoiceKind::Type: ok = v == 0.0 || v == 1.0; break;
      case ChoiceKind::Drive: ok = v == std::round(v) && v >= 0 && v < kMaxDriveLevels; break;
      case ChoiceKind::Alpha: ok = std::isnan(v) || std::abs(v) <= kMaxAngle; break;
      default: ok = std::isnan(v) || std::abs(v) <= kMaxLength; break;
      }
      if (!ok) {
        out.push_back({n, formatted(v) + " is not a value this choice can take",
                       ProblemCode::ChoiceValue, {v}});
        continue;
      }
      if (!std::isnan(v) || c.kind == ChoiceKind::Joints || c.kind == ChoiceKind::Type ||
          c.kind == ChoiceKind::Drive)
        continue;
      bool free = false;
      for (const DesignParameter& p : parameters)
        free = free || (p.joint == c.joint && p.quantity == *choiceQuantity(c.kind));
      if (!free)
        out.push_back({n, std::string("the option \"free\" needs ") + designQuantityName(*choiceQuantity(c.kind)) +
                              std::to_string(c.joint + 1) + " free with bounds",
                       ProblemCode::ChoiceNeedsFree, {}});
    }
    if (c.kind == ChoiceKind::Drive &&
        (!driveCatalogue || drivePairs(*driveCatalogue, robot.joints[c.joint].isRevolute()).empty()))
      out.push_back({n, "a drive choice needs a drive catalogue with a motor and gearbox for the "
                        "joint's kind",
                     ProblemCode::NoCatalogue, {}});
    if (c.kind == ChoiceKind::D && !robot.joints[c.joint].isRevolute() && !typeChosen(c.joint))
      out.push_back({n, "d is the variable of a prismatic joint; free its offset instead",
                     ProblemCode::PrismaticD, {}});
  }
  if (std::any_of(choices.begin(), choices.end(),
                  [](const DesignChoice& c) { return c.kind == ChoiceKind::Type; }) &&
      !(prismaticLower < prismaticUpper && revoluteLower < revoluteUpper))
    out.push_back({"structure", "the limits of a joint whose type changes need lower < upper",
                   ProblemCode::LimitsOrder, {prismaticLower, prismaticUpper}});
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
    if (p.quantity == DesignQuantity::Theta && j.isRevolute() && !typeChosen(p.joint))
      out.push_back({n, "theta is the variable of a revolute joint; free its offset instead",
                     ProblemCode::RevoluteTheta, {}});
    if (p.quantity == DesignQuantity::D && !j.isRevolute() && !typeChosen(p.joint))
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
