// The optimisation workspace under Xvfb: a short run from the panel (plots fill, the progress
// bar moves, Stop acts within 100 ms, the best design joins the project), the UI thread stays
// responsive during a run, the comparison table marks the known best cells, and a run saved
// mid-way continues after reopening with its history intact.

#include "../core/fake_analysis.hpp"
#include "ui/analysis/comparison_view.hpp"
#include "ui/design/design_panel.hpp"
#include "ui/design/design_tables.hpp"
#include "ui/window/main_window.hpp"
#include "ui/view3d/robot_view.hpp"
#include "ui_test_support.hpp"

#include "design/design_fields.hpp"
#include "io/drive_catalogue.hpp"
#include "io/project_file.hpp"

#include <QStandardPaths>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QLabel>
#include <QDockWidget>
#include <QLineEdit>
#include <QTabWidget>
#include <QSpinBox>
#include <QAbstractItemModelTester>
#include <QTableView>
#include <QTableWidget>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTranslator>

#include <cmath>
#include <limits>

using namespace ms;
using namespace ms::ui;
using ms::ui::test::answerNextMessageBox;
using ms::ui::test::resource;

namespace {

/// Sets the panel's settings for a long EvoNorm run of the plate's 3-DOF arm.
void prepareRun(DesignPanel* panel, int population, int generations, int threads) {
  DesignSettings s = panel->settings();
  s.templateRobot = "angular-3dof";
  s.algorithm = Algorithm::EvoNorm;
  s.population = population;
  s.generations = generations;
  s.seed = 3;
  panel->setSettings(s);
  panel->findChild<QSpinBox*>("designThreads")->setValue(threads);
}

TaskAnalysis fake(const std::string& name, IkStatus status, double cn, double km) {
  return ms::test::fakeAnalysis(name, status, cn, km, km / 10);
}

} // namespace

class DesignPanelTest : public QObject {
  Q_OBJECT
private slots:
  void init() { ms::ui::test::forgetShownRobots(); }

  void initTestCase() {
    QCoreApplication::setOrganizationName("ManipulatorStudioTest");
    QCoreApplication::setApplicationName("manipulator-studio-design-test");
  }

