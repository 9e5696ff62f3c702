#include "ui/robot/table_models.hpp"

#include "model/validation.hpp"
#include "ui/common/problem_text.hpp"

#include <QCoreApplication>
#include <QHeaderView>
#include <QTableView>
#include <QLocale>
#include <QSettings>
#include <QStringList>

#include <cmath>
#include <limits>

namespace ms {
namespace ui {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QString number(double v) {
  if (std::isinf(v)) return QString(); // an unbounded limit: an empty cell
  return displayNumber(v, 8);
}

} // namespace

// ---------------------------------------------------------------------------------------------
Units Units::load() {
  QSettings s;
  Units u;
  u.degrees = s.value("units/degrees", true).toBool();
  u.millimetres = s.value("units/millimetres", false).toBool();
  return u;
}

void Units::save() const {
  QSettings s;
  s.setValue("units/degrees", degrees);
  s.setValue("units/millimetres", millimetres);
}

// ---------------------------------------------------------------------------------------------
EditableTableModel::EditableTableModel(ProjectDocument* doc, QObject* parent)
    : QAbstractTableModel(parent), m_doc(doc) {}

int EditableTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(columns().size());
}

QString EditableTableModel::unitSuffix(Quantity q) const {
  switch (q) {
  case Quantity::Length: return m_units.lengthUnit();
  case Quantity::Angle: return m_units.angleUnit();
  case Quantity::Mass: return QStringLiteral("kg");
  case Quantity::Inertia: return QStringLiteral("kg m²");
  case Quantity::AngularRate: return m_units.angleUnit() + QStringLiteral("/s");
  case Quantity::LinearRate: return m_units.lengthUnit() + QStringLiteral("/s");
  case Quantity::Torque: return QStringLiteral("N m");
  case Quantity::Force: return QStringLiteral("N");
  default: return QString();
  }
}

QVariant EditableTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  if (section < 0 || section >= static_cast<int>(columns().size())) return {};
  const Column& c = columns()[section];
  const QString name = QCoreApplication::translate("TableHeader", c.header);
  const QString unit = unitSuffix(c.quantity);
  if (c.quantity == Quantity::JointVariable)
    return name + QStringLiteral(" [%1 | %2]").arg(m_units.angleUnit(), m_units.lengthUnit());
  if (c.quantity == Quantity::JointRate)
    return name + QStringLiteral(" [%1 | %2]")
                      .arg(unitSuffix(Quantity::AngularRate), unitSuffix(Quantity::LinearRate));
  if (c.quantity == Quantity::JointEffort) return name + QStringLiteral(" [N m | N]");
  return unit.isEmpty() ? name : name + QStringLiteral(" [%1]").arg(unit);
}

Quantity EditableTableModel::cellQuantity(int, int column) const {
  return columns()[column].quantity;
}
QString EditableTableModel::placeholder(int) const {
  return QString();
}
QString JointTableModel::placeholder(int) const {
  return QStringLiteral("q");
}
bool EditableTableModel::editable(int, int) const {
  return true;
}

Quantity EditableTableModel::quantity(const QModelIndex& index) const {
  return cellQuantity(index.row(), index.column());
}

double EditableTableModel::toDisplay(Quantity q, double si) const {
  if (q == Quantity::Length || q == Quantity::LinearRate) return si * m_units.lengthFactor();
  if (q == Quantity::Angle || q == Quantity::AngularRate) return si * m_units.angleFactor();
  return si;
}

double EditableTableModel::fromDisplay(Quantity q, double shown) const {
  if (q == Quantity::Length || q == Quantity::LinearRate) return shown / m_units.lengthFactor();
  if (q == Quantity::Angle || q == Quantity::AngularRate) return shown / m_units.angleFactor();
  return shown;
}

