#include "ui/window/main_window.hpp"
#include "ui/window/file_actions.hpp"

#include "ui/common/file_dialogs.hpp"

#include "ui/analysis/analysis_model.hpp"
#include "ui/analysis/analysis_panel.hpp"
#include "ui/analysis/analysis_settings.hpp"
#include "ui/design/campaign_dialog.hpp"
#include "ui/analysis/comparison_view.hpp"
#include "ui/design/design_panel.hpp"
#ifdef MS_HAVE_SYMBOLIC
#include "ui/robot/symbolic_dialog.hpp"
#endif
#ifdef MS_HAVE_URDF
#include "urdf/urdf_export.hpp"
#include "urdf/urdf_import.hpp"
#include "ui/robot/urdf_import_dialog.hpp"
#endif
#include "ui/view3d/robot_view.hpp"
#include "ui/drives/drives_panel.hpp"
#include "ui/trajectory/trajectory_panel.hpp"
#include "ui/workspace/workspace_panel.hpp"
#include "ui/robot/table_models.hpp"

#include "ik/ik_solver.hpp"
#include "io/atomic_file.hpp"
#include "io/project_file.hpp"
#include "io/waypoint_csv.hpp"
#include "kinematics/forward_kinematics.hpp"

#include <csignal>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QTabWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QTime>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QtConcurrent/QtConcurrent>

#include <cmath>

