// The desktop application's URDF import and export and its symbolic model dialog, under Xvfb:
// an exported robot comes back with the same forward kinematics, a bad file is refused with a
// message and nothing changes, and the symbolic model is generated in the background (the UI
// stays responsive), shown, exported and cancellable.

#include "ui/analysis/analysis_model.hpp"
#include "ui/design/campaign_dialog.hpp"
#include "ui/analysis/comparison_view.hpp"
#include "ui/window/main_window.hpp"
#ifdef MS_HAVE_URDF
#include "ui/robot/urdf_import_dialog.hpp"
#endif
#include "ui/common/project_document.hpp"
#include "ui/view3d/robot_view.hpp"
#include "ui/robot/symbolic_dialog.hpp"
#include "ui_test_support.hpp"

#include "campaign/campaign_merge.hpp"
#include "kinematics/forward_kinematics.hpp"

#include <QStandardPaths>
#include <QApplication>

#include <cmath>
#include <QElapsedTimer>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QHeaderView>
#include <QTableView>
#include <QTableWidget>
#include <filesystem>
#include <QTimer>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::answerNextMessageBox;
using ms::ui::test::onNextDialog;
using ms::ui::test::resource;

class ToolsTest : public QObject {
  Q_OBJECT
private slots:
  void init() { ms::ui::test::forgetShownRobots(); }

  void initTestCase() {
    QCoreApplication::setOrganizationName("ManipulatorStudioTest");
    QCoreApplication::setApplicationName("manipulator-studio-tools-test");
  }

