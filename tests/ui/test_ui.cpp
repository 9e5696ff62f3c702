// Desktop application tests (Qt Test, under Xvfb): table models against
// QAbstractItemModelTester, edits through the models with undo, refused input, save and reopen,
// background analysis with stale results dropped, the main window's 3D view, no Qt 5 in the
// process, and the Spanish translation.

#include "model/validation.hpp"
#include "ui/analysis/analysis_model.hpp"
#include "ui/analysis/analysis_runner.hpp"
#include "ui/design/design_panel.hpp"
#include "ui/common/file_dialogs.hpp"
#include "ui/common/live_plot.hpp"
#include "ui/window/main_window.hpp"
#include "ui/common/problem_text.hpp"
#include "ui/common/project_document.hpp"
#include "ui/view3d/robot_view.hpp"
#include "ui/robot/table_models.hpp"
#include "ui_test_support.hpp"

#include "io/project_file.hpp"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMessageBox>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTabWidget>
#include <QTest>
#include <QTranslator>

#include <cmath>
#include <sys/wait.h>
#include <unistd.h>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::answerNextMessageBox;

namespace {

QString resource(const char* relative) {
  return QStringLiteral(MS_RESOURCE_DIR "/") + relative;
}

bool sameRobot(const Robot& a, const Robot& b) {
  return serializeProject(Project{{a}, {}, {}, {}}) == serializeProject(Project{{b}, {}, {}, {}});
}

/// A fresh folder `name` under the temporary folder with a copy of the plate example in it.
QString plateCopyIn(const QString& name) {
  const QString dir = QDir::tempPath() + "/" + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir + "/sub");
  QFile::copy(resource("examples/thesis-plate.json"), dir + "/plate.json");
  return dir + "/plate.json";
}

/// Moves the current robot's first joint by 0.1 m (an unsaved edit); returns the robot.
Robot editFirstJoint(MainWindow& w) {
  Robot r = *w.document()->robot();
  r.joints[0].a += 0.1;
  w.document()->editRobot(w.document()->currentRobot(), r, "edit");
  return r;
}

} // namespace

class UiTest : public QObject {
  Q_OBJECT
private slots:
  void init() { ms::ui::test::forgetShownRobots(); }

  void initTestCase() {
    QCoreApplication::setOrganizationName("ManipulatorStudioTest");
    QCoreApplication::setApplicationName("manipulator-studio-test");
  }