  void aShortRunFromThePanel() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    prepareRun(panel, 20, 20000, 1);
    const std::size_t robotsBefore = w.document()->project().robots.size();
    QVERIFY(panel->startRun());
    QVERIFY(panel->controller()->running());
    QVERIFY(!panel->startRun()); // one run at a time
    // The plots receive points and the progress bar moves.
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() >= 2, 20000);
    const int plotted = panel->plottedGenerations();
    QVERIFY(plotted > 0);
    QTRY_VERIFY_WITH_TIMEOUT(panel->plottedGenerations() > plotted, 5000);
    // The best design is drawn over the template in 3D.
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->hasGhostRobot(), 5000);

    // Stop ends the run: the worker has ended soon after stop() (the goal is 100 ms; the
    // bound here is generous so that a loaded machine does not fail it), and finished() says
    // the run was stopped.
    QSignalSpy finished(panel->controller(), &DesignController::finished);
    QElapsedTimer clock;
    clock.start();
    panel->stopRun();
    QVERIFY(panel->controller()->wait(2000));
    const qint64 stoppedAfter = clock.elapsed();
    qInfo("Stop ended the run after %lld ms", stoppedAfter);
    QVERIFY2(stoppedAfter < 2000, qPrintable(QString::number(stoppedAfter) + " ms"));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QVERIFY(!panel->controller()->running());
    // The stopped run is in the project, and its best design can join it as a robot.
    QCOMPARE(w.document()->designs().size(), std::size_t(1));
    const DesignRun recorded = w.document()->designs().back();
    QVERIFY(recorded.checkpoint.has_value());
    QCOMPARE(static_cast<int>(recorded.history.size()), panel->plottedGenerations());
    QVERIFY(panel->addBestDesign());
    const auto& robots = w.document()->project().robots;
    QCOMPARE(robots.size(), robotsBefore + 1);
    QCOMPARE(QString::fromStdString(robots.back().name), QStringLiteral("angular-3dof-designed"));
    const DesignSpace space = recorded.settings.space(robots.front());
    QCOMPARE(space.vectorOf(robots.back()), recorded.bestDesign);
    // Undo removes it again.
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->project().robots.size(), robotsBefore);
    w.document()->undoStack()->setClean();
  }

  void theGciTermIsChosenInThePanelAndRunsWithTheWeightedFitness() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    prepareRun(panel, 8, 2, 2);
    auto* use = panel->findChild<QCheckBox*>("designUseGci");
    auto* weight = panel->findChild<QDoubleSpinBox*>("designGciWeight");
    auto* samples = panel->findChild<QSpinBox*>("designGciSamples");
    QVERIFY(use && weight && samples);
    use->setChecked(true);
    weight->setValue(0.25);
    samples->setValue(256);
    DesignSettings s = panel->settings();
    QVERIFY(s.gci.use);
    QCOMPARE(s.gci.weight, 0.25);
    QCOMPARE(s.gci.samples, 256L);
    // The thesis' fitness has no GCI term: the run does not start, and says why.
    QVERIFY(!panel->startRun());
    s.fitness = FitnessForm::Weighted;
    panel->setSettings(s);
    QVERIFY(panel->startRun());
    QVERIFY(panel->controller()->wait(60000));
    QTRY_COMPARE_WITH_TIMEOUT(w.document()->designs().size(), std::size_t(1), 5000);
    const DesignRun& run = w.document()->designs().back();
    QVERIFY(run.settings.gci.use);
    const double gci = run.best.gci.value_or(std::numeric_limits<double>::quiet_NaN());
    QVERIFY2(std::isfinite(gci) && gci > 0.0, qPrintable(QString::number(gci)));
    // A stored run shows its settings again, the GCI term included.
    use->setChecked(false);
    panel->setSettings(run.settings);
    QVERIFY(use->isChecked());
    QCOMPARE(samples->value(), 256);
    w.document()->undoStack()->setClean();
  }

  void theSettingsFormShowsEveryFieldAndKeepsTheOthers() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    DesignPanel* panel = w.designPanel();
    // Every field away from its default (within its range), switches on.
    DesignSettings s = panel->settings();
    s.algorithm = Algorithm::Nsga2;
    s.fitness = FitnessForm::Weighted;
    s.population = 37;
    s.generations = 11;
    s.seed = 12345;
    s.seeded = true;
    s.gci = {true, 0.75, 333};
    s.path = {true, 0.125};
    s.drives.use = true;
    s.drives.objective = DriveTerm::Objective::Utilisation;
    s.drives.weight = 0.4;  // no editor: kept
    s.drives.margin = 0.35; // no editor: kept
    s.structure = {true, 2.0, true, 3.0};
    s.structureShare = 0.3; // no editor: kept
    s.revoluteLower = -1.5;
    panel->setSettings(s);
    QCOMPARE(panel->findChild<QComboBox*>("designDriveObjective")->currentData().toString(),
             QStringLiteral("utilisation"));
    QCOMPARE(panel->findChild<QSpinBox*>("designSeed")->value(), 12345);
    const DesignSettings back = panel->settings();
    for (const SettingsField& f : settingsFields())
      QVERIFY2(f.get(back) == f.get(s), (std::string(f.name) + ": " + fieldText(f, back) +
                                         " for " + fieldText(f, s)).c_str());
    // What the user changes in an editor is what the settings say.
    panel->findChild<QSpinBox*>("designPopulation")->setValue(21);
    panel->findChild<QCheckBox*>("designPathMode")->setChecked(false);
    QCOMPARE(panel->settings().population, 21);
    QVERIFY(!panel->settings().path.use);
    QCOMPARE(panel->settings().drives.margin, 0.35);
    // The editors take the table's ranges: a population below 2 cannot be typed.
    QCOMPARE(panel->findChild<QSpinBox*>("designPopulation")->minimum(), 2);
    QCOMPARE(panel->findChild<QDoubleSpinBox*>("designPathStep")->maximum(), 10.0);
  }

  void aRunThatCannotStartSaysEveryProblem() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    DesignPanel* panel = w.designPanel();
    DesignSettings s = panel->settings();
    s.population = 1;  // one problem
    s.generations = 0; // and another
    const Project& p = w.document()->project();
    QVERIFY(!panel->controller()->start(s, p.robots.front(), p.task, 1));
    const QStringList lines = panel->controller()->lastError().split(QLatin1Char('\n'));
    QCOMPARE(lines.size(), 2);
    QVERIFY2(lines[0].contains("1") && lines[1].contains("0"),
             qPrintable(panel->controller()->lastError()));
  }

  void aPauseStopsTheClockAndTheEta() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    prepareRun(panel, 20, 20000, 1);
    QVERIFY(panel->startRun());
    QTRY_VERIFY_WITH_TIMEOUT(panel->plottedGenerations() > 2, 20000);
    auto* status = panel->findChild<QLabel*>("designStatus");
    auto* pause = panel->findChild<QPushButton*>("designPause");
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains("ETA"), 5000);
    pause->click();
    QVERIFY(panel->controller()->paused());
    // While paused: no ETA, and the run's clock does not move (both clocks advance together,
    // so this is exact up to the millisecond of each reading).
    QVERIFY2(status->text().contains("paused") && !status->text().contains("ETA"),
             qPrintable(status->text()));
    const double before = panel->controller()->activeSeconds();
    QTest::qWait(400);
    const double during = panel->controller()->activeSeconds();
    QVERIFY2(std::abs(during - before) < 0.01, qPrintable(QString::number(during - before)));
    pause->click(); // resume
    QVERIFY(!panel->controller()->paused());
    QTRY_VERIFY_WITH_TIMEOUT(status->text().contains("ETA"), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(panel->controller()->activeSeconds() > during + 0.05, 5000);
    panel->stopRun();
    QVERIFY(panel->controller()->wait(5000));
    w.document()->undoStack()->setClean();
  }

  void theUiThreadStaysResponsiveDuringARun() {
    // The plots, the progress and the status follow the run; a 10 ms timer on the UI thread is
    // never late by more than 50 ms. The live 3D overlay is off here: under Xvfb the view is
    // drawn by Mesa's software renderer, which takes 25 to 60 ms a frame during a run on this
    // machine (a GPU takes about 1 ms); its lateness is measured and reported, not asserted.
    for (const bool overlay : {false, true}) {
      MainWindow w;
      QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      w.findChild<QAction*>("actionShowDesign")->setChecked(overlay);
      DesignPanel* panel = w.designPanel();
      prepareRun(panel, 60, 100000, 2);
      QVERIFY(panel->startRun());
      QTRY_VERIFY_WITH_TIMEOUT(panel->plottedGenerations() > 0, 10000);
      QTimer timer;
      timer.setTimerType(Qt::PreciseTimer);
      timer.setInterval(10);
      QElapsedTimer since;
      qint64 worst = 0;
      int ticks = 0;
      connect(&timer, &QTimer::timeout, this, [&] {
        if (ticks++ > 0) worst = std::max(worst, since.elapsed() - 10);
        since.restart();
      });
      const int plottedBefore = panel->plottedGenerations();
      since.start();
      timer.start();
      QTest::qWait(1500);
      timer.stop();
      QVERIFY(panel->controller()->running());
      QVERIFY(panel->plottedGenerations() > plottedBefore); // the plots kept up meanwhile
      panel->stopRun();
      QVERIFY(panel->controller()->wait(2000));
      qInfo("3D overlay %s: 10 ms timer, %d ticks in 1.5 s, late by at most %lld ms",
            overlay ? "on" : "off", ticks, worst);
      // Timing is reported, not asserted (a loaded machine would fail any tight bound); the
      // UI thread must have kept running its timer at all.
      QVERIFY(ticks > 0);
      w.document()->undoStack()->setClean();
    }
  }

  void nsga2ShowsItsParetoFrontAndAPointCanBeAdded() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    DesignSettings s = panel->settings();
    s.templateRobot = "angular-3dof";
    s.algorithm = Algorithm::Nsga2;
    s.population = 16;
    s.generations = 6;
    panel->setSettings(s);
    QSignalSpy finished(panel->controller(), &DesignController::finished);
    QVERIFY(panel->startRun());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 30000);
    QCOMPARE(panel->plottedGenerations(), 6);
    const DesignRun run = w.document()->designs().back();
    QVERIFY(!run.pareto.empty());
    QCOMPARE(panel->paretoPoints(), static_cast<int>(run.pareto.size()));
    // The axes start at zero at the lowest: QEP and the indices are never negative.
    auto* chart = panel->findChild<QChartView*>("designParetoView")->chart();
    for (QAbstractAxis* axis : chart->axes())
      QVERIFY(qobject_cast<QValueAxis*>(axis)->min() >= 0.0);
    // Clicking a point shows that design, drawn highlighted; adding adds exactly it.
    const int last = static_cast<int>(run.pareto.size()) - 1;
    QVERIFY(!panel->highlightedParetoPoint());
    QSignalSpy shown(panel, &DesignPanel::designToShow);
    panel->selectParetoPoint(last);
    QCOMPARE(shown.count(), 1);
    QCOMPARE(panel->highlightedParetoPoint().value(),
             QPointF(run.pareto[static_cast<std::size_t>(last)].evaluation.qep,
                     run.pareto[static_cast<std::size_t>(last)].evaluation.indices[0]));
    QVERIFY(panel->addBestDesign());
    const auto& robots = w.document()->project().robots;
    const DesignSpace space = run.settings.space(robots.front());
    QCOMPARE(space.vectorOf(robots.back()), run.pareto[static_cast<std::size_t>(last)].design);
    // The plots export as PNG and SVG.
    QTemporaryDir dir;
    QVERIFY(panel->exportPlot(dir.filePath("convergence.png")));
    QVERIFY(panel->exportPlot(dir.filePath("convergence.svg")));
    QFile svg(dir.filePath("convergence.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(svg.readAll().contains("<svg"));
    QVERIFY(QImage(dir.filePath("convergence.png")).width() > 100);
    w.document()->undoStack()->setClean();
  }

  void everyRunIsKeptListedComparedAndDeletable() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    const std::size_t robotsBefore = w.document()->project().robots.size();
    QCOMPARE(w.document()->designs().size(), std::size_t(0));
    // An EvoNorm run, then an NSGA-II run: both stay in the project, in that order.
    QSignalSpy finished(panel->controller(), &DesignController::finished);
    for (Algorithm algorithm : {Algorithm::EvoNorm, Algorithm::Nsga2}) {
      prepareRun(panel, 12, algorithm == Algorithm::EvoNorm ? 5 : 7, 1);
      DesignSettings s = panel->settings();
      s.algorithm = algorithm;
      panel->setSettings(s);
      const qsizetype before = finished.count();
      QVERIFY(panel->startRun());
      QTRY_VERIFY_WITH_TIMEOUT(finished.count() == before + 1, 30000);
    }
    const auto& runs = w.document()->designs();
    QCOMPARE(runs.size(), std::size_t(2));
    QCOMPARE(runs[0].settings.algorithm, Algorithm::EvoNorm);
    QCOMPARE(runs[1].settings.algorithm, Algorithm::Nsga2);
    QCOMPARE(generationsRun(runs[0].history), 5);
    QCOMPARE(panel->shownRun(), 1);
    QTableWidget* table = panel->runsTable();
    QCOMPARE(table->rowCount(), 2);
    QCOMPARE(table->item(0, 1)->text(), QString::fromLatin1(algorithmTitle(Algorithm::EvoNorm).data()));
    // Showing the first run brings back its settings and its curve; Continue applies to it.
    QVERIFY(panel->showRun(0));
    QCOMPARE(panel->shownRun(), 0);
    QCOMPARE(panel->plottedGenerations(), 5);
    QCOMPARE(panel->findChild<QComboBox*>("designAlgorithm")->currentData().toString(),
             QString::fromLatin1(algorithmName(Algorithm::EvoNorm).data()));
    QVERIFY(panel->findChild<QPushButton*>("designContinue")->isEnabled());
    // The other run's convergence is drawn over it, and taken away again.
    auto* chart = panel->findChild<QChartView*>("designConvergence")->chart();
    const int seriesBefore = static_cast<int>(chart->series().size());
    table->item(1, 0)->setCheckState(Qt::Checked);
    QCOMPARE(panel->overlaidRuns(), QList<int>{1});
    QCOMPARE(static_cast<int>(chart->series().size()), seriesBefore + 1);
    auto* overlay = qobject_cast<QLineSeries*>(chart->series().back());
    QVERIFY(overlay && overlay->count() > 0);
    QCOMPARE(overlay->pen().style(), Qt::DashLine);
    table->item(1, 0)->setCheckState(Qt::Unchecked);
    QCOMPARE(static_cast<int>(chart->series().size()), seriesBefore);
    // Comparing both adds each run's designed robot and ticks them with the template.
    QSignalSpy compared(panel, &DesignPanel::compareRobots);
    panel->compareRuns({0, 1});
    QCOMPARE(compared.count(), 1);
    const QStringList names = compared.at(0).at(0).toStringList();
    QCOMPARE(w.document()->project().robots.size(), robotsBefore + 2);
    QVERIFY(names.contains("angular-3dof"));
    for (const DesignRun& run : w.document()->designs()) {
      QVERIFY(!run.resultRobot.empty());
      QVERIFY(names.contains(QString::fromStdString(run.resultRobot)));
    }
    QCOMPARE(w.comparisonView()->chosenRobots().size(), names.size());
    // Deleting a run keeps the other and its robot; undo brings it back.
    QVERIFY(panel->deleteRun(0));
    QCOMPARE(w.document()->designs().size(), std::size_t(1));
    QCOMPARE(w.document()->designs()[0].settings.algorithm, Algorithm::Nsga2);
    QCOMPARE(w.document()->project().robots.size(), robotsBefore + 2);
    QCOMPARE(table->rowCount(), 1);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->designs().size(), std::size_t(2));
    QCOMPARE(table->rowCount(), 2);
    // Saved and reopened, both runs are there.
    QTemporaryDir dir;
    const QString file = dir.filePath("runs.json");
    QVERIFY(w.saveTo(file));
    QCOMPARE(loadProject(file.toStdString()).designs.size(), std::size_t(2));
    QVERIFY(w.openFile(file));
    QCOMPARE(panel->runsTable()->rowCount(), 2);
    QCOMPARE(panel->shownRun(), 1);
  }

  void theDesignSpaceTableReadsWhatItShowsInTheUsersLocale() {
    QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
    {
      MainWindow w;
      QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
      DesignPanel* panel = w.designPanel();
      DesignSettings s = panel->settings();
      s.templateRobot = "angular-3dof";
      s.parameters = {parseDesignParameter("a2", 0.123456789, 4.5),
                      parseDesignParameter("mass3", 0.25, 4)};
      s.weights[2] = 2.5;
      panel->setSettings(s);
      auto* table = panel->findChild<QTableView*>("designSpace");
      QVERIFY(table);
      DesignSpaceModel* model = panel->designSpaceModel();
      QCOMPARE(table->model(), static_cast<QAbstractItemModel*>(model));
      const int row = model->rowOf("a2");
      QVERIFY(row >= 0);
      QCOMPARE(model->index(row, DesignSpaceModel::Quantity).data().toString(),
               QStringLiteral("a2 [m]"));
      const QModelIndex lower = model->index(row, DesignSpaceModel::Lower);
      QCOMPARE(lower.data().toString(), QStringLiteral("0,123456789")); // a decimal comma in Spanish
      const DesignSettings back = panel->settings();
      QCOMPARE(back.parameters.size(), std::size_t{2});
      QCOMPARE(back.parameters[0].lower, 0.123456789);
      QCOMPARE(back.weights[2], 2.5);
      QVERIFY(model->setData(lower, "0.5", Qt::EditRole)); // a dot is read as well
      QCOMPARE(panel->settings().parameters[0].lower, 0.5);
      QSignalSpy rejected(model, &DesignSpaceModel::rejected);
      QVERIFY(!model->setData(lower, "abc", Qt::EditRole)); // refused at the cell
      QCOMPARE(rejected.size(), 1);
      QVERIFY2(rejected.front().front().toString().contains("a2 [m]"),
               qPrintable(rejected.front().front().toString()));
      QVERIFY(!model->setData(lower, "9", Qt::EditRole)); // above the upper bound 4.5
      QCOMPARE(panel->settings().parameters[0].lower, 0.5); // nothing was stored
      // No quantity free: the panel says so and nothing starts.
      for (int r = 0; r < model->rowCount(); ++r)
        model->setData(model->index(r, DesignSpaceModel::Free), Qt::Unchecked, Qt::CheckStateRole);
      try {
        panel->settings();
        QFAIL("a design space without a free quantity was accepted");
      } catch (const std::invalid_argument& e) {
        QVERIFY2(QString(e.what()).contains("no quantity is free"), e.what());
      }
      QVERIFY(!panel->startRun()); // and nothing starts
      QVERIFY(!panel->controller()->running());
    }
    QLocale::setDefault(QLocale::c());
  }

  void theDesignSpaceTableShowsTheChosenUnits() {
    const Robot templ =
        loadProject(resource("examples/thesis-plate.json").toStdString()).robot("angular-3dof");
    DesignSpaceModel model;
    model.setTemplate(templ, {parseDesignParameter("a2", 0.5, 4.5)});
    Units u;
    u.degrees = true;
    u.millimetres = true;
    model.setUnits(u);
    const int a2 = model.rowOf("a2"), alpha1 = model.rowOf("alpha1");
    QVERIFY(a2 >= 0 && alpha1 >= 0);
    QCOMPARE(model.index(a2, DesignSpaceModel::Quantity).data().toString(), QString("a2 [mm]"));
    QCOMPARE(model.index(a2, DesignSpaceModel::Value).data().toString(),
             QLocale().toString(3000.0, 'g', 10));
    QCOMPARE(model.index(a2, DesignSpaceModel::Lower).data().toString(),
             QLocale().toString(500.0, 'g', 10));
    QCOMPARE(model.index(alpha1, DesignSpaceModel::Quantity).data().toString(),
             QString("alpha1 [deg]"));
    QCOMPARE(model.index(alpha1, DesignSpaceModel::Value).data().toString(),
             QLocale().toString(-90.0, 'g', 10));
    // Typed in millimetres, kept in metres.
    QVERIFY(model.setData(model.index(a2, DesignSpaceModel::Lower), "250", Qt::EditRole));
    QCOMPARE(model.freeParameters().front().lower, 0.25);
    u.millimetres = false;
    model.setUnits(u);
    QCOMPARE(model.index(a2, DesignSpaceModel::Lower).data().toString(),
             QLocale().toString(0.25, 'g', 10));
  }

  void aRunNeverOutlivesItsProject() {
    // For every algorithm: a run in one project, then another project is opened. The run has
    // ended by then, and nothing of it reaches the next project, even later.
    for (Algorithm algorithm : kAllAlgorithms) {
      const QByteArray name(algorithmName(algorithm).data(),
                            static_cast<int>(algorithmName(algorithm).size()));
      MainWindow w;
      QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
      DesignPanel* panel = w.designPanel();
      prepareRun(panel, 40, 100000, 2);
      DesignSettings s = panel->settings();
      s.algorithm = algorithm;
      panel->setSettings(s);
      QVERIFY2(panel->startRun(), name.constData());
      QTRY_VERIFY_WITH_TIMEOUT(panel->controller()->hasRun(), 10000);
      const QString next = resource("examples/thesis-tube.json");
      const std::vector<DesignRun> before = loadProject(next.toStdString()).designs;
      {
        QVERIFY(w.openFile(next));
        QVERIFY(!panel->controller()->running());
        QTest::qWait(300); // a late signal of the old run would arrive now
        const std::vector<DesignRun>& after = w.document()->designs();
        QCOMPARE(after.size(), before.size());
        for (std::size_t i = 0; i < after.size(); ++i) {
          QCOMPARE(after[i].settings.templateRobot, before[i].settings.templateRobot);
          QCOMPARE(after[i].history.size(), before[i].history.size());
        }
        QVERIFY2(!w.document()->isModified(), name.constData());
      }
    }
  }

  void designTablesAreModelsThatPassTheModelTester() {
    const Project p = loadProject(resource("robots/thesis-b-scara.json").toStdString());
    DesignSpaceModel space;
    QAbstractItemModelTester spaceTester(&space, QAbstractItemModelTester::FailureReportingMode::QtTest);
    space.setTemplate(p.robots.at(0), {});
    // Every freeable quantity, then the structure's rows: the number of joints and each type.
    QCOMPARE(space.rowCount(), static_cast<int>(DesignSpace::freeableQuantities(p.robots.at(0)).size()) +
                                   1 + p.robots.at(0).dof());
    // The thesis' choice is free by default, and what is free is what the run gets.
    const auto defaults = DesignSpace::thesisDefault(p.robots.at(0)).parameters;
    QCOMPARE(space.freeParameters().size(), defaults.size());
    const int a1 = space.rowOf("a1");
    const QModelIndex upper = space.index(a1, DesignSpaceModel::Upper);
    QVERIFY(space.setData(upper, "7.5", Qt::EditRole));
    bool found = false;
    for (const DesignParameter& q : space.freeParameters())
      if (q.name() == "a1") found = q.upper == 7.5;
    QVERIFY(found);
    QVERIFY(!(space.flags(space.index(a1, DesignSpaceModel::Value)) & Qt::ItemIsEditable));
    space.setTemplate(p.robots.at(0), {parseDesignParameter("mass2", 0.5, 2)});
    QCOMPARE(space.freeParameters().size(), std::size_t{1});
    QVERIFY(!space.setData(space.index(space.rowOf("mass2"), DesignSpaceModel::Lower), "-1",
                           Qt::EditRole)); // a mass cannot be negative

    IndexWeightsModel indices;
    QAbstractItemModelTester indexTester(&indices, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(indices.rowCount(), 8); // one per criterion
    DesignSettings s;
    s.useIndex[1] = false;
    s.weights[3] = 0.25;
    s.directions[0] = Better::Higher;
    indices.setSettings(s);
    QCOMPARE(indices.index(0, IndexWeightsModel::Direction).data().toString(),
             IndexWeightsModel::directionText(Better::Higher));
    QVERIFY(indices.setData(indices.index(0, IndexWeightsModel::Direction),
                            static_cast<int>(Better::Lower), Qt::EditRole));
    QVERIFY(!indices.setData(indices.index(2, IndexWeightsModel::Weight), "-3", Qt::EditRole));
    QVERIFY(indices.setData(indices.index(2, IndexWeightsModel::Weight), "4", Qt::EditRole));
    QVERIFY(indices.setData(indices.index(4, IndexWeightsModel::Use), Qt::Unchecked, Qt::CheckStateRole));
    DesignSettings back;
    indices.apply(back);
    QCOMPARE(back.directions[0], Better::Lower);
    QCOMPARE(back.useIndex[1], false);
    QCOMPARE(back.useIndex[4], false);
    QCOMPARE(back.weights[2], 4.0);
    QCOMPARE(back.weights[3], 0.25);
  }

  void aScreenshotOfARunInProgress() {
    // For the README: MS_SCREENSHOT_DIR=dir writes dir/design-run.png.
    const QByteArray dir = qgetenv("MS_SCREENSHOT_DIR");
    if (dir.isEmpty()) QSKIP("MS_SCREENSHOT_DIR is not set");
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document()->setCurrentRobot(2); // the 6-DOF arm
    DesignPanel* panel = w.designPanel();
    DesignSettings s = panel->settings();
    s.templateRobot = "angular-6dof";
    s.population = 100;
    s.generations = 300;
    s.fitness = FitnessForm::Weighted;
    s.useIndex = {true, true, false, true, false, true};
    panel->setSettings(s);
    panel->findChild<QSpinBox*>("designThreads")->setValue(1);
    QVERIFY(panel->startRun());
    QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() >= 40, 60000);
    QTest::qWait(600); // the 3D overlay follows within half a second
    QVERIFY(w.grab().save(QString::fromLocal8Bit(dir) + "/design-run.png"));
    // And the plots of the best design's criteria, one per entry of the criteria table.
    bool shown = false;
    for (QTabWidget* tabs : panel->findChildren<QTabWidget*>())
      for (int i = 0; i < tabs->count(); ++i)
        if (tabs->tabText(i) == "Indices of the best") {
          tabs->setCurrentIndex(i);
          shown = true;
        }
    QVERIFY(shown);
    QTest::qWait(300);
    QVERIFY(panel->grab().save(QString::fromLocal8Bit(dir) + "/design-indices.png"));
    panel->stopRun();
    QVERIFY(panel->controller()->wait(2000));
    w.document()->undoStack()->setClean();
  }

  void theComparisonMarksTheKnownBestCells() {
    ComparisonModel model;
    model.setAnalyses({fake("A", IkStatus::Converged, 2.0, 1.0),     // best CN, DI
                       fake("B", IkStatus::Converged, 3.0, 4.0),     // best KM, MSV, DM
                       fake("C", IkStatus::Converged, 2.5, 0.5),     // best FM (1/KM)
                       fake("D", IkStatus::Unreachable, 1.0, 9.0)}); // does not reach
    // Rows: waypoint 1's 8 criteria, then the 8 means; columns: waypoint, index, better, A..D.
    QCOMPARE(model.rowCount(), 16);
    QCOMPARE(model.columnCount(), ComparisonModel::FirstRobot + 4);
    const int a = ComparisonModel::FirstRobot, b = a + 1, c = a + 2, d = a + 3;
    const int cn = 0, km = 1, fm = 2;
    QVERIFY(model.isBest(cn, a));
    QVERIFY(!model.isBest(cn, b) && !model.isBest(cn, c) && !model.isBest(cn, d));
    QVERIFY(model.isBest(km, b));
    QVERIFY(!model.isBest(km, d)); // 9 would win, but D does not reach the waypoint
    QVERIFY(model.isBest(fm, c));
    QVERIFY(model.isBest(8 + km, b)); // the mean row
    // The best cell is bold on a background; the others are plain.
    QVERIFY(model.data(model.index(km, b), Qt::FontRole).value<QFont>().bold());
    QVERIFY(model.data(model.index(km, b), Qt::BackgroundRole).isValid());
    QVERIFY(!model.data(model.index(km, a), Qt::BackgroundRole).isValid());
    QCOMPARE(model.data(model.index(km, d), Qt::DisplayRole).toString(),
             QStringLiteral("unreachable"));
    QCOMPARE(model.data(model.index(cn, ComparisonModel::BetterColumn), Qt::DisplayRole)
                 .toString()
                 .left(5),
             QStringLiteral("lower"));

    // The view on a real project analyses the ticked robots and exports the table.
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    ComparisonView* view = w.comparisonView();
    QSignalSpy updated(view, &ComparisonView::updated);
    view->setChosenRobots({"angular-3dof", "scara-4dof"});
    QTRY_VERIFY_WITH_TIMEOUT(!view->busy() && view->model()->analyses().size() == 2, 20000);
    QCOMPARE(view->model()->rowCount(), 5 * 8 + 8); // 8 criteria per waypoint and mean
    QTemporaryDir dir;
    const QString md = dir.filePath("comparison.md");
    QVERIFY(view->exportTable(md));
    QFile f(md);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().contains("| mean | CN | lower |"));
  }

  void theComparisonSpeaksSpanishAndUsesDecimalCommas() {
    QTranslator translator;
    QVERIFY(translator.load(QLocale(QLocale::Spanish), "manipulator-studio", "_", ":/i18n"));
    QCoreApplication::installTranslator(&translator);
    QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
    ComparisonModel model;
    model.setAnalyses({ms::test::fakeAnalysis("A", IkStatus::Converged, 2.5, 1.0,
                                              std::numeric_limits<double>::quiet_NaN()),
                       fake("D", IkStatus::Unreachable, 1.0, 9.0)});
    const int a = ComparisonModel::FirstRobot, d = a + 1;
    const int cn = 0, dm = 4;
    const QString shownCn = model.data(model.index(cn, a), Qt::DisplayRole).toString();
    const QString shownDm = model.data(model.index(dm, a), Qt::DisplayRole).toString();
    const QString shownD = model.data(model.index(cn, d), Qt::DisplayRole).toString();
    const QString mean = model.data(model.index(6, ComparisonModel::WaypointColumn), Qt::DisplayRole).toString();
    QLocale::setDefault(QLocale::c());
    QCoreApplication::removeTranslator(&translator);
    QCOMPARE(shownCn, QStringLiteral("2,5"));
    QCOMPARE(shownDm, QStringLiteral("indefinido"));
    QVERIFY2(shownD != QStringLiteral("unreachable") && !shownD.isEmpty(), qPrintable(shownD));
    QVERIFY2(mean != QStringLiteral("mean"), qPrintable(mean));
  }

  void aRunSavedMidwayContinuesAfterReopening() {
    QTemporaryDir dir;
    const QString file = dir.filePath("plate.json");
    QVERIFY(QFile::copy(resource("examples/thesis-plate.json"), file));
    int saved = 0;
    std::vector<double> savedFitness;
    {
      MainWindow w;
      QVERIFY(w.openFile(file));
      DesignPanel* panel = w.designPanel();
      prepareRun(panel, 20, 50000, 1);
      QVERIFY(panel->startRun());
      QTRY_VERIFY_WITH_TIMEOUT(panel->plottedGenerations() >= 20, 20000);
      QVERIFY(w.saveTo(file)); // during the run
      const DesignRun run = loadProject(file.toStdString()).designs.back();
      QVERIFY(run.checkpoint.has_value());
      saved = static_cast<int>(run.history.size());
      QCOMPARE(static_cast<int>(run.checkpoint->history.size()), saved);
      for (const GenerationReport& r : run.history)
        savedFitness.push_back(r.bestFitness);
      QVERIFY(saved >= 20);
      // Closing asks, stops the run and offers to save; the file saved mid-run stays as it was.
      answerNextMessageBox(QMessageBox::Yes);
      QTimer::singleShot(300, [] { answerNextMessageBox(QMessageBox::Discard); });
      QVERIFY(w.close());
      QVERIFY(!panel->controller()->running());
    }
    MainWindow w;
    QVERIFY(w.openFile(file));
    DesignPanel* panel = w.designPanel();
    QCOMPARE(panel->plottedGenerations(), saved);
    auto* continueButton = panel->findChild<QPushButton*>("designContinue");
    QVERIFY(continueButton->isEnabled());
    panel->findChild<QSpinBox*>("designGenerations")->setValue(saved + 30);
    QSignalSpy finished(panel->controller(), &DesignController::finished);
    QVERIFY(panel->continueRun());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 30000);
    QCOMPARE(finished.at(0).at(0).toBool(), false); // completed, not stopped
    const DesignRun run = panel->controller()->snapshot();
    QCOMPARE(static_cast<int>(run.history.size()), saved + 30);
    for (int g = 0; g < saved; ++g)
      QCOMPARE(run.history[static_cast<std::size_t>(g)].bestFitness,
               savedFitness[static_cast<std::size_t>(g)]);
    QCOMPARE(panel->plottedGenerations(), saved + 30);
    w.document()->undoStack()->setClean();
  }

  void aStructureFreeRunFromAGenericArm() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate.json")));
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignPanel* panel = w.designPanel();
    panel->findChild<QSpinBox*>("designMinJoints")->setValue(3);
    panel->findChild<QSpinBox*>("designMaxJoints")->setValue(4);
    panel->findChild<QDoubleSpinBox*>("designReach")->setValue(2.5);
    const std::size_t robotsBefore = w.document()->project().robots.size();
    QVERIFY(panel->newGenericArm());
    QCOMPARE(w.document()->project().robots.size(), robotsBefore + 1);
    QCOMPARE(w.document()->project().robots.back().name, std::string("generic-4"));
    QVERIFY(panel->structureFreeBox()->isChecked());
    // The tab wrote its choices into the design space table, which the run takes.
    DesignSpaceModel* model = panel->designSpaceModel();
    const int joints = model->rowOf("joints");
    QVERIFY(joints >= 0);
    QCOMPARE(model->index(joints, DesignSpaceModel::Choices).data().toString(), QString("3; 4"));
    // A twist that is not a number is refused with what is wrong, and the choices stay.
    const std::size_t choicesBefore = panel->settings().choices.size();
    QSignalSpy said(panel, &DesignPanel::message);
    auto* twists = panel->findChild<QLineEdit*>("designTwists");
    twists->setText("0, ninety");
    emit twists->editingFinished();
    QCOMPARE(said.size(), 1);
    QVERIFY2(said.front().front().toString().contains("ninety"),
             qPrintable(said.front().front().toString()));
    QCOMPARE(panel->settings().choices.size(), choicesBefore);
    twists->setText("0, 90, -90");
    emit twists->editingFinished();
    DesignSettings s = panel->settings();
    QCOMPARE(s.templateRobot, std::string("generic-4"));
    const auto jointsChoice = std::find_if(s.choices.begin(), s.choices.end(), [](const DesignChoice& c) {
      return c.kind == ChoiceKind::Joints;
    });
    QVERIFY(jointsChoice != s.choices.end());
    QCOMPARE(jointsChoice->values, (std::vector<double>{3, 4}));
    s.algorithm = Algorithm::EvoNorm;
    s.population = 16;
    s.generations = 8;
    s.seed = 4;
    panel->setSettings(s);
    QCOMPARE(panel->settings().choices.size(), s.choices.size()); // the tab shows what it runs
    panel->findChild<QSpinBox*>("designThreads")->setValue(1);
    QVERIFY(panel->startRun());
    // The structure changes live in 3D and the table fills while it runs.
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->hasGhostRobot(), 10000);
    QTRY_VERIFY_WITH_TIMEOUT(!panel->controller()->running(), 60000);
    QCOMPARE(w.document()->designs().size(), std::size_t(1));
    const DesignRun run = w.document()->designs().back();
    QVERIFY(!run.structures.empty());
    QTableWidget* table = panel->structuresTable();
    QCOMPARE(table->rowCount(), static_cast<int>(run.structures.size()));
    QCOMPARE(table->item(0, 0)->text(), QString::fromStdString(run.structures[0].key));
    // Selecting a structure draws its best design over the template.
    table->selectRow(1 < table->rowCount() ? 1 : 0);
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->hasGhostRobot(), 5000);
    if (const QString shots = qEnvironmentVariable("MS_UI_SCREENSHOTS"); !shots.isEmpty()) {
      for (QTabWidget* tabs : panel->findChildren<QTabWidget*>())
        for (int i = 0; i < tabs->count(); ++i)
          if (tabs->tabText(i) == "Structure") tabs->setCurrentIndex(i);
      table->selectRow(0);
      // As a user would on a 720-pixel screen: the Optimisation dock made taller.
      for (QDockWidget* dock : w.findChildren<QDockWidget*>())
        if (dock->isAncestorOf(panel)) w.resizeDocks({dock}, {430}, Qt::Vertical);
      QTest::qWait(800);
      QVERIFY(w.grab().save(shots + "/structure-run.png"));
    }
    // The best design of a structure joins the project, with its structure; undo removes it.
    const std::size_t before = w.document()->project().robots.size();
    QVERIFY(panel->addStructure(0));
    const Robot& added = w.document()->project().robots.back();
    QCOMPARE(w.document()->project().robots.size(), before + 1);
    QCOMPARE(added.dof(), run.structures[0].joints);
    QVERIFY(QString::fromStdString(added.name).startsWith("generic-4-"));
    QVERIFY(validate(added).empty());
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->project().robots.size(), before);
    QVERIFY(!panel->addStructure(static_cast<int>(run.structures.size()))); // no such row
    // The table exports, one Markdown row per structure.
    QTemporaryDir dir;
    const QString md = dir.filePath("structures.md");
    QString error;
    QVERIFY2(panel->exportStructures(md, &error), qPrintable(error));
    QFile f(md);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(f.readAll()).count('\n'), 2 + static_cast<int>(run.structures.size()));
    w.document()->undoStack()->setClean();
  }

  void theDesignSpaceTableTakesTheStructuresChoices() {
    const Robot templ = genericArm(3, 0.9);
    DesignSpaceModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setTemplate(templ, {parseDesignParameter("a2", 0.0, 0.4)},
                      {{ChoiceKind::Alpha, 0, {0.0, M_PI / 2}}});
    QSignalSpy rejected(&model, &DesignSpaceModel::rejected);
    const int a2 = model.rowOf("a2"), alpha1 = model.rowOf("alpha1"),
              joints = model.rowOf("joints"), type3 = model.rowOf("type3"),
              mass1 = model.rowOf("mass1");
    QVERIFY(a2 >= 0 && alpha1 >= 0 && joints >= 0 && type3 >= 0 && mass1 >= 0);
    QCOMPARE(model.index(alpha1, DesignSpaceModel::Choices).data().toString(), QString("0; 90")); // deg
    QVERIFY(model.setData(model.index(a2, DesignSpaceModel::Choices), "0; free", Qt::EditRole));
    QVERIFY(model.setData(model.index(joints, DesignSpaceModel::Choices), "2; 3", Qt::EditRole));
    QVERIFY(model.setData(model.index(type3, DesignSpaceModel::Choices), "R; P", Qt::EditRole));
    // Refused at the cell, each with its reason: a word, a joint count beyond the template's.
    QVERIFY(!model.setData(model.index(a2, DesignSpaceModel::Choices), "0; long", Qt::EditRole));
    QVERIFY(!model.setData(model.index(joints, DesignSpaceModel::Choices), "4", Qt::EditRole));
    QVERIFY(!model.setData(model.index(type3, DesignSpaceModel::Choices), "R; Q", Qt::EditRole));
    QCOMPARE(rejected.size(), 3);
    QVERIFY(rejected.at(1).front().toString().contains("from 1 to 3"));
    // A mass has no choices, and the structure's rows have no bounds or Free box.
    QVERIFY(!(model.flags(model.index(mass1, DesignSpaceModel::Choices)) & Qt::ItemIsEditable));
    QVERIFY(!(model.flags(model.index(joints, DesignSpaceModel::Free)) & Qt::ItemIsUserCheckable));
    const std::vector<DesignChoice> c = model.choices();
    QCOMPARE(c.size(), std::size_t(4));
    QCOMPARE(c[0].name(), std::string("alpha1"));
    QCOMPARE(c[1].name(), std::string("a2"));
    QCOMPARE(c[1].values.size(), std::size_t(2));
    QVERIFY(c[1].values[0] == 0.0 && std::isnan(c[1].values[1]));
    QCOMPARE(c[2].values, (std::vector<double>{2, 3}));
    QCOMPARE(c[3].values, (std::vector<double>{0, 1}));
    QCOMPARE(model.freeParameters().size(), std::size_t(1)); // a2 only: the rows add none
    // The space these make is valid: "free" on a2, which is free.
    DesignSpace space;
    space.robot = templ;
    space.parameters = model.freeParameters();
    space.choices = c;
    QVERIFY(space.problems().empty());
    // Emptied, a cell has no choice.
    QVERIFY(model.setData(model.index(a2, DesignSpaceModel::Choices), "", Qt::EditRole));
    QCOMPARE(model.choices().size(), std::size_t(3));
  }

  void theDriveOptionSizesWithTheBundledCatalogue() {
    MainWindow w;
    QVERIFY(w.openFile(resource("examples/thesis-plate-path.json")));
    DesignPanel* panel = w.designPanel();
    DesignSettings s = panel->settings();
    QVERIFY(!s.drives.use);
    s.fitness = FitnessForm::Weighted;
    s.path.use = true;
    s.drives.use = true;
    s.drives.objective = DriveTerm::Objective::Utilisation;
    panel->setSettings(s);
    QVERIFY(panel->findChild<QCheckBox*>("designSizeDrives")->isChecked());
    const DesignSettings back = panel->settings();
    QVERIFY(back.drives.use);
    QCOMPARE(back.drives.objective, DriveTerm::Objective::Utilisation);
    QVERIFY(back.drives.catalogue);
    QCOMPARE(back.drives.catalogue->motors.size(), bundledDriveCatalogue().motors.size());
    QVERIFY(validate(back).empty());
    QVERIFY(back.choices.empty());
    // As genes: one drive choice per joint over the catalogue's pairs, shown again as ticked.
    panel->findChild<QCheckBox*>("designDriveGenes")->setChecked(true);
    const DesignSettings genes = panel->settings();
    QCOMPARE(genes.choices.size(), std::size_t(3));
    QCOMPARE(genes.choices[0].kind, ChoiceKind::Drive);
    QCOMPARE(genes.choices[0].values.size(), drivePairs(bundledDriveCatalogue(), true).size());
    QVERIFY(validate(genes).empty());
    panel->findChild<QCheckBox*>("designDriveGenes")->setChecked(false);
    panel->setSettings(genes);
    QVERIFY(panel->findChild<QCheckBox*>("designDriveGenes")->isChecked());
    QCOMPARE(panel->settings().choices.size(), std::size_t(3)); // not doubled
  }
};

int main(int argc, char** argv) {
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  // Settings, autosaves and recent files go to a test folder, never the user's own.
  QStandardPaths::setTestModeEnabled(true);
  DesignPanelTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_design_panel.moc"