QVariant EditableTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= m_rows) return {};
  const QVariant v = value(index.row(), index.column());
  const Quantity q = cellQuantity(index.row(), index.column());
  if (role == Qt::UserRole) return v;
  if (role == Qt::TextAlignmentRole)
    return q == Quantity::Text ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                               : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ToolTipRole && !editable(index.row(), index.column()))
    return QCoreApplication::translate(
        "TableModel", "This is the joint variable q; its constant part is the offset.");
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  if (!v.isValid()) return role == Qt::DisplayRole ? placeholder(index.column()) : QVariant();
  if (q == Quantity::JointType) {
    if (role == Qt::EditRole) return v;
    return v.toString() == QLatin1String("prismatic")
               ? QCoreApplication::translate("TableModel", "prismatic")
               : QCoreApplication::translate("TableModel", "revolute");
  }
  if (q == Quantity::Text || q == Quantity::Components) return v;
  if (q == Quantity::Sign) return v.toDouble() < 0 ? QStringLiteral("-1") : QStringLiteral("+1");
  return number(toDisplay(q, v.toDouble()));
}

bool EditableTableModel::setData(const QModelIndex& index, const QVariant& input, int role) {
  if (role != Qt::EditRole || !index.isValid() || index.row() >= m_rows) return false;
  if (!editable(index.row(), index.column())) return false;
  const Quantity q = cellQuantity(index.row(), index.column());
  QVariant si;
  const QString text = input.toString().trimmed();
  if (q == Quantity::Text || q == Quantity::JointType || q == Quantity::Components) {
    si = text;
  } else if (q == Quantity::Sign) {
    if (text == QLatin1String("+1") || text == QLatin1String("1"))
      si = 1.0;
    else if (text == QLatin1String("-1"))
      si = -1.0;
    else {
      emit editRejected(tr("The sign must be +1 or -1, not \"%1\".").arg(text));
      return false;
    }
  } else if (text.isEmpty()) {
    si = QVariant(); // "no value": no limit, no orientation
  } else {
    bool ok = false;
    const double shown = QLocale().toDouble(text, &ok);
    const double shownC = ok ? shown : text.toDouble(&ok);
    if (!ok || !std::isfinite(shownC)) {
      emit editRejected(tr("\"%1\" is not a number.").arg(text));
      return false;
    }
    si = fromDisplay(q, shownC);
  }
  const std::optional<QString> error = apply(index.row(), index.column(), si);
  if (error) {
    emit editRejected(*error);
    return false;
  }
  return true;
}

Qt::ItemFlags EditableTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (editable(index.row(), index.column())) f |= Qt::ItemIsEditable;
  return f;
}

void EditableTableModel::setUnits(const Units& units) {
  m_units = units;
  emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
  if (m_rows > 0) emit dataChanged(index(0, 0), index(m_rows - 1, columnCount() - 1));
}

void EditableTableModel::followCurrentRobot() {
  auto reset = [this] { refresh(); };
  connect(m_doc, &ProjectDocument::robotChanged, this, [this](int i) {
    if (i == m_doc->currentRobot()) refresh();
  });
  connect(m_doc, &ProjectDocument::currentRobotChanged, this, reset);
  connect(m_doc, &ProjectDocument::robotsChanged, this, reset);
  connect(m_doc, &ProjectDocument::projectReset, this, reset);
  m_rows = rowCount();
}

void EditableTableModel::refresh() {
  const int rows = rowCount();
  if (rows != m_rows) {
    beginResetModel();
    m_rows = rows;
    endResetModel();
  } else if (rows > 0) {
    emit dataChanged(index(0, 0), index(rows - 1, columnCount() - 1));
  }
}

// ---------------------------------------------------------------------------------------------
JointTableModel::JointTableModel(ProjectDocument* doc, QObject* parent)
    : EditableTableModel(doc, parent) {
  followCurrentRobot();
}

int JointTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !m_doc->robot() ? 0 : m_doc->robot()->dof();
}