namespace ms {
namespace ui {

struct MainWindow::Actions {
  QAction *newProject, *open, *save, *saveAs, *revert, *exportPng, *quit;
  QAction *importUrdf, *exportUrdf, *symbolic, *openCampaign;
  QAction *undo, *redo, *degrees, *millimetres;
  QAction *removeRobot, *duplicateRobot, *closedFormIk;
  QAction *frames, *ellipsoid, *resetCamera, *restoreLayout, *animate, *showDesign;
  QAction *langSystem, *langEnglish, *langSpanish;
};

namespace {


/// Joint type column: a combo box with the two types.
class JointTypeDelegate : public QStyledItemDelegate {
public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                        const QModelIndex&) const override {
    auto* box = new QComboBox(parent);
    box->addItem(QCoreApplication::translate("TableModel", "revolute"), QStringLiteral("revolute"));
    box->addItem(QCoreApplication::translate("TableModel", "prismatic"),
                 QStringLiteral("prismatic"));
    return box;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    auto* box = static_cast<QComboBox*>(editor);
    box->setCurrentIndex(box->findData(index.data(Qt::EditRole)));
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model,
                    const QModelIndex& index) const override {
    model->setData(index, static_cast<QComboBox*>(editor)->currentData(), Qt::EditRole);
  }
};

int selectedRow(QTableView* t) {
  const QModelIndexList rows = t->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), a(std::make_unique<Actions>()) {
  setObjectName("MainWindow");
  setAcceptDrops(true);
  m_units = Units::load();
  m_view = new RobotView(this);
  m_view->setMinimumSize(320, 240);
  setCentralWidget(m_view);

  m_jointModel = new JointTableModel(&m_doc, this);
  m_linkModel = new LinkTableModel(&m_doc, this);
  m_waypointModel = new WaypointTableModel(&m_doc, this);
  m_analysisModel = new AnalysisModel(this);
  for (EditableTableModel* m : {static_cast<EditableTableModel*>(m_jointModel),
                                static_cast<EditableTableModel*>(m_linkModel),
                                static_cast<EditableTableModel*>(m_waypointModel)}) {
    m->setUnits(m_units);
    connect(m, &EditableTableModel::editRejected, this, [this](const QString& why) {
      statusBar()->showMessage(tr("Not changed: %1").arg(why), 8000);
      log(tr("Edit refused: %1").arg(why));
    });
  }
  m_analysisModel->setUnits(m_units);

  // The file actions finish or record a running design run first (the panel exists by then).
  m_files = new FileActions(&m_doc, this,
                            {[this](bool ask) { return m_designPanel->finishBeforeClosing(ask); },
                             [this] {
                               if (m_designPanel->controller()->running()) m_designPanel->recordRun();
                             },
                             [this](const QString& message) { log(message); }});
  buildActions();
  buildDocks();
  buildMenus();

  m_analysisDelay.setSingleShot(true);
  m_analysisDelay.setInterval(150);
  connect(&m_analysisDelay, &QTimer::timeout, this, [this] {
    if (const Robot* r = m_doc.robot()) m_runner.request(*r, m_doc.project().task);
  });
  connect(&m_runner, &AnalysisRunner::started, this,
          [this] { m_analysisPanel->showBusy(); });
  connect(&m_runner, &AnalysisRunner::finished, this, &MainWindow::showAnalysis);

  connect(&m_doc, &ProjectDocument::robotChanged, this, [this](int i) {
    if (i == m_doc.currentRobot()) scheduleAnalysis();
    updateRobotSelector();
  });
  connect(&m_doc, &ProjectDocument::taskChanged, this, [this] {
    m_view->setTask(m_doc.project().task);
    scheduleAnalysis();
  });
  connect(&m_doc, &ProjectDocument::robotsChanged, this, &MainWindow::updateRobotSelector);
  connect(&m_doc, &ProjectDocument::currentRobotChanged, this, [this] {
    updateRobotSelector();
    a->removeRobot->setEnabled(m_doc.robot() != nullptr);
    a->duplicateRobot->setEnabled(m_doc.robot() != nullptr);
    scheduleAnalysis();
    // Framed once the analysis shows the new robot: framing now would fit the previous one.
    m_fitAfterAnalysis = true;
    m_files->rememberCurrentRobot();
    updateGhost(); // a design overlay belongs to its template robot only
  });
  connect(&m_doc, &ProjectDocument::projectReset, this, [this] {
    m_fitAfterAnalysis = true;
    m_view->setTask(m_doc.project().task);
    updateRobotSelector();
    updateTitle();
  });
  connect(&m_doc, &ProjectDocument::modifiedChanged, this, [this] { updateTitle(); });
  connect(&m_doc, &ProjectDocument::filePathChanged, this, [this] { updateTitle(); });

  m_animation.setInterval(600);
  connect(&m_animation, &QTimer::timeout, this, [this] {
    m_analysisPanel->stepWaypoint();
  });

  m_defaultState = saveState();
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  if (!s.contains("window/geometry")) {
    // The default size: most of a large screen, all of a small one (a 1366x768 laptop).
    QSize size(1400, 900);
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
      const QSize available = screen->availableGeometry().size();
      size = available.width() > 1400 && available.height() > 900 ? available * 0.9 : available;
    }
    resize(size);
  }
  if (!s.contains("window/state")) restoreDefaultLayout();
  m_files->newProject();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
  auto make = [this](const QString& text, QKeySequence key = {}) {
    auto* act = new QAction(text, this);
    if (!key.isEmpty()) act->setShortcut(key);
    return act;
  };
  a->newProject = make(tr("&New"), QKeySequence::New);
  a->open = make(tr("&Open…"), QKeySequence::Open);
  a->save = make(tr("&Save"), QKeySequence::Save);
  a->saveAs = make(tr("Save &As…"), QKeySequence::SaveAs);
  a->revert = make(tr("&Revert to Saved"));
  a->exportPng = make(tr("Export 3D View as &PNG…"));
  a->quit = make(tr("&Quit"), QKeySequence::Quit);
  connect(a->newProject, &QAction::triggered, this, [this] {
    if (m_files->maybeSave()) m_files->newProject();
  });
  connect(a->open, &QAction::triggered, m_files, &FileActions::open);
  connect(a->save, &QAction::triggered, m_files, &FileActions::save);
  connect(a->saveAs, &QAction::triggered, m_files, &FileActions::saveAs);
  connect(a->revert, &QAction::triggered, m_files, &FileActions::revert);
  connect(a->exportPng, &QAction::triggered, this, &MainWindow::exportViewPng);
  connect(a->quit, &QAction::triggered, this, &QWidget::close);
  a->openCampaign = make(tr("Open &Campaign…"));
  a->openCampaign->setObjectName("actionOpenCampaign");
  a->openCampaign->setToolTip(tr("A design campaign's folder or its merged summary: the jobs' "
                                 "states and best designs"));
  connect(a->openCampaign, &QAction::triggered, this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Open a Campaign Folder or a Merged Summary"));
    if (!folder.isEmpty()) openCampaign(folder);
  });
  a->importUrdf = make(tr("&Import URDF…"));
  a->importUrdf->setObjectName("actionImportUrdf");
  a->exportUrdf = make(tr("E&xport Robot as URDF…"));
  a->exportUrdf->setObjectName("actionExportUrdf");
  a->symbolic = make(tr("&Symbolic Model…"));
  a->symbolic->setObjectName("actionSymbolic");
  connect(a->importUrdf, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import URDF"), QString(),
                                                      tr("URDF files (*.urdf *.xml)"));
    if (!path.isEmpty()) importUrdf(path);
  });
  connect(a->exportUrdf, &QAction::triggered, this, [this] {
    const Robot* r = m_doc.robot();
    if (!r) return;
    const QString path = saveFileName(this, tr("Export URDF"),
                                      QString::fromStdString(r->name) + ".urdf",
                                      tr("URDF files (*.urdf)"));
    if (!path.isEmpty()) exportUrdf(path);
  });
  connect(a->symbolic, &QAction::triggered, this, [this] { openSymbolicModel(); });
