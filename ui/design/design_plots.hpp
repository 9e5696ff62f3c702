#pragma once
// The Optimisation dock's plots, as tabs: the convergence (the best fitness and its QEP per
// generation, other runs' best fitness dashed over it), the criteria of the best design, the
// population's fitness, and NSGA-II's Pareto front with a chosen design. Only the visible
// charts take new points; the others catch up when shown.

#include "design/design_optimizer.hpp"

#include <QPointF>
#include <QString>
#include <QTabWidget>
#include <QVector>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
QT_BEGIN_NAMESPACE
class QChartView;
class QScatterSeries;
QT_END_NAMESPACE

namespace ms {
namespace ui {

class LivePlot;

class DesignPlots : public QTabWidget {
  Q_OBJECT
public:
  explicit DesignPlots(QWidget* parent = nullptr);
  ~DesignPlots() override;

  /// Empties every plot and the Pareto front (no design chosen); the plots span `generations`.
  void clear(int generations);
  /// Adds a batch of generations of a run of `total` generations (the first batch after
  /// clear() sets the span; a continued run widens it).
  void append(const QVector<GenerationReport>& batch, int total);
  /// Generations received since clear().
  int plotted() const { return m_plotted; }

  /// Other runs' best fitness per generation, drawn dashed over the convergence plot (their
  /// labels and histories).
  void setOverlays(std::vector<std::pair<QString, std::vector<GenerationReport>>> runs);

  /// The Pareto front (NSGA-II's non-dominated designs); a chosen design beyond it is dropped.
  void setFront(const std::vector<ParetoPoint>& front);
  const std::vector<ParetoPoint>& front() const { return m_front; }
  /// Chooses design `i` of the front (drawn highlighted, its values below the plot), of a task
  /// of `waypoints` waypoints; false when the front has no such design.
  bool choose(int i, std::size_t waypoints);
  /// The chosen design of the front, or -1.
  int chosen() const { return m_chosen; }
  int frontPoints() const;
  /// Where the chosen design is drawn (nullopt: none is chosen).
  std::optional<QPointF> highlighted() const;

  /// Writes the visible plot as PNG or SVG (by the suffix).
  bool exportPlot(const QString& path, QString* error = nullptr) const;

signals:
  /// A point of the Pareto front was clicked (its index in front()).
  void frontPointClicked(int index);
  void message(const QString& text); ///< for the log

private:
  void resetCurves(int generations);
  void syncVisible();
  void drawOverlays();
  void drawFront();
  void highlight();

  std::unique_ptr<LivePlot> m_convergence;
  PerIndex<std::unique_ptr<LivePlot>> m_indexPlots;
  std::unique_ptr<LivePlot> m_population;
  QCheckBox* m_logScale = nullptr;
  QChartView* m_frontView = nullptr;
  QScatterSeries* m_frontSeries = nullptr;
  QScatterSeries* m_chosenSeries = nullptr;
  QComboBox* m_frontX = nullptr;
  QComboBox* m_frontY = nullptr;
  QLabel* m_frontInfo = nullptr;
  std::vector<std::pair<QString, std::vector<GenerationReport>>> m_overlays;
  std::vector<ParetoPoint> m_front;
  int m_chosen = -1;
  int m_plotted = 0; ///< generations received since clear()
  int m_total = 0;   ///< generations the plots span
};

} // namespace ui
} // namespace ms
