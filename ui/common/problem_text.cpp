#include "ui/common/problem_text.hpp"

#include "ui/common/units.hpp"

#include <QStringList>
#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>

namespace ms {
namespace ui {

QString problemText(const Problem& p) {
  auto v = [&](std::size_t i) {
    return i < p.values.size() ? displayNumber(p.values[i]) : QString();
  };
  QString why;
  switch (p.code) {
  case ProblemCode::NotANumber:
    why = QCoreApplication::translate("Problem", "is not a number (NaN)");
    break;
  case ProblemCode::Infinite: why = QCoreApplication::translate("Problem", "is infinite"); break;
  case ProblemCode::NotRotation:
    why = QCoreApplication::translate("Problem", "rotation part is not a proper rotation matrix");
    break;
  case ProblemCode::NotSymmetric:
    why = QCoreApplication::translate("Problem",
                                      "is not symmetric (ixy, ixz, iyz must equal iyx, izx, izy)");
    break;
  case ProblemCode::NotPositiveSemiDefinite:
    why = QCoreApplication::translate(
              "Problem",
              "is not positive semi-definite (smallest principal moment %1 kg m² is negative)")
              .arg(v(0));
    break;
  case ProblemCode::TriangleInequality:
    why = QCoreApplication::translate(
              "Problem",
              "violates the triangle inequality of principal moments: %1 > %2 + %3 kg m², which no "
              "body can have")
              .arg(v(0), v(1), v(2));
    break;
  case ProblemCode::NoJoints:
    why = QCoreApplication::translate("Problem", "the robot has no joints");
    break;
  case ProblemCode::TooManyJoints:
    why =
        QCoreApplication::translate("Problem", "the robot has %1 joints; at most %2 are supported")
            .arg(v(0), v(1));
    break;
  case ProblemCode::LinkCount:
    why = QCoreApplication::translate("Problem",
                                      "there are %1 links for %2 joints; each joint needs one link")
              .arg(v(0), v(1));
    break;
  case ProblemCode::BadSign:
    why = QCoreApplication::translate("Problem", "must be +1 or -1, not %1").arg(v(0));
    break;
  case ProblemCode::RevoluteTheta:
    why = QCoreApplication::translate(
        "Problem",
        "a revolute joint's theta is its variable (sign*q + offset); put the constant angle "
        "in offset");
    break;
  case ProblemCode::PrismaticD:
    why = QCoreApplication::translate(
        "Problem",
        "a prismatic joint's d is its variable (sign*q + offset); put the constant length in "
        "offset");
    break;
  case ProblemCode::LimitsOrder:
    why = QCoreApplication::translate("Problem", "lower limit %1 is above upper limit %2")
              .arg(v(0), v(1));
    break;
  case ProblemCode::NegativeMass:
    why = QCoreApplication::translate("Problem", "is negative (%1 kg)").arg(v(0));
    break;
  case ProblemCode::NoComponent:
    why = QCoreApplication::translate("Problem", "constrains no component");
    break;
  case ProblemCode::OrientationWithoutRpy:
    why = QCoreApplication::translate("Problem",
                                      "constrains orientation but the waypoint has no rpy");
    break;
  case ProblemCode::NotPositive:
    why = QCoreApplication::translate("Problem", "must be positive");
    break;
  case ProblemCode::Negative:
    why = QCoreApplication::translate("Problem", "must not be negative (%1)").arg(v(0));
    break;
  case ProblemCode::TooManyShapes:
    why = QCoreApplication::translate("Problem", "has %1 shapes; at most %2 are allowed")
              .arg(v(0))
              .arg(v(1));
    break;
  case ProblemCode::NoFreeQuantity:
    why = QCoreApplication::translate("Problem", "no quantity is free");
    break;
  case ProblemCode::NoSuchJoint:
    why = QCoreApplication::translate("Problem", "there is no joint %1").arg(v(0));
    break;
  case ProblemCode::BlendNeedsLin:
    why = QCoreApplication::translate("Problem",
                                      "a blend joins a LIN segment to the LIN segment after it");
    break;
  case ProblemCode::PathNeedsWeighted:
    why = QCoreApplication::translate("Problem",
                                      "path mode needs the weighted fitness or NSGA-II; the "
                                      "thesis' fitness (Eq. 3.3.2) has no path term");
    break;
  case ProblemCode::NoPath:
    why = QCoreApplication::translate(
        "Problem", "path mode needs the task's path: give its segments (the Trajectory dock)");
    break;
  case ProblemCode::SegmentCount:
    why = QCoreApplication::translate(
              "Problem", "has %1 segments; a path through these waypoints needs %2")
              .arg(v(0), v(1));
    break;
  case ProblemCode::GciNeedsWeighted:
    why = QCoreApplication::translate("Problem",
                                      "the GCI is a term of the weighted fitness and an objective "
                                      "of NSGA-II; the thesis' fitness (Eq. 3.3.2) has none");
    break;
  case ProblemCode::RegionCorners:
    why = QCoreApplication::translate(
        "Problem", "the box's max corner must be above its min corner in x, y and z");
    break;
  case ProblemCode::BoundsOrder:
    why = QCoreApplication::translate("Problem",
                                      "the bounds %1 and %2 must be finite with lower <= upper")
              .arg(v(0), v(1));
    break;
  case ProblemCode::TooSmall:
    why = QCoreApplication::translate("Problem", "is %1; it must be at least %2").arg(v(0), v(1));
    break;
  case ProblemCode::NegativeWeight:
    why = QCoreApplication::translate("Problem", "the weight %1 must be finite and not negative")
              .arg(v(0));
    break;
  case ProblemCode::NoWaypoints:
    why = QCoreApplication::translate("Problem", "the task has no waypoints");
    break;
  case ProblemCode::CannotContinue:
    why = QCoreApplication::translate("Problem", "only EvoNorm runs can be continued");
    break;
  case ProblemCode::TooLarge:
    why = QCoreApplication::translate("Problem", "is %1; more than %2 is not a physical robot")
              .arg(v(0), v(1));
    break;
  case ProblemCode::TooLong:
    why = QCoreApplication::translate("Problem", "is %1 bytes long; at most %2 are allowed")
              .arg(v(0), v(1));
    break;
  case ProblemCode::TooManyWaypoints:
    why = QCoreApplication::translate("Problem",
                                      "the task has %1 waypoints; at most %2 are supported")
              .arg(v(0), v(1));
    break;
  case ProblemCode::BadCheckpoint:
    why = QCoreApplication::translate(
        "Problem", "the checkpoint does not belong to this run (it was edited or mixed up)");
    break;
  case ProblemCode::CsvCells:
    why = QCoreApplication::translate("Problem", "expected x,y,z or x,y,z,roll,pitch,yaw");
    break;
  case ProblemCode::DriveCount:
    why = QCoreApplication::translate(
              "Problem", "there are %1 drive entries for %2 joints; give one per joint")
              .arg(v(0), v(1));
    break;
  case ProblemCode::PeakBelowRating:
    why = QCoreApplication::translate("Problem",
                                      "the peak torque %1 is below the continuous (rated) torque %2")
              .arg(v(0), v(1));
    break;
  case ProblemCode::Efficiency:
    why = QCoreApplication::translate("Problem", "must be above 0 and at most 1, not %1").arg(v(0));
    break;
  case ProblemCode::EnvelopeOrder:
    why = QCoreApplication::translate(
        "Problem", "the envelope's speeds must start at 0 and increase from point to point");
    break;
  case ProblemCode::GearboxKind:
    why = QCoreApplication::translate("Problem",
                                      "a screw drives a prismatic joint and a rotary gearbox a "
                                      "revolute one; this gearbox does not fit its joint");
    break;
  case ProblemCode::NoSuchFrame:
    why = QCoreApplication::translate("Problem",
                                      "is frame %1; the frames are 0 (the base) to %2")
              .arg(v(0), v(1));
    break;
  case ProblemCode::DrivesNeedPath:
    why = QCoreApplication::translate(
        "Problem", "drive sizing needs path mode: the drives are sized on the path");
    break;
  case ProblemCode::NoCatalogue:
    why = QCoreApplication::translate(
        "Problem", "the drive catalogue has no motor and gearbox for some joint's kind");
    break;
  case ProblemCode::ChoiceEmpty:
    why = QCoreApplication::translate("Problem", "a choice needs at least one value");
    break;
  case ProblemCode::ChoiceValue:
    why = QCoreApplication::translate("Problem", "%1 is not a value this choice can take")
              .arg(v(0));
    break;
  case ProblemCode::ChoiceNeedsFree:
    why = QCoreApplication::translate(
        "Problem", "the option \"free\" needs the quantity to be free with bounds");
    break;
  case ProblemCode::ChoiceTwice:
    why = QCoreApplication::translate("Problem", "is chosen twice");
    break;
  case ProblemCode::TooFewJoints:
    why = QCoreApplication::translate("Problem",
                                      "a structure with %1 joints cannot meet the task's %2 "
                                      "constrained components")
              .arg(v(0))
              .arg(v(1));
    break;
  case ProblemCode::TooManyLevels:
    why = QCoreApplication::translate("Problem", "lists %1 values; at most %2 are allowed")
              .arg(v(0))
              .arg(v(1));
    break;
  case ProblemCode::TooMuchMemory: {
    const double gib = 1024.0 * 1024.0 * 1024.0;
    const QLocale locale;
    why = QCoreApplication::translate("Problem",
                                      "the run needs about %1 GiB of memory and this machine has "
                                      "%2 GiB; choose a smaller population")
              .arg(locale.toString(p.values.size() > 0 ? p.values[0] / gib : 0.0, 'g', 3),
                   locale.toString(p.values.size() > 1 ? p.values[1] / gib : 0.0, 'g', 3));
    break;
  }
  case ProblemCode::StructureNeedsWeighted:
    why = QCoreApplication::translate("Problem",
                                      "the structure's terms belong to the weighted fitness and "
                                      "NSGA-II; the thesis' fitness (Eq. 3.3.2) has none");
    break;
  case ProblemCode::ChoicesNeedAlgorithm:
    why = QCoreApplication::translate(
        "Problem", "CMA-ES has no discrete variables; choose the structure with EvoNorm or NSGA-II");
    break;
  case ProblemCode::NothingToContinue:
    why = QCoreApplication::translate(
              "Problem", "%1 generations are not more than the %2 already run; raise Generations")
              .arg(v(0), v(1));
    break;
  }
  return p.path.empty() ? why : problemPath(p.path) + QStringLiteral(": ") + why;
}

QString problemPath(const std::string& path) {
  // "links[1].mass" is table row 2: counted from 1 and named as the tables name them.
  static const QRegularExpression item(QStringLiteral("([A-Za-z_]+)\\[(\\d+)\\]"));
  const QString text = QString::fromStdString(path);
  QString out;
  qsizetype last = 0;
  QRegularExpressionMatchIterator it = item.globalMatch(text);
  while (it.hasNext()) {
    const QRegularExpressionMatch m = it.next();
    out += text.mid(last, m.capturedStart() - last);
    const QString list = m.captured(1);
    const qlonglong number = m.captured(2).toLongLong() + 1;
    QString one;
    if (list == QLatin1String("joints"))
      one = QCoreApplication::translate("Problem", "joint %1");
    else if (list == QLatin1String("links"))
      one = QCoreApplication::translate("Problem", "link %1");
    else if (list == QLatin1String("waypoints"))
      one = QCoreApplication::translate("Problem", "waypoint %1");
    else if (list == QLatin1String("robots"))
      one = QCoreApplication::translate("Problem", "robot %1");
    else if (list == QLatin1String("shapes") || list == QLatin1String("base_shapes"))
      one = QCoreApplication::translate("Problem", "shape %1");
    out += one.isEmpty() ? m.captured(0) : one.arg(number);
    last = m.capturedEnd();
  }
  out += text.mid(last);
  return out.replace(QLatin1Char('.'), QStringLiteral(", "));
}

QString problemsText(const std::vector<Problem>& problems) {
  QStringList lines;
  for (const Problem& p : problems)
    lines << problemText(p);
  return lines.join(QLatin1Char('\n'));
}

} // namespace ui
} // namespace ms