#ifndef MS_HAVE_URDF
  a->importUrdf->setEnabled(false);
  a->exportUrdf->setEnabled(false);
#endif
#ifndef MS_HAVE_SYMBOLIC
  a->symbolic->setEnabled(false);
#endif

  a->undo = m_doc.undoStack()->createUndoAction(this, tr("&Undo"));
  a->undo->setShortcut(QKeySequence::Undo);
  a->redo = m_doc.undoStack()->createRedoAction(this, tr("&Redo"));
  a->redo->setShortcut(QKeySequence::Redo);
  a->degrees = make(tr("Angles in &Degrees"));
  a->degrees->setCheckable(true);
  a->degrees->setChecked(m_units.degrees);
  a->millimetres = make(tr("Lengths in &Millimetres"));
  a->millimetres->setCheckable(true);
  a->millimetres->setChecked(m_units.millimetres);
  connect(a->degrees, &QAction::toggled, this, [this](bool on) {
    Units u = m_units;
    u.degrees = on;
    setUnits(u);
  });
  connect(a->millimetres, &QAction::toggled, this, [this](bool on) {
    Units u = m_units;
    u.millimetres = on;
    setUnits(u);
  });

  a->removeRobot = make(tr("&Remove Robot"));
  a->duplicateRobot = make(tr("&Duplicate Robot"));
  connect(a->removeRobot, &QAction::triggered, this, [this] {
    if (m_doc.robot())
      m_doc.removeRobot(m_doc.currentRobot(),
                        tr("Remove robot %1").arg(QString::fromStdString(m_doc.robot()->name)));
  });
  connect(a->duplicateRobot, &QAction::triggered, this, [this] {
    if (!m_doc.robot()) return;
    Robot copy = *m_doc.robot();
    copy.name = uniqueRobotName(copy.name + "-copy", m_doc.project().robots);
    m_doc.addRobot(copy, tr("Duplicate robot %1").arg(QString::fromStdString(m_doc.robot()->name)));
  });

  a->frames = make(tr("DH &Frames"));
  a->frames->setCheckable(true);
  a->frames->setChecked(true);
  connect(a->frames, &QAction::toggled, m_view, &RobotView::setFramesVisible);
  a->showDesign = make(tr("Show the Best &Design over the Robot"));
  a->showDesign->setObjectName("actionShowDesign");
  a->showDesign->setCheckable(true);
  a->showDesign->setChecked(true);
  a->showDesign->setToolTip(
      tr("During and after a design run, the best design drawn translucent over the robot"));
  connect(a->showDesign, &QAction::toggled, this, [this] { updateGhost(); });
  a->ellipsoid = make(tr("Manipulability &Ellipsoid"));
  a->ellipsoid->setCheckable(true);
  connect(a->ellipsoid, &QAction::toggled, m_view, &RobotView::setEllipsoidVisible);
  a->resetCamera = make(tr("Reset &Camera"));
  connect(a->resetCamera, &QAction::triggered, m_view, &RobotView::resetCamera);
  a->closedFormIk = make(tr("&Closed-Form IK Where Possible"));
  a->closedFormIk->setObjectName("actionClosedFormIk");
  a->closedFormIk->setCheckable(true);
  a->closedFormIk->setChecked(closedFormIkChosen());
  a->closedFormIk->setToolTip(tr("Solve IK in closed form, every branch, for the arm families "
                                 "that have one; off: always numerically"));
  connect(a->closedFormIk, &QAction::toggled, this, [this](bool on) {
    chooseClosedFormIk(on);
    scheduleAnalysis();
    m_comparison->refresh();
  });
  a->restoreLayout = make(tr("Restore Default &Layout"));
  connect(a->restoreLayout, &QAction::triggered, this, &MainWindow::restoreDefaultLayout);
  a->animate = make(tr("&Animate Through Waypoints"));
  a->animate->setCheckable(true);
  connect(a->animate, &QAction::toggled, this,
          [this](bool on) { on ? m_animation.start() : m_animation.stop(); });

  a->langSystem = make(tr("&System Language"));
  a->langEnglish = make(QStringLiteral("English"));
  a->langSpanish = make(QStringLiteral("Español"));
  for (QAction* l : {a->langSystem, a->langEnglish, a->langSpanish})
    l->setCheckable(true);
  const QString lang = QSettings().value("language", "system").toString();
  (lang == "en" ? a->langEnglish : lang == "es" ? a->langSpanish : a->langSystem)->setChecked(true);
  connect(a->langSystem, &QAction::triggered, this, [this] { setLanguage("system"); });
  connect(a->langEnglish, &QAction::triggered, this, [this] { setLanguage("en"); });
  connect(a->langSpanish, &QAction::triggered, this, [this] { setLanguage("es"); });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName("menuFile");
  file->addAction(a->newProject);
  file->addAction(a->open);
  m_files->setRecentMenu(file->addMenu(tr("Open &Recent")));
  file->addAction(a->save);
  file->addAction(a->saveAs);
  file->addAction(a->revert);
  file->addSeparator();
  file->addAction(a->openCampaign);
  file->addAction(a->exportPng);
  file->addAction(a->importUrdf);
  file->addAction(a->exportUrdf);
  file->addSeparator();
  file->addAction(a->quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName("menuEdit");
  edit->addAction(a->undo);
  edit->addAction(a->redo);
  edit->addSeparator();
  edit->addAction(a->degrees);
  edit->addAction(a->millimetres);

  QMenu* robot = menuBar()->addMenu(tr("&Robot"));
  robot->setObjectName("menuRobot");
  m_presetMenu = robot->addMenu(tr("Add &Preset"));
  for (const QString& preset : QDir(":/presets").entryList({"*.json"}, QDir::Files, QDir::Name)) {
    const QString path = ":/presets/" + preset;
    m_presetMenu->addAction(QFileInfo(preset).completeBaseName(), this,
                            [this, path] { addPreset(path); });
  }
  robot->addAction(a->duplicateRobot);
  robot->addAction(a->removeRobot);
  robot->addSeparator();
  robot->addAction(a->closedFormIk);
  robot->addAction(a->symbolic);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->setObjectName("menuView");
  view->addAction(a->frames);
  view->addAction(a->ellipsoid);
  view->addAction(a->showDesign);
  view->addAction(a->animate);
  view->addAction(a->resetCamera);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>())
    view->addAction(d->toggleViewAction());
  view->addAction(a->restoreLayout);

  QMenu* language = menuBar()->addMenu(tr("&Language"));
  language->setObjectName("menuLanguage");
  language->addAction(a->langSystem);
  language->addAction(a->langEnglish);
  language->addAction(a->langSpanish);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName("menuHelp");
  help->addAction(tr("&About Manipulator Studio"), this, [this] {
    QMessageBox::about(
        this, tr("About Manipulator Studio"),
        tr("<b>Manipulator Studio</b> %1<br>Design serial robot manipulators for a task: "
           "DH model, kinematics, Newton-Euler dynamics, six performance indices.")
            .arg(QApplication::applicationVersion()));
  });

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  bar->addAction(a->newProject);
  bar->addAction(a->open);
  bar->addAction(a->save);
  bar->addSeparator();
  bar->addAction(a->undo);
  bar->addAction(a->redo);
  bar->addSeparator();
  bar->addAction(a->frames);
  bar->addAction(a->ellipsoid);
  bar->addAction(a->resetCamera);
}

