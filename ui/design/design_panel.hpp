#pragma once
// The optimisation workspace: the settings of a design run (algorithm, template, design space,
// indices), Start / Pause / Stop / Continue, progress, and live plots of the convergence, the
// best design's indices, the population and (NSGA-II) the Pareto front. The run itself is a
// DesignController's; its settings, history and best design join the project's design runs
// (the "designs" section), from which a stopped EvoNorm run continues after reopening. The Runs
// table lists every run of the project: shown, overlaid in the convergence plot, compared, deleted.

#include "ui/design/design_controller.hpp"
#include "ui/common/units.hpp"

#include <QElapsedTimer>
#include <QPointF>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;
class QTableWidget;
class QTabWidget;

namespace ms {
namespace ui {

class ProjectDocument;
class DesignPlots;
class RunHistory;
class StructureTab;
class DesignSpaceModel;
class IndexWeightsModel;
class SettingsForm;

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
  /// Writes the current or last run into the project's design runs (undoable): a new run is
  /// added after the others, a continued one replaces the run it continues.
  void recordRun();
  /// The project's run the panel shows and Continue continues (an index of designs()), or -1.
  int shownRun() const { return m_runIndex; }
  /// Shows run `index` of the project: its settings, plots and Pareto front. Not during a run.
  bool showRun(int index);
  /// Removes run `index` from the project (undoable); the designed robot stays.
  bool deleteRun(int index);
  /// Brings these runs' designed robots, with their templates, into the Comparison dock; a run
  /// whose best design is not a robot of the project yet gets it added (undoable).
  void compareRuns(const QList<int>& runs);
  /// Draws these runs' best fitness in the convergence plot, dashed, over the shown run's.
  void setOverlaidRuns(const QList<int>& runs);
  QList<int> overlaidRuns() const { return m_overlaid; }
  QTableWidget* runsTable() const;
  /// If a run is active: asks whether to stop it (unless `ask` is false), stops it, waits and
  /// records it. False when the user chose to keep it running.
  bool finishBeforeClosing(bool ask = true);

  /// The best design so far as a robot (the template when there is none).
  /// The design the panel shows: the run's best, or the selected Pareto point, with the
  /// settings and template it belongs to.
  struct ShownDesign {
    DesignSettings settings;
    const Robot* templ = nullptr;
    DesignSpace space; ///< settings.space(*templ), made once
    Eigen::VectorXd design;
  };
  std::optional<ShownDesign> shownDesign() const;
  std::optional<Robot> bestRobot() const;
  /// Generations shown in the convergence plot.
  int plottedGenerations() const;
  QProgressBar* progressBar() const { return m_progress; }
  /// Points of the Pareto front plot (NSGA-II).
  int paretoPoints() const;
  /// Selects Pareto point i as if clicked (shows it in 3D; "Add" then adds it).
  void selectParetoPoint(int i);
  /// Where the selected Pareto point is drawn highlighted (nullopt: none is selected).
  std::optional<QPointF> highlightedParetoPoint() const;
  DesignSpaceModel* designSpaceModel() const { return m_spaceModel; }
  /// Lengths and angles of the design space table in the Edit menu's units.
  void setUnits(const Units& units);
  IndexWeightsModel* indexWeightsModel() const { return m_indexModel; }
  /// Writes the visible plot as PNG or SVG (by the suffix).
  bool exportPlot(const QString& path, QString* error = nullptr) const;

  // Structure-free design (the Structure tab).
  /// Adds a generic arm of the shown most joints and reach to the project (undoable), makes it
  /// the template and frees its lengths and masses as structureSettings() does.
  bool newGenericArm();
  /// The structures of the run shown or running, best first, one row each.
  QTableWidget* structuresTable() const;
  /// Adds the best design of structure `row` to the project (undoable).
  bool addStructure(int row);
  /// Writes the structure table (format by the suffix).
  bool exportStructures(const QString& path, QString* error = nullptr) const;
  QCheckBox* structureFreeBox() const;

signals:
  /// The design to show over the template in 3D changed (throttled to a few per second).
  void designToShow(const ms::Robot& robot);
  void runningChanged(bool running);
  void message(const QString& text); ///< for the log
  /// These robots are to be compared (the Comparison dock ticks them and comes to the front).
  void compareRobots(const QStringList& names);

private slots:
  void showRejected(const QString& reason);

private:
  void buildUi();
  void fillTemplates();
  void fillSpace(const Robot& templ, const std::vector<DesignParameter>& chosen,
                 const std::vector<DesignChoice>& choices = {});
  void loadFromProject();
  void fillRuns();
  void onDesignsChanged();
  void drawOverlays();
  void clearPlots();
  void appendReports(const QVector<GenerationReport>& batch);
  void onFinished(bool stopped);
  void updateButtons();
  void updateStatus(const GenerationReport& last);
  const Robot* templateRobot() const;
  /// The project's robot of this name, or null.
  const Robot* projectRobot(const std::string& name) const;
  /// The run whose structures the table shows (running, or the one shown).
  std::optional<DesignRun> structureRun() const;
  void fillStructures(const std::vector<StructureBest>& structures);
  /// Puts the structure tab's choices into the design space table (or clears them when the
  /// tab's box is off); false, with the reason shown, when the tab's values are wrong.
  bool applyStructure();
  void showDesignThrottled(bool force);

  ProjectDocument* m_doc;
  DesignController m_controller;
  std::optional<DesignRun> m_stored; ///< the project's run shown (for Continue and the plots)
  int m_runIndex = -1;               ///< its index in the project's runs (-1: none, or new)
  QList<int> m_overlaid;             ///< runs whose convergence is drawn over it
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
  QCheckBox* m_useGci = nullptr;
  QDoubleSpinBox* m_gciWeight = nullptr;
  QSpinBox* m_gciSamples = nullptr;
  QCheckBox* m_pathMode = nullptr;
  QCheckBox* m_sizeDrives = nullptr;
  QCheckBox* m_driveGenes = nullptr;
  QComboBox* m_driveObjective = nullptr;
  SettingsForm* m_form = nullptr; ///< the settings fields' editors
  QDoubleSpinBox* m_pathStep = nullptr;
  StructureTab* m_structureTab = nullptr;
  DesignSpaceModel* m_spaceModel = nullptr;
  IndexWeightsModel* m_indexModel = nullptr;
  QTableView* m_space = nullptr;
  QTableView* m_indices = nullptr;
  RunHistory* m_history = nullptr;
  // run
  QPushButton* m_start = nullptr;
  QPushButton* m_pause = nullptr;
  QPushButton* m_stop = nullptr;
  QPushButton* m_continue = nullptr;
  QPushButton* m_add = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  DesignPlots* m_plots = nullptr;
};

} // namespace ui
} // namespace ms
