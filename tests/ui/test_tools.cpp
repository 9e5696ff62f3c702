// The desktop application's URDF import and export and its symbolic model dialog, under Xvfb:
// an exported robot comes back with the same forward kinematics, a bad file is refused with a
// message and nothing changes, and the symbolic model is generated in the background (the UI
// stays responsive), shown, exported and cancellable.

#include "ui/main_window.hpp"
#include "ui/project_document.hpp"
#include "ui/robot_view.hpp"
#include "ui/symbolic_dialog.hpp"
#include "ui_test_support.hpp"

#include "kinematics/forward_kinematics.hpp"

#include <QStandardPaths>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::answerNextMessageBox;
using ms::ui::test::resource;

class ToolsTest : public QObject {
  Q_OBJECT
private slots:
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
    QVERIFY(w.importUrdf(file));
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
    QString message;
    answerNextMessageBox(QMessageBox::Ok, &message);
    QVERIFY(!w.importUrdf(bad));
    QVERIFY(message.contains("floating"));
    QCOMPARE(w.document()->project().robots.size(), before);
    w.document()->undoStack()->setClean();
#endif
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
