#pragma once
// The comparison of robots on the task (the thesis' Tables 4.2.11 and 4.3.21): a row per
// (waypoint, index) and a mean row per index, a column per robot; the best cell of each row
// highlighted and each index's direction shown. The analyses run in the background.

#include "analysis/task_analysis.hpp"
#include "trajectory/trajectory.hpp"
#include "io/table_export.hpp"

#include <QAbstractTableModel>
#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QLabel;
class QListWidget;
class QTableView;

namespace ms {
namespace ui {

class ProjectDocument;

/// What a background comparison produces.
struct ComparisonResult {
  std::vector<TaskAnalysis> analyses;
  /// The task's timed path planned for each robot (empty without a path; nullopt: not planned).
  std::vector<std::optional<TrajectoryResult>> plans;
  QString error; ///< non-empty when a robot could not be analysed
};

class ComparisonModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { WaypointColumn, IndexColumn, BetterColumn, FirstRobot };
  explicit ComparisonModel(QObject* parent = nullptr);

  /// Shows these analyses (same task, same waypoint count; throws std::invalid_argument if not)
  /// and, when given (one per analysis), the plans of the task's path as the last rows.
  void setAnalyses(std::vector<TaskAnalysis> analyses,
                   std::vector<std::optional<TrajectoryResult>> plans = {});
  /// The path rows' comparison (nullptr without plans).
  const PathComparison* pathComparison() const { return m_plans.empty() ? nullptr : &m_paths; }
  const Comparison& comparison() const { return m_comparison; }
  const std::vector<TaskAnalysis>& analyses() const { return m_analyses; }
  /// True when the cell shows a best value of its row.
  bool isBest(int row, int column) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
  QVariant pathData(int pathRow, int column, int role) const;
  static constexpr int kRows = static_cast<int>(kIndexCount); ///< per waypoint: one per criterion
  int waypointRows() const { return m_comparison.waypoints * kRows; }
  static constexpr int kPathRows = 2 + kRows; ///< feasible, duration, each criterion's mean
  std::vector<TaskAnalysis> m_analyses;
  Comparison m_comparison;
  std::vector<std::optional<TrajectoryResult>> m_plans;
  PathComparison m_paths;
};

class ComparisonView : public QWidget {
  Q_OBJECT
public:
  explicit ComparisonView(ProjectDocument* doc, QWidget* parent = nullptr);
  ~ComparisonView() override;

  ComparisonModel* model() { return m_model; }
  /// Robots ticked for the comparison (all by default).
  QStringList chosenRobots() const;
  void setChosenRobots(const QStringList& names);
  /// Analyses the chosen robots in the background; a later request replaces a running one.
  void refresh();
  bool busy() const;
  /// Writes the table (CSV, Markdown or LaTeX by the file's suffix); false with a message on
  /// failure.
  bool exportTable(const QString& path, QString* error = nullptr) const;

signals:
  void updated(); ///< the table shows the latest analyses

private:
  void fillRobotList();
  void onFinished();

  ProjectDocument* m_doc;
  ComparisonModel* m_model;
  QListWidget* m_robots;
  QTableView* m_table;
  QLabel* m_status;
  QFutureWatcher<std::shared_ptr<const ComparisonResult>> m_watcher;
  /// The running comparison's cancel flag (kept alive by the job that reads it).
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
  QStringList m_known; ///< robots listed before; new ones start ticked
  bool m_pending = false;
};

} // namespace ui
} // namespace ms