const std::vector<EditableTableModel::Column>& JointTableModel::columns() const {
  static const std::vector<EditableTableModel::Column> c = {
      {QT_TRANSLATE_NOOP("TableHeader", "Name"), Quantity::Text},
      {QT_TRANSLATE_NOOP("TableHeader", "Type"), Quantity::JointType},
      {QT_TRANSLATE_NOOP("TableHeader", "θ"), Quantity::Angle},
      {QT_TRANSLATE_NOOP("TableHeader", "d"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "a"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "α"), Quantity::Angle},
      {QT_TRANSLATE_NOOP("TableHeader", "Sign"), Quantity::Sign},
      {QT_TRANSLATE_NOOP("TableHeader", "Offset"), Quantity::JointVariable},
      {QT_TRANSLATE_NOOP("TableHeader", "Lower limit"), Quantity::JointVariable},
      {QT_TRANSLATE_NOOP("TableHeader", "Upper limit"), Quantity::JointVariable},
      {QT_TRANSLATE_NOOP("TableHeader", "Max speed"), Quantity::JointRate},
      {QT_TRANSLATE_NOOP("TableHeader", "Max effort"), Quantity::JointEffort},
  };
  return c;
}

Quantity JointTableModel::cellQuantity(int row, int column) const {
  const bool revolute = m_doc->robot()->joints.at(row).isRevolute();
  switch (columns()[column].quantity) {
  case Quantity::JointVariable: return revolute ? Quantity::Angle : Quantity::Length;
  case Quantity::JointRate: return revolute ? Quantity::AngularRate : Quantity::LinearRate;
  case Quantity::JointEffort: return revolute ? Quantity::Torque : Quantity::Force;
  default: return columns()[column].quantity;
  }
}

bool JointTableModel::editable(int row, int column) const {
  const Joint& j = m_doc->robot()->joints.at(row);
  if (column == Theta) return !j.isRevolute();
  if (column == D) return j.isRevolute();
  return true;
}

QVariant JointTableModel::value(int row, int column) const {
  const Joint& j = m_doc->robot()->joints.at(row);
  switch (column) {
  case Name: return QString::fromStdString(j.name);
  case Type: return j.isRevolute() ? QStringLiteral("revolute") : QStringLiteral("prismatic");
  case Theta: return j.isRevolute() ? QVariant() : QVariant(j.theta);
  case D: return j.isRevolute() ? QVariant(j.d) : QVariant();
  case A: return j.a;
  case Alpha: return j.alpha;
  case Sign: return j.sign;
  case Offset: return j.offset;
  case Lower: return j.lower;
  case Upper: return j.upper;
  case MaxSpeed: return j.velocityLimit; // infinite (not known): an empty cell
  case MaxEffort: return j.effortLimit;
  }
  return {};
}