void MainWindow::buildDocks() {
  auto rowButtons = [this](EditableTableModel* model, QTableView* table, QHBoxLayout* row) {
    auto* add = new QPushButton(tr("Add"));
    auto* remove = new QPushButton(tr("Remove"));
    auto* up = new QPushButton(tr("Up"));
    auto* down = new QPushButton(tr("Down"));
    for (QPushButton* b : {add, remove, up, down})
      row->addWidget(b);
    connect(add, &QPushButton::clicked, this, [model, table] {
      const int r = selectedRow(table);
      model->addRow(r < 0 ? model->rowCount() : r + 1);
    });
    connect(remove, &QPushButton::clicked, this,
            [model, table] { model->deleteRow(selectedRow(table)); });
    connect(up, &QPushButton::clicked, this, [model, table] {
      const int r = selectedRow(table);
      if (model->moveRow(r, r - 1)) table->selectRow(r - 1);
    });
    connect(down, &QPushButton::clicked, this, [model, table] {
      const int r = selectedRow(table);
      if (model->moveRow(r, r + 1)) table->selectRow(r + 1);
    });
  };

  // Robot: selector and DH table.
  auto robotPane = [this, rowButtons] {
    auto* pane = new QWidget;
    auto* rl = new QVBoxLayout(pane);
    m_robotSelector = new QComboBox;
    connect(m_robotSelector, &QComboBox::activated, this,
            [this](int i) { m_doc.setCurrentRobot(i); });
    rl->addWidget(m_robotSelector);
    m_jointTable = makeTableView(m_jointModel, pane);
    m_jointTable->setItemDelegateForColumn(JointTableModel::Type,
                                           new JointTypeDelegate(m_jointTable));
    rl->addWidget(m_jointTable);
    auto* jb = new QHBoxLayout;
    rowButtons(m_jointModel, m_jointTable, jb);
    rl->addLayout(jb);
    return pane;
  };

  // The task: its waypoints, and (a tab the Trajectory dock adds) its timed path.
  QTabWidget* taskTabs = nullptr;
  auto taskPane = [this, rowButtons, &taskTabs] {
    auto* pane = new QWidget;
    auto* tl = new QVBoxLayout(pane);
    m_waypointTable = makeTableView(m_waypointModel, pane);
    tl->addWidget(m_waypointTable);
    auto* tb = new QHBoxLayout;
    rowButtons(m_waypointModel, m_waypointTable, tb);
    auto* importCsv = new QPushButton(tr("Import CSV…"));
    auto* exportCsv = new QPushButton(tr("Export CSV…"));
    auto* csv = new QHBoxLayout; // a row of its own, so that the dock is as narrow as the others
    csv->addWidget(importCsv);
    csv->addWidget(exportCsv);
    csv->addStretch();
    connect(importCsv, &QPushButton::clicked, this, &MainWindow::importWaypoints);
    connect(exportCsv, &QPushButton::clicked, this, &MainWindow::exportWaypoints);
    tl->addLayout(tb);
    tl->addLayout(csv);
    taskTabs = new QTabWidget;
    taskTabs->setObjectName("taskTabs");
    taskTabs->setDocumentMode(true);
    taskTabs->addTab(pane, tr("Waypoints"));
    return taskTabs;
  };

  // Analysis: status, waypoint slider, per-waypoint table, plot of one index.
  auto analysisPane = [this] {
    m_analysisPanel = new AnalysisPanel(m_analysisModel, this);
    connect(m_analysisPanel, &AnalysisPanel::waypointChanged, this, &MainWindow::showWaypoint);
    return m_analysisPanel;
  };

  auto logPane = [this] {
    m_log = new QPlainTextEdit;
    m_log->setReadOnly(true);
    m_log->setMaximumBlockCount(2000);
    return m_log;
  };

  auto designPane = [this] {
    m_designPanel = new DesignPanel(&m_doc, this);
    m_designPanel->setUnits(m_units);
    connect(m_designPanel, &DesignPanel::message, this, &MainWindow::log);
    connect(m_designPanel, &DesignPanel::designToShow, this, [this](const Robot& r) {
      m_overlay.setDesign(r);
      updateGhost();
    });
    connect(m_designPanel, &DesignPanel::runningChanged, this, [this](bool running) {
      if (running) m_overlay.setDesign(std::nullopt);
      statusBar()->showMessage(running ? tr("Design run in progress") : tr("Design run ended"),
                               4000);
    });
    connect(m_designPanel, &DesignPanel::compareRobots, this, [this](const QStringList& names) {
      m_comparison->setChosenRobots(names);
      if (QDockWidget* d = m_docks.dock("dockComparison")) {
        d->show();
        d->raise();
      }
      log(tr("Comparing %1").arg(names.join(QStringLiteral(", "))));
    });
    return m_designPanel;
  };

  auto comparisonPane = [this] {
    m_comparison = new ComparisonView(&m_doc, this);
    return m_comparison;
  };

  auto workspacePane = [this] {
    m_workspacePanel = new WorkspacePanel(&m_doc, this);
    connect(m_workspacePanel, &WorkspacePanel::message, this, &MainWindow::log);
    return m_workspacePanel;
  };

  auto trajectoryPane = [this, &taskTabs] {
    m_trajectoryPanel = new TrajectoryPanel(&m_doc, this);
    // The path is part of the task: its editor is the Task dock's second tab.
    taskTabs->addTab(m_trajectoryPanel->takePathEditor(), tr("Path"));
    connect(m_trajectoryPanel, &TrajectoryPanel::message, this, &MainWindow::log);
    return m_trajectoryPanel;
  };

  auto drivesPane = [this] {
    m_drivesPanel = new DrivesPanel(&m_doc, m_trajectoryPanel, this);
    connect(m_drivesPanel, &DrivesPanel::message, this, &MainWindow::log);
    return m_drivesPanel;
  };

  // The docks: id, title, area, tab group, content, in the order they are made and tabbed.
  // Later entries may use what earlier ones made (the Trajectory dock adds its path editor to
  // the Task dock's tabs; the Drives dock follows the Trajectory dock's plan).
  m_docks.addAll({
      {"dockRobot", tr("Robot (DH table)"), Qt::LeftDockWidgetArea, "", robotPane},
      {"dockDynamics", tr("Dynamics (links)"), Qt::LeftDockWidgetArea, "",
       [this] { return m_linkTable = makeTableView(m_linkModel, this); }},
      {"dockTask", tr("Task (waypoints)"), Qt::RightDockWidgetArea, "", taskPane},
      {"dockAnalysis", tr("Analysis"), Qt::RightDockWidgetArea, "", analysisPane},
      {"dockLog", tr("Log"), Qt::BottomDockWidgetArea, "bottom", logPane},
      {"dockOptimisation", tr("Optimisation"), Qt::BottomDockWidgetArea, "bottom", designPane},
      {"dockComparison", tr("Comparison"), Qt::BottomDockWidgetArea, "bottom", comparisonPane},
      {"dockWorkspace", tr("Workspace"), Qt::BottomDockWidgetArea, "bottom", workspacePane},
      {"dockTrajectory", tr("Trajectory"), Qt::BottomDockWidgetArea, "bottom", trajectoryPane},
      {"dockDrives", tr("Drives"), Qt::BottomDockWidgetArea, "bottom", drivesPane},
  });
  m_docks.dock("dockOptimisation")->raise();
  routeScene();
  connect(&m_doc, &ProjectDocument::projectReset, this, [this] {
    m_overlay.setDesign(std::nullopt);
    updateGhost();
  });
}

