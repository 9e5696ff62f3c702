#include "model/validation.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace ms {
namespace {

std::string joinProblems(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += "; ";
    text += p.toString();
  }
  return text;
}

std::string indexed(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

class Checker {
public:
  explicit Checker(std::vector<Problem>& out) : m_out(out) {}

  void add(std::string path, ProblemCode code, std::string message,
           std::vector<double> values = {}) {
    m_out.push_back({std::move(path), std::move(message), code, std::move(values)});
  }
  void nonFinite(const std::string& path, double v) {
    if (std::isnan(v))
      add(path, ProblemCode::NotANumber, "is not a number (NaN)");
    else
      add(path, ProblemCode::Infinite, "is infinite");
  }
  bool finite(const std::string& path, double v) {
    if (std::isfinite(v)) return true;
    nonFinite(path, v);
    return false;
  }
  template <typename Derived>
  bool finite(const std::string& path, const Eigen::MatrixBase<Derived>& m) {
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        if (!std::isfinite(m(r, c))) {
          std::string where =
              path + "[" + std::to_string(m.cols() == 1 ? r : r * m.cols() + c) + "]";
          nonFinite(where, m(r, c));
          return false;
        }
    return true;
  }

  /// A finite value within +-limit; `unit` for the message.
  bool within(const std::string& path, double v, double limit, const char* unit) {
    if (!finite(path, v)) return false;
    if (std::abs(v) <= limit) return true;
    add(path, ProblemCode::TooLarge,
        "is " + fmt(v) + " " + unit + "; more than " + fmt(limit) + " " + unit +
            " is not a physical robot",
        {v, limit});
    return false;
  }
  template <typename Derived>
  bool within(const std::string& path, const Eigen::MatrixBase<Derived>& m, double limit,
              const char* unit) {
    if (!finite(path, m)) return false;
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        if (!within(path + "[" + std::to_string(m.cols() == 1 ? r : r * m.cols() + c) + "]",
                    m(r, c), limit, unit))
          return false;
    return true;
  }
  void name(const std::string& path, const std::string& text, std::size_t limit) {
    if (text.size() > limit)
      add(path, ProblemCode::TooLong,
          "is " + std::to_string(text.size()) + " bytes long; at most " + std::to_string(limit) +
              " are allowed",
          {static_cast<double>(text.size()), static_cast<double>(limit)});
  }

private:
  std::vector<Problem>& m_out;
};

void validateTransform(Checker& check, const Eigen::Isometry3d& X, const std::string& path) {
  if (!check.finite(path, X.matrix())) return;
  if (!check.within(path + ".xyz", Eigen::Vector3d(X.translation()), kMaxLength, "m")) return;
  const Eigen::Matrix3d R = X.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      R.determinant() < 0.0)
    check.add(path, ProblemCode::NotRotation, "rotation part is not a proper rotation matrix");
}

void validateShapes(Checker& check, const std::vector<Shape>& shapes, const std::string& path) {
  if (shapes.size() > kMaxShapes) {
    check.add(path, ProblemCode::TooManyShapes,
              "has " + std::to_string(shapes.size()) + " shapes; at most " +
                  std::to_string(kMaxShapes) + " are allowed",
              {static_cast<double>(shapes.size()), static_cast<double>(kMaxShapes)});
    return;
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    const std::string p = indexed(path, i);
    validateTransform(check, s.origin, p + ".origin");
    check.name(p + ".mesh", s.mesh, kMaxMeshNameLength);
    check.name(p + ".material", s.material, kMaxNameLength);
    auto positive = [&](const std::string& where, double v) {
      if (check.within(where, v, kMaxLength, "m") && !(v > 0.0))
        check.add(where, ProblemCode::NotPositive, "must be positive");
    };
    switch (s.kind) {
    case Shape::Kind::Mesh: // a scale
      for (int k = 0; k < 3; ++k)
        if (!check.within(p + ".size[" + std::to_string(k) + "]", s.size(k), kMaxLength, "m"))
          break;
      break;
    case Shape::Kind::Box:
      for (int k = 0; k < 3; ++k)
        positive(p + ".size[" + std::to_string(k) + "]", s.size(k));
      break;
    case Shape::Kind::Cylinder:
      positive(p + ".length", s.length);
      [[fallthrough]];
    case Shape::Kind::Sphere: positive(p + ".radius", s.radius); break;
    }
    for (std::size_t k = 0; s.hasColor && k < 4; ++k) {
      const std::string where = p + ".rgba[" + std::to_string(k) + "]";
      if (!check.finite(where, s.color[k])) continue;
      if (s.color[k] < 0.0)
        check.add(where, ProblemCode::Negative, "must not be negative (" + fmt(s.color[k]) + ")",
                  {s.color[k]});
      else if (s.color[k] > 1.0)
        check.add(where, ProblemCode::TooLarge,
                  "is " + fmt(s.color[k]) + "; a colour component is at most 1", {s.color[k], 1.0});
    }
  }
}

} // namespace