std::optional<QString> JointTableModel::apply(int row, int column, const QVariant& si) {
  const int r = m_doc->currentRobot();
  Robot robot = *m_doc->robot();
  Joint& j = robot.joints.at(row);
  const double v = si.isValid() ? si.toDouble() : kInf;
  const QString name = QString::fromStdString(j.name);
  QString what;
  switch (column) {
  case Name:
    if (si.toString().isEmpty()) return tr("A joint needs a name.");
    j.name = si.toString().toStdString();
    what = tr("Rename joint %1").arg(name);
    break;
  case Type: {
    const QString t = si.toString();
    if (t != QLatin1String("revolute") && t != QLatin1String("prismatic"))
      return tr("The joint type must be revolute or prismatic.");
    const bool toPrismatic = t == QLatin1String("prismatic");
    if (toPrismatic == !j.isRevolute()) return std::nullopt;
    // The constant of the old variable column becomes the new offset, and back.
    if (toPrismatic) {
      j.theta = j.offset;
      j.offset = j.d;
      j.d = 0.0;
      j.type = JointType::Prismatic;
    } else {
      j.d = j.offset;
      j.offset = j.theta;
      j.theta = 0.0;
      j.type = JointType::Revolute;
    }
    j.lower = -kInf;
    j.upper = kInf;
    j.velocityLimit = kInf; // rad/s and m/s, N m and N: the old values mean nothing now
    j.effortLimit = kInf;
    what = tr("Make joint %1 %2").arg(name, toPrismatic ? tr("prismatic") : tr("revolute"));
    break;
  }
  case Theta:
  case D:
  case A:
  case Alpha:
  case Offset:
    if (!si.isValid()) return tr("This cell needs a number.");
    (column == Theta   ? j.theta
     : column == D     ? j.d
     : column == A     ? j.a
     : column == Alpha ? j.alpha
                       : j.offset) = v;
    what = tr("Edit %1 of joint %2")
               .arg(QCoreApplication::translate("TableHeader", columns()[column].header), name);
    break;
  case Sign:
    j.sign = v;
    what = tr("Flip joint %1").arg(name);
    break;
  case Lower:
    j.lower = si.isValid() ? v : -kInf;
    what = tr("Edit lower limit of joint %1").arg(name);
    break;
  case Upper:
    j.upper = v;
    what = tr("Edit upper limit of joint %1").arg(name);
    break;
  case MaxSpeed:
    j.velocityLimit = v; // empty: not known
    what = tr("Edit the largest speed of joint %1").arg(name);
    break;
  case MaxEffort:
    j.effortLimit = v;
    what = tr("Edit the largest effort of joint %1").arg(name);
    break;
  default: return tr("This column cannot be edited.");
  }
  const QString problem = problemsText(validate(robot));
  if (!problem.isEmpty()) return problem;
  m_doc->editRobot(r, robot, what);
  return std::nullopt;
}

bool JointTableModel::addRow(int before) {
  if (!m_doc->robot()) return false;
  Robot robot = *m_doc->robot();
  if (robot.dof() >= kMaxJoints) {
    emit editRejected(tr("A robot can have at most %1 joints.").arg(kMaxJoints));
    return false;
  }
  before = std::clamp(before, 0, robot.dof());
  Joint j;
  j.a = 0.5;
  j.name = "q" + std::to_string(robot.dof() + 1);
  Link l;
  l.mass = 1.0;
  robot.joints.insert(robot.joints.begin() + before, j);
  robot.links.insert(robot.links.begin() + before, l);
  if (!robot.drives.empty()) robot.drives.insert(robot.drives.begin() + before, std::nullopt);
  m_doc->editRobot(m_doc->currentRobot(), robot, tr("Add joint"));
  return true;
}

bool JointTableModel::deleteRow(int row) {
  if (!m_doc->robot() || row < 0 || row >= m_doc->robot()->dof()) return false;
  Robot robot = *m_doc->robot();
  if (robot.dof() == 1) {
    emit editRejected(tr("A robot needs at least one joint."));
    return false;
  }
  const QString name = QString::fromStdString(robot.joints[row].name);
  robot.joints.erase(robot.joints.begin() + row);
  robot.links.erase(robot.links.begin() + row);
  if (static_cast<int>(robot.drives.size()) > row) robot.drives.erase(robot.drives.begin() + row);
  if (!robot.hasDrives()) robot.drives.clear();
  m_doc->editRobot(m_doc->currentRobot(), robot, tr("Remove joint %1").arg(name));
  return true;
}

bool JointTableModel::moveRow(int from, int to) {
  if (!m_doc->robot()) return false;
  Robot robot = *m_doc->robot();
  if (from < 0 || to < 0 || from >= robot.dof() || to >= robot.dof() || from == to) return false;
  std::swap(robot.joints[from], robot.joints[to]);
  std::swap(robot.links[from], robot.links[to]);
  if (!robot.drives.empty()) { // the drives move with their joints
    robot.drives.resize(static_cast<std::size_t>(robot.dof()));
    std::swap(robot.drives[from], robot.drives[to]);
  }
  m_doc->editRobot(m_doc->currentRobot(), robot,
                   tr("Move joint %1").arg(QString::fromStdString(robot.joints[to].name)));
  return true;
}