void MainWindow::routeScene() {
  // The one place where what the docks publish reaches the 3D view's layers: the design drawn
  // over the robot, the trajectory's swept path and pose, the workspace's cloud.
  connect(&m_overlay, &DesignOverlay::poseReady, m_view,
          [this](const Robot& design, const Eigen::VectorXd& q) { m_view->setGhostRobot(design, q); });
  connect(&m_overlay, &DesignOverlay::cleared, m_view, [this] { m_view->clearGhostRobot(); });
  connect(m_trajectoryPanel, &TrajectoryPanel::sweptPathChanged, m_view, &RobotView::setSweptPath);
  connect(m_trajectoryPanel, &TrajectoryPanel::poseToShow, m_view,
          [this](const Robot& robot, const Eigen::VectorXd& q) { m_view->setRobot(robot, q); });
  connect(m_workspacePanel, &WorkspacePanel::cloudChanged, m_view, &RobotView::setWorkspaceCloud);
  connect(m_workspacePanel, &WorkspacePanel::cloudCleared, m_view, &RobotView::clearWorkspaceCloud);
  connect(m_workspacePanel, &WorkspacePanel::frameRequested, m_view, [this] {
    // The first estimates of a run frame the cloud with the robot (it is often far larger).
    if (m_view->workspacePointsShown() > 0) m_view->resetCamera();
  });
}