ValidationError::ValidationError(std::vector<Problem> problems)
    : std::invalid_argument(joinProblems(problems)), m_problems(std::move(problems)) {}

std::vector<Problem> validateInertia(const Eigen::Matrix3d& I, const std::string& path) {
  std::vector<Problem> out;
  Checker check(out);
  if (!check.finite(path, I)) return out;
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  const double tol = 1e-9 * scale;
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > tol) {
    check.add(path, ProblemCode::NotSymmetric,
              "is not symmetric (ixy, ixz, iyz must equal iyx, izx, izy)");
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues(); // ascending
  if (p(2) > kMaxInertia) {
    check.add(path, ProblemCode::TooLarge,
              "has a principal moment of " + fmt(p(2)) + " kg m^2; more than " +
                  fmt(kMaxInertia) + " kg m^2 is not a physical robot",
              {p(2), kMaxInertia});
    return out;
  }
  if (p(0) < -tol) {
    check.add(path, ProblemCode::NotPositiveSemiDefinite,
              "is not positive semi-definite (smallest principal moment " + fmt(p(0)) +
                  " kg m^2 is negative)",
              {p(0)});
    return out;
  }
  // The largest principal moment may not exceed the sum of the other two (equality: a rod or a
  // flat plate). Otherwise no distribution of mass has this inertia.
  if (p(2) > p(0) + p(1) + tol)
    check.add(path, ProblemCode::TriangleInequality,
              "violates the triangle inequality of principal moments: " + fmt(p(2)) + " > " +
                  fmt(p(0)) + " + " + fmt(p(1)) + " kg m^2, which no body can have",
              {p(2), p(0), p(1)});
  return out;
}

namespace {

/// A value that must be finite, within +-limit and > 0 (or >= 0 when zero is allowed).
void positiveValue(Checker& check, const std::string& path, double v, double limit,
                   const char* unit, bool zeroAllowed = false) {
  if (!check.within(path, v, limit, unit)) return;
  if (zeroAllowed ? v < 0.0 : !(v > 0.0))
    check.add(path, zeroAllowed ? ProblemCode::Negative : ProblemCode::NotPositive,
              zeroAllowed ? "must not be negative (" + fmt(v) + ")"
                          : "must be positive, not " + fmt(v),
              {v});
}

/// Most torque [N m or N], speed [rad/s] and ratio a drive may have, as physical bounds.
constexpr double kMaxTorque = 1e8;
constexpr double kMaxSpeed = 1e6;
constexpr double kMaxRatio = 1e7;

void validatePrice(Checker& check, const std::string& path, double price) {
  if (std::isnan(price)) return; // not given
  positiveValue(check, path, price, 1e12, "", true);
}

} // namespace

