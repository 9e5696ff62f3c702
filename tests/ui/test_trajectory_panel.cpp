// The Trajectory dock (Qt Test, under Xvfb): the plan of the bundled welding path is the core's,
// the segments are edited undoably and bad values refused, a joint's velocity limit shows as
// marked samples and events, and Add / Remove Path are undoable.

#include "ui/analysis/comparison_view.hpp"
#include "ui/window/main_window.hpp"
#include "ui/common/project_document.hpp"
#include "ui/view3d/robot_view.hpp"
#include "ui/trajectory/trajectory_panel.hpp"

#include "io/project_file.hpp"
#include "ui_test_support.hpp"

#include <QComboBox>
#include <QFile>
#include <QTemporaryDir>
#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTabWidget>
#include <QTest>
#include <QTranslator>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::child;
using ms::ui::test::resource;
using ms::ui::test::waitForPlan;

class TrajectoryPanelTest : public QObject {
  Q_OBJECT
private slots:
  void theWeldingPathIsPlannedAsTheCorePlansIt() {
    MainWindow w;
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.restoreDefaultLayout();
    TrajectoryPanel* panel = w.trajectoryPanel();
    QSignalSpy planned(panel, &TrajectoryPanel::planned);
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    QVERIFY(waitForPlan(panel, planned));
    const TrajectoryResult* r = panel->result();
    const Project p = loadProject(resource("examples/thesis-plate-path.json").toStdString());
    const TrajectoryResult core = planTrajectory(*w.document()->robot(), p.task);
    QCOMPARE(r->samples.size(), core.samples.size());
    QCOMPARE(r->duration, core.duration);
    QCOMPARE(r->joints[1].peakEffort, core.joints[1].peakEffort);
    QVERIFY(r->feasible());
    QVERIFY(w.view()->hasSweptPath());
    QVERIFY2(child<QLabel>(panel, "trajectorySummary")->text().contains("Feasible"),
             qPrintable(child<QLabel>(panel, "trajectorySummary")->text()));
    // The torque plot: one curve per joint, the (empty) markers beyond the limits, the cursor;
    // no limit lines (the plate's robots give no effort limits).
    panel->setPlot(2);
    QCOMPARE(panel->plottedSeries(), w.document()->robot()->dof() + 2);
    QCOMPARE(panel->violationMarkers(), 0);
    // The time slider poses the arm at that sample.
    auto* slider = child<QSlider>(panel, "trajectoryTime");
    QCOMPARE(slider->maximum(), static_cast<int>(r->samples.size()) - 1);
    slider->setValue(slider->maximum() / 2);
    QCOMPARE(panel->shownSample(), slider->maximum() / 2);
    QVERIFY(child<QLabel>(panel, "trajectoryTimeLabel")->text().startsWith("t = "));
    if (const QString shots = qEnvironmentVariable("MS_UI_SCREENSHOTS"); !shots.isEmpty()) {
      w.findChild<QDockWidget*>("dockTrajectory")->raise();
      w.findChild<QTabWidget*>("taskTabs")->setCurrentIndex(1);
      QTest::qWait(300);
      QVERIFY(w.saveWindowScreenshot(shots + "/trajectory-dock.png"));
    }
    w.document()->undoStack()->setClean();
    w.close();
  }