void MainWindow::restoreDefaultLayout() {
  restoreState(m_defaultState);
  // The docks in proportion to the window, not to what their content asks for (the
  // Optimisation dock's content asks for half the height of a 1080-line screen): the robot's
  // tables on the left and the task's on the right each about a quarter of the width, the bottom
  // docks a third of the height (less on a small screen), the tables above shared so that each
  // shows several rows.
  const auto dockNamed = [this](const char* name) { return m_docks.dock(name); };
  QDockWidget* robot = dockNamed("dockRobot");
  QDockWidget* dynamics = dockNamed("dockDynamics");
  QDockWidget* task = dockNamed("dockTask");
  QDockWidget* analysis = dockNamed("dockAnalysis");
  QDockWidget* design = dockNamed("dockOptimisation");
  const int w = width(), h = height();
  const int bottom = h * (h < 900 ? 30 : 34) / 100, top = h - bottom;
  resizeDocks({robot, task}, {w * 27 / 100, w * 30 / 100}, Qt::Horizontal);
  resizeDocks({design}, {bottom}, Qt::Vertical);
  resizeDocks({robot, dynamics}, {top * 52 / 100, top * 48 / 100}, Qt::Vertical);
  resizeDocks({task, analysis}, {top * 45 / 100, top * 55 / 100}, Qt::Vertical);
}

void MainWindow::updateGhost() {
  // The design at the waypoint the robot shows, solved from the robot's pose there.
  const Robot* robot = m_doc.robot();
  const Task& task = m_doc.project().task;
  if (!robot || task.waypoints.empty()) {
    m_overlay.update(false, nullptr, nullptr);
    return;
  }
  const int w =
      std::clamp(m_analysisPanel->waypoint(), 0, static_cast<int>(task.waypoints.size()) - 1);
  const AnalysisResult* r = m_analysisModel->result();
  const Eigen::VectorXd* start = nullptr;
  if (r && w < static_cast<int>(r->analysis.waypoints.size()))
    start = &r->analysis.waypoints[static_cast<std::size_t>(w)].q;
  // The design is drawn over the robot it was designed from (its template), not over others;
  // a structure-free design may have fewer joints than its template.
  const bool own = m_overlay.design() && m_overlay.design()->name == robot->name;
  m_overlay.update(a->showDesign->isChecked() && own,
                   &task.waypoints[static_cast<std::size_t>(w)], start);
}