std::vector<Problem> validateMotor(const Motor& m, const std::string& path) {
  std::vector<Problem> out;
  Checker check(out);
  check.name(path + ".name", m.name, kMaxNameLength);
  check.name(path + ".manufacturer", m.manufacturer, kMaxNameLength);
  check.name(path + ".kind", m.kind, kMaxNameLength);
  check.name(path + ".datasheet", m.datasheet, 64 * kMaxNameLength);
  positiveValue(check, path + ".rotor_inertia", m.rotorInertia, kMaxInertia, "kg m^2", true);
  positiveValue(check, path + ".continuous_torque", m.continuousTorque, kMaxTorque, "N m");
  positiveValue(check, path + ".peak_torque", m.peakTorque, kMaxTorque, "N m");
  positiveValue(check, path + ".max_speed", m.maxSpeed, kMaxSpeed, "rad/s");
  positiveValue(check, path + ".mass", m.mass, kMaxMass, "kg", true);
  positiveValue(check, path + ".torque_constant", m.torqueConstant, kMaxTorque, "N m/A", true);
  validatePrice(check, path + ".price", m.price);
  if (m.peakTorque < m.continuousTorque)
    check.add(path + ".peak_torque", ProblemCode::PeakBelowRating,
              "the peak torque " + fmt(m.peakTorque) + " N m is below the continuous torque " +
                  fmt(m.continuousTorque) + " N m",
              {m.peakTorque, m.continuousTorque});
  for (std::size_t k = 0; k < m.envelope.size(); ++k) {
    const std::string p = indexed(path + ".envelope", k);
    const auto [speed, torque] = m.envelope[k];
    positiveValue(check, p + "[0]", speed, kMaxSpeed, "rad/s", true);
    positiveValue(check, p + "[1]", torque, kMaxTorque, "N m", true);
    if ((k == 0 && speed != 0.0) || (k > 0 && !(speed > m.envelope[k - 1].first)))
      check.add(p, ProblemCode::EnvelopeOrder,
                k == 0 ? "the envelope must start at speed 0, not " + fmt(speed) + " rad/s"
                       : "the speeds must increase: " + fmt(speed) + " rad/s follows " +
                             fmt(m.envelope[k - 1].first) + " rad/s",
                {static_cast<double>(k)});
    if (torque > m.peakTorque)
      check.add(p + "[1]", ProblemCode::TooLarge,
                "is " + fmt(torque) + " N m, above the peak torque " + fmt(m.peakTorque) + " N m",
                {torque, m.peakTorque});
    if (speed > m.maxSpeed)
      check.add(p + "[0]", ProblemCode::TooLarge,
                "is " + fmt(speed) + " rad/s, above the maximum speed " + fmt(m.maxSpeed) +
                    " rad/s",
                {speed, m.maxSpeed});
  }
  return out;
}

std::vector<Problem> validateGearbox(const Gearbox& g, const std::string& path) {
  std::vector<Problem> out;
  Checker check(out);
  check.name(path + ".name", g.name, kMaxNameLength);
  check.name(path + ".manufacturer", g.manufacturer, kMaxNameLength);
  check.name(path + ".kind", g.kind, kMaxNameLength);
  check.name(path + ".datasheet", g.datasheet, 64 * kMaxNameLength);
  positiveValue(check, path + ".ratio", g.ratio, kMaxRatio, "");
  if (check.finite(path + ".efficiency", g.efficiency) &&
      !(g.efficiency > 0.0 && g.efficiency <= 1.0))
    check.add(path + ".efficiency", ProblemCode::Efficiency,
              "must be above 0 and at most 1, not " + fmt(g.efficiency), {g.efficiency});
  positiveValue(check, path + ".inertia", g.inertia, kMaxInertia, "kg m^2", true);
  const char* unit = g.linear() ? "N" : "N m";
  positiveValue(check, path + ".rated_torque", g.ratedTorque, kMaxTorque, unit);
  positiveValue(check, path + ".peak_torque", g.peakTorque, kMaxTorque, unit);
  if (!std::isinf(g.maxInputSpeed) || g.maxInputSpeed < 0.0)
    positiveValue(check, path + ".max_input_speed", g.maxInputSpeed, kMaxSpeed, "rad/s");
  positiveValue(check, path + ".mass", g.mass, kMaxMass, "kg", true);
  validatePrice(check, path + ".price", g.price);
  if (g.peakTorque < g.ratedTorque)
    check.add(path + ".peak_torque", ProblemCode::PeakBelowRating,
              "the peak torque " + fmt(g.peakTorque) + " " + unit + " is below the rated torque " +
                  fmt(g.ratedTorque) + " " + unit,
              {g.peakTorque, g.ratedTorque});
  return out;
}

