#include "ui/workspace/workspace_panel.hpp"

#include "io/workspace_export.hpp"
#include "model/validation.hpp"
#include "ui/common/file_dialogs.hpp"
#include "ui/common/project_document.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <cmath>

namespace ms {
namespace ui {
namespace {

enum RegionChoice { WholeWorkspace = 0, TaskRegion, AroundWaypoints, CustomRegion };

/// The rows of the combo box, in its order.
ComponentMask rowsOf(int choice) {
  ComponentMask m;
  switch (choice) {
  case 1: return ComponentMask::fullPose();
  case 2:
    m.set(ComponentMask::X);
    m.set(ComponentMask::Y);
    return m;
  case 3:
    m.set(ComponentMask::X);
    m.set(ComponentMask::Y);
    m.set(ComponentMask::Yaw);
    return m;
  default: return ComponentMask::position();
  }
}

QString number(double v, int digits = 4) {
  return QString::fromStdString(formatNumber(v, digits));
}

QString estimate(const Estimate& e) {
  if (!std::isfinite(e.value) || !std::isfinite(e.halfWidth)) return number(e.value);
  return QStringLiteral("%1 ± %2").arg(number(e.value), number(e.halfWidth, 2));
}

} // namespace

WorkspacePanel::WorkspacePanel(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent), m_doc(doc) {
  // Settings.
  m_samples = new QSpinBox;
  m_samples->setObjectName("workspaceSamples");
  m_samples->setRange(1000, 2'000'000);
  m_samples->setSingleStep(10000);
  m_samples->setValue(100000);
  m_samples->setGroupSeparatorShown(true);
  m_samples->setToolTip(tr("Joint-space samples in all, over the replicas"));
  m_replicas = new QSpinBox;
  m_replicas->setObjectName("workspaceReplicas");
  m_replicas->setRange(2, 64);
  m_replicas->setValue(8);
  m_replicas->setToolTip(tr("Randomised replicas of the Sobol sequence: their spread gives the "
                            "95 % intervals"));
  m_seed = new QSpinBox;
  m_seed->setObjectName("workspaceSeed");
  m_seed->setRange(0, 1'000'000'000);
  m_seed->setValue(1);
  m_rows = new QComboBox;
  m_rows->setObjectName("workspaceRows");
  m_rows->addItems({tr("Position (x, y, z)"), tr("Full pose"), tr("Planar (x, y)"),
                    tr("Planar with yaw (x, y, yaw)")});
  m_rows->setToolTip(tr("The Jacobian rows of the indices, as for the task analysis"));
  m_region = new QComboBox;
  m_region->setObjectName("workspaceRegion");
  m_region->addItems({tr("Whole workspace"), tr("Task region (project)"),
                      tr("Around the waypoints (+10 %)"), tr("Custom")});
  m_customRegion = new QLineEdit;
  m_customRegion->setObjectName("workspaceCustomRegion");
  m_customRegion->setPlaceholderText(QStringLiteral("box:x0,y0,z0,x1,y1,z1 | sphere:x,y,z,r"));
  m_customRegion->setToolTip(tr("A box by its corners or a sphere by its centre and radius, in "
                                "metres"));
  m_storeRegion = new QPushButton(tr("Store as Task Region"));
  m_storeRegion->setObjectName("workspaceStoreRegion");
  m_storeRegion->setToolTip(tr("Keep the chosen region in the project's task (undoable): the "
                               "CLI and design runs use it too"));
  m_clearRegion = new QPushButton(tr("Remove Task Region"));
  m_clearRegion->setObjectName("workspaceClearRegion");
  m_start = new QPushButton(tr("Start"));
  m_start->setObjectName("workspaceStart");
  m_stop = new QPushButton(tr("Stop"));
  m_stop->setObjectName("workspaceStop");
  m_stop->setEnabled(false);
  m_progress = new QProgressBar;
  m_progress->setObjectName("workspaceProgress");
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setTextVisible(false);

  auto* settings = new QGroupBox(tr("Sampling"));
  auto* form = new QFormLayout(settings);
  auto* run = new QHBoxLayout; // first: visible without scrolling on a small screen
  run->addWidget(m_start);
  run->addWidget(m_stop);
  run->addWidget(m_progress, 1);
  form->addRow(run);
  form->addRow(tr("Samples:"), m_samples);
  form->addRow(tr("Replicas:"), m_replicas);
  form->addRow(tr("Seed:"), m_seed);
  form->addRow(tr("Rows:"), m_rows);
  form->addRow(tr("Region:"), m_region);
  form->addRow(QString(), m_customRegion);
  auto* regionButtons = new QHBoxLayout;
  regionButtons->addWidget(m_storeRegion);
  regionButtons->addWidget(m_clearRegion);
  form->addRow(regionButtons);

  // Estimates.
  m_status = new QLabel(tr("Start samples the robot's joint space."));
  m_status->setObjectName("workspaceStatus");
  m_status->setWordWrap(true);
  m_table = new QTableWidget(kWorkspaceQuantities + 3, 4);
  m_table->setObjectName("workspaceTable");
  m_table->setHorizontalHeaderLabels({tr("Mean (95 %)"), tr("Min"), tr("Median"), tr("Max")});
  QStringList rowNames;
  for (int k = 0; k < kWorkspaceQuantities; ++k)
    rowNames << QString::fromStdString(std::string(workspaceQuantityName(k)));
  rowNames << tr("GCI (joint space)") << tr("GCI (volume)") << tr("Reachable");
  m_table->setVerticalHeaderLabels(rowNames);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(false);
  m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
  auto* estimates = new QVBoxLayout;
  estimates->addWidget(m_table, 1);
  estimates->addWidget(m_status);

  // The 3D view and export.
  m_show = new QCheckBox(tr("Show in the 3D view"));
  m_show->setObjectName("workspaceShow");
  m_show->setChecked(true);
  m_colourBy = new QComboBox;
  m_colourBy->setObjectName("workspaceColourBy");
  for (int k = 0; k < kWorkspaceQuantities; ++k)
    m_colourBy->addItem(QString::fromStdString(std::string(workspaceQuantityName(k))));
  m_colourBy->setCurrentIndex(6); // 1/CN: the GCI's integrand, bounded in [0, 1]
  m_log = new QCheckBox(tr("Log scale"));
  m_log->setObjectName("workspaceLog");
  m_sectionAxis = new QComboBox;
  m_sectionAxis->setObjectName("workspaceSectionAxis");
  m_sectionAxis->addItems({tr("None"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")});
  m_sectionAt = new QSlider(Qt::Horizontal);
  m_sectionAt->setObjectName("workspaceSectionAt");
  m_sectionAt->setRange(0, 1000);
  m_sectionAt->setValue(500);
  m_sectionAt->setEnabled(false);
  m_sectionLabel = new QLabel;
  m_sectionLabel->setObjectName("workspaceSectionLabel");
  m_sectionLabel->setWordWrap(true);
  m_exportCloud = new QPushButton(tr("Export Cloud…"));
  m_exportCloud->setObjectName("workspaceExportCloud");
  m_exportTable = new QPushButton(tr("Export Table…"));
  m_exportTable->setObjectName("workspaceExportTable");
  m_exportCloud->setEnabled(false);
  m_exportTable->setEnabled(false);
  auto* display = new QGroupBox(tr("Display"));
  auto* dform = new QFormLayout(display);
  dform->addRow(m_show);
  dform->addRow(tr("Colour by:"), m_colourBy);
  dform->addRow(m_log);
  dform->addRow(tr("Section:"), m_sectionAxis);
  dform->addRow(m_sectionAt);
  dform->addRow(m_sectionLabel);
  auto* exports = new QHBoxLayout;
  exports->addWidget(m_exportCloud);
  exports->addWidget(m_exportTable);
  dform->addRow(exports);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(settings);
  layout->addLayout(estimates, 1);
  layout->addWidget(display);

  connect(m_start, &QPushButton::clicked, this, [this] { start(); });
  connect(m_stop, &QPushButton::clicked, this, &WorkspacePanel::stop);
  connect(m_region, &QComboBox::currentIndexChanged, this, &WorkspacePanel::updateRegionControls);
  connect(m_customRegion, &QLineEdit::textChanged, this, &WorkspacePanel::updateRegionControls);
  connect(m_storeRegion, &QPushButton::clicked, this, &WorkspacePanel::storeRegion);
  connect(m_clearRegion, &QPushButton::clicked, this, &WorkspacePanel::clearRegion);
  connect(doc, &ProjectDocument::taskChanged, this, &WorkspacePanel::updateRegionControls);
  connect(doc, &ProjectDocument::projectReset, this, [this] {
    stop();
    m_result.reset();
    emit cloudCleared();
    m_exportCloud->setEnabled(false);
    m_exportTable->setEnabled(false);
    m_table->clearContents();
    m_status->setText(tr("Start samples the robot's joint space."));
    updateRegionControls();
  });
  connect(m_show, &QCheckBox::toggled, this, &WorkspacePanel::redrawCloud);
  connect(m_colourBy, &QComboBox::currentIndexChanged, this, &WorkspacePanel::redrawCloud);
  connect(m_log, &QCheckBox::toggled, this, &WorkspacePanel::redrawCloud);
  connect(m_sectionAxis, &QComboBox::currentIndexChanged, this, [this] {
    m_sectionAt->setEnabled(m_sectionAxis->currentIndex() > 0);
    redrawCloud();
  });
  connect(m_sectionAt, &QSlider::valueChanged, this, &WorkspacePanel::redrawCloud);
  connect(m_exportCloud, &QPushButton::clicked, this, [this] {
    exportWithDialog(this, tr("Export Workspace Cloud"), tr("CSV (*.csv);;VTK PolyData (*.vtp)"),
                     [this](const QString& path, QString* error) { return exportCloud(path, error); });
  });
  connect(m_exportTable, &QPushButton::clicked, this, [this] {
    exportWithDialog(this, tr("Export Workspace Table"), tableFileFilters(),
                     [this](const QString& path, QString* error) { return exportTable(path, error); });
  });

  m_progressTimer.setInterval(100);
  connect(&m_progressTimer, &QTimer::timeout, this, [this] {
    if (m_done && m_total > 0)
      m_progress->setValue(static_cast<int>(1000.0 * static_cast<double>(m_done->load()) /
                                            static_cast<double>(m_total)));
  });
  connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
    const Outcome o = m_watcher.result();
    m_progressTimer.stop();
    m_start->setEnabled(true);
    m_stop->setEnabled(false);
    if (!o.error.isEmpty()) {
      m_status->setText(tr("Cannot sample the workspace: %1").arg(o.error));
      emit message(m_status->text());
    } else {
      m_progress->setValue(o.result->complete ? 1000 : m_progress->value());
      showResult(o.result);
      emit message(o.result->complete
                       ? tr("Workspace: %1 samples analysed").arg(o.result->samples)
                       : tr("Workspace: stopped after %1 samples").arg(o.result->samples));
    }
    emit runningChanged(false);
  });
  updateRegionControls();
}

WorkspacePanel::~WorkspacePanel() {
  if (m_control) m_control->stop = true;
  m_watcher.waitForFinished();
}

bool WorkspacePanel::running() const {
  return m_watcher.isRunning();
}

std::optional<WorkspaceRegion> WorkspacePanel::chosenRegion() const {
  const Task& task = m_doc->project().task;
  switch (m_region->currentIndex()) {
  case TaskRegion: return parseWorkspaceRegion("project", &task);
  case AroundWaypoints: return parseWorkspaceRegion("task", &task);
  case CustomRegion: return parseWorkspaceRegion(m_customRegion->text().trimmed().toStdString(), &task);
  default: return std::nullopt;
  }
}

void WorkspacePanel::updateRegionControls() {
  const Task& task = m_doc->project().task;
  m_customRegion->setVisible(m_region->currentIndex() == CustomRegion);
  QString problem;
  try {
    chosenRegion();
  } catch (const std::exception& e) {
    problem = QString::fromStdString(e.what());
  }
  m_region->setToolTip(problem.isEmpty() && task.region
                           ? tr("The project's task region: %1")
                                 .arg(QString::fromStdString(task.region->description()))
                           : problem);
  m_customRegion->setStyleSheet(problem.isEmpty() || m_region->currentIndex() != CustomRegion
                                    ? QString()
                                    : QStringLiteral("QLineEdit { background: #fde2e2; }"));
  m_storeRegion->setEnabled(problem.isEmpty() && m_region->currentIndex() != WholeWorkspace &&
                            m_region->currentIndex() != TaskRegion);
  m_clearRegion->setEnabled(task.region.has_value());
}

void WorkspacePanel::storeRegion() {
  try {
    const auto region = chosenRegion();
    if (!region) return;
    Task task = m_doc->project().task;
    task.region = region;
    requireValid(task);
    m_doc->editTask(task, tr("Set the task region"));
    m_region->setCurrentIndex(TaskRegion);
    emit message(tr("Task region: %1").arg(QString::fromStdString(region->description())));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Task Region"), QString::fromStdString(e.what()));
  }
}

void WorkspacePanel::clearRegion() {
  Task task = m_doc->project().task;
  if (!task.region) return;
  task.region.reset();
  m_doc->editTask(task, tr("Remove the task region"));
  if (m_region->currentIndex() == TaskRegion) m_region->setCurrentIndex(WholeWorkspace);
}

bool WorkspacePanel::start() {
  if (running()) return false;
  const Robot* robot = m_doc->robot();
  WorkspaceOptions options;
  try {
    if (!robot) throw std::invalid_argument("the project has no robot");
    requireValid(*robot);
    options.region = chosenRegion();
  } catch (const std::exception& e) {
    m_status->setText(tr("Cannot sample the workspace: %1").arg(QString::fromStdString(e.what())));
    emit message(m_status->text());
    return false;
  }
  options.samples = m_samples->value();
  options.replicas = m_replicas->value();
  options.seed = static_cast<std::uint64_t>(m_seed->value());
  options.rows = rowsOf(m_rows->currentIndex());
  options.keepCloud = true;
  m_total = options.samples / options.replicas * options.replicas;
  m_control = std::make_shared<StopPause>();
  m_done = std::make_shared<std::atomic<long>>(0);
  const quint64 generation = ++m_generation;
  m_result.reset();
  m_table->clearContents();
  m_progress->setValue(0);
  m_status->setText(tr("Sampling %1 configurations…").arg(m_total));
  m_start->setEnabled(false);
  m_stop->setEnabled(true);
  m_progressTimer.start();
  emit runningChanged(true);

  const QPointer<WorkspacePanel> self(this);
  auto control = m_control;
  auto done = m_done;
  m_watcher.setFuture(QtConcurrent::run([self, generation, robot = *robot, options, control,
                                         done]() -> Outcome {
    Outcome out;
    try {
      const auto progress = [done](long d, long) { done->store(d); };
      // Snapshots go to the UI thread; the panel drops those of an older run.
      const auto snapshot = [self, generation](const WorkspaceResult& r) {
        auto copy = std::make_shared<const WorkspaceResult>(r);
        QMetaObject::invokeMethod(
            self.data(),
            [self, generation, copy] {
              if (self && self->m_generation == generation && self->running()) self->showResult(copy);
            },
            Qt::QueuedConnection);
      };
      out.result = std::make_shared<const WorkspaceResult>(
          analyzeWorkspace(robot, options, progress, control.get(), snapshot));
    } catch (const std::exception& e) {
      out.error = QString::fromStdString(e.what());
    }
    return out;
  }));
  return true;
}

void WorkspacePanel::stop() {
  if (m_control) m_control->stop = true;
}

void WorkspacePanel::showResult(std::shared_ptr<const WorkspaceResult> result) {
  m_result = std::move(result);
  const WorkspaceResult& r = *m_result;
  const auto set = [this](int row, int column, const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(row, column, item);
  };
  for (int k = 0; k < kWorkspaceQuantities; ++k) {
    const QuantityStatistics& q = r.quantities[static_cast<std::size_t>(k)];
    set(k, 0, estimate(q.mean));
    set(k, 1, number(q.min));
    set(k, 2, number(q.percentiles[2]));
    set(k, 3, number(q.max));
  }
  set(kWorkspaceQuantities, 0, estimate(r.gciJoint));
  set(kWorkspaceQuantities + 1, 0, estimate(r.gciVolume));
  const QString unit = r.dimensions == 2 ? QStringLiteral("m²") : QStringLiteral("m³");
  set(kWorkspaceQuantities + 2, 0, QStringLiteral("%1 %2").arg(number(r.volume), unit));
  set(kWorkspaceQuantities + 2, 1, number(r.volumeLower));
  set(kWorkspaceQuantities + 2, 3, number(r.volumeUpper));
  for (int row = kWorkspaceQuantities; row < kWorkspaceQuantities + 3; ++row)
    for (int column = 0; column < 4; ++column)
      if (!m_table->item(row, column)) set(row, column, QString());
  m_table->item(kWorkspaceQuantities + 1, 0)->setToolTip(QString::fromStdString(r.volumeWeighting));
  m_table->item(kWorkspaceQuantities + 2, 0)
      ->setToolTip(tr("The mean of the interior and the occupied cells; min and max are those "
                      "two at the resolution %1 m").arg(number(r.resolution)));
  QString status =
      (r.dimensions == 2
           ? tr("%1 samples (%2 in the region), %3 replicas; the arm is planar: reachable area "
                "at a resolution of %4 m, between %5 and %6 %7.")
           : tr("%1 samples (%2 in the region), %3 replicas; reachable volume at a resolution "
                "of %4 m, between %5 and %6 %7."))
          .arg(r.samples)
          .arg(r.inRegion)
          .arg(r.replicas)
          .arg(number(r.resolution))
          .arg(number(r.volumeLower), number(r.volumeUpper), unit);
  if (!r.complete) status += QLatin1Char(' ') + (running() ? tr("Sampling…") : tr("Stopped early."));
  if (r.singleSampleCells * 5 > r.occupiedCells)
    status += QLatin1Char(' ') + tr("More than a fifth of the cells hold one sample: take more "
                                    "samples for this resolution.");
  m_status->setText(status);
  m_exportCloud->setEnabled(true);
  m_exportTable->setEnabled(true);
  redrawCloud();
  // The first estimates of a run frame the cloud with the robot (it is often far larger).
  if (m_framedGeneration != m_generation && m_result->cloud.size() > 0 && m_show->isChecked()) {
    m_framedGeneration = m_generation;
    emit frameRequested();
  }
  emit updated();
}

void WorkspacePanel::redrawCloud() {
  updateSection();
  if (!m_result || !m_show->isChecked() || m_result->cloud.size() == 0) {
    emit cloudCleared();
    return;
  }
  CloudDisplay display;
  display.quantity = m_colourBy->currentIndex();
  display.logScale = m_log->isChecked();
  const int axis = m_sectionAxis->currentIndex() - 1;
  if (axis >= 0 && m_result->dimensions == 3 && m_result->inRegion > 0) {
    display.sectionAxis = axis;
    display.sectionThickness = m_result->resolution;
    const double lo = m_result->bounds.min()(axis), hi = m_result->bounds.max()(axis);
    display.sectionCoordinate = lo + (hi - lo) * m_sectionAt->value() / 1000.0;
  }
  emit cloudChanged(m_result->cloud, display);
}

void WorkspacePanel::updateSection() {
  const int axis = m_sectionAxis->currentIndex() - 1;
  if (axis < 0 || !m_result || m_result->inRegion == 0) {
    m_sectionLabel->clear();
    return;
  }
  if (m_result->dimensions != 3) {
    m_sectionLabel->setText(tr("The arm is planar: its workspace is an area, shown whole."));
    return;
  }
  const double lo = m_result->bounds.min()(axis), hi = m_result->bounds.max()(axis);
  const double at = lo + (hi - lo) * m_sectionAt->value() / 1000.0;
  m_sectionLabel->setText(tr("%1 = %2 m: section area %3 m²")
                              .arg(m_sectionAxis->currentText(), number(at),
                                   number(workspaceSectionArea(*m_result, axis, at))));
}

bool WorkspacePanel::exportCloud(const QString& path, QString* error) const {
  return writeExport(path, [&] {
    if (!m_result) throw std::invalid_argument("there is no sampled workspace to export");
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != "csv" && suffix != "vtp")
      throw std::invalid_argument("the cloud is written as .csv or .vtp");
    return suffix == "csv" ? workspaceCloudCsv(m_result->cloud) : workspaceCloudVtp(m_result->cloud);
  }, error);
}

bool WorkspacePanel::exportTable(const QString& path, QString* error) const {
  return writeExport(path, [&] {
    if (!m_result) throw std::invalid_argument("there is no sampled workspace to export");
    return workspaceTable(*m_result, tableFormatOfSuffix(path));
  }, error);
}

} // namespace ui
} // namespace ms