  void urdfExportThenImportKeepsTheKinematics() {
#ifndef MS_HAVE_URDF
    QSKIP("built without URDF support");
#else
    MainWindow w;
    QVERIFY(w.openFile(resource("robots/puma560.json")));
    QTemporaryDir dir;
    const QString file = dir.filePath("puma.urdf");
    QVERIFY(w.exportUrdf(file));
    QVERIFY(QFile::exists(file));
    const std::size_t before = w.document()->project().robots.size();
    // The dialog proposes the exported chain; cancelled, nothing is added.
    onNextDialog<UrdfImportDialog>([](UrdfImportDialog* d) { d->reject(); });
    QVERIFY(!w.importUrdf(file));
    QCOMPARE(w.document()->project().robots.size(), before);
    QString preview;
    onNextDialog<UrdfImportDialog>([&preview](UrdfImportDialog* d) {
      preview = d->previewText();
      d->accept();
    });
    QVERIFY(w.importUrdf(file));
    QVERIFY2(preview.contains("(RRRRRR) from 'base_link' to 'tool'"), qPrintable(preview));
    const auto& robots = w.document()->project().robots;
    QCOMPARE(robots.size(), before + 1);
    QVERIFY(robots.back().name != robots.front().name); // made unique
    const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.1, -0.4, 0.7, 0.2, -0.3, 0.5).finished();
    const Eigen::Isometry3d a = toolPose(robots.front(), q), b = toolPose(robots.back(), q);
    QVERIFY((a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    w.document()->undoStack()->undo(); // the import is one undo step
    QCOMPARE(w.document()->project().robots.size(), before);

    // A file that is not URDF: a message that says why, and the project is unchanged.
    const QString bad = dir.filePath("bad.urdf");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("<robot name='x'><link name='a'/><joint name='j' type='floating'>"
            "<parent link='a'/><child link='b'/></joint><link name='b'/></robot>");
    f.close();
    bool okEnabled = true;
    onNextDialog<UrdfImportDialog>([&](UrdfImportDialog* d) {
      preview = d->previewText();
      okEnabled = d->result().has_value();
      d->accept(); // what Import would do, were it enabled: nothing is imported
    });
    QVERIFY(!w.importUrdf(bad));
    QVERIFY2(preview.contains("floating"), qPrintable(preview));
    QVERIFY(!okEnabled);
    // Text that is not URDF at all: a message that says why.
    QFile g(bad);
    QVERIFY(g.open(QIODevice::WriteOnly | QIODevice::Truncate));
    g.write("<robot name='x'><link name='a'>");
    g.close();
    QString message;
    answerNextMessageBox(QMessageBox::Ok, &message);
    QVERIFY(!w.importUrdf(bad));
    QVERIFY2(message.contains("malformed XML"), qPrintable(message));
    QCOMPARE(w.document()->project().robots.size(), before);
    w.document()->undoStack()->setClean();
#endif
  }

  void theImportDialogProposesAChainAndPreviewsEachChoice() {
#ifndef MS_HAVE_URDF
    QSKIP("built without URDF support");
#else
    QFile f(QString(MS_SOURCE_DIR) + "/tests/urdf/real/panda.urdf");
    QVERIFY(f.open(QIODevice::ReadOnly));
    UrdfImportDialog d(f.readAll().toStdString(), "panda.urdf");
    QCOMPARE(QString::fromStdString(d.options().root), QString("panda_link0"));
    QCOMPARE(QString::fromStdString(d.options().tip), QString("panda_hand_tcp"));
    QVERIFY(d.result().has_value());
    QVERIFY2(d.previewText().contains("(RRRRRRR) from 'panda_link0'"), qPrintable(d.previewText()));
    QVERIFY(d.previewText().contains("left out the moving side branch"));
    // A finger as the tip: its mimic joint cannot be an arm joint; Import is disabled.
    d.setTip("panda_rightfinger");
    QVERIFY(!d.result().has_value());
    QVERIFY2(d.previewText().contains("mimics joint 'panda_finger_joint1'"), qPrintable(d.previewText()));
    // The other finger makes an 8-joint arm; carrying the branches adds the fingers' mass.
    d.setTip("panda_hand");
    QVERIFY(d.result().has_value());
    const double plain = d.result()->robot.links.back().mass;
    d.setCarryBranches(true);
    QVERIFY(std::abs(d.result()->robot.links.back().mass - plain - 0.03) < 1e-12);
    // Held 4 cm open, the fingers (slid apart) change the last body's inertia.
    const Eigen::Matrix3d closed = d.result()->robot.links.back().inertia;
    d.setBranchPosition("panda_finger_joint1", 0.04);
    d.setBranchPosition("panda_finger_joint2", 0.04);
    QVERIFY(d.result().has_value());
    QVERIFY((d.result()->robot.links.back().inertia - closed).norm() > 1e-6);
    d.setBranchPosition("panda_finger_joint1", std::nan(""));
    QVERIFY(!d.result().has_value());
    QVERIFY2(d.previewText().contains("panda_finger_joint1"), qPrintable(d.previewText()));
    d.setBranchPosition("panda_finger_joint1", 0.0);
    d.setBranchPosition("panda_finger_joint2", 0.0);
    // A tip above the root.
    d.setRoot("panda_link3");
    d.setTip("panda_link1");
    QVERIFY(!d.result().has_value());
    QVERIFY(d.previewText().contains("is not below link 'panda_link3'"));
    // The window at its size: look at it (the proposed chain in bold).
    d.setRoot("panda_link0");
    d.setTip("panda_hand_tcp");
    d.setCarryBranches(false);
    QVERIFY(d.result().has_value());
    d.resize(700, 640);
    d.show();
    QTest::qWait(100);
    d.grab().save(QDir::temp().filePath("ms-urdf-import-dialog.png"));
#endif
  }

  void theWindowFitsA1280x720Screen() {
    // No dock sets the window's minimum size: each scrolls when the window is small.
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.minimumSizeHint().width() <= 1280 && w.minimumSizeHint().height() <= 720,
             qPrintable(QString("minimum %1x%2").arg(w.minimumSizeHint().width())
                            .arg(w.minimumSizeHint().height())));
    w.resize(1280, 720);
    QTest::qWait(300);
    QCOMPARE(w.size(), QSize(1280, 720));
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
      if (d->isVisible() && !d->visibleRegion().isEmpty())
        QVERIFY2(d->width() > 0 && d->height() > 0, qPrintable(d->windowTitle()));
    // The pose slider says which waypoint it shows.
    auto* number = w.findChild<QLabel*>("waypointNumber");
    QVERIFY(number);
    QTRY_COMPARE_WITH_TIMEOUT(number->text(), QString("1 of 5"), 10000);
    w.grab().save(QDir::temp().filePath("ms-window-1280x720.png"));
    w.document()->undoStack()->setClean();
  }