CampaignDialog* MainWindow::openCampaign(const QString& folder) {
  auto* dialog = new CampaignDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  QString error;
  // Reading every finished job's result takes about a second for 300 jobs.
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool opened = dialog->open(folder, &error);
  QApplication::restoreOverrideCursor();
  if (!opened) {
    delete dialog;
    QMessageBox::warning(this, tr("Cannot open the campaign"), error);
    log(tr("Cannot open the campaign %1: %2").arg(folder, error));
    return nullptr;
  }
  connect(dialog, &CampaignDialog::addRequested, this, [this, dialog] {
    const std::vector<CampaignDialog::Chosen> chosen = dialog->chosenDesigns();
    // A job's task as a file would hold it, to tell whether it is the project's.
    const auto taskText = [](const Task& t) {
      Project p;
      p.task = t;
      return serializeProject(p);
    };
    const std::string projectTask = taskText(m_doc.project().task);
    QStringList names, otherTask;
    m_doc.undoStack()->beginMacro(tr("Add %n Campaign Design(s)", "", int(chosen.size())));
    for (const CampaignDialog::Chosen& c : chosen) {
      Robot robot = c.robot;
      robot.name = uniqueRobotName(robot.name, m_doc.project().robots);
      m_doc.addRobot(robot, tr("Add Campaign Design"));
      names << QString::fromStdString(robot.name);
      if (c.task && taskText(*c.task) != projectTask) otherTask << names.back();
    }
    m_doc.undoStack()->endMacro();
    m_comparison->setChosenRobots(names);
    if (auto* dock = m_docks.dock("dockComparison")) {
      dock->show();
      dock->raise();
    }
    log(tr("Added %n campaign design(s) to the project and the comparison: %1", "",
           int(names.size()))
            .arg(names.join(", ")));
    if (!otherTask.isEmpty())
      log(tr("Note: %1 were designed for another task than the project's; the Comparison dock "
             "rates them on the project's task.")
              .arg(otherTask.join(", ")));
  });
  dialog->show();
  log(tr("Opened the campaign %1: %2").arg(folder, dialog->statusText()));
  return dialog;
}