// ---------------------------------------------------------------------------------------------
LinkTableModel::LinkTableModel(ProjectDocument* doc, QObject* parent)
    : EditableTableModel(doc, parent) {
  followCurrentRobot();
}

int LinkTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !m_doc->robot() ? 0 : static_cast<int>(m_doc->robot()->links.size());
}

const std::vector<EditableTableModel::Column>& LinkTableModel::columns() const {
  static const std::vector<EditableTableModel::Column> c = {
      {QT_TRANSLATE_NOOP("TableHeader", "Mass"), Quantity::Mass},
      {QT_TRANSLATE_NOOP("TableHeader", "COM x"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "COM y"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "COM z"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "Ixx"), Quantity::Inertia},
      {QT_TRANSLATE_NOOP("TableHeader", "Iyy"), Quantity::Inertia},
      {QT_TRANSLATE_NOOP("TableHeader", "Izz"), Quantity::Inertia},
      {QT_TRANSLATE_NOOP("TableHeader", "Ixy"), Quantity::Inertia},
      {QT_TRANSLATE_NOOP("TableHeader", "Ixz"), Quantity::Inertia},
      {QT_TRANSLATE_NOOP("TableHeader", "Iyz"), Quantity::Inertia},
  };
  return c;
}

QVariant LinkTableModel::value(int row, int column) const {
  const Link& l = m_doc->robot()->links.at(row);
  switch (column) {
  case Mass: return l.mass;
  case ComX: return l.com.x();
  case ComY: return l.com.y();
  case ComZ: return l.com.z();
  case Ixx: return l.inertia(0, 0);
  case Iyy: return l.inertia(1, 1);
  case Izz: return l.inertia(2, 2);
  case Ixy: return l.inertia(0, 1);
  case Ixz: return l.inertia(0, 2);
  case Iyz: return l.inertia(1, 2);
  }
  return {};
}

std::optional<QString> LinkTableModel::apply(int row, int column, const QVariant& si) {
  if (!si.isValid()) return tr("This cell needs a number.");
  const double v = si.toDouble();
  Robot robot = *m_doc->robot();
  Link& l = robot.links.at(row);
  static const int rc[][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  if (column == Mass)
    l.mass = v;
  else if (column <= ComZ)
    l.com(column - ComX) = v;
  else {
    const auto [r, c] = rc[column - Ixx];
    l.inertia(r, c) = v;
    l.inertia(c, r) = v;
  }
  const QString problem = problemsText(validate(robot));
  if (!problem.isEmpty()) return problem;
  m_doc->editRobot(m_doc->currentRobot(), robot,
                   tr("Edit %1 of link %2")
                       .arg(QCoreApplication::translate("TableHeader", columns()[column].header))
                       .arg(row + 1));
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
WaypointTableModel::WaypointTableModel(ProjectDocument* doc, QObject* parent)
    : EditableTableModel(doc, parent) {
  auto reset = [this] { refresh(); };
  connect(doc, &ProjectDocument::taskChanged, this, reset);
  connect(doc, &ProjectDocument::projectReset, this, reset);
  m_rows = rowCount();
}

int WaypointTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_doc->project().task.waypoints.size());
}

const std::vector<EditableTableModel::Column>& WaypointTableModel::columns() const {
  static const std::vector<EditableTableModel::Column> c = {
      {QT_TRANSLATE_NOOP("TableHeader", "x"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "y"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "z"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "Roll"), Quantity::Angle},
      {QT_TRANSLATE_NOOP("TableHeader", "Pitch"), Quantity::Angle},
      {QT_TRANSLATE_NOOP("TableHeader", "Yaw"), Quantity::Angle},
      {QT_TRANSLATE_NOOP("TableHeader", "Constrained"), Quantity::Components},
      {QT_TRANSLATE_NOOP("TableHeader", "Tolerance"), Quantity::Length},
      {QT_TRANSLATE_NOOP("TableHeader", "Orientation tolerance"), Quantity::Angle},
  };
  return c;
}