  void theDefaultLayoutShowsFiveRowsOfEachTableAt1920x1080() {
    // The first layout (and View > Restore Default Layout) at the two sizes of the README's
    // screenshots: at 1920x1080 each table of the robot and the task shows five rows or more.
    for (const QSize size : {QSize(1920, 1080), QSize(1366, 768)}) {
      MainWindow w;
      QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
      w.resize(size);
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.restoreDefaultLayout();
      QTest::qWait(300);
      QCOMPARE(w.size(), size);
      for (const char* name : {"dockRobot", "dockDynamics", "dockTask", "dockAnalysis"}) {
        auto* dock = w.findChild<QDockWidget*>(name);
        QVERIFY(dock);
        // The dock's own table (the Task dock also holds the path's segment table, in its
        // second tab).
        QTableView* table = nullptr;
        for (QTableView* t : dock->findChildren<QTableView*>())
          if (!table && t->objectName() != "trajectorySegments") table = t;
        QVERIFY(table);
        const int shown = table->viewport()->visibleRegion().boundingRect().height() /
                          table->verticalHeader()->defaultSectionSize();
        if (size.height() >= 1080)
          QVERIFY2(shown >= 5, qPrintable(QString("%1: %2 rows").arg(name).arg(shown)));
        else
          QVERIFY2(shown >= 3, qPrintable(QString("%1: %2 rows").arg(name).arg(shown)));
      }
      // The divider between the Task and Analysis docks moves (their content does not hold it).
      auto* task = w.findChild<QDockWidget*>("dockTask");
      auto* analysis = w.findChild<QDockWidget*>("dockAnalysis");
      const int taskBefore = task->height();
      w.resizeDocks({task, analysis}, {taskBefore - 60, analysis->height() + 60}, Qt::Vertical);
      QTRY_VERIFY(std::abs(task->height() - (taskBefore - 60)) <= 6);
      w.restoreDefaultLayout();
      QTRY_VERIFY(std::abs(task->height() - taskBefore) <= 6);
      if (const QByteArray dir = qgetenv("MS_SCREENSHOT_DIR"); !dir.isEmpty()) {
        QTRY_VERIFY_WITH_TIMEOUT(w.analysisModel()->rowCount() == 5, 20000);
        QTest::qWait(500);
        w.grab().save(QString("%1/main-window-%2x%3.png")
                          .arg(QString::fromLocal8Bit(dir))
                          .arg(size.width())
                          .arg(size.height()));
      }
      w.document()->undoStack()->setClean();
    }
  }

  void aCampaignsJobsAndBestDesignsComeIntoTheProject() {
    // A campaign of four jobs (two robots x two seeds): three finished, one whose input was
    // damaged after planning (failed).
    QTemporaryDir tmp;
    const std::filesystem::path dir = tmp.filePath("campaign").toStdString();
    // (No raw string literal: moc does not read them.)
    const std::string text =
        "{\"campaign\": \"ui-study\", \"project\": \"" +
        resource("examples/thesis-plate.json").toStdString() +
        "\", \"settings\": {\"population\": 8, \"generations\": 3}, \"axes\": "
        "{\"robot\": [\"angular-3dof\", \"scara-4dof\"], \"seed\": [1, 2]}}";
    writePlan(parseCampaign(text, "."), dir, text);
    {
      QFile damaged(QString::fromStdString((dir / "jobs" / "0001-angular-3dof-s2" / "input.json").string()));
      QVERIFY(damaged.open(QIODevice::WriteOnly));
      damaged.write("{");
    }
    const CampaignPlan plan = loadPlan(dir);
    for (std::size_t i = 0; i < plan.jobs.size(); ++i)
      QCOMPARE(runJob(dir, plan, i) == JobOutcome::Finished, i != 1);

    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    const std::size_t robotsBefore = w.document()->project().robots.size();
    CampaignDialog* d = w.openCampaign(QString::fromStdString(dir.string()));
    QVERIFY(d);
    QVERIFY2(d->statusText().contains("4 jobs, 3 finished, 1 failed"), qPrintable(d->statusText()));
    auto* table = ms::ui::test::child<QTableWidget>(d, "campaignTable");
    QCOMPARE(table->rowCount(), 4);
    QCOMPARE(table->item(1, 0)->text(), QString("0001-angular-3dof-s2"));
    QCOMPARE(table->item(1, 3)->text(), QString("failed")); // job, robot, seed, state
    QVERIFY(table->item(1, table->columnCount() - 1)->text().contains("input.json"));
    // The most waypoints reached is bold: every finished job reaches all five.
    QCOMPARE(table->item(0, 5)->text(), QString("5/5"));
    QVERIFY(table->item(0, 5)->font().bold());

    auto* add = ms::ui::test::child<QPushButton>(d, "campaignAdd");
    QVERIFY(!add->isEnabled());
    d->selectJobs({"0000-angular-3dof-s1", "0001-angular-3dof-s2", "0003-scara-4dof-s2"});
    QCOMPARE(d->chosenDesigns().size(), std::size_t(2)); // the failed job has no design
    QVERIFY(add->isEnabled());
    QCOMPARE(add->text(), QString("&Add 2 to Project and Compare"));
    if (const QString shots = qEnvironmentVariable("MS_UI_SCREENSHOTS"); !shots.isEmpty()) {
      d->resize(1100, 300);
      QTest::qWait(300);
      QVERIFY(d->grab().save(shots + "/campaign-dialog.png"));
    }
    add->click();
    const Project& p = w.document()->project();
    QCOMPARE(p.robots.size(), robotsBefore + 2);
    QCOMPARE(p.robots[robotsBefore].name, std::string("0000-angular-3dof-s1"));
    QCOMPARE(p.robots[robotsBefore + 1].name, std::string("0003-scara-4dof-s2"));
    QCOMPARE(p.robots[robotsBefore + 1].dof(), 4);
    QCOMPARE(w.comparisonView()->chosenRobots(),
             QStringList({"0000-angular-3dof-s1", "0003-scara-4dof-s2"}));
    w.document()->undoStack()->undo(); // one step
    QCOMPARE(w.document()->project().robots.size(), robotsBefore);
    d->close();

    // The merged summary opens too; it cannot be refreshed.
    const std::filesystem::path merged = tmp.filePath("summary").toStdString();
    writeSummary(summarizeCampaign(dir, plan), merged);
    CampaignDialog* s = w.openCampaign(QString::fromStdString(merged.string()));
    QVERIFY(s);
    QVERIFY2(s->statusText().contains("merged summary"), qPrintable(s->statusText()));
    QVERIFY(!ms::ui::test::child<QPushButton>(s, "campaignRefresh")->isEnabled());
    s->selectJobs({"0002-scara-4dof-s1"});
    QCOMPARE(s->chosenDesigns().size(), std::size_t(1));
    QCOMPARE(s->chosenDesigns()[0].robot.dof(), 4);
    s->close();

    // A folder that is neither is refused with a message.
    QString message;
    answerNextMessageBox(QMessageBox::Ok, &message);
    QVERIFY(!w.openCampaign(tmp.path()));
    QVERIFY2(message.contains("neither a campaign folder"), qPrintable(message));
    w.document()->undoStack()->setClean();
  }