bool MainWindow::importUrdf(const QString& path) {
#ifdef MS_HAVE_URDF
  UrdfImport imported;
  try {
    const std::string xml = readUrdfFile(path.toStdString());
    UrdfImportDialog dialog(xml, path, this);
    if (dialog.exec() != QDialog::Accepted || !dialog.result()) return false;
    imported = *dialog.result();
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot import URDF"), QString::fromStdString(e.what()));
    log(tr("URDF import failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  Robot& robot = imported.robot;
  const std::string name =
      uniqueRobotName(robot.name.empty() ? "imported" : robot.name, m_doc.project().robots);
  robot.name = name;
  m_doc.addRobot(robot, tr("Import URDF"));
  log(tr("Imported %1 as the robot '%2' (%3 joints, from link '%4' to link '%5')")
          .arg(path, QString::fromStdString(name))
          .arg(robot.dof())
          .arg(QString::fromStdString(imported.root), QString::fromStdString(imported.tip)));
  for (const std::string& note : imported.notes)
    log(tr("Note: %1").arg(QString::fromStdString(note)));
  return true;
#else
  Q_UNUSED(path);
  return false;
#endif
}

bool MainWindow::exportUrdf(const QString& path) {
#ifdef MS_HAVE_URDF
  const Robot* r = m_doc.robot();
  if (!r) return false;
  try {
    saveUrdf(*r, path.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Cannot export URDF"),
                         tr("%1\n\nNo file was written.").arg(QString::fromStdString(e.what())));
    log(tr("URDF export failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  log(tr("Exported the robot '%1' to %2").arg(QString::fromStdString(r->name), path));
  for (const std::string& note : urdfExportNotes(*r))
    log(tr("Note: %1").arg(QString::fromStdString(note)));
  return true;
#else
  Q_UNUSED(path);
  return false;
#endif
}

SymbolicDialog* MainWindow::openSymbolicModel() {
#ifdef MS_HAVE_SYMBOLIC
  const Robot* r = m_doc.robot();
  if (!r) return nullptr;
  auto* dialog = new SymbolicDialog(*r, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
  return dialog;
#else
  return nullptr;
#endif
}

void MainWindow::log(const QString& message) {
  m_log->appendPlainText(QTime::currentTime().toString("HH:mm:ss ") + message);
}

void MainWindow::updateTitle() {
  const QString name =
      m_doc.filePath().isEmpty() ? tr("Untitled") : QFileInfo(m_doc.filePath()).fileName();
  setWindowTitle(QStringLiteral("%1[*] — Manipulator Studio").arg(name));
  setWindowModified(m_doc.isModified());
  a->revert->setEnabled(!m_doc.filePath().isEmpty() && m_doc.isModified());
}

void MainWindow::updateRobotSelector() {
  m_robotSelector->clear();
  for (const Robot& r : m_doc.project().robots)
    m_robotSelector->addItem(
        QStringLiteral("%1 (%2 DOF)").arg(QString::fromStdString(r.name)).arg(r.dof()));
  m_robotSelector->setCurrentIndex(m_doc.currentRobot());
}

void MainWindow::scheduleAnalysis() {
  if (const Robot* r = m_doc.robot()) {
    const int n = r->dof();
    m_view->setRobot(*r, Eigen::VectorXd::Zero(n));
    m_analysisDelay.start();
  }
}

void MainWindow::showAnalysis(const std::shared_ptr<const AnalysisResult>& result) {
  const QString text = m_analysisPanel->showResult(result);
  if (!m_analysisModel->result()) return;
  if (result) log(text);
  showWaypoint(m_analysisPanel->waypoint());
  if (m_fitAfterAnalysis) { // frame the first pose of a newly opened project
    m_fitAfterAnalysis = false;
    m_view->resetCamera();
  }
  emit analysisShown();
}

void MainWindow::showWaypoint(int index) {
  const AnalysisResult* r = m_analysisModel->result();
  const Robot* robot = m_doc.robot();
  if (!r || !robot || r->robot.dof() != robot->dof() || index < 0 ||
      index >= static_cast<int>(r->analysis.waypoints.size()))
    return;
  m_view->setRobot(*robot, r->analysis.waypoints[index].q);
  if (m_overlay.design()) updateGhost();
}

void MainWindow::setUnits(const Units& units) {
  m_units = units;
  m_units.save();
  m_jointModel->setUnits(units);
  m_linkModel->setUnits(units);
  m_waypointModel->setUnits(units);
  m_analysisModel->setUnits(units);
  m_designPanel->setUnits(units);
}

void MainWindow::setLanguage(const QString& code) {
  QSettings().setValue("language", code);
  for (QAction* l : {a->langSystem, a->langEnglish, a->langSpanish})
    l->setChecked(false);
  (code == "en" ? a->langEnglish : code == "es" ? a->langSpanish : a->langSystem)->setChecked(true);
  QMessageBox::information(this, tr("Language"),
                           tr("The language changes when Manipulator Studio starts again."));
}

bool MainWindow::openFile(const QString& path) {
  return m_files->openFile(path);
}

void MainWindow::setBatch(bool batch) {
  m_files->setBatch(batch);
}

bool MainWindow::saveTo(const QString& path) {
  return m_files->saveTo(path);
}

QString MainWindow::autosavePath() {
  return FileActions::autosavePath();
}

bool MainWindow::offerRecovery() {
  return m_files->offerRecovery();
}

QStringList MainWindow::orphanedAutosaves() {
  return FileActions::orphanedAutosaves();
}

void MainWindow::autosave() {
  m_files->autosave();
}

void MainWindow::exportViewPng() {
  const QString path =
      saveFileName(this, tr("Export 3D View"), "view.png", tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  if (!m_view->renderImage().save(path, "PNG"))
    QMessageBox::warning(this, tr("Export"), tr("Cannot write %1").arg(path));
}

bool MainWindow::saveWindowScreenshot(const QString& path) {
  return grab().save(path, "PNG");
}

void MainWindow::importWaypoints() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import Waypoints"), QString(),
                                                    tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    QMessageBox::warning(this, tr("Import"), tr("Cannot read %1").arg(path));
    return;
  }
  std::vector<Waypoint> wps;
  if (const auto err = waypointsFromCsv(f.readAll().toStdString(), wps)) {
    QMessageBox::warning(this, tr("Import"),
                         tr("%1: %2").arg(path, QString::fromStdString(err->toString())));
    return;
  }
  Task t = m_doc.project().task;
  t.waypoints = wps;
  m_doc.editTask(t, tr("Import waypoints"));
}

void MainWindow::exportWaypoints() {
  const QString path =
      saveFileName(this, tr("Export Waypoints"), "waypoints.csv", tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  try {
    writeFileAtomically(path.toStdString(),
                        waypointsToCsv(m_doc.project().task));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export"), QString::fromStdString(e.what()));
  }
}

void MainWindow::addPreset(const QString& resource) {
  QFile f(resource);
  if (!f.open(QIODevice::ReadOnly)) return;
  try {
    Project p = parseProject(f.readAll().toStdString(), resource.toStdString());
    for (Robot& r : p.robots) {
      r.name = uniqueRobotName(r.name, m_doc.project().robots);
      m_doc.addRobot(r, tr("Add preset %1").arg(QString::fromStdString(r.name)));
    }
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()));
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!m_files->maybeSave()) {
    event->ignore();
    return;
  }
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  QFile::remove(FileActions::autosavePath());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile() && m_files->maybeSave())
    m_files->openFile(urls.first().toLocalFile());
}

} // namespace ui
} // namespace ms
