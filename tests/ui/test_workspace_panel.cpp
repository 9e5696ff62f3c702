// The Workspace dock (Qt Test, under Xvfb): a run gives the core's own estimates, the 3D view
// draws the cloud coloured by the chosen index (log scale, sections), snapshots arrive while it
// runs and Stop ends it early, the task region is stored undoably, and the exported .vtp is read
// back by VTK's own XML reader.

#include "ui/window/main_window.hpp"
#include "ui/common/project_document.hpp"
#include "ui/view3d/robot_view.hpp"
#include "ui/workspace/workspace_panel.hpp"

#include "io/project_file.hpp"
#include "ui_test_support.hpp"
#include "io/workspace_export.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSlider>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::child;
using ms::ui::test::resource;

namespace {

/// Runs the panel to its end; false if it did not start or end within the timeout.
bool runToEnd(WorkspacePanel* panel, int timeoutMs = 60000) {
  QSignalSpy ended(panel, &WorkspacePanel::runningChanged);
  if (!panel->start()) return false;
  QElapsedTimer t;
  t.start();
  while (panel->running() && t.elapsed() < timeoutMs)
    QTest::qWait(20);
  QTest::qWait(50); // the finished signal
  return !panel->running() && !ended.isEmpty() && !ended.last().at(0).toBool();
}

} // namespace

