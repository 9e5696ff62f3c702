#pragma once
// The optimisation workspace: the settings of a design run (algorithm, template, design space,
// indices), Start / Pause / Stop / Continue, progress, and live plots of the convergence, the
// best design's indices, the population and (NSGA-II) the Pareto front. The run itself is a
// DesignController's; its settings, history and best design go into the project's "design"
// section, from which a stopped EvoNorm run continues after reopening.

#include "ui/design_controller.hpp"
#include "ui/units.hpp"

#include <QElapsedTimer>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;
class QTabWidget;
QT_BEGIN_NAMESPACE
class QChartView;
class QLineSeries;
class QScatterSeries;
QT_END_NAMESPACE

namespace ms {
namespace ui {

class ProjectDocument;
class LivePlot;
class DesignSpaceModel;
class IndexWeightsModel;

class DesignPanel : public QWidget {
  Q_OBJECT
public:
  explicit DesignPanel(ProjectDocument* doc, QWidget* parent = nullptr);
  ~DesignPanel() override;

  DesignController* controller() { return &m_controller; }

  /// The settings the widgets show; throws std::invalid_argument when no quantity is free.
  DesignSettings settings() const;
  /// Shows these settings (the template must be a robot of the project).
  void setSettings(const DesignSettings& settings);

  /// Starts a fresh run with the shown settings; false (after telling why) if it cannot.
  bool startRun();
  /// Continues the project's stopped EvoNorm run up to the shown number of generations.
  bool continueRun();
  void togglePause();
  void stopRun();
  /// Adds the best design as a new robot "<template>-designed" (undoable) and records the run.
  bool addBestDesign();
  /// Writes the current or last run into the project's "design" section (undoable).
  void recordRun();
  /// If a run is active: asks whether to stop it (unless `ask` is false), stops it, waits and
  /// records it. False when the user chose to keep it running.
  bool finishBeforeClosing(bool ask = true);

  /// The best design so far as a robot (the template when there is none).
  std::optional<Robot> bestRobot() const;
  /// Generations shown in the convergence plot.
  int plottedGenerations() const;
  QProgressBar* progressBar() const { return m_progress; }
  /// Points of the Pareto front plot (NSGA-II).
  int paretoPoints() const;
  /// Selects Pareto point i as if clicked (shows it in 3D; "Add" then adds it).
  void selectParetoPoint(int i);
  DesignSpaceModel* designSpaceModel() const { return m_spaceModel; }
  /// Lengths and angles of the design space table in the Edit menu's units.
  void setUnits(const Units& units);
  IndexWeightsModel* indexWeightsModel() const { return m_indexModel; }
  /// Writes the visible plot as PNG or SVG (by the suffix).
  bool exportPlot(const QString& path, QString* error = nullptr) const;

signals:
  /// The design to show over the template in 3D changed (throttled to a few per second).
  void designToShow(const ms::Robot& robot);
  void runningChanged(bool running);
  void message(const QString& text); ///< for the log

private slots:
  void showRejected(const QString& reason);

private:
  void buildUi();
  void fillTemplates();
  void fillSpace(const Robot& templ, const std::vector<DesignParameter>& chosen);
  void loadFromProject();
  void clearPlots();
  void appendReports(const QVector<GenerationReport>& batch);
  void updatePareto(const std::vector<ParetoPoint>& front);
  void syncVisiblePlots();
  void onFinished(bool stopped);
  void updateButtons();
  void updateStatus(const GenerationReport& last);
  const Robot* templateRobot() const;
  void showDesignThrottled(bool force);

  ProjectDocument* m_doc;
  DesignController m_controller;
  std::optional<DesignRun> m_stored; ///< the project's run (for Continue and the plots)
  std::vector<ParetoPoint> m_front;
  int m_selectedPareto = -1;
  QElapsedTimer m_sinceShown;
  bool m_recorded = false;   ///< the finished run is in the project
  int m_firstGeneration = 0; ///< of the current run (a continued run starts later)

  // settings
  QComboBox* m_template = nullptr;
  QComboBox* m_algorithm = nullptr;
  QComboBox* m_fitness = nullptr;
  QSpinBox* m_population = nullptr;
  QSpinBox* m_generations = nullptr;
  QSpinBox* m_seed = nullptr;
  QSpinBox* m_threads = nullptr;
  QCheckBox* m_seeded = nullptr;
  DesignSpaceModel* m_spaceModel = nullptr;
  IndexWeightsModel* m_indexModel = nullptr;
  QTableView* m_space = nullptr;
  QTableView* m_indices = nullptr;
  // run
  QPushButton* m_start = nullptr;
  QPushButton* m_pause = nullptr;
  QPushButton* m_stop = nullptr;
  QPushButton* m_continue = nullptr;
  QPushButton* m_add = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  // plots
  QTabWidget* m_plots = nullptr;
  QCheckBox* m_logScale = nullptr;
  std::unique_ptr<LivePlot> m_convergence;
  std::array<std::unique_ptr<LivePlot>, 6> m_indexPlots;
  std::unique_ptr<LivePlot> m_populationPlot;
  int m_plotted = 0; ///< generations received into the plots
  QChartView* m_paretoView = nullptr;
  QScatterSeries* m_paretoSeries = nullptr;
  QComboBox* m_paretoX = nullptr;
  QComboBox* m_paretoY = nullptr;
  QLabel* m_paretoInfo = nullptr;
};

} // namespace ui
} // namespace ms