  void segmentEditsAreUndoableAndBadValuesRefused() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    TrajectoryPanel* panel = w.trajectoryPanel();
    QSignalSpy planned(panel, &TrajectoryPanel::planned);
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    QVERIFY(waitForPlan(panel, planned));
    const double before = panel->result()->duration;
    auto* table = child<QTableWidget>(&w, "trajectorySegments");
    QCOMPARE(table->rowCount(), 4);
    QVERIFY(w.findChild<QDockWidget*>("dockTask")->isAncestorOf(table)); // the path is the task's
    ProjectDocument* doc = w.document();
    table->item(0, 1)->setText("0.2"); // twice the speed on the first segment
    QCOMPARE(doc->project().task.path->segments[0].law.speed, 0.2);
    QVERIFY(waitForPlan(panel, planned));
    QVERIFY(panel->result()->duration < before);
    QSignalSpy messages(panel, &TrajectoryPanel::message);
    table->item(1, 2)->setText("-3"); // a negative acceleration
    QVERIFY(!messages.isEmpty());
    QVERIFY2(messages.last().at(0).toString().contains("positive"),
             qPrintable(messages.last().at(0).toString()));
    QCOMPARE(doc->project().task.path->segments[1].law.acceleration, 0.5);
    QCOMPARE(table->item(1, 2)->text(), QLocale().toString(0.5, 'g', 6)); // shown as it is
    table->item(1, 2)->setText("fast");
    QVERIFY(messages.last().at(0).toString().contains("must be a number"));
    doc->undoStack()->undo();
    QCOMPARE(doc->project().task.path->segments[0].law.speed, 0.1);
    QCOMPARE(table->item(0, 1)->text(), QLocale().toString(0.1, 'g', 6));
    // A blend at the first corner: no stop there, a shorter path; none on the last segment.
    QVERIFY(waitForPlan(panel, planned)); // the plan after the undo
    const double unblended = panel->result()->duration;
    table->item(0, 5)->setText("0.05");
    QCOMPARE(doc->project().task.path->segments[0].blend, 0.05);
    QVERIFY(waitForPlan(panel, planned));
    QVERIFY(panel->result()->duration < unblended);
    table->item(3, 5)->setText("0.05");
    QVERIFY2(messages.last().at(0).toString().contains("a blend joins a LIN segment"),
             qPrintable(messages.last().at(0).toString()));
    QCOMPARE(doc->project().task.path->segments[3].blend, 0.0);
    doc->undoStack()->undo(); // the first corner's blend
    QCOMPARE(doc->project().task.path->segments[0].blend, 0.0);
    // A segment made CIRC gets a via point off its chord, and plans.
    {
      // Through the Kind column's editor, as a double-click opens it.
      QTableWidgetItem* kind = table->item(3, 0);
      QCOMPARE(kind->text(), QStringLiteral("LIN"));
      table->setCurrentItem(kind);
      table->editItem(kind);
      auto* box = table->viewport()->findChild<QComboBox*>();
      QVERIFY(box);
      QCOMPARE(box->currentIndex(), 1);
      box->setCurrentIndex(2);
      emit box->activated(2); // the user's choice commits it
    }
    QCOMPARE(doc->project().task.path->segments[3].kind, SegmentKind::Circ);
    QVERIFY(waitForPlan(panel, planned));
    QCOMPARE(panel->result()->profiles.size(), std::size_t(4));
    doc->undoStack()->setClean();
    w.close();
  }

  void aVelocityLimitShowsAsMarkedSamplesAndEvents() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    TrajectoryPanel* panel = w.trajectoryPanel();
    QSignalSpy planned(panel, &TrajectoryPanel::planned);
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    QVERIFY(waitForPlan(panel, planned));
    const double peak = panel->result()->joints[0].peakSpeed;
    ProjectDocument* doc = w.document();
    Robot r = *doc->robot();
    r.joints[0].velocityLimit = 0.5 * peak;
    doc->editRobot(doc->currentRobot(), r, "limit");
    QVERIFY(waitForPlan(panel, planned));
    QVERIFY(!panel->result()->feasible());
    panel->setPlot(1);
    QVERIFY(panel->violationMarkers() > 0);
    auto* events = child<QListWidget>(panel, "trajectoryEvents");
    QVERIFY(events->count() > 0);
    QVERIFY2(events->item(0)->text().contains("velocity limit"), qPrintable(events->item(0)->text()));
    events->setCurrentRow(0); // moves the slider to the event
    QCOMPARE(panel->result()->samples[static_cast<std::size_t>(panel->shownSample())].time >=
                 panel->result()->events[0].time - 1e-9,
             true);
    doc->undoStack()->setClean();
    w.close();
  }

  void theComparisonGetsThePathRows() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    ComparisonView* view = w.comparisonView();
    QSignalSpy updated(view, &ComparisonView::updated);
    view->refresh();
    QTRY_VERIFY_WITH_TIMEOUT(!view->busy() && view->model()->rowCount() > 0, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(view->model()->pathComparison() != nullptr, 60000);
    ComparisonModel* m = view->model();
    const int waypointRows = 5 * 8 + 8; // 5 waypoints and the means, 8 criteria each
    QCOMPARE(m->rowCount(), waypointRows + 10); // feasible, duration, 8 criteria's means
    QCOMPARE(m->data(m->index(waypointRows, ComparisonModel::WaypointColumn), Qt::DisplayRole).toString(),
             QStringLiteral("path"));
    QCOMPARE(m->data(m->index(waypointRows, ComparisonModel::FirstRobot), Qt::DisplayRole).toString(),
             QStringLiteral("yes"));
    // The CN mean row: the core's own plan and comparison mark the same robot.
    const Project p = loadProject(resource("examples/thesis-plate-path.json").toStdString());
    std::vector<TrajectoryResult> plans;
    for (const Robot& r : p.robots)
      plans.push_back(planTrajectory(r, p.task));
    const PathComparison c = comparePaths({&plans[0], &plans[1], &plans[2]});
    for (int r = 0; r < 3; ++r)
      QCOMPARE(m->isBest(waypointRows + 2, ComparisonModel::FirstRobot + r),
               static_cast<bool>(c.bestMean[0][static_cast<std::size_t>(r)]));
    QVERIFY(m->isBest(waypointRows + 2, ComparisonModel::FirstRobot)); // angular-3dof: CN 1.78
    QTemporaryDir dir;
    const QString md = dir.filePath("cmp.md");
    QVERIFY(view->exportTable(md));
    QFile f(md);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(f.readAll()).contains("| path | feasible |"));
    w.document()->undoStack()->setClean();
    w.close();
  }

  void eventsAreListedInTheInterfacesLanguage() {
    PathEvent e;
    e.kind = PathEvent::Kind::VelocityLimit;
    e.joint = 1;
    e.value = 2.5;
    e.limit = 2.0;
    QVERIFY(TrajectoryPanel::eventText(e).contains("joint 2 moves faster than its velocity limit"));
    QTranslator tr;
    QVERIFY(tr.load(QStringLiteral(":/i18n/manipulator-studio_es.qm")));
    QCoreApplication::installTranslator(&tr);
    const QString es = TrajectoryPanel::eventText(e);
    QCoreApplication::removeTranslator(&tr);
    QVERIFY2(es.contains(QStringLiteral("límite de velocidad")), qPrintable(es));
  }

  void addAndRemovePathAreUndoable() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    TrajectoryPanel* panel = w.trajectoryPanel();
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    ProjectDocument* doc = w.document();
    QVERIFY(!doc->project().task.path);
    auto* add = child<QPushButton>(&w, "trajectoryAddPath");
    auto* remove = child<QPushButton>(&w, "trajectoryRemovePath");
    QVERIFY(add->isEnabled());
    QVERIFY(!remove->isEnabled());
    QSignalSpy planned(panel, &TrajectoryPanel::planned);
    add->click();
    QVERIFY(doc->project().task.path);
    QCOMPARE(doc->project().task.path->segments.size(), std::size_t(4));
    QVERIFY(waitForPlan(panel, planned));
    QVERIFY(remove->isEnabled());
    remove->click();
    QVERIFY(!doc->project().task.path);
    doc->undoStack()->undo();
    QVERIFY(doc->project().task.path);
    doc->undoStack()->undo();
    QVERIFY(!doc->project().task.path);
    doc->undoStack()->setClean();
    w.close();
  }
};

int main(int argc, char** argv) {
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  TrajectoryPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_trajectory_panel.moc"
