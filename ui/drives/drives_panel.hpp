#pragma once
// The Drives dock: each joint's motor and gearbox (chosen from the drive catalogues, undoable),
// its utilisation per check along the task's timed path as bars (drive/drive_check.hpp), a
// torque-speed chart of the chosen joint with the path's operating points over the motor's
// envelope, Size (drive/sizing.hpp), and export of the drive table (CSV, Markdown, LaTeX).
// The path's motion comes from the Trajectory dock's plan.

#include "drive/sizing.hpp"

#include <QWidget>

#include <optional>

class QChart;
class QChartView;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace ms {
namespace ui {

class ProjectDocument;
class TrajectoryPanel;

class DrivesPanel : public QWidget {
  Q_OBJECT
public:
  DrivesPanel(ProjectDocument* doc, TrajectoryPanel* trajectory, QWidget* parent = nullptr);

  /// The catalogue the dock chooses from: the bundled one and the files loaded.
  const DriveCatalogue& catalogue() const { return m_catalogue; }
  /// Adds a catalogue file's entries (replacing entries of the same name); false and `error`
  /// when it cannot be read.
  bool loadCatalogue(const QString& path, QString* error);
  /// Sizes every joint's drive on the current plan (one undo step); false when there is no plan.
  bool size();
  /// The checks of the current robot's drives on the current plan (unset: no plan or no drives).
  const std::optional<DriveReport>& report() const { return m_report; }
  /// The joint the torque-speed chart shows (0-based).
  void setChartJoint(int joint);
  /// Operating points and envelope points in the chart (for tests).
  int operatingPoints() const { return m_operatingPoints; }
  int pointsBeyondEnvelope() const { return m_beyond; }
  bool exportTable(const QString& path, QString* error) const;

signals:
  void message(const QString& text);

private:
  void refresh();  ///< recomputes the report from the plan and fills the table and the chart
  void fillTable();
  void plotJoint();
  void chooseDrive(int joint, int motor, int gearbox); ///< -1, -1: no drive
  SizingOptions sizingOptions() const;

  ProjectDocument* m_doc;
  TrajectoryPanel* m_trajectory;
  DriveCatalogue m_catalogue;
  QLabel* m_catalogueLabel = nullptr;
  QPushButton* m_loadCatalogue = nullptr;
  QDoubleSpinBox* m_margin = nullptr;
  QDoubleSpinBox* m_dwell = nullptr;
  QComboBox* m_criterion = nullptr;
  QPushButton* m_size = nullptr;
  QPushButton* m_remove = nullptr;
  QPushButton* m_export = nullptr;
  QTableWidget* m_table = nullptr;
  QLabel* m_summary = nullptr;
  QComboBox* m_chartJoint = nullptr;
  QChartView* m_chartView = nullptr;
  QChart* m_chart = nullptr;
  std::optional<DriveReport> m_report;
  std::vector<JointLoad> m_loads;
  bool m_filling = false;
  int m_operatingPoints = 0;
  int m_beyond = 0;
};

} // namespace ui
} // namespace ms
