#pragma once
// The main window: the 3D view in the centre; docks for the robot (DH table and dynamics), the
// task, the analysis and a log; File, Edit, Robot, View and Language menus.

#include "ui/window/dock_registry.hpp"
#include "ui/analysis/analysis_runner.hpp"
#include "ui/design/design_overlay.hpp"
#include "ui/common/project_document.hpp"
#include "ui/common/units.hpp"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QTimer>

#include <optional>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QSlider;
class QTableView;
QT_BEGIN_NAMESPACE
class QChartView;
QT_END_NAMESPACE

namespace ms {
namespace ui {

class AnalysisModel;
class AnalysisPanel;
class CampaignDialog;
class ComparisonView;
class DesignPanel;
class TrajectoryPanel;
class DrivesPanel;
class WorkspacePanel;
class SymbolicDialog;
class EditableTableModel;
class FileActions;
class IndexPlot;
class JointTableModel;
class LinkTableModel;
class RobotView;
class WaypointTableModel;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ProjectDocument* document() { return &m_doc; }
  RobotView* view() { return m_view; }
  AnalysisModel* analysisModel() { return m_analysisModel; }
  JointTableModel* jointModel() { return m_jointModel; }
  LinkTableModel* linkModel() { return m_linkModel; }
  WaypointTableModel* waypointModel() { return m_waypointModel; }
  AnalysisRunner* analysisRunner() { return &m_runner; }
  DesignPanel* designPanel() { return m_designPanel; }
  ComparisonView* comparisonView() { return m_comparison; }
  WorkspacePanel* workspacePanel() { return m_workspacePanel; }
  TrajectoryPanel* trajectoryPanel() { return m_trajectoryPanel; }
  DrivesPanel* drivesPanel() { return m_drivesPanel; }

  /// Opens a project file; on failure shows why and keeps the current project.
  bool openFile(const QString& path);
  /// Saves to path; on failure shows why (the previous file is untouched).
  bool saveTo(const QString& path);
  /// The docks where they start, sized in proportion to the window (View > Restore Default
  /// Layout; also the first layout when no layout was saved).
  void restoreDefaultLayout();
  /// Adds the serial chain of a URDF file as a new robot; on failure shows why.
  bool importUrdf(const QString& path);
  /// Writes the current robot as URDF (atomically); on failure shows why.
  bool exportUrdf(const QString& path);
  /// Opens the campaign dialog on a campaign folder or a merged summary (nullptr, with a message
  /// shown, when it is neither); its chosen designs join the project and the Comparison dock.
  CampaignDialog* openCampaign(const QString& folder);
  /// Opens the symbolic model dialog of the current robot (nullptr without GiNaC or a robot).
  SymbolicDialog* openSymbolicModel();
  /// Batch use (a screenshot from the command line): errors that would show a dialog go to
  /// stderr.
  void setBatch(bool batch);
  /// Writes a PNG of the whole window.
  bool saveWindowScreenshot(const QString& path);
  /// Where the autosave of the current session goes.
  static QString autosavePath();
  /// Offers to recover the newest autosave left by an instance that did not end cleanly (each
  /// running instance has its own); the recovered work is tied to its file again and marked
  /// modified. Removes the orphaned autosaves. True when something was recovered.
  bool offerRecovery();
  /// Autosaves of instances that no longer run, newest first.
  static QStringList orphanedAutosaves();
  /// Writes the autosave now if the project has unsaved changes (the timer calls it each minute).
  void autosave();

signals:
  void analysisShown(); ///< the analysis dock shows the latest result

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildActions();
  void buildMenus();
  void buildDocks();
  /// Connects what the docks publish for the 3D view to its layers.
  void routeScene();
  void log(const QString& message);
  void exportViewPng();
  void importWaypoints();
  void exportWaypoints();
  void addPreset(const QString& resource);
  void updateTitle();
  void updateRobotSelector();
  void scheduleAnalysis();
  void showAnalysis(const std::shared_ptr<const AnalysisResult>& result);
  void showWaypoint(int index);
  void setUnits(const Units& units);
  void setLanguage(const QString& code);
  void updateGhost();

  ProjectDocument m_doc;
  AnalysisRunner m_runner;
  Units m_units;
  RobotView* m_view = nullptr;
  JointTableModel* m_jointModel = nullptr;
  LinkTableModel* m_linkModel = nullptr;
  WaypointTableModel* m_waypointModel = nullptr;
  AnalysisModel* m_analysisModel = nullptr;
  QTableView* m_jointTable = nullptr;
  QTableView* m_linkTable = nullptr;
  QTableView* m_waypointTable = nullptr;
  QComboBox* m_robotSelector = nullptr;
  AnalysisPanel* m_analysisPanel = nullptr;
  QPlainTextEdit* m_log = nullptr;
  DesignPanel* m_designPanel = nullptr;
  ComparisonView* m_comparison = nullptr;
  WorkspacePanel* m_workspacePanel = nullptr;
  TrajectoryPanel* m_trajectoryPanel = nullptr;
  DrivesPanel* m_drivesPanel = nullptr;
  DesignOverlay m_overlay; ///< the design drawn over the robot, posed in the background
  FileActions* m_files = nullptr; ///< open, save, recent files, autosave and recovery
  QMenu* m_presetMenu = nullptr;
  QTimer m_analysisDelay;
  QTimer m_animation;
  QByteArray m_defaultState;
  DockRegistry m_docks{this}; ///< the docks, by id (buildDocks() has their table)
  bool m_fitAfterAnalysis = true;

  struct Actions;
  std::unique_ptr<Actions> a;
};

} // namespace ui
} // namespace ms
