#pragma once
// Table models over the current robot's DH table and links, and over the task's waypoints.
//
// Each column has a quantity that fixes its unit (length, angle, mass, ...). Display and edit
// roles use the display units; Qt::UserRole gives the SI value. An edit is parsed, applied to a
// copy of the robot or task, validated with core's rules, and only then pushed as an undoable
// command; a refused edit leaves the model untouched and emits editRejected with the reason.

#include "ui/common/project_document.hpp"
#include "ui/common/units.hpp"

#include <QAbstractTableModel>

#include <optional>

class QTableView;

namespace ms {
namespace ui {

enum class Quantity {
  Text,
  JointType,
  Sign,
  Length,
  Angle,
  JointVariable,
  JointRate,   ///< the joint variable's rate: AngularRate or LinearRate by joint type
  JointEffort, ///< Torque or Force by joint type
  AngularRate,
  LinearRate,
  Torque,
  Force,
  Mass,
  Inertia,
  Components
};

class EditableTableModel : public QAbstractTableModel {
  Q_OBJECT
public:
  EditableTableModel(ProjectDocument* doc, QObject* parent);

  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

  void setUnits(const Units& units);
  const Units& units() const { return m_units; }
  Quantity quantity(const QModelIndex& index) const;

  /// Row operations, each one undoable step; return false (and say why) when refused.
  virtual bool addRow(int before) = 0;
  virtual bool deleteRow(int row) = 0;
  virtual bool moveRow(int from, int to) = 0;

signals:
  void editRejected(const QString& reason);

protected:
  struct Column {
    const char* header; ///< English; translated in headerData
    Quantity quantity;
  };
  virtual const std::vector<Column>& columns() const = 0;
  /// SI value (double), or text for Text/JointType/Components columns; invalid if not applicable.
  virtual QVariant value(int row, int column) const = 0;
  /// Applies an SI value (or text); returns the reason when refused.
  virtual std::optional<QString> apply(int row, int column, const QVariant& si) = 0;
  /// Quantity of a cell when it depends on the row (JointVariable: angle or length).
  virtual Quantity cellQuantity(int row, int column) const;
  virtual bool editable(int row, int column) const;
  /// Shown where a cell has no value (the joint variable, no orientation, no limit).
  virtual QString placeholder(int column) const;
  /// Refreshes on every change of the current robot (the joint and link models).
  void followCurrentRobot();
  void refresh(); ///< after the document changed: dataChanged or a reset when rows changed

  ProjectDocument* m_doc;
  Units m_units;
  int m_rows = 0;

private:
  double toDisplay(Quantity q, double si) const;
  double fromDisplay(Quantity q, double shown) const;
  QString unitSuffix(Quantity q) const;
};

/// The DH table of the current robot: name, type, theta, d, a, alpha, sign, offset, limits,
/// and the drive limits (largest speed and effort; an empty cell: not known).
class JointTableModel : public EditableTableModel {
  Q_OBJECT
public:
  enum Column {
    Name,
    Type,
    Theta,
    D,
    A,
    Alpha,
    Sign,
    Offset,
    Lower,
    Upper,
    MaxSpeed,
    MaxEffort,
    ColumnCount
  };
  explicit JointTableModel(ProjectDocument* doc, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  bool addRow(int before) override;
  bool deleteRow(int row) override;
  bool moveRow(int from, int to) override;

protected:
  const std::vector<EditableTableModel::Column>& columns() const override;
  QVariant value(int row, int column) const override;
  std::optional<QString> apply(int row, int column, const QVariant& si) override;
  Quantity cellQuantity(int row, int column) const override;
  bool editable(int row, int column) const override;
  QString placeholder(int column) const override;
};

/// Mass properties of the current robot's links: mass, centre of mass, inertia about it.
class LinkTableModel : public EditableTableModel {
  Q_OBJECT
public:
  enum Column { Mass, ComX, ComY, ComZ, Ixx, Iyy, Izz, Ixy, Ixz, Iyz, ColumnCount };
  explicit LinkTableModel(ProjectDocument* doc, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  bool addRow(int) override { return false; } // links follow the joints
  bool deleteRow(int) override { return false; }
  bool moveRow(int, int) override { return false; }

protected:
  const std::vector<EditableTableModel::Column>& columns() const override;
  QVariant value(int row, int column) const override;
  std::optional<QString> apply(int row, int column, const QVariant& si) override;
};

/// The task's waypoints: position, optional roll-pitch-yaw, constrained components, tolerances.
class WaypointTableModel : public EditableTableModel {
  Q_OBJECT
public:
  enum Column {
    X,
    Y,
    Z,
    Roll,
    Pitch,
    Yaw,
    Constrain,
    Tolerance,
    OrientationTolerance,
    ColumnCount
  };
  explicit WaypointTableModel(ProjectDocument* doc, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  bool addRow(int before) override;
  bool deleteRow(int row) override;
  bool moveRow(int from, int to) override;


protected:
  const std::vector<EditableTableModel::Column>& columns() const override;
  QVariant value(int row, int column) const override;
  std::optional<QString> apply(int row, int column, const QVariant& si) override;
  bool editable(int row, int column) const override;
};

/// A table view as every table of the window has it: row selection, single selection, columns
/// fitted to their contents, alternating row colours.
QTableView* makeTableView(QAbstractItemModel* model, QWidget* parent);

} // namespace ui
} // namespace ms
