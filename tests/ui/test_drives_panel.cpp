// The Drives dock (Qt Test, under Xvfb): Size gives the core's choice on the bundled welding
// path in one undo step, the bars show each check's utilisation (red where a check fails with
// the margin), a drive chosen in the table is undoable, the torque-speed chart holds the path's
// operating points, and the table exports.

#include "ui/drives/drives_panel.hpp"
#include "ui/window/main_window.hpp"
#include "ui/common/project_document.hpp"
#include "ui/trajectory/trajectory_panel.hpp"

#include "io/drive_catalogue.hpp"
#include "io/project_file.hpp"
#include "ui_test_support.hpp"

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::child;
using ms::ui::test::resource;
using ms::ui::test::waitForPlan;

class DrivesPanelTest : public QObject {
  Q_OBJECT
private slots:
  void sizeGivesTheCoresChoiceAndTheBarsShowTheChecks() {
    MainWindow w;
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.restoreDefaultLayout();
    TrajectoryPanel* trajectory = w.trajectoryPanel();
    DrivesPanel* panel = w.drivesPanel();
    QSignalSpy planned(trajectory, &TrajectoryPanel::planned);
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    QVERIFY(waitForPlan(trajectory, planned));
    ProjectDocument* doc = w.document();
    QVERIFY(!doc->robot()->hasDrives());
    QVERIFY(child<QLabel>(panel, "drivesSummary")->text().contains("No drives yet"));

    const int undoBefore = doc->undoStack()->count();
    QVERIFY(panel->size());
    QCOMPARE(doc->undoStack()->count(), undoBefore + 1);
    QVERIFY(doc->robot()->hasDrives());
    // The core's sizing on the same plan.
    const Project p = loadProject(resource("examples/thesis-plate-path.json").toStdString());
    Robot bare = *doc->robot();
    bare.drives.clear();
    const SizingResult core = sizeDrives(bare, p.task.path->payload, trajectory->result()->samples,
                                         bundledDriveCatalogue(), SizingOptions{});
    for (int j = 0; j < bare.dof(); ++j) {
      QCOMPARE(doc->robot()->drive(j)->motor.name, core.robot.drive(j)->motor.name);
      QCOMPARE(doc->robot()->drive(j)->gearbox.name, core.robot.drive(j)->gearbox.name);
    }
    QVERIFY(waitForPlan(trajectory, planned)); // the robot changed: planned again
    QTest::qWait(50);
    QVERIFY(panel->report().has_value());
    QCOMPARE(panel->report()->driveMass, core.report.driveMass);
    // One bar per joint and check with a rating; its value is the utilisation in percent.
    const auto* u = &*panel->report()->joints[1];
    auto* bar = child<QProgressBar>(panel, "drivesBar2_motor-rms");
    QCOMPARE(bar->value(), static_cast<int>(std::clamp(100.0 * u->utilisation[1], 0.0, 100.0)));
    QCOMPARE(bar->property("fails").toBool(), false);
    // A margin that the worst check cannot meet: its bar turns red, the summary says so.
    const double worst = panel->report()->worstUtilisation;
    child<QDoubleSpinBox>(panel, "drivesMargin")->setValue(1.0 / worst - 1.0 + 0.05);
    QTest::qWait(50); // the table's replaced bars are deleted later
    const int wj = panel->report()->worstJoint;
    const DriveCheck wc = panel->report()->joints[wj]->worst;
    auto* worstBar = child<QProgressBar>(
        panel, QStringLiteral("drivesBar%1_%2").arg(wj + 1).arg(QString::fromLatin1(driveCheckName(wc).data())).toLatin1().constData());
    QVERIFY(worstBar->property("fails").toBool());
    QVERIFY(child<QLabel>(panel, "drivesSummary")->text().contains("fails"));
    child<QDoubleSpinBox>(panel, "drivesMargin")->setValue(0.2);

    // The torque-speed chart of joint 2: every sample is an operating point (the plan has fewer
    // than the chart's cap).
    panel->setChartJoint(1);
    QCOMPARE(panel->operatingPoints(), static_cast<int>(trajectory->result()->samples.size()));
    QCOMPARE(panel->pointsBeyondEnvelope(), 0);

    if (const QString shots = qEnvironmentVariable("MS_UI_SCREENSHOTS"); !shots.isEmpty()) {
      w.findChild<QDockWidget*>("dockDrives")->raise();
      QTest::qWait(300);
      QVERIFY(w.saveWindowScreenshot(shots + "/drives-dock.png"));
    }

    // A smaller gearbox chosen for joint 2 in the table: undoable, and it fails its checks.
    auto* gears = child<QComboBox>(panel, "drivesGearbox2");
    const int small = gears->findText("Harmonic Drive CSF-8-50-2UP");
    QVERIFY(small > 0);
    gears->setCurrentIndex(small);
    emit gears->activated(small);
    QTest::qWait(50);
    QCOMPARE(QString::fromStdString(doc->robot()->drive(1)->gearbox.name),
             QString("Harmonic Drive CSF-8-50-2UP"));
    QVERIFY(panel->report().has_value());
    QVERIFY(!panel->report()->passes());
    doc->undoStack()->undo();
    QTest::qWait(50);
    QCOMPARE(doc->robot()->drive(1)->gearbox.name, core.robot.drive(1)->gearbox.name);

    // Export of the drive table, as the core writes it.
    QTemporaryDir dir;
    QString error;
    QVERIFY2(panel->exportTable(dir.filePath("drives.md"), &error), qPrintable(error));
    QFile md(dir.filePath("drives.md"));
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(md.readAll());
    QVERIFY(text.startsWith("| joint"));
    QVERIFY(text.contains(QString::fromStdString(core.robot.drive(1)->motor.name)));

    // Remove Drives, undoable.
    child<QPushButton>(panel, "drivesRemove")->click();
    QVERIFY(!doc->robot()->hasDrives());
    doc->undoStack()->undo();
    QVERIFY(doc->robot()->hasDrives());
    doc->undoStack()->setClean();
    w.close();
  }

  void aBadCatalogueFileIsRefusedWithItsPath() {
    MainWindow w;
    DrivesPanel* panel = w.drivesPanel();
    const std::size_t before = panel->catalogue().motors.size();
    QTemporaryDir dir;
    QFile f(dir.filePath("bad.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "manipulator-studio-drives", "version": 1, "motors": [{"name": "x",
      "continuous_torque": 2, "peak_torque": 1, "max_speed": 100}]})");
    f.close();
    QString error;
    QVERIFY(!panel->loadCatalogue(dir.filePath("bad.json"), &error));
    QVERIFY2(error.contains("motors[0].peak_torque"), qPrintable(error));
    QCOMPARE(panel->catalogue().motors.size(), before);
    DriveCatalogue mine;
    mine.motors.push_back(bundledDriveCatalogue().motors.front());
    mine.motors.back().name = "My motor";
    QFile good(dir.filePath("good.json"));
    QVERIFY(good.open(QIODevice::WriteOnly));
    good.write(QByteArray::fromStdString(serializeDriveCatalogue(mine)));
    good.close();
    QVERIFY(panel->loadCatalogue(dir.filePath("good.json"), &error));
    QCOMPARE(panel->catalogue().motors.size(), before + 1);
  }
};

QTEST_MAIN(DrivesPanelTest)
#include "test_drives_panel.moc"