bool WaypointTableModel::editable(int, int) const {
  return true;
}

QVariant WaypointTableModel::value(int row, int column) const {
  const Waypoint& w = m_doc->project().task.waypoints.at(row);
  switch (column) {
  case X:
  case Y:
  case Z: return w.position(column - X);
  case Roll:
  case Pitch:
  case Yaw: return w.rpy ? QVariant((*w.rpy)(column - Roll)) : QVariant();
  case Constrain: return QString::fromStdString(w.constrained.toString());
  case Tolerance: return w.tolerance;
  case OrientationTolerance: return w.orientationTolerance;
  }
  return {};
}

std::optional<QString> WaypointTableModel::apply(int row, int column, const QVariant& si) {
  Task task = m_doc->project().task;
  Waypoint& w = task.waypoints.at(row);
  switch (column) {
  case X:
  case Y:
  case Z:
    if (!si.isValid()) return tr("A waypoint needs a position.");
    w.position(column - X) = si.toDouble();
    break;
  case Roll:
  case Pitch:
  case Yaw:
    if (!si.isValid()) { // clearing an angle frees the orientation
      w.rpy.reset();
      for (auto c : {ComponentMask::Roll, ComponentMask::Pitch, ComponentMask::Yaw})
        w.constrained.set(c, false);
    } else {
      if (!w.rpy) {
        w.rpy = Eigen::Vector3d::Zero();
        for (auto c : {ComponentMask::Roll, ComponentMask::Pitch, ComponentMask::Yaw})
          w.constrained.set(c);
      }
      (*w.rpy)(column - Roll) = si.toDouble();
    }
    break;
  case Constrain: {
    ComponentMask mask;
    for (const QString& part : si.toString().split(',', Qt::SkipEmptyParts)) {
      const auto c = componentFromName(part.trimmed().toStdString());
      if (!c) return tr("\"%1\" is not one of x, y, z, roll, pitch, yaw.").arg(part.trimmed());
      mask.set(*c);
    }
    w.constrained = mask;
    break;
  }
  case Tolerance:
  case OrientationTolerance:
    if (!si.isValid()) return tr("A tolerance is needed.");
    (column == Tolerance ? w.tolerance : w.orientationTolerance) = si.toDouble();
    break;
  }
  const QString problem = problemsText(validate(task));
  if (!problem.isEmpty()) return problem;
  m_doc->editTask(task, tr("Edit waypoint %1").arg(row + 1));
  return std::nullopt;
}

bool WaypointTableModel::addRow(int before) {
  Task task = m_doc->project().task;
  before = std::clamp(before, 0, static_cast<int>(task.waypoints.size()));
  Waypoint w = task.waypoints.empty() ? Waypoint{} : task.waypoints[std::max(before - 1, 0)];
  task.waypoints.insert(task.waypoints.begin() + before, w);
  m_doc->editTask(task, tr("Add waypoint"));
  return true;
}

bool WaypointTableModel::deleteRow(int row) {
  Task task = m_doc->project().task;
  if (row < 0 || row >= static_cast<int>(task.waypoints.size())) return false;
  task.waypoints.erase(task.waypoints.begin() + row);
  m_doc->editTask(task, tr("Remove waypoint %1").arg(row + 1));
  return true;
}

bool WaypointTableModel::moveRow(int from, int to) {
  Task task = m_doc->project().task;
  const int n = static_cast<int>(task.waypoints.size());
  if (from < 0 || to < 0 || from >= n || to >= n || from == to) return false;
  std::swap(task.waypoints[from], task.waypoints[to]);
  m_doc->editTask(task, tr("Move waypoint %1").arg(from + 1));
  return true;
}

QTableView* makeTableView(QAbstractItemModel* model, QWidget* parent) {
  auto* t = new QTableView(parent);
  t->setModel(model);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->verticalHeader()->setDefaultSectionSize(22);
  t->setAlternatingRowColors(true);
  return t;
}

} // namespace ui
} // namespace ms
