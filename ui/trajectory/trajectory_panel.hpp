#pragma once
// The Trajectory dock: the task's timed path (model/task.hpp's TaskPath) edited segment by
// segment (undoable, validated), planned in the background after every change
// (trajectory/trajectory.hpp), plotted against time (joint positions, speeds, torques with
// their limits and violations marked, or an index), its events listed, and the arm animated
// along it in the 3D view with a time slider.

#include "trajectory/trajectory.hpp"

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include <atomic>

#include <memory>

class QChart;
class QChartView;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QTableWidget;

namespace ms {
namespace ui {

class ProjectDocument;

class TrajectoryPanel : public QWidget {
  Q_OBJECT
public:
  explicit TrajectoryPanel(ProjectDocument* doc, QWidget* parent = nullptr);
  ~TrajectoryPanel() override;

  /// The latest plan of the current robot on the task's path (nullptr: none yet, or no path).
  const TrajectoryResult* result() const { return m_result.get(); }
  /// Plans again now (in the background); `planned` follows.
  void replan();
  bool planning() const { return m_watcher.isRunning(); }
  /// Shows the arm at sample `index` of the plan (the time slider does this).
  void showSample(int index);
  int shownSample() const;
  /// What the chart shows: 0 q, 1 qd, 2 tau, 3 + k index k.
  void setPlot(int which);
  /// Series of the chart now (for tests): joints, limit lines, violation markers, the cursor.
  int plottedSeries() const;
  int violationMarkers() const { return m_violationMarkers; }
  /// The path's editor (segments, payload, Add / Remove Path, time step), taken out of the
  /// panel for the caller to place (the main window puts it in the Task dock); the panel keeps
  /// driving it.
  QWidget* takePathEditor();
  /// An event as the dock lists it, in the interface's language.
  static QString eventText(const PathEvent& e);

signals:
  void planned(); ///< a new plan (or the message why there is none) is shown
  /// Scene data for the 3D view (the main window routes it): the tool's path of the plan
  /// (empty: none), and the arm at the shown sample.
  void sweptPathChanged(const std::vector<Eigen::Vector3d>& points);
  void poseToShow(const ms::Robot& robot, const Eigen::VectorXd& q);
  void message(const QString& text);

private:
  struct Outcome {
    quint64 generation = 0;
    std::shared_ptr<const TrajectoryResult> result;
    Robot robot;
    QString error;
  };
  void fillFromTask();
  void applyEdits();
  void showOutcome(const Outcome& o);
  void plot();
  /// The time label and the chart's cursor at sample `index` (the arm is not moved).
  void updateCursor(int index);

  ProjectDocument* m_doc;
  QWidget* m_pathBox = nullptr;
  QTableWidget* m_segments = nullptr;
  QDoubleSpinBox* m_payloadMass = nullptr;
  std::array<QDoubleSpinBox*, 3> m_payloadCom{};
  QDoubleSpinBox* m_timeStep = nullptr;
  QPushButton* m_addPath = nullptr;
  QPushButton* m_removePath = nullptr;
  QComboBox* m_plotChoice = nullptr;
  QChartView* m_chartView = nullptr;
  QChart* m_chart = nullptr;
  QSlider* m_time = nullptr;
  QLabel* m_timeLabel = nullptr;
  QPushButton* m_play = nullptr;
  QLabel* m_summary = nullptr;
  QListWidget* m_events = nullptr;

  bool m_filling = false; ///< the widgets are being filled from the task: not an edit
  quint64 m_generation = 0;
  std::shared_ptr<const TrajectoryResult> m_result;
  Robot m_robot; ///< the robot of m_result
  int m_violationMarkers = 0;
  QTimer m_replanDelay;
  QTimer m_playTimer;
  QFutureWatcher<Outcome> m_watcher;
  /// The running plan's cancel flag: raised when the panel closes or a newer edit makes the
  /// plan stale.
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
};

} // namespace ui
} // namespace ms