std::vector<Problem> validate(const Robot& robot) {
  std::vector<Problem> out;
  Checker check(out);
  if (robot.joints.empty()) {
    check.add("joints", ProblemCode::NoJoints, "the robot has no joints");
    return out;
  }
  if (robot.dof() > kMaxJoints)
    check.add("joints", ProblemCode::TooManyJoints,
              "the robot has " + std::to_string(robot.dof()) + " joints; at most " +
                  std::to_string(kMaxJoints) + " are supported",
              {static_cast<double>(robot.dof()), static_cast<double>(kMaxJoints)});
  if (robot.links.size() != robot.joints.size())
    check.add("links", ProblemCode::LinkCount,
              "there are " + std::to_string(robot.links.size()) + " links for " +
                  std::to_string(robot.joints.size()) + " joints; each joint needs one link",
              {static_cast<double>(robot.links.size()), static_cast<double>(robot.joints.size())});

  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    const Joint& j = robot.joints[i];
    const std::string p = indexed("joints", i);
    check.within(p + ".theta", j.theta, kMaxAngle, "rad");
    check.within(p + ".d", j.d, kMaxLength, "m");
    check.within(p + ".a", j.a, kMaxLength, "m");
    check.within(p + ".alpha", j.alpha, kMaxAngle, "rad");
    check.within(p + ".offset", j.offset, j.isRevolute() ? kMaxAngle : kMaxLength,
                 j.isRevolute() ? "rad" : "m");
    check.name(p + ".name", j.name, kMaxNameLength);
    if (j.sign != 1.0 && j.sign != -1.0)
      check.add(p + ".sign", ProblemCode::BadSign, "must be +1 or -1, not " + fmt(j.sign),
                {j.sign});
    if (j.isRevolute() && j.theta != 0.0)
      check.add(p + ".theta", ProblemCode::RevoluteTheta,
                "a revolute joint's theta is its variable (sign*q + offset); put the "
                "constant angle in offset");
    if (!j.isRevolute() && j.d != 0.0)
      check.add(p + ".d", ProblemCode::PrismaticD,
                "a prismatic joint's d is its variable (sign*q + offset); put the "
                "constant length in offset");
    if (std::isnan(j.lower)) check.nonFinite(p + ".limits[0]", j.lower);
    if (std::isnan(j.upper)) check.nonFinite(p + ".limits[1]", j.upper);
    if (j.lower > j.upper)
      check.add(p + ".limits", ProblemCode::LimitsOrder,
                "lower limit " + fmt(j.lower) + " is above upper limit " + fmt(j.upper),
                {j.lower, j.upper});
    for (const auto& [what, v] : {std::pair{".velocity_limit", j.velocityLimit},
                                  std::pair{".effort_limit", j.effortLimit}}) {
      if (std::isnan(v))
        check.nonFinite(p + what, v);
      else if (!(v > 0.0))
        check.add(p + what, ProblemCode::NotPositive, "must be positive");
    }
    for (const auto& [what, v] :
         {std::pair{".damping", j.damping}, std::pair{".friction", j.friction}})
      if (check.finite(p + what, v) && v < 0.0)
        check.add(p + what, ProblemCode::Negative, "must not be negative (" + fmt(v) + ")", {v});
  }
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Link& l = robot.links[i];
    const std::string p = indexed("links", i);
    if (check.within(p + ".mass", l.mass, kMaxMass, "kg") && l.mass < 0.0)
      check.add(p + ".mass", ProblemCode::NegativeMass, "is negative (" + fmt(l.mass) + " kg)",
                {l.mass});
    check.within(p + ".com", l.com, kMaxLength, "m");
    for (Problem& pr : validateInertia(l.inertia, p + ".inertia"))
      out.push_back(std::move(pr));
    check.name(p + ".name", l.name, kMaxNameLength);
    validateShapes(check, l.shapes, p + ".shapes");
  }
  if (!robot.drives.empty() && robot.drives.size() != robot.joints.size())
    check.add("drives", ProblemCode::DriveCount,
              "there are " + std::to_string(robot.drives.size()) + " drive entries for " +
                  std::to_string(robot.joints.size()) + " joints; give one per joint (null: none)",
              {static_cast<double>(robot.drives.size()), static_cast<double>(robot.joints.size())});
  for (std::size_t i = 0; i < robot.drives.size() && i < robot.joints.size(); ++i) {
    if (!robot.drives[i]) continue;
    const Drive& d = *robot.drives[i];
    const std::string p = indexed("joints", i) + ".drive";
    for (Problem& pr : validateMotor(d.motor, p + ".motor"))
      out.push_back(std::move(pr));
    for (Problem& pr : validateGearbox(d.gearbox, p + ".gearbox"))
      out.push_back(std::move(pr));
    const bool revolute = robot.joints[i].isRevolute();
    if (d.gearbox.linear() == revolute)
      check.add(p + ".gearbox.kind", ProblemCode::GearboxKind,
                revolute ? "a " + d.gearbox.kind + " is for a prismatic joint; joint " +
                               std::to_string(i + 1) + " is revolute"
                         : "a " + (d.gearbox.kind.empty() ? std::string("rotary gearbox")
                                                          : d.gearbox.kind) +
                               " is for a revolute joint; joint " + std::to_string(i + 1) +
                               " is prismatic (use a ballscrew or leadscrew)");
    positiveValue(check, p + ".viscous", d.viscous, kMaxTorque, revolute ? "N m s/rad" : "N s/m",
                  true);
    positiveValue(check, p + ".coulomb", d.coulomb, kMaxTorque, revolute ? "N m" : "N", true);
    if (d.placed) {
      if (d.frame < 0 || d.frame > robot.dof())
        check.add(p + ".frame", ProblemCode::NoSuchFrame,
                  "is " + std::to_string(d.frame) + "; the frames are 0 (the base) to " +
                      std::to_string(robot.dof()),
                  {static_cast<double>(d.frame), static_cast<double>(robot.dof())});
      check.within(p + ".offset", d.offset, kMaxLength, "m");
    }
  }
  validateShapes(check, robot.baseShapes, "base_shapes");
  check.name("base_name", robot.baseName, kMaxNameLength);
  check.name("tool_name", robot.toolName, kMaxNameLength);
  validateTransform(check, robot.base, "base");
  validateTransform(check, robot.tool, "tool");
  check.within("gravity", robot.gravity, kMaxGravity, "m/s^2");
  check.name("name", robot.name, kMaxNameLength);
  check.name("description", robot.description, 64 * kMaxNameLength);
  return out;
}

