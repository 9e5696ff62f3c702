#pragma once
// The Analysis dock's contents: the status of the current robot's task analysis, a slider
// through the waypoints' poses, the per-waypoint table (an AnalysisModel) and a plot of one
// index along the task.

#include "ui/analysis/analysis_runner.hpp"

#include <QWidget>

#include <memory>

class QChartView;
class QComboBox;
class QLabel;
class QSlider;
class QTableView;

namespace ms {
namespace ui {

class AnalysisModel;

class AnalysisPanel : public QWidget {
  Q_OBJECT
public:
  explicit AnalysisPanel(AnalysisModel* model, QWidget* parent = nullptr);

  /// Shows `result` (nullptr: redraws the model's current one); returns the status text.
  QString showResult(const std::shared_ptr<const AnalysisResult>& result);
  /// "Analysing…" while a new result is computed.
  void showBusy();

  /// The waypoint whose pose is shown (0 when there is none).
  int waypoint() const;
  void setWaypoint(int index);
  /// The next waypoint, wrapping round (the animation).
  void stepWaypoint();
  int waypointCount() const;

  QTableView* table() const { return m_table; }

signals:
  /// The shown waypoint changed (by the slider, the table or setWaypoint()).
  void waypointChanged(int index);

private:
  void plot(const AnalysisResult& r);

  AnalysisModel* m_model;
  QLabel* m_status = nullptr;
  QLabel* m_waypointLabel = nullptr; ///< "3 of 5" beside the slider
  QSlider* m_slider = nullptr;
  QTableView* m_table = nullptr;
  QComboBox* m_plotIndex = nullptr;
  QChartView* m_plot = nullptr;
};

} // namespace ui
} // namespace ms