  void modelsPassTheModelTester() {
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate.json"));
    JointTableModel joints(&doc);
    LinkTableModel links(&doc);
    WaypointTableModel waypoints(&doc);
    QAbstractItemModelTester t1(&joints, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t2(&links, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t3(&waypoints, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(joints.rowCount(), 3);
    QCOMPARE(waypoints.rowCount(), 5);
    // Row changes and robot switches go through the tester too.
    QVERIFY(joints.addRow(1));
    QCOMPARE(joints.rowCount(), 4);
    doc.setCurrentRobot(2);
    QCOMPARE(joints.rowCount(), 6);
    QVERIFY(waypoints.deleteRow(0));
    QCOMPARE(waypoints.rowCount(), 4);
    doc.undoStack()->undo();
    QCOMPARE(waypoints.rowCount(), 5);
    AnalysisModel analysis;
    QAbstractItemModelTester t4(&analysis, QAbstractItemModelTester::FailureReportingMode::QtTest);
    auto r = std::make_shared<AnalysisResult>();
    r->robot = *doc.robot();
    r->task = doc.project().task;
    r->analysis = analyzeTask(r->robot, r->task);
    analysis.setResult(r);
    QCOMPARE(analysis.rowCount(), 5);
    QCOMPARE(analysis.columnCount(), AnalysisModel::FirstIndex + 6 + 8); // 6 joints, 8 criteria
  }

  void theDocksAreMadeFromTheirTableAndTheBottomOnesShareOneTabStack() {
    MainWindow w;
    const char* ids[] = {"dockRobot",       "dockDynamics",   "dockTask",      "dockAnalysis",
                         "dockLog",         "dockOptimisation", "dockComparison", "dockWorkspace",
                         "dockTrajectory",  "dockDrives"};
    QCOMPARE(w.findChildren<QDockWidget*>().size(), static_cast<qsizetype>(std::size(ids)));
    for (const char* id : ids) {
      auto* d = w.findChild<QDockWidget*>(id);
      QVERIFY2(d, id);
      QVERIFY2(d->widget() && d->widget()->objectName() == QString(id) + "Scroll", id);
    }
    // The bottom docks are one tab stack, in the table's order, the Optimisation dock in front.
    QDockWidget* log = w.findChild<QDockWidget*>("dockLog");
    QStringList stack;
    for (QDockWidget* d : w.tabifiedDockWidgets(log))
      stack << d->objectName();
    QCOMPARE(stack, QStringList({"dockOptimisation", "dockComparison", "dockWorkspace",
                                 "dockTrajectory", "dockDrives"}));
    QCOMPARE(w.dockWidgetArea(log), Qt::BottomDockWidgetArea);
    QCOMPARE(w.dockWidgetArea(w.findChild<QDockWidget*>("dockRobot")), Qt::LeftDockWidgetArea);
    QVERIFY(w.tabifiedDockWidgets(w.findChild<QDockWidget*>("dockRobot")).isEmpty());
    // The Task dock holds the path editor the Trajectory dock gave it.
    auto* taskTabs = w.findChild<QTabWidget*>("taskTabs");
    QVERIFY(taskTabs);
    QCOMPARE(taskTabs->count(), 2);
  }

  void drivesFollowTheirJointsWhenJointsAreAddedMovedOrRemoved() {
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate-drives.json"));
    JointTableModel joints(&doc);
    const Robot before = *doc.robot();
    QVERIFY(before.hasDrives());
    const auto motorOf = [&](int j) {
      const Drive* d = doc.robot()->drive(j);
      return d ? d->motor.name + " + " + d->gearbox.name : std::string("none");
    };
    const std::string m0 = motorOf(0), m1 = motorOf(1), m2 = motorOf(2);
    QVERIFY(m1 != m0); // joint 2's drive differs from joint 1's
    QVERIFY(joints.moveRow(0, 1));
    QCOMPARE(motorOf(0), m1);
    QCOMPARE(motorOf(1), m0);
    QVERIFY(validate(*doc.robot()).empty());
    QVERIFY(joints.addRow(1)); // a new joint has no drive
    QCOMPARE(doc.robot()->dof(), 4);
    QCOMPARE(motorOf(1), std::string("none"));
    QCOMPARE(motorOf(2), m0);
    QVERIFY(validate(*doc.robot()).empty());
    QVERIFY(joints.deleteRow(0));
    QCOMPARE(motorOf(0), std::string("none"));
    QCOMPARE(motorOf(1), m0);
    QCOMPARE(motorOf(2), m2);
    QVERIFY(validate(*doc.robot()).empty());
  }

  void editsChangeTheRobotAndUndoRestoresIt() {
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate.json"));
    const Robot before = *doc.robot();
    JointTableModel joints(&doc);
    Units u;
    u.degrees = true;
    u.millimetres = true;
    joints.setUnits(u);
    // a of joint 2 in millimetres: 3 m shows as 3000.
    QCOMPARE(joints.data(joints.index(1, JointTableModel::A), Qt::DisplayRole).toString(),
             QLocale().toString(3000.0, 'g', 8));
    QVERIFY(joints.setData(joints.index(1, JointTableModel::A), "2500", Qt::EditRole));
    QCOMPARE(doc.robot()->joints[1].a, 2.5);
    QVERIFY(joints.setData(joints.index(0, JointTableModel::Alpha), "45", Qt::EditRole));
    QVERIFY(std::abs(doc.robot()->joints[0].alpha - M_PI / 4) < 1e-15);
    QVERIFY(joints.setData(joints.index(2, JointTableModel::Type), "prismatic", Qt::EditRole));
    QCOMPARE(doc.robot()->joints[2].type, JointType::Prismatic);
    QCOMPARE(doc.undoStack()->count(), 3);
    QVERIFY(doc.isModified());
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Make joint q3 prismatic"));
    while (doc.undoStack()->canUndo())
      doc.undoStack()->undo();
    QVERIFY(sameRobot(*doc.robot(), before));
    QVERIFY(!doc.isModified());
    doc.undoStack()->redo();
    QCOMPARE(doc.robot()->joints[1].a, 2.5);
  }

  void problemsNameTheRowAsTheTableCountsIt() {
    QCOMPARE(problemPath("links[1].mass"), QString("link 2, mass"));
    QCOMPARE(problemPath("task.waypoints[0].position"), QString("task, waypoint 1, position"));
    QCOMPARE(problemPath("joints[11].limits[0]"), QString("joint 12, limits[0]"));
    QCOMPARE(problemPath("generations"), QString("generations"));
    // A negative mass typed into row 2 of the links table.
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate.json"));
    LinkTableModel links(&doc);
    QSignalSpy rejected(&links, &EditableTableModel::editRejected);
    QVERIFY(!links.setData(links.index(1, LinkTableModel::Mass), "-1", Qt::EditRole));
    QCOMPARE(rejected.count(), 1);
    const QString why = rejected.at(0).at(0).toString();
    QVERIFY2(why.startsWith("link 2, mass: "), qPrintable(why));
  }

  void theLogScaleKeepsEveryLineOfALongRunInView() {
    // A long run whose best fitness falls to 1e-13 and whose QEP lives near 1e-22: on the
    // logarithmic scale every point shown lies within the axis, as log10 of its value.
    LivePlot plot("convergence", {"best", "qep"}, true, nullptr);
    plot.reset(1500);
    plot.setLog(true);
    for (int g = 0; g < 1500; ++g) {
      plot.add(0, g, std::pow(10.0, -3.0 - 10.0 * g / 1499.0));
      plot.add(1, g, std::pow(10.0, -20.0 - 5.0 * g / 1499.0));
      if (g % 100 == 99) plot.sync(); // as the panel syncs, batch by batch
    }
    plot.add(1, 1500, 0.0); // a zero cannot be drawn on a logarithmic scale: left out
    plot.sync();
    QCOMPARE(plot.linear->labelFormat(), QString("1e%.0f"));
    for (QLineSeries* series : plot.series) {
      const QList<QPointF> points = series->points();
      QCOMPARE(points.size(), 1500 / plot.stride);
      for (const QPointF& p : points)
        QVERIFY2(p.y() >= plot.linear->min() && p.y() <= plot.linear->max(),
                 qPrintable(QString("%1 outside %2..%3").arg(p.y()).arg(plot.linear->min())
                                .arg(plot.linear->max())));
    }
    QVERIFY(std::abs(plot.series[0]->points().front().y() - (-3.0)) < 1e-12);
    QCOMPARE(plot.linear->min(), -25.0);
    QCOMPARE(plot.linear->max(), -3.0);
    // Back on the linear scale the values are the values.
    plot.setLog(false);
    QVERIFY(std::abs(plot.series[0]->points().front().y() - 1e-3) < 1e-15);
    QCOMPARE(plot.series[1]->points().size(), 1500 / plot.stride + 1); // the zero as well
  }

  void saveDialogsAddTheChosenFileType() {
    QCOMPARE(withFilterSuffix("/tmp/cmp2", "Markdown (*.md)"), QString("/tmp/cmp2.md"));
    QCOMPARE(withFilterSuffix("/tmp/cmp2", "LaTeX (*.tex *.latex)"), QString("/tmp/cmp2.tex"));
    QCOMPARE(withFilterSuffix("/tmp/cmp2.csv", "Markdown (*.md)"), QString("/tmp/cmp2.csv"));
    QCOMPARE(withFilterSuffix("/tmp/dir.v2/cmp2", "CSV (*.csv)"), QString("/tmp/dir.v2/cmp2.csv"));
    QCOMPARE(withFilterSuffix("/tmp/cmp2", "All files (*)"), QString("/tmp/cmp2"));
    QCOMPARE(withFilterSuffix("", "CSV (*.csv)"), QString());
  }

  void driveLimitsAreEditedInDisplayUnitsAndEmptyMeansNotKnown() {
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate.json"));
    JointTableModel joints(&doc);
    Units u;
    u.degrees = true;
    joints.setUnits(u);
    QVERIFY(joints.headerData(JointTableModel::MaxSpeed, Qt::Horizontal, Qt::DisplayRole)
                .toString()
                .contains("deg/s | m/s"));
    QVERIFY(joints.headerData(JointTableModel::MaxEffort, Qt::Horizontal, Qt::DisplayRole)
                .toString()
                .contains("N m | N"));
    const QModelIndex speed = joints.index(0, JointTableModel::MaxSpeed);
    QCOMPARE(joints.data(speed, Qt::DisplayRole).toString(), QString()); // not known
    QVERIFY(joints.setData(speed, "180", Qt::EditRole));                   // deg/s
    QVERIFY(std::abs(doc.robot()->joints[0].velocityLimit - M_PI) < 1e-15);
    QVERIFY(joints.setData(joints.index(0, JointTableModel::MaxEffort), "150", Qt::EditRole));
    QCOMPARE(doc.robot()->joints[0].effortLimit, 150.0);
    // Zero is no limit a drive can have; an empty cell makes it unknown again.
    QSignalSpy rejected(&joints, &EditableTableModel::editRejected);
    QVERIFY(!joints.setData(speed, "0", Qt::EditRole));
    QCOMPARE(rejected.count(), 1);
    QVERIFY(joints.setData(speed, "", Qt::EditRole));
    QVERIFY(std::isinf(doc.robot()->joints[0].velocityLimit));
  }

  void invalidInputIsRefusedWithAReason() {
    ProjectDocument doc;
    doc.load(resource("examples/thesis-plate.json"));
    JointTableModel joints(&doc);
    LinkTableModel links(&doc);
    WaypointTableModel waypoints(&doc);
    QSignalSpy jointSpy(&joints, &EditableTableModel::editRejected);
    QSignalSpy linkSpy(&links, &EditableTableModel::editRejected);
    QSignalSpy wpSpy(&waypoints, &EditableTableModel::editRejected);
    const Robot before = *doc.robot();
    QVERIFY(!joints.setData(joints.index(0, JointTableModel::A), "abc", Qt::EditRole));
    QVERIFY(jointSpy.last().at(0).toString().contains("not a number"));
    QVERIFY(!joints.setData(joints.index(0, JointTableModel::Sign), "2", Qt::EditRole));
    QVERIFY(!links.setData(links.index(1, LinkTableModel::Mass), "-1", Qt::EditRole));
    QVERIFY(linkSpy.last().at(0).toString().contains("negative"));
    QVERIFY(!links.setData(links.index(1, LinkTableModel::Iyy), "5", Qt::EditRole));
    QVERIFY(linkSpy.last().at(0).toString().contains("triangle inequality"));
    QVERIFY(
        !waypoints.setData(waypoints.index(0, WaypointTableModel::Tolerance), "0", Qt::EditRole));
    QVERIFY(wpSpy.last().at(0).toString().contains("positive"));
    QVERIFY(
        !waypoints.setData(waypoints.index(0, WaypointTableModel::Constrain), "x,w", Qt::EditRole));
    // The variable column of a revolute joint is not editable.
    QVERIFY(!(joints.flags(joints.index(0, JointTableModel::Theta)) & Qt::ItemIsEditable));
    QVERIFY(sameRobot(*doc.robot(), before));
    QCOMPARE(doc.undoStack()->count(), 0);
  }

  void openEditSaveReopen() {
    QTemporaryDir dir;
    const QString path = dir.filePath("project.json");
    QVERIFY(QFile::copy(resource("examples/thesis-plate.json"), path));
    ProjectDocument doc;
    doc.load(path);
    WaypointTableModel waypoints(&doc);
    QVERIFY(waypoints.setData(waypoints.index(2, WaypointTableModel::Z), "-0.5", Qt::EditRole));
    doc.save(path);
    QVERIFY(!doc.isModified());
    ProjectDocument again;
    again.load(path);
    QCOMPARE(QString::fromStdString(serializeProject(again.project())),
             QString::fromStdString(serializeProject(doc.project())));
    QCOMPARE(again.project().task.waypoints[2].position.z(), -0.5);

    // A failed save (the target is a non-empty directory) leaves the old file intact.
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray saved = f.readAll();
    f.close();
    QDir(dir.path()).mkpath("blocked.json/keep");
    bool threw = false;
    try {
      doc.save(dir.filePath("blocked.json"));
    } catch (const ProjectError&) {
      threw = true;
    }
    QVERIFY(threw);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), saved);
  }

  void crashRecoveryBringsBackTheWorkTiedToItsFile() {
    const QString file = plateCopyIn("ms-recovery");
    const QString dir = QFileInfo(file).absolutePath();
    QVERIFY(QFile::exists(file));
    for (const QString& f : MainWindow::orphanedAutosaves())
      QFile::remove(f);
    // The autosave of an instance that crashed (its pid runs no more), with unsaved changes.
    Project changed = loadProject(file.toStdString());
    changed.robots[0].joints[0].a = 0.75;
    const QByteArray of = QJsonDocument(QJsonArray{file}).toJson(QJsonDocument::Compact);
    changed.extra["autosave_of"] = of.mid(1, of.size() - 2).toStdString();
    const QString appData = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(appData);
    const pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ::waitpid(dead, nullptr, 0);
    const QString orphan = appData + QStringLiteral("/autosave-%1.json").arg(dead);
    saveProject(changed, orphan.toStdString());
    // A running instance's autosave (here: the parent's pid) is not an orphan.
    const QString running = appData + QStringLiteral("/autosave-%1.json").arg(::getppid());
    saveProject(changed, running.toStdString());
    QCOMPARE(MainWindow::orphanedAutosaves(), QStringList{orphan});

    MainWindow w;
    answerNextMessageBox(QMessageBox::Yes);
    QVERIFY(w.offerRecovery());
    QCOMPARE(w.document()->filePath(), file);             // tied to its file again
    QVERIFY(w.document()->isModified());                  // and not saved
    QCOMPARE(w.document()->project().robots[0].joints[0].a, 0.75);
    QVERIFY(!QFile::exists(orphan));
    QVERIFY(QFile::exists(running));                      // another instance's: kept
    w.autosave();                                         // autosaving goes on, in its own file
    QVERIFY(QFile::exists(MainWindow::autosavePath()));
    QVERIFY(w.saveTo(w.document()->filePath()));          // saves back to the project's file
    QCOMPARE(loadProject(file.toStdString()).robots[0].joints[0].a, 0.75);
    QVERIFY(!QFile::exists(MainWindow::autosavePath()));
    QFile::remove(running);
    QDir(dir).removeRecursively();
  }

  void savingOverAFileChangedOnDiskAsks() {
    const QString file = plateCopyIn("ms-changed");
    const QString dir = QFileInfo(file).absolutePath();
    QVERIFY(QFile::exists(file));
    MainWindow w;
    QVERIFY(w.openFile(file));
    const Robot r = editFirstJoint(w);
    // Another program writes the file meanwhile.
    Project other = loadProject(file.toStdString());
    other.robots[0].name = "changed-elsewhere";
    saveProject(other, file.toStdString());
    answerNextMessageBox(QMessageBox::Cancel);
    QVERIFY(!w.saveTo(file)); // asked, and the user kept the other program's work
    QCOMPARE(loadProject(file.toStdString()).robots[0].name, std::string("changed-elsewhere"));
    answerNextMessageBox(QMessageBox::Save);
    QVERIFY(w.saveTo(file)); // asked again, and overwritten on purpose
    QCOMPARE(loadProject(file.toStdString()).robots[0].joints[0].a, r.joints[0].a);
    QVERIFY(w.saveTo(file)); // unchanged on disk since: no question
    QDir(dir).removeRecursively();
  }

  void openRecentListsEachFileOnce() {
    QSettings().remove("recentFiles");
    const QString file = plateCopyIn("ms-recent");
    const QString dir = QFileInfo(file).absolutePath();
    QVERIFY(QFile::exists(file));
    QVERIFY(QFile::link(file, dir + "/link.json"));
    MainWindow w;
    for (const QString& name : {file, dir + "/sub/../plate.json", dir + "/link.json", file})
      QVERIFY(w.openFile(name));
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    QCOMPARE(recent.size(), 1);
    QCOMPARE(recent.front(), QFileInfo(file).canonicalFilePath());
    QDir(dir).removeRecursively();
  }

  void theAutosaveNamesItsProjectEvenWithQuotesInThePath() {
    const QString file = plateCopyIn("ms-autosave \"quoted\" \\dir");
    const QString dir = QFileInfo(file).absolutePath();
    QVERIFY(QFile::exists(file));
    MainWindow w;
    QVERIFY(w.openFile(file));
    const Robot r = editFirstJoint(w);
    QFile::remove(MainWindow::autosavePath());
    w.autosave();
    QVERIFY(QFile::exists(MainWindow::autosavePath()));
    const Project saved = loadProject(MainWindow::autosavePath().toStdString());
    QCOMPARE(QString::fromStdString(saved.extra.at("autosave_of")),
             QString::fromUtf8(QJsonDocument(QJsonArray{QFileInfo(file).absoluteFilePath()})
                                   .toJson(QJsonDocument::Compact)
                                   .mid(1)
                                   .chopped(1)));
    QCOMPARE(saved.robots.front().joints[0].a, r.joints[0].a);
    QFile::remove(MainWindow::autosavePath());
    w.document()->undoStack()->setClean();
    QDir(dir).removeRecursively();
  }

  void analysisRunsInTheBackgroundAndDropsStaleResults() {
    const Project p = loadProject((resource("examples/thesis-plate.json")).toStdString());
    AnalysisRunner runner;
    QSignalSpy spy(&runner, &AnalysisRunner::finished);
    Robot edited = p.robots[0];
    edited.joints[1].a = 0.1; // reach 3.1 m: waypoints 1 and 5 (3.32 m away) are out of reach
    // The plate's waypoints 4000 times over (closed-form IK solves each in microseconds: the
    // last request must outlast the check that the work is still going on).
    Task many;
    for (int k = 0; k < 4000; ++k)
      for (Waypoint w : p.task.waypoints) {
        w.position.z() += 1e-6 * k;
        many.waypoints.push_back(w);
      }
    runner.request(p.robots[0], p.task);
    runner.request(p.robots[1], p.task);
    runner.request(edited, many);
    QVERIFY(runner.busy()); // request() returned at once; the work is on another thread
    QVERIFY(spy.wait(20000));
    QTest::qWait(200);
    QCOMPARE(spy.count(), 1); // only the latest request is reported
    const auto result = spy.first().at(0).value<std::shared_ptr<const AnalysisResult>>();
    QCOMPARE(result->generation, runner.latest());
    QCOMPARE(result->robot.joints[1].a, 0.1);
    QCOMPARE(result->analysis.waypoints.size(), many.waypoints.size());
    QVERIFY(result->analysis.reachedCount < static_cast<int>(many.waypoints.size()));
  }

  void mainWindowShowsTheRobotAndItsAnalysis() {
    MainWindow w;
    w.resize(1280, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy shown(&w, &MainWindow::analysisShown);
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    QTRY_COMPARE_WITH_TIMEOUT(w.analysisModel()->rowCount(), 5, 20000);
    QCOMPARE(w.analysisModel()
                 ->data(w.analysisModel()->index(0, AnalysisModel::Status), Qt::DisplayRole)
                 .toString(),
             AnalysisModel::statusText(IkStatus::Converged));
    // The 3D view is not a blank frame: many distinct colours.
    const QImage img = w.view()->renderImage();
    QVERIFY(!img.isNull());
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 4)
      for (int x = 0; x < img.width(); x += 4)
        colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
    // An edit re-runs the analysis.
    shown.clear();
    QVERIFY(
        w.jointModel()->setData(w.jointModel()->index(1, JointTableModel::A), "2.5", Qt::EditRole));
    QVERIFY(shown.wait(20000));
    QCOMPARE(w.analysisModel()->result()->robot.joints[1].a, 2.5);
    w.document()->undoStack()->setClean(); // no unsaved-changes prompt on close
    w.close();
  }

  void switchingRobotsFramesTheNewOneAndKeepsTheDesignOverItsTemplate() {
    // The plate project with a copy of its first robot five times as large, and the same
    // number of joints (a new number of joints always refitted the view).
    Project p = loadProject(resource("examples/thesis-plate.json").toStdString());
    Robot big = p.robots.front();
    big.name = "angular-3dof-large";
    for (Joint& j : big.joints)
      j.a *= 5, j.d *= 5;
    for (Link& l : big.links)
      l.com *= 5;
    p.robots.insert(p.robots.begin() + 1, big);
    QTemporaryDir dir;
    const QString file = dir.filePath("two-sizes.json");
    saveProject(p, file.toStdString());
    {
      MainWindow w;
      w.resize(1280, 860);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QSignalSpy shown(&w, &MainWindow::analysisShown);
      QVERIFY(w.openFile(file));
      QVERIFY(shown.wait(20000));
      // Framed: inside the view, centred, and filling it on one axis (up to the fit's margin).
      const auto inside = [&w] {
        const QRectF r = w.view()->sceneBoundsInView();
        return !r.isEmpty() && r.left() >= -1.0 && r.right() <= 1.0 && r.top() >= -1.0 &&
               r.bottom() <= 1.0 && std::abs(r.center().x()) < 0.1 &&
               std::abs(r.center().y()) < 0.1 && std::max(r.width(), r.height()) > 1.6;
      };
      QVERIFY(inside());
      // A design of the first robot is drawn over it...
      Robot design = p.robots.front();
      design.joints[1].a *= 1.1;
      emit w.designPanel()->designToShow(design);
      QTRY_VERIFY_WITH_TIMEOUT(w.view()->hasGhostRobot(), 10000);
      // ...and not over the large robot, which is framed whole once it is shown.
      shown.clear();
      w.document()->setCurrentRobot(1);
      QVERIFY(shown.wait(20000));
      QTRY_VERIFY_WITH_TIMEOUT(!w.view()->hasGhostRobot(), 5000);
      QVERIFY2(inside(), qPrintable(QString("%1 %2 %3 %4")
                                        .arg(w.view()->sceneBoundsInView().left())
                                        .arg(w.view()->sceneBoundsInView().right())
                                        .arg(w.view()->sceneBoundsInView().top())
                                        .arg(w.view()->sceneBoundsInView().bottom())));
      shown.clear();
      w.document()->setCurrentRobot(0);
      QVERIFY(shown.wait(20000));
      QTRY_VERIFY_WITH_TIMEOUT(w.view()->hasGhostRobot(), 10000);
      w.document()->setCurrentRobot(1);
      w.close();
    }
    // Reopened, the project shows the robot it showed last.
    MainWindow again;
    QVERIFY(again.openFile(file));
    QCOMPARE(again.document()->currentRobot(), 1);
    again.close();
  }

  void closedFormIkCanBeTurnedOff() {
    MainWindow w;
    QSignalSpy shown(&w, &MainWindow::analysisShown);
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    QVERIFY(shown.wait(20000));
    auto* action = w.findChild<QAction*>("actionClosedFormIk");
    QVERIFY(action && action->isChecked());
    QCOMPARE(w.analysisModel()->result()->analysis.closedFormCount, 5); // the 3-DOF arm
    shown.clear();
    action->setChecked(false);
    QVERIFY(shown.wait(20000));
    QCOMPARE(w.analysisModel()->result()->analysis.closedFormCount, 0);
    QCOMPARE(w.analysisModel()->result()->analysis.reachedCount, 5);
    action->setChecked(true); // the setting is kept: leave it as it was
    QVERIFY(QSettings().value("analysis/closedFormIk").toBool());
    w.close();
  }

  void noQt5LibraryIsLoaded() {
    QFile maps("/proc/self/maps");
    QVERIFY(maps.open(QIODevice::ReadOnly));
    const QByteArray text = maps.readAll();
    QVERIFY(text.contains("libQt6Core"));
    QVERIFY2(!text.contains("libQt5"), "a Qt 5 library is mapped into the process");
  }

  void spanishTranslationShowsSpanishMenus() {
    QTranslator tr;
    QVERIFY(tr.load(QLocale(QLocale::Spanish), "manipulator-studio", "_", ":/i18n"));
    QCoreApplication::installTranslator(&tr);
    {
      MainWindow w;
      QStringList titles;
      for (QAction* a : w.menuBar()->actions())
        titles << a->text();
      QVERIFY2(titles.contains("&Archivo"), qPrintable(titles.join(", ")));
      QVERIFY2(titles.contains("&Editar"), qPrintable(titles.join(", ")));
      QVERIFY2(titles.contains("&Ver"), qPrintable(titles.join(", ")));
      // Core's validation problems reach the user in Spanish too.
      QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
      QSignalSpy refused(w.linkModel(), &EditableTableModel::editRejected);
      QVERIFY(!w.linkModel()->setData(w.linkModel()->index(1, LinkTableModel::Mass), "-1",
                                      Qt::EditRole));
      QVERIFY2(refused.last().at(0).toString().contains("es negativa"),
               qPrintable(refused.last().at(0).toString()));
    }
    // Every criterion of the table has its Spanish long name (a new entry without one fails).
    for (const Criterion& c : criteria()) {
      const QString shown = AnalysisModel::indexText(c.id);
      QVERIFY2(!shown.isEmpty() && shown != QString::fromLatin1(c.longName.data(),
                                                                 static_cast<int>(c.longName.size())),
               qPrintable(QStringLiteral("%1 is not translated").arg(shown)));
    }
    QCoreApplication::removeTranslator(&tr);
  }
};

int main(int argc, char** argv) {
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  // Settings, autosaves and recent files go to a test folder, never the user's own.
  QStandardPaths::setTestModeEnabled(true);
  qRegisterMetaType<std::shared_ptr<const ms::ui::AnalysisResult>>();
  UiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_ui.moc"