  void theSymbolicModelIsMadeInTheBackground() {
#ifndef MS_HAVE_SYMBOLIC
    QSKIP("built without GiNaC");
#else
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    SymbolicDialog* dialog = w.openSymbolicModel();
    QVERIFY(dialog);
    dialog->choose("fk", "text");
    QSignalSpy done(dialog, &SymbolicDialog::generated);
    dialog->generate();
    QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 20000);
    // The thesis' 3-DOF arm: px = 3 cos(q1) cos(q2) + 3 cos(q1) cos(q2 + q3), as GiNaC prints it.
    QVERIFY2(dialog->shownText().contains("px"), qPrintable(dialog->shownText()));
    QVERIFY(dialog->shownText().contains("cos(q1)"));
    if (const QByteArray dir = qgetenv("MS_SCREENSHOT_DIR"); !dir.isEmpty()) {
      dialog->show();
      QVERIFY(QTest::qWaitForWindowExposed(dialog));
      dialog->grab().save(QString::fromLocal8Bit(dir) + "/symbolic.png");
    }
    dialog->choose("fk", "latex");
    QVERIFY(dialog->shownText().contains("\\cos"));
    QTemporaryDir dir;
    QVERIFY(dialog->exportTo(dir.filePath("fk.tex")));

    // A 6-DOF tau with the constants as symbols: the UI thread keeps ticking meanwhile.
    w.document()->setCurrentRobot(2);
    SymbolicDialog* big = w.openSymbolicModel();
    big->choose("tau", "c", true);
    QSignalSpy bigDone(big, &SymbolicDialog::generated);
    QTimer timer;
    timer.setInterval(10);
    QElapsedTimer since;
    qint64 worst = 0;
    int ticks = 0;
    connect(&timer, &QTimer::timeout, this, [&] {
      if (ticks++ > 0) worst = std::max(worst, since.elapsed() - 10);
      since.restart();
    });
    big->generate();
    since.start();
    timer.start();
    QTRY_VERIFY_WITH_TIMEOUT(bigDone.count() == 1, 60000);
    timer.stop();
    // Reported, not asserted: the UI thread kept ticking while the model was generated.
    qInfo("symbolic tau: 10 ms timer, %d ticks, late by at most %lld ms", ticks, worst);
    QVERIFY(ticks > 0);
    QVERIFY2(big->shownText().contains("void ms_"), qPrintable(big->statusText()));
    // Cancel stops a generation: nothing is shown and the dialog says so.
    big->generate();
    big->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(bigDone.count() == 2, 20000);
    QCOMPARE(big->statusText(), QStringLiteral("Cancelled."));
    QVERIFY(big->shownText().isEmpty());
    QVERIFY(!big->busy());
    w.document()->undoStack()->setClean();
#endif
  }
};

int main(int argc, char** argv) {
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  // Settings, autosaves and recent files go to a test folder, never the user's own.
  QStandardPaths::setTestModeEnabled(true);
  ToolsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_tools.moc"