class WorkspacePanelTest : public QObject {
  Q_OBJECT
private slots:
  void aRunGivesTheCoresEstimatesAndDrawsTheCloud() {
    MainWindow w;
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.restoreDefaultLayout(); // as a 1280x720 screen shows it
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    WorkspacePanel* panel = w.workspacePanel();
    child<QSpinBox>(panel, "workspaceSamples")->setValue(20000);
    child<QSpinBox>(panel, "workspaceSeed")->setValue(5);
    QVERIFY(runToEnd(panel));
    const WorkspaceResult* r = panel->result();
    QVERIFY(r);
    QVERIFY(r->complete);

    // The same numbers as the core's own analysis with those settings.
    WorkspaceOptions o;
    o.samples = 20000;
    o.seed = 5;
    o.keepCloud = true;
    const WorkspaceResult core = analyzeWorkspace(*w.document()->robot(), o);
    QCOMPARE(r->gciJoint.value, core.gciJoint.value);
    QCOMPARE(r->volume, core.volume);
    QCOMPARE(r->cloud.size(), core.cloud.size());
    auto* table = child<QTableWidget>(panel, "workspaceTable");
    QVERIFY2(table->item(kWorkspaceQuantities, 0)->text().contains(QStringLiteral("±")),
             qPrintable(table->item(kWorkspaceQuantities, 0)->text()));

    // The cloud is in the view, coloured by 1/CN over its 2nd to 98th percentile.
    RobotView* view = w.view();
    QCOMPARE(view->workspacePointsShown(), core.cloud.size());
    const auto range = view->workspaceColourRange();
    QVERIFY(range[0] >= 0.0 && range[1] <= 1.0 && range[0] < range[1]);
    std::vector<float> finite;
    for (long i = 0; i < core.cloud.size(); ++i)
      if (const float v = core.cloud.values[static_cast<std::size_t>(i * kWorkspaceQuantities + 6)];
          std::isfinite(v))
        finite.push_back(v);
    const auto percentile = [&](double f) {
      auto nth = finite.begin() + static_cast<long>(f * static_cast<double>(finite.size() - 1));
      std::nth_element(finite.begin(), nth, finite.end());
      return static_cast<double>(*nth);
    };
    QCOMPARE(range[0], percentile(0.02));
    QCOMPARE(range[1], percentile(0.98));
    const QImage img = view->renderImage();
    QVERIFY(!img.isNull());
    // MS_UI_SCREENSHOTS=DIR keeps a picture of the window, to look at.
    if (const QString shots = qEnvironmentVariable("MS_UI_SCREENSHOTS"); !shots.isEmpty()) {
      w.findChild<QDockWidget*>("dockWorkspace")->raise();
      QTest::qWait(200);
      QVERIFY(w.saveWindowScreenshot(shots + "/workspace-dock.png"));
    }

    // Colour by CN on a log scale: the range is CN's (>= 1).
    child<QComboBox>(panel, "workspaceColourBy")->setCurrentIndex(0);
    child<QCheckBox>(panel, "workspaceLog")->setChecked(true);
    QVERIFY(view->workspaceColourRange()[0] >= 1.0);

    // A section along z: exactly the points in the cells' layer at the slider's height.
    child<QComboBox>(panel, "workspaceSectionAxis")->setCurrentIndex(3);
    auto* at = child<QSlider>(panel, "workspaceSectionAt");
    at->setValue(500);
    const double z = r->bounds.min().z() + 0.5 * (r->bounds.max().z() - r->bounds.min().z());
    long inLayer = 0;
    for (long i = 0; i < r->cloud.size(); ++i)
      inLayer += std::floor(r->cloud.xyz[static_cast<std::size_t>(3 * i + 2)] / r->resolution) ==
                         std::floor(z / r->resolution)
                     ? 1
                     : 0;
    QVERIFY(inLayer > 0);
    QCOMPARE(view->workspacePointsShown(), inLayer);
    QVERIFY2(child<QLabel>(panel, "workspaceSectionLabel")->text().contains("section area"),
             qPrintable(child<QLabel>(panel, "workspaceSectionLabel")->text()));
    child<QCheckBox>(panel, "workspaceShow")->setChecked(false);
    QCOMPARE(view->workspacePointsShown(), 0L);

    // The .vtp export, read back by VTK's XML reader: every point and every array.
    QTemporaryDir dir;
    const QString vtp = dir.filePath("cloud.vtp");
    QString error;
    QVERIFY2(panel->exportCloud(vtp, &error), qPrintable(error));
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.toStdString().c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    QCOMPARE(static_cast<long>(data->GetNumberOfPoints()), r->cloud.size());
    QCOMPARE(static_cast<long>(data->GetNumberOfVerts()), r->cloud.size());
    auto* inverseCn = vtkFloatArray::SafeDownCast(data->GetPointData()->GetArray("inverse_CN"));
    auto* undefined =
        vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("undefined"));
    QVERIFY(inverseCn && undefined);
    for (int k = 0; k < kWorkspaceQuantities; ++k)
      QVERIFY(data->GetPointData()->GetArray(workspaceColumnName(k).c_str()));
    long checked = 0;
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); i += 97, ++checked) {
      double p[3];
      data->GetPoint(i, p);
      QCOMPARE(static_cast<float>(p[2]), r->cloud.xyz[static_cast<std::size_t>(3 * i + 2)]);
      const float v = r->cloud.values[static_cast<std::size_t>(i * kWorkspaceQuantities + 6)];
      QCOMPARE(inverseCn->GetValue(i), std::isfinite(v) ? v : 0.0f);
    }
    QVERIFY(checked > 100);
    // The table export.
    const QString md = dir.filePath("workspace.md");
    QVERIFY2(panel->exportTable(md, &error), qPrintable(error));
    QFile f(md);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY2(text.contains("| GCI (joint space) |"), qPrintable(text));
    QVERIFY(!panel->exportCloud(dir.filePath("cloud.txt"), &error));
    QVERIFY2(error.contains(".csv or .vtp"), qPrintable(error));
    w.document()->undoStack()->setClean();
    w.close();
  }

  void snapshotsArriveWhileRunningAndStopEndsEarly() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openFile(resource("robots/puma560.json")));
    WorkspacePanel* panel = w.workspacePanel();
    child<QSpinBox>(panel, "workspaceSamples")->setValue(2'000'000); // seconds of work
    QSignalSpy updated(panel, &WorkspacePanel::updated);
    QVERIFY(panel->start());
    QVERIFY(panel->running());
    QTRY_VERIFY_WITH_TIMEOUT(!updated.isEmpty(), 30000); // a snapshot, before the end
    QVERIFY(panel->running());
    QVERIFY(panel->result() && !panel->result()->complete);
    QVERIFY(w.view()->workspacePointsShown() > 0);
    panel->stop();
    QTRY_VERIFY_WITH_TIMEOUT(!panel->running(), 10000);
    QTest::qWait(50);
    QVERIFY(panel->result());
    QVERIFY(!panel->result()->complete);
    QVERIFY(panel->result()->samples < 2'000'000);
    QVERIFY(child<QPushButton>(panel, "workspaceStart")->isEnabled());
    w.close();
  }

  void theTaskRegionIsStoredUndoablyAndBadRegionsAreRefused() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    WorkspacePanel* panel = w.workspacePanel();
    auto* region = child<QComboBox>(panel, "workspaceRegion");
    auto* custom = child<QLineEdit>(panel, "workspaceCustomRegion");
    auto* store = child<QPushButton>(panel, "workspaceStoreRegion");
    region->setCurrentIndex(3);
    custom->setText("sphere:0.5,0,0.3");
    QVERIFY(!store->isEnabled());
    QSignalSpy messages(panel, &WorkspacePanel::message);
    QVERIFY(!panel->start());
    QVERIFY2(messages.last().at(0).toString().contains("sphere:x,y,z,r takes 4 numbers"),
             qPrintable(messages.last().at(0).toString()));
    custom->setText("sphere:0.5,0,0.3,0.4");
    QVERIFY(store->isEnabled());
    store->click();
    ProjectDocument* doc = w.document();
    QVERIFY(doc->project().task.region);
    QCOMPARE(doc->project().task.region->radius, 0.4);
    QCOMPARE(region->currentIndex(), 1); // now the task region
    // The run counts only the samples in the sphere.
    child<QSpinBox>(panel, "workspaceSamples")->setValue(10000);
    QVERIFY(runToEnd(panel));
    QVERIFY(panel->result()->inRegion < panel->result()->samples);
    for (long i = 0; i < panel->result()->cloud.size(); ++i) {
      const float* p = panel->result()->cloud.xyz.data() + 3 * i;
      QVERIFY(Eigen::Vector3d(p[0] - 0.5, p[1], p[2] - 0.3).norm() <= 0.4 + 1e-6);
    }
    // Saved with the project, and undone in one step.
    QTemporaryDir dir;
    const QString file = dir.filePath("region.json");
    doc->save(file);
    QVERIFY(loadProject(file.toStdString()).task.region);
    doc->undoStack()->undo();
    QVERIFY(!doc->project().task.region);
    doc->undoStack()->redo();
    QVERIFY(doc->project().task.region);
    child<QPushButton>(panel, "workspaceClearRegion")->click();
    QVERIFY(!doc->project().task.region);
    QCOMPARE(region->currentIndex(), 0);
    doc->undoStack()->setClean();
    w.close();
  }
};

int main(int argc, char** argv) {
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  WorkspacePanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_workspace_panel.moc"