std::vector<Problem> validate(const Task& task) {
  std::vector<Problem> out;
  Checker check(out);
  check.name("name", task.name, kMaxNameLength);
  if (task.waypoints.size() > kMaxWaypoints) {
    check.add("waypoints", ProblemCode::TooManyWaypoints,
              "the task has " + std::to_string(task.waypoints.size()) +
                  " waypoints; at most " + std::to_string(kMaxWaypoints) + " are supported",
              {static_cast<double>(task.waypoints.size()), static_cast<double>(kMaxWaypoints)});
    return out;
  }
  for (std::size_t i = 0; i < task.waypoints.size(); ++i) {
    const Waypoint& w = task.waypoints[i];
    const std::string p = indexed("waypoints", i);
    check.within(p + ".position", w.position, kMaxLength, "m");
    if (w.rpy) check.within(p + ".rpy", *w.rpy, kMaxAngle, "rad");
    if (w.constrained.empty())
      check.add(p + ".constrain", ProblemCode::NoComponent, "constrains no component");
    if (w.constrained.anyOrientation() && !w.rpy)
      check.add(p + ".constrain", ProblemCode::OrientationWithoutRpy,
                "constrains orientation but the waypoint has no rpy");
    if (check.within(p + ".tolerance", w.tolerance, kMaxLength, "m") && w.tolerance <= 0.0)
      check.add(p + ".tolerance", ProblemCode::NotPositive, "must be positive");
    if (check.finite(p + ".orientation_tolerance", w.orientationTolerance) &&
        w.orientationTolerance <= 0.0)
      check.add(p + ".orientation_tolerance", ProblemCode::NotPositive, "must be positive");
  }
  if (const auto& path = task.path) {
    if (!task.waypoints.empty() && path->segments.size() + 1 != task.waypoints.size())
      check.add("path.segments", ProblemCode::SegmentCount,
                "has " + std::to_string(path->segments.size()) + " segments for " +
                    std::to_string(task.waypoints.size()) +
                    " waypoints; a path needs one per pair of consecutive waypoints",
                {static_cast<double>(path->segments.size()),
                 static_cast<double>(task.waypoints.size()) - 1.0});
    for (std::size_t i = 0; i < path->segments.size(); ++i) {
      const PathSegment& s = path->segments[i];
      const std::string p = indexed("path.segments", i);
      for (const auto& [what, v] : {std::pair{".speed", s.law.speed},
                                    std::pair{".acceleration", s.law.acceleration}})
        if (check.within(p + what, v, kMaxLength, s.kind == SegmentKind::Ptp ? "rad or m" : "m") &&
            !(v > 0.0))
          check.add(p + what, ProblemCode::NotPositive, "must be positive");
      if (check.within(p + ".duration", s.law.duration, 1e6, "s") && s.law.duration < 0.0)
        check.add(p + ".duration", ProblemCode::Negative,
                  "must not be negative (" + fmt(s.law.duration) + ")", {s.law.duration});
      if (s.kind == SegmentKind::Circ) check.within(p + ".via", s.via, kMaxLength, "m");
      if (check.within(p + ".blend", s.blend, kMaxLength, "m") && s.blend != 0.0) {
        if (s.blend < 0.0)
          check.add(p + ".blend", ProblemCode::Negative, "must not be negative (" + fmt(s.blend) + ")",
                    {s.blend});
        else if (s.kind != SegmentKind::Lin || i + 1 >= path->segments.size() ||
                 path->segments[i + 1].kind != SegmentKind::Lin)
          check.add(p + ".blend", ProblemCode::BlendNeedsLin,
                    "a blend joins a LIN segment to the LIN segment after it");
      }
    }
    const Payload& load = path->payload;
    if (check.within("path.payload.mass", load.mass, kMaxMass, "kg") && load.mass < 0.0)
      check.add("path.payload.mass", ProblemCode::NegativeMass,
                "is negative (" + fmt(load.mass) + " kg)", {load.mass});
    check.within("path.payload.com", load.com, kMaxLength, "m");
    for (Problem& pr : validateInertia(load.inertia, "path.payload.inertia"))
      out.push_back(std::move(pr));
    if (path->start) check.within("path.start", *path->start, kMaxLength, "rad or m");
  }
  if (const auto& r = task.region) {
    if (r->shape == WorkspaceRegion::Shape::Box) {
      if (check.within("region.min", r->lower, kMaxLength, "m") &&
          check.within("region.max", r->upper, kMaxLength, "m") &&
          !(r->lower.array() < r->upper.array()).all())
        check.add("region.max", ProblemCode::RegionCorners,
                  "the box's max corner must be above its min corner in x, y and z");
    } else {
      check.within("region.centre", r->centre, kMaxLength, "m");
      if (check.within("region.radius", r->radius, kMaxLength, "m") && r->radius <= 0.0)
        check.add("region.radius", ProblemCode::NotPositive, "must be positive");
    }
  }
  return out;
}

void requireValid(const Robot& robot) {
  auto problems = validate(robot);
  if (!problems.empty()) throw ValidationError(std::move(problems));
}

void requireValid(const Task& task) {
  auto problems = validate(task);
  if (!problems.empty()) throw ValidationError(std::move(problems));
}

void requireJointVector(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& values,
                        const char* what) {
  if (values.size() != robot.dof())
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(values.size()) +
                                " values; robot '" + robot.name + "' has " +
                                std::to_string(robot.dof()) + " joints");
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values(i)))
      throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] is not finite");
}

} // namespace ms
