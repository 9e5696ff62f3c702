#include "ui/drives/drives_panel.hpp"

#include "io/drive_catalogue.hpp"
#include "io/drive_export.hpp"
#include "ui/common/file_dialogs.hpp"
#include "ui/common/project_document.hpp"
#include "ui/trajectory/trajectory_panel.hpp"
#include "ui/common/units.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

namespace ms {
namespace ui {
namespace {

enum Column { JointCol = 0, MotorCol, GearCol, MassCol, FirstCheckCol };
constexpr int kMaxPoints = 3000; ///< operating points drawn; every k-th sample of a longer plan

QString checkTitle(DriveCheck c) {
  switch (c) {
  case DriveCheck::MotorPeak: return DrivesPanel::tr("Motor peak");
  case DriveCheck::MotorRms: return DrivesPanel::tr("Motor RMS");
  case DriveCheck::MotorSpeed: return DrivesPanel::tr("Motor speed");
  case DriveCheck::Envelope: return DrivesPanel::tr("Envelope");
  case DriveCheck::GearPeak: return DrivesPanel::tr("Gear peak");
  case DriveCheck::GearRated: return DrivesPanel::tr("Gear rated");
  case DriveCheck::GearSpeed: return DrivesPanel::tr("Gear speed");
  }
  return {};
}

QDoubleSpinBox* spin(double lo, double hi, double value, double step, const QString& suffix,
                     const char* name) {
  auto* s = new QDoubleSpinBox;
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setDecimals(2);
  s->setSingleStep(step);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

} // namespace

DrivesPanel::DrivesPanel(ProjectDocument* doc, TrajectoryPanel* trajectory, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_trajectory(trajectory), m_catalogue(bundledDriveCatalogue()) {
  m_catalogueLabel = new QLabel;
  m_catalogueLabel->setObjectName("drivesCatalogue");
  m_loadCatalogue = new QPushButton(tr("Load Catalogue…"));
  m_loadCatalogue->setObjectName("drivesLoadCatalogue");
  m_loadCatalogue->setToolTip(tr("Add a catalogue file (JSON) to the bundled one; its entries "
                                 "replace bundled ones of the same name"));
  m_margin = spin(0.0, 10.0, 0.2, 0.05, QString(), "drivesMargin");
  m_margin->setToolTip(tr("A drive passes when every utilisation times (1 + margin) is at most 1"));
  m_dwell = spin(0.0, 1e5, 0.0, 1.0, tr(" s"), "drivesDwell");
  m_dwell->setToolTip(tr("Seconds of holding the last pose added to the cycle (RMS checks)"));
  m_criterion = new QComboBox;
  m_criterion->setObjectName("drivesCriterion");
  m_criterion->addItem(tr("Lightest"), static_cast<int>(SizingCriterion::Mass));
  m_criterion->addItem(tr("Cheapest"), static_cast<int>(SizingCriterion::Price));
  m_criterion->addItem(tr("Smallest rating"), static_cast<int>(SizingCriterion::Rating));
  m_size = new QPushButton(tr("Size"));
  m_size->setObjectName("drivesSize");
  m_size->setToolTip(tr("Choose every joint's lightest (cheapest, smallest) motor and gearbox "
                        "that pass every check on the path with the margin"));
  m_remove = new QPushButton(tr("Remove Drives"));
  m_remove->setObjectName("drivesRemove");
  m_export = new QPushButton(tr("Export Table…"));
  m_export->setObjectName("drivesExport");

  m_table = new QTableWidget(0, FirstCheckCol + kDriveCheckCount);
  m_table->setObjectName("drivesTable");
  QStringList header{tr("Joint"), tr("Motor"), tr("Gearbox"), tr("Mass [kg]")};
  for (DriveCheck c : kAllDriveChecks)
    header << checkTitle(c);
  m_table->setHorizontalHeaderLabels(header);
  m_table->horizontalHeaderItem(MassCol)->setToolTip(tr("Motor and gearbox"));
  for (DriveCheck c : kAllDriveChecks)
    m_table->horizontalHeaderItem(FirstCheckCol + static_cast<int>(c))
        ->setToolTip(tr("Utilisation: %1 over its rating along the path")
                         .arg(QString::fromLatin1(driveCheckTitle(c).data(),
                                                  static_cast<int>(driveCheckTitle(c).size()))));
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_summary = new QLabel(tr("No plan yet: the drives are checked on the task's path."));
  m_summary->setObjectName("drivesSummary");
  // One line, cut where the dock ends (a wrapped label would make the dock's scroll area size
  // the panel by its preferred height); the tooltip holds the whole text.
  m_summary->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  m_chartJoint = new QComboBox;
  m_chartJoint->setObjectName("drivesChartJoint");
  m_chart = new QChart;
  // No legend (it would take the height a small screen does not have): the tooltip says what
  // the lines and the points are.
  m_chart->legend()->hide();
  QFont titleFont = m_chart->titleFont();
  titleFont.setPointSizeF(titleFont.pointSizeF() * 0.85);
  m_chart->setTitleFont(titleFont);
  m_chart->setMinimumSize(QSizeF(160.0, 80.0));
  m_chart->setMargins(QMargins(2, 2, 2, 2));
  m_chartView = new QChartView(m_chart);
  m_chartView->setObjectName("drivesChart");
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setToolTip(tr("Motor side. Black: the peak torque envelope; dashed blue: the "
                             "continuous torque; green: the path's operating points; red: "
                             "points beyond the envelope"));

  // One row of controls across the dock, then the table beside the chart, so that both keep
  // some height on a small screen.
  auto* controls = new QHBoxLayout;
  controls->addWidget(m_catalogueLabel);
  controls->addWidget(m_loadCatalogue);
  controls->addSpacing(8);
  controls->addWidget(new QLabel(tr("Margin:")));
  controls->addWidget(m_margin);
  controls->addWidget(new QLabel(tr("Dwell:")));
  controls->addWidget(m_dwell);
  controls->addWidget(m_criterion);
  controls->addWidget(m_size);
  controls->addWidget(m_remove);
  controls->addWidget(m_export);
  controls->addStretch();
  controls->addWidget(new QLabel(tr("Torque-speed of:")));
  controls->addWidget(m_chartJoint);
  auto* left = new QVBoxLayout;
  left->addWidget(m_table, 1);
  left->addWidget(m_summary);
  auto* below = new QHBoxLayout;
  below->addLayout(left, 3);
  below->addWidget(m_chartView, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addLayout(below, 1);
  m_table->setMinimumHeight(60);
  m_chartView->setMinimumHeight(90);

  connect(m_trajectory, &TrajectoryPanel::planned, this, &DrivesPanel::refresh);
  // Queued: a drive chosen in one of the table's combo boxes changes the robot, and the refresh
  // rebuilds the table (that combo box with it) after the box's signal has returned.
  connect(doc, &ProjectDocument::robotChanged, this, &DrivesPanel::refresh, Qt::QueuedConnection);
  connect(doc, &ProjectDocument::currentRobotChanged, this, &DrivesPanel::refresh,
          Qt::QueuedConnection);
  connect(doc, &ProjectDocument::projectReset, this, &DrivesPanel::refresh);
  for (QDoubleSpinBox* s : {m_margin, m_dwell})
    connect(s, &QDoubleSpinBox::valueChanged, this, &DrivesPanel::refresh);
  connect(m_size, &QPushButton::clicked, this, [this] { size(); });
  connect(m_remove, &QPushButton::clicked, this, [this] {
    const Robot* robot = m_doc->robot();
    if (!robot || !robot->hasDrives()) return;
    Robot after = *robot;
    after.drives.clear();
    m_doc->editRobot(m_doc->currentRobot(), after, tr("Remove the drives"));
  });
  connect(m_loadCatalogue, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load Drive Catalogue"), QString(),
                                                      tr("Drive catalogues (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    if (!loadCatalogue(path, &error)) QMessageBox::warning(this, tr("Load Drive Catalogue"), error);
  });
  connect(m_export, &QPushButton::clicked, this, [this] {
    exportWithDialog(this, tr("Export Drive Table"), tableFileFilters(),
                     [this](const QString& path, QString* error) { return exportTable(path, error); });
  });
  connect(m_chartJoint, &QComboBox::currentIndexChanged, this, [this] {
    if (!m_filling) plotJoint();
  });
  connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (!m_filling && row >= 0) setChartJoint(row);
  });
  refresh();
}

bool DrivesPanel::loadCatalogue(const QString& path, QString* error) {
  try {
    m_catalogue = mergeCatalogues(std::move(m_catalogue), loadDriveCatalogue(path.toStdString()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  emit message(tr("Drive catalogue %1 loaded").arg(path));
  refresh();
  return true;
}

SizingOptions DrivesPanel::sizingOptions() const {
  SizingOptions o;
  o.margin = m_margin->value();
  o.dwell = m_dwell->value();
  o.criterion = static_cast<SizingCriterion>(m_criterion->currentData().toInt());
  return o;
}

bool DrivesPanel::size() {
  const Robot* robot = m_doc->robot();
  const TrajectoryResult* plan = m_trajectory->result();
  const Task& task = m_doc->project().task;
  if (!robot || !plan || !task.path) {
    emit message(tr("Sizing needs a planned path: give the task a path (Task dock, Path tab)."));
    return false;
  }
  SizingResult sized;
  try {
    sized = sizeDrives(*robot, task.path->payload, plan->samples, m_catalogue, sizingOptions());
  } catch (const std::exception& e) {
    emit message(tr("Cannot size the drives: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  m_doc->editRobot(m_doc->currentRobot(), sized.robot, tr("Size the drives"));
  emit message(sized.feasible
                   ? tr("Drives sized: %1 kg in all after %n pass(es)", "", sized.iterations)
                         .arg(displayNumber(sized.report.driveMass))
                   : tr("Drives sized, but not every joint passes: %1")
                         .arg(QString::fromStdString(sized.message)));
  return true;
}

void DrivesPanel::chooseDrive(int joint, int motor, int gearbox) {
  const Robot* robot = m_doc->robot();
  if (!robot) return;
  Robot after = *robot;
  after.drives.resize(static_cast<std::size_t>(after.dof()));
  auto& slot = after.drives[static_cast<std::size_t>(joint)];
  if (motor < 0 || gearbox < 0) {
    slot.reset();
  } else {
    Drive d = slot.value_or(Drive{}); // keeps the friction and the placement
    d.motor = m_catalogue.motors[static_cast<std::size_t>(motor)];
    d.gearbox = m_catalogue.gearboxes[static_cast<std::size_t>(gearbox)];
    slot = d;
  }
  if (!after.hasDrives()) after.drives.clear();
  m_doc->editRobot(m_doc->currentRobot(), after, tr("Change the drive of joint %1").arg(joint + 1));
}

void DrivesPanel::refresh() {
  m_catalogueLabel->setText(tr("Catalogue: %n motor(s)", "", static_cast<int>(m_catalogue.motors.size())) +
                            QStringLiteral(", ") +
                            tr("%n gearbox(es)", "", static_cast<int>(m_catalogue.gearboxes.size())));
  m_report.reset();
  m_loads.clear();
  const Robot* robot = m_doc->robot();
  const TrajectoryResult* plan = m_trajectory->result();
  const Task& task = m_doc->project().task;
  const bool planned = robot && plan && task.path && !plan->samples.empty() &&
                       plan->samples.front().q.size() == robot->dof();
  if (planned && robot->hasDrives()) {
    try {
      m_loads = jointLoads(*robot, task.path->payload, plan->samples);
      m_report = checkDrives(*robot, m_loads, m_margin->value(), m_dwell->value());
    } catch (const std::exception& e) {
      m_summary->setText(QString::fromStdString(e.what()));
    }
  }
  m_size->setEnabled(planned);
  m_remove->setEnabled(robot && robot->hasDrives());
  m_export->setEnabled(m_report.has_value());
  if (!robot)
    m_summary->setText(tr("The project has no robot."));
  else if (!planned)
    m_summary->setText(tr("No planned path: the drives are checked on the task's path (Task dock, "
                          "Path tab)."));
  else if (!robot->hasDrives())
    m_summary->setText(tr("No drives yet: Size chooses them, or pick a motor and a gearbox per "
                          "joint."));
  else if (m_report) {
    const int worst = m_report->worstJoint;
    const DriveUtilisation& u = *m_report->joints[static_cast<std::size_t>(worst)];
    const QString text =
        tr("Drives %1 kg in all. Worst: joint %2, %3 at %4 %.")
            .arg(displayNumber(m_report->driveMass))
            .arg(worst + 1)
            .arg(checkTitle(u.worst).toLower())
            .arg(QString::fromStdString(utilisationText(u.worstUtilisation(), false)));
    m_summary->setText(m_report->passes() ? text
                                          : text + QStringLiteral(" ") +
                                                tr("It fails with the margin %1.")
                                                    .arg(displayNumber(m_margin->value(), 3)));
    m_summary->setStyleSheet(m_report->passes() ? QString() : QStringLiteral("color: #b00020"));
  }
  if (!m_report) m_summary->setStyleSheet(QString());
  m_summary->setToolTip(m_summary->text());
  fillTable();
  plotJoint();
}

void DrivesPanel::fillTable() {
  m_filling = true;
  const Robot* robot = m_doc->robot();
  const int n = robot ? robot->dof() : 0;
  const int chartJoint = std::max(0, m_chartJoint->currentIndex());
  m_table->clearContents();
  m_table->setRowCount(n);
  m_chartJoint->clear();
  for (int j = 0; j < n; ++j) {
    const Joint& joint = robot->joints[static_cast<std::size_t>(j)];
    const Drive* drive = robot->drive(j);
    const QString name = QString::number(j + 1) +
                         (joint.name.empty() ? QString() : QStringLiteral(" ") +
                                                               QString::fromStdString(joint.name));
    m_chartJoint->addItem(name);
    auto* label = new QTableWidgetItem(name);
    label->setFlags(label->flags() & ~Qt::ItemIsEditable);
    m_table->setItem(j, JointCol, label);

    // The motor and the gearbox: the catalogue's (of the joint's kind), or none.
    auto* motors = new QComboBox;
    motors->setObjectName(QStringLiteral("drivesMotor%1").arg(j + 1));
    motors->addItem(tr("(none)"), -1);
    motors->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    motors->setMinimumContentsLength(16);
    for (std::size_t m = 0; m < m_catalogue.motors.size(); ++m)
      motors->addItem(QString::fromStdString(m_catalogue.motors[m].name), static_cast<int>(m));
    auto* gears = new QComboBox;
    gears->setObjectName(QStringLiteral("drivesGearbox%1").arg(j + 1));
    gears->addItem(tr("(none)"), -1);
    gears->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    gears->setMinimumContentsLength(16);
    for (std::size_t g = 0; g < m_catalogue.gearboxes.size(); ++g)
      if (m_catalogue.gearboxes[g].linear() != joint.isRevolute())
        gears->addItem(QString::fromStdString(m_catalogue.gearboxes[g].name), static_cast<int>(g));
    if (drive) {
      // A drive from the project that the catalogue does not hold is shown by its name.
      int mi = motors->findText(QString::fromStdString(drive->motor.name));
      if (mi < 0) {
        motors->addItem(QString::fromStdString(drive->motor.name) + tr(" (project)"), -2);
        mi = motors->count() - 1;
      }
      motors->setCurrentIndex(mi);
      int gi = gears->findText(QString::fromStdString(drive->gearbox.name));
      if (gi < 0) {
        gears->addItem(QString::fromStdString(drive->gearbox.name) + tr(" (project)"), -2);
        gi = gears->count() - 1;
      }
      gears->setCurrentIndex(gi);
    }
    const auto chosen = [this, j, motors, gears] {
      const int m = motors->currentData().toInt(), g = gears->currentData().toInt();
      if (m == -2 || g == -2) return; // the project's own entry: unchanged
      const Robot* r = m_doc->robot();
      const Drive* d = r ? r->drive(j) : nullptr;
      if (m < 0 && g < 0) {
        if (d) chooseDrive(j, -1, -1);
        return;
      }
      if (m < 0 || g < 0) return; // wait for the other half of the pair
      chooseDrive(j, m, g);
    };
    connect(motors, &QComboBox::activated, this, chosen);
    connect(gears, &QComboBox::activated, this, chosen);
    m_table->setCellWidget(j, MotorCol, motors);
    m_table->setCellWidget(j, GearCol, gears);
    auto* mass = new QTableWidgetItem(drive ? displayNumber(drive->mass()) : QString());
    mass->setFlags(mass->flags() & ~Qt::ItemIsEditable);
    mass->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_table->setItem(j, MassCol, mass);

    const auto& u = m_report ? m_report->joints[static_cast<std::size_t>(j)]
                             : std::optional<DriveUtilisation>{};
    for (DriveCheck c : kAllDriveChecks) {
      const int i = static_cast<int>(c);
      if (!u || !std::isfinite(u->rating[i])) {
        auto* empty = new QTableWidgetItem(u ? QStringLiteral("–") : QString());
        empty->setFlags(empty->flags() & ~Qt::ItemIsEditable);
        empty->setTextAlignment(Qt::AlignCenter);
        m_table->setItem(j, FirstCheckCol + i, empty);
        continue;
      }
      auto* bar = new QProgressBar;
      bar->setObjectName(QStringLiteral("drivesBar%1_%2").arg(j + 1).arg(
          QString::fromLatin1(driveCheckName(c).data(), static_cast<int>(driveCheckName(c).size()))));
      const double percent = 100.0 * u->utilisation[i];
      bar->setRange(0, 100);
      bar->setValue(static_cast<int>(std::clamp(percent, 0.0, 100.0)));
      bar->setFormat(QString::fromStdString(utilisationText(u->utilisation[i])));
      bar->setTextVisible(true);
      const bool fails = u->utilisation[i] * (1.0 + m_margin->value()) > 1.0;
      bar->setStyleSheet(fails ? QStringLiteral("QProgressBar::chunk { background: #d32f2f; }")
                               : percent > 60.0
                                   ? QStringLiteral("QProgressBar::chunk { background: #f9a825; }")
                                   : QStringLiteral("QProgressBar::chunk { background: #43a047; }"));
      bar->setToolTip(tr("%1 of %2 (%3)")
                          .arg(displayNumber(u->value[i]), displayNumber(u->rating[i]),
                               fails ? tr("fails with the margin") : tr("passes")));
      bar->setProperty("fails", fails);
      m_table->setCellWidget(j, FirstCheckCol + i, bar);
    }
  }
  m_chartJoint->setCurrentIndex(std::min(chartJoint, n - 1));
  m_filling = false;
}

void DrivesPanel::setChartJoint(int joint) {
  m_chartJoint->setCurrentIndex(joint);
  plotJoint();
}

void DrivesPanel::plotJoint() {
  m_chart->removeAllSeries();
  for (QAbstractAxis* axis : m_chart->axes())
    m_chart->removeAxis(axis);
  m_operatingPoints = 0;
  m_beyond = 0;
  const Robot* robot = m_doc->robot();
  const int j = m_chartJoint->currentIndex();
  const Drive* drive = robot && j >= 0 ? robot->drive(j) : nullptr;
  if (!drive) {
    m_chart->setTitle(tr("No drive on this joint"));
    return;
  }
  m_chart->setTitle(tr("%1 + %2: motor torque [N m] over speed [rad/s]")
                        .arg(QString::fromStdString(drive->motor.name),
                             QString::fromStdString(drive->gearbox.name)));
  const Motor& motor = drive->motor;
  auto* envelope = new QLineSeries;
  envelope->setName(tr("Peak envelope"));
  if (motor.envelope.empty()) {
    envelope->append(0.0, motor.peakTorque);
    envelope->append(motor.maxSpeed, motor.peakTorque);
  } else {
    for (const auto& [speed, torque] : motor.envelope)
      envelope->append(speed, torque);
    if (motor.envelope.back().first < motor.maxSpeed)
      envelope->append(motor.maxSpeed, motor.envelope.back().second);
  }
  envelope->append(motor.maxSpeed, 0.0);
  QPen envelopePen(QColor(33, 33, 33));
  envelopePen.setWidthF(2.0);
  envelope->setPen(envelopePen);
  auto* continuous = new QLineSeries;
  continuous->setName(tr("Continuous"));
  continuous->append(0.0, motor.continuousTorque);
  continuous->append(motor.maxSpeed, motor.continuousTorque);
  QPen dashed(QColor(21, 101, 192));
  dashed.setStyle(Qt::DashLine);
  continuous->setPen(dashed);
  auto* inside = new QScatterSeries;
  inside->setName(tr("Path"));
  inside->setMarkerSize(4.0);
  inside->setColor(QColor(67, 160, 71));
  inside->setBorderColor(Qt::transparent);
  auto* outside = new QScatterSeries;
  outside->setName(tr("Beyond the envelope"));
  outside->setMarkerSize(6.0);
  outside->setColor(QColor(211, 47, 47));
  outside->setBorderColor(Qt::transparent);
  double maxTorque = motor.peakTorque, maxSpeed = motor.maxSpeed;
  if (j < static_cast<int>(m_loads.size())) {
    const auto points = motorOperatingPoints(*drive, m_loads[static_cast<std::size_t>(j)]);
    const std::size_t step = std::max<std::size_t>(1, points.size() / kMaxPoints);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto [w, t] = points[k];
      const bool beyond = w > motor.maxSpeed || t > motor.envelopeTorque(w);
      m_beyond += beyond;
      if (k % step != 0 && !beyond) continue;
      (beyond ? outside : inside)->append(w, t);
      ++m_operatingPoints;
      maxTorque = std::max(maxTorque, t);
      maxSpeed = std::max(maxSpeed, w);
    }
  }
  auto* x = new QValueAxis;
  x->setLabelFormat(QStringLiteral("%.0f"));
  x->setTickCount(4);
  x->setRange(0.0, maxSpeed * 1.05);
  auto* y = new QValueAxis;
  y->setLabelFormat(QStringLiteral("%.3g"));
  y->setTickCount(5);
  y->setRange(0.0, maxTorque * 1.1);
  QFont labels = x->labelsFont();
  labels.setPointSizeF(labels.pointSizeF() * 0.85);
  x->setLabelsFont(labels);
  y->setLabelsFont(labels);
  m_chart->addAxis(x, Qt::AlignBottom);
  m_chart->addAxis(y, Qt::AlignLeft);
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{envelope, continuous, inside, outside}) {
    m_chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  }
}

bool DrivesPanel::exportTable(const QString& path, QString* error) const {
  return writeExport(path, [&] {
    const Robot* robot = m_doc->robot();
    if (!robot || !m_report) throw std::invalid_argument("there are no checked drives to export");
    return driveTable(*robot, *m_report, tableFormatOfSuffix(path));
  }, error);
}

} // namespace ui
} // namespace ms
