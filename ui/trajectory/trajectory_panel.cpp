#include "ui/trajectory/trajectory_panel.hpp"

#include "io/project_file.hpp"
#include "model/validation.hpp"
#include "ui/common/problem_text.hpp"
#include "ui/common/project_document.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPen>
#include <QPointer>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>
#include <cmath>

namespace ms {
namespace ui {
namespace {

enum Column { Kind = 0, Speed, Acceleration, Duration, Quintic, Blend, ViaX, ViaY, ViaZ, Columns };
constexpr int kMaxPlotted = 2000; ///< points per series; every k-th sample of a longer plan

QColor jointColour(int j) {
  static const QColor colours[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                                   QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194),
                                   QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};
  return colours[j % 9];
}

/// A number the user typed, in their locale or in C's.
bool readNumber(const QString& text, double& out) {
  bool ok = false;
  out = QLocale().toDouble(text.trimmed(), &ok);
  if (!ok) out = QLocale::c().toDouble(text.trimmed(), &ok);
  return ok && std::isfinite(out);
}

QString number(double v) {
  return QLocale().toString(v, 'g', 6);
}

QDoubleSpinBox* spin(double lo, double hi, int decimals, const QString& suffix, const char* name) {
  auto* s = new QDoubleSpinBox;
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  return s;
}

const QStringList& kindNames() {
  static const QStringList names{QStringLiteral("PTP"), QStringLiteral("LIN"), QStringLiteral("CIRC")};
  return names;
}

/// The Kind column: an item holding the SegmentKind (Qt::UserRole) and its name, edited with a
/// combo box. A combo box in every row was a widget per segment: 100,000 segments took the GUI
/// thread seconds to fill.
class SegmentKindDelegate : public QStyledItemDelegate {
public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                        const QModelIndex&) const override {
    auto* box = new QComboBox(parent);
    box->addItems(kindNames());
    // A choice takes effect at once, as the combo box of a row did.
    connect(box, &QComboBox::activated, this, [this, box] {
      auto* self = const_cast<SegmentKindDelegate*>(this);
      emit self->commitData(box);
      emit self->closeEditor(box);
    });
    return box;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    static_cast<QComboBox*>(editor)->setCurrentIndex(index.data(Qt::UserRole).toInt());
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model,
                    const QModelIndex& index) const override {
    const int kind = static_cast<QComboBox*>(editor)->currentIndex();
    if (kind == index.data(Qt::UserRole).toInt()) return;
    // Both roles in one change, so that applyEdits() runs once, on the new kind.
    model->setItemData(index, {{Qt::DisplayRole, kindNames().at(kind)}, {Qt::UserRole, kind}});
  }
};

} // namespace

TrajectoryPanel::TrajectoryPanel(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent), m_doc(doc) {
  m_segments = new QTableWidget(0, Columns);
  m_segments->setObjectName("trajectorySegments");
  m_segments->setHorizontalHeaderLabels({tr("Kind"), tr("Speed"), tr("Accel."), tr("Time [s]"),
                                         tr("Quintic"), tr("Blend [m]"), tr("Via x [m]"),
                                         tr("Via y [m]"), tr("Via z [m]")});
  m_segments->horizontalHeaderItem(Blend)->setToolTip(
      tr("LIN into LIN: the tool leaves the line this far before the segment's end and turns on "
         "the arc tangent to both lines, without stopping (0: it stops at the waypoint)"));
  m_segments->horizontalHeaderItem(Speed)->setToolTip(
      tr("Peak speed: m/s along the path for LIN and CIRC, rad/s (or m/s) of every joint for PTP"));
  m_segments->horizontalHeaderItem(Acceleration)->setToolTip(
      tr("Peak acceleration: m/s² along the path for LIN and CIRC, rad/s² of every joint for PTP"));
  m_segments->horizontalHeaderItem(Duration)->setToolTip(
      tr("A fixed duration (0: from the speed and acceleration)"));
  m_segments->setItemDelegateForColumn(Kind, new SegmentKindDelegate(m_segments));
  m_segments->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_segments->verticalHeader()->setDefaultSectionSize(m_segments->fontMetrics().height() + 8);
  m_payloadMass = spin(0.0, 1e6, 3, tr(" kg"), "trajectoryPayloadMass");
  const char* comNames[] = {"trajectoryPayloadX", "trajectoryPayloadY", "trajectoryPayloadZ"};
  for (int c = 0; c < 3; ++c)
    m_payloadCom[static_cast<std::size_t>(c)] = spin(-1e4, 1e4, 4, tr(" m"), comNames[c]);
  m_timeStep = spin(0.0005, 1.0, 4, tr(" s"), "trajectoryTimeStep");
  m_timeStep->setValue(0.01);
  m_timeStep->setSingleStep(0.005);
  m_addPath = new QPushButton(tr("Add Path"));
  m_addPath->setObjectName("trajectoryAddPath");
  m_addPath->setToolTip(tr("One LIN segment per pair of waypoints, at 0.25 m/s"));
  m_removePath = new QPushButton(tr("Remove Path"));
  m_removePath->setObjectName("trajectoryRemovePath");

  auto* pathBox = new QGroupBox(tr("Path"));
  m_pathBox = pathBox;
  pathBox->setObjectName("trajectoryPathEditor");
  auto* pathLayout = new QVBoxLayout(pathBox);
  pathLayout->addWidget(m_segments, 1);
  // Two short rows, so that the path's box stays narrow beside the chart.
  auto* payload = new QGridLayout;
  payload->addWidget(new QLabel(tr("Payload:")), 0, 0);
  payload->addWidget(m_payloadMass, 0, 1);
  payload->addWidget(new QLabel(tr("COM (tool frame):")), 1, 0);
  for (int c = 0; c < 3; ++c)
    payload->addWidget(m_payloadCom[static_cast<std::size_t>(c)], 1, 1 + c);
  payload->setColumnStretch(4, 1);
  pathLayout->addLayout(payload);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_addPath);
  buttons->addWidget(m_removePath);
  buttons->addWidget(new QLabel(tr("Time step:")));
  buttons->addWidget(m_timeStep);
  buttons->addStretch();
  pathLayout->addLayout(buttons);

  // The chart, the time slider.
  m_plotChoice = new QComboBox;
  m_plotChoice->setObjectName("trajectoryPlot");
  m_plotChoice->addItems({tr("Joint positions q"), tr("Joint speeds qd"), tr("Joint torques τ")});
  for (Index k : kAllIndices)
    m_plotChoice->addItem(QString::fromLatin1(indexName(k).data(), static_cast<int>(indexName(k).size())));
  m_chart = new QChart;
  m_chart->legend()->setAlignment(Qt::AlignRight);
  m_chart->setMargins(QMargins(2, 2, 2, 2));
  m_chartView = new QChartView(m_chart);
  m_chartView->setObjectName("trajectoryChart");
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumHeight(120);
  m_time = new QSlider(Qt::Horizontal);
  m_time->setObjectName("trajectoryTime");
  m_time->setRange(0, 0);
  m_timeLabel = new QLabel;
  m_timeLabel->setObjectName("trajectoryTimeLabel");
  m_play = new QPushButton(tr("Play"));
  m_play->setObjectName("trajectoryPlay");
  m_play->setCheckable(true);
  // One row of controls above the chart, so that the chart keeps the height of a small screen.
  auto* chartLayout = new QVBoxLayout;
  auto* controls = new QHBoxLayout;
  controls->addWidget(m_plotChoice);
  controls->addWidget(m_play);
  controls->addWidget(m_time, 1);
  controls->addWidget(m_timeLabel);
  chartLayout->addLayout(controls);
  chartLayout->addWidget(m_chartView, 1);

  m_summary = new QLabel(tr("No plan yet."));
  m_summary->setObjectName("trajectorySummary");
  m_summary->setWordWrap(true);
  m_events = new QListWidget;
  m_events->setObjectName("trajectoryEvents");
  auto* side = new QVBoxLayout;
  side->addWidget(m_summary);
  side->addWidget(m_events, 1);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(pathBox, 2);
  layout->addLayout(chartLayout, 5);
  layout->addLayout(side, 2);

  m_replanDelay.setSingleShot(true);
  m_replanDelay.setInterval(150);
  connect(&m_replanDelay, &QTimer::timeout, this, &TrajectoryPanel::replan);
  const auto taskChanged = [this] {
    fillFromTask();
    m_replanDelay.start();
  };
  connect(doc, &ProjectDocument::taskChanged, this, taskChanged);
  connect(doc, &ProjectDocument::projectReset, this, taskChanged);
  connect(doc, &ProjectDocument::robotChanged, this, [this] { m_replanDelay.start(); });
  connect(doc, &ProjectDocument::currentRobotChanged, this, [this] { m_replanDelay.start(); });
  connect(m_segments, &QTableWidget::itemChanged, this, [this] {
    if (!m_filling) applyEdits();
  });
  for (QDoubleSpinBox* s : {m_payloadMass, m_payloadCom[0], m_payloadCom[1], m_payloadCom[2]})
    connect(s, &QDoubleSpinBox::editingFinished, this, [this] {
      if (!m_filling) applyEdits();
    });
  connect(m_timeStep, &QDoubleSpinBox::editingFinished, this, [this] { m_replanDelay.start(); });
  connect(m_addPath, &QPushButton::clicked, this, [this] {
    Task task = m_doc->project().task;
    if (task.waypoints.size() < 2) {
      emit message(tr("A path needs at least two waypoints."));
      return;
    }
    TaskPath path;
    path.segments.resize(task.waypoints.size() - 1);
    task.path = path;
    m_doc->editTask(task, tr("Add a path"));
  });
  connect(m_removePath, &QPushButton::clicked, this, [this] {
    Task task = m_doc->project().task;
    if (!task.path) return;
    task.path.reset();
    m_doc->editTask(task, tr("Remove the path"));
  });
  connect(m_plotChoice, &QComboBox::currentIndexChanged, this, [this] { plot(); });
  connect(m_time, &QSlider::valueChanged, this, &TrajectoryPanel::showSample);
  m_playTimer.setInterval(30);
  connect(m_play, &QPushButton::toggled, this, [this](bool on) {
    if (on && m_time->value() >= m_time->maximum()) m_time->setValue(0);
    on ? m_playTimer.start() : m_playTimer.stop();
  });
  connect(&m_playTimer, &QTimer::timeout, this, [this] {
    if (!m_result || m_result->samples.size() < 2) return m_play->setChecked(false);
    const double dt = m_result->samples[1].time - m_result->samples[0].time;
    const int step = std::max(1, static_cast<int>(std::lround(0.03 / std::max(dt, 1e-6))));
    const int next = std::min(m_time->value() + step, m_time->maximum());
    m_time->setValue(next);
    if (next >= m_time->maximum()) m_play->setChecked(false);
  });
  connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
    const Outcome o = m_watcher.result();
    if (o.generation == m_generation) showOutcome(o);
    else m_replanDelay.start(); // a newer request came meanwhile
  });
  connect(m_events, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!m_result || row < 0 || row >= static_cast<int>(m_result->events.size())) return;
    const double t = m_result->events[static_cast<std::size_t>(row)].time;
    const auto it = std::lower_bound(m_result->samples.begin(), m_result->samples.end(), t,
                                     [](const TrajectorySample& s, double x) { return s.time < x; });
    m_time->setValue(static_cast<int>(std::min<std::ptrdiff_t>(
        it - m_result->samples.begin(), static_cast<std::ptrdiff_t>(m_result->samples.size()) - 1)));
  });
  fillFromTask();
}

QWidget* TrajectoryPanel::takePathEditor() {
  layout()->removeWidget(m_pathBox);
  m_pathBox->setParent(nullptr);
  return m_pathBox;
}

TrajectoryPanel::~TrajectoryPanel() {
  *m_cancel = true; // a plan of a long path stops within a sample instead of running to its end
  m_watcher.waitForFinished();
}

void TrajectoryPanel::fillFromTask() {
  m_filling = true;
  const Task& task = m_doc->project().task;
  const bool has = task.path.has_value();
  m_segments->setRowCount(has ? static_cast<int>(task.path->segments.size()) : 0);
  if (has) {
    for (int i = 0; i < m_segments->rowCount(); ++i) {
      const PathSegment& s = task.path->segments[static_cast<std::size_t>(i)];
      auto* kind = new QTableWidgetItem(kindNames().at(static_cast<int>(s.kind)));
      kind->setData(Qt::UserRole, static_cast<int>(s.kind));
      kind->setToolTip(tr("Double-click to choose PTP, LIN or CIRC"));
      m_segments->setItem(i, Kind, kind);
      const auto set = [&](int column, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_segments->setItem(i, column, item);
      };
      set(Speed, number(s.law.speed));
      set(Acceleration, number(s.law.acceleration));
      set(Duration, number(s.law.duration));
      set(Blend, number(s.blend));
      auto* quintic = new QTableWidgetItem;
      quintic->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
      quintic->setCheckState(s.law.kind == TimeLawKind::Quintic ? Qt::Checked : Qt::Unchecked);
      m_segments->setItem(i, Quintic, quintic);
      for (int c = 0; c < 3; ++c) {
        set(ViaX + c, s.kind == SegmentKind::Circ ? number(s.via(c)) : QString());
        m_segments->item(i, ViaX + c)->setFlags(s.kind == SegmentKind::Circ
                                                     ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable
                                                     : Qt::ItemIsSelectable);
      }
    }
    m_segments->setVerticalHeaderLabels([&] {
      QStringList l;
      for (int i = 0; i < m_segments->rowCount(); ++i)
        l << tr("%1 → %2").arg(i + 1).arg(i + 2);
      return l;
    }());
  }
  // The via columns only when some segment is an arc: the table stays narrow otherwise.
  bool arcs = false;
  if (has)
    for (const PathSegment& s : task.path->segments)
      arcs = arcs || s.kind == SegmentKind::Circ;
  for (int c = ViaX; c <= ViaZ; ++c)
    m_segments->setColumnHidden(c, !arcs);
  m_payloadMass->setValue(has ? task.path->payload.mass : 0.0);
  for (int c = 0; c < 3; ++c)
    m_payloadCom[static_cast<std::size_t>(c)]->setValue(has ? task.path->payload.com(c) : 0.0);
  for (QWidget* w : {static_cast<QWidget*>(m_segments), static_cast<QWidget*>(m_payloadMass),
                     static_cast<QWidget*>(m_payloadCom[0]), static_cast<QWidget*>(m_payloadCom[1]),
                     static_cast<QWidget*>(m_payloadCom[2])})
    w->setEnabled(has);
  m_addPath->setEnabled(!has && task.waypoints.size() >= 2);
  m_removePath->setEnabled(has);
  m_filling = false;
}

void TrajectoryPanel::applyEdits() {
  Task task = m_doc->project().task;
  if (!task.path) return;
  TaskPath& path = *task.path;
  path.segments.resize(static_cast<std::size_t>(m_segments->rowCount()));
  QString problem;
  for (int i = 0; i < m_segments->rowCount() && problem.isEmpty(); ++i) {
    PathSegment& s = path.segments[static_cast<std::size_t>(i)];
    if (const QTableWidgetItem* kind = m_segments->item(i, Kind)) {
      const auto chosen = static_cast<SegmentKind>(kind->data(Qt::UserRole).toInt());
      if (chosen == SegmentKind::Circ && s.kind != SegmentKind::Circ) {
        // A new arc: its via point on the chord's perpendicular bisector, a tenth of the way out.
        const Eigen::Vector3d a = task.waypoints[static_cast<std::size_t>(i)].position;
        const Eigen::Vector3d b = task.waypoints[static_cast<std::size_t>(i) + 1].position;
        Eigen::Vector3d side = (b - a).cross(Eigen::Vector3d::UnitZ());
        if (side.norm() < 1e-9 * std::max((b - a).norm(), 1e-300)) side = (b - a).cross(Eigen::Vector3d::UnitX());
        s.via = 0.5 * (a + b) + 0.1 * (b - a).norm() * side.normalized();
      }
      s.kind = chosen;
    }
    const auto read = [&](int column, double& into, const QString& what) {
      const QTableWidgetItem* item = m_segments->item(i, column);
      if (!item) return;
      double v = 0.0;
      if (readNumber(item->text(), v))
        into = v;
      else
        problem = tr("Segment %1: %2 must be a number, not \"%3\".").arg(i + 1).arg(what, item->text());
    };
    read(Speed, s.law.speed, tr("the speed"));
    read(Acceleration, s.law.acceleration, tr("the acceleration"));
    read(Duration, s.law.duration, tr("the duration"));
    read(Blend, s.blend, tr("the blend"));
    if (const QTableWidgetItem* q = m_segments->item(i, Quintic))
      s.law.kind = q->checkState() == Qt::Checked ? TimeLawKind::Quintic : TimeLawKind::Trapezoid;
    if (s.kind == SegmentKind::Circ) {
      const QTableWidgetItem* x = m_segments->item(i, ViaX);
      if (x && !x->text().isEmpty())
        for (int c = 0; c < 3; ++c)
          read(ViaX + c, s.via(c), tr("the via point"));
    }
  }
  path.payload.mass = m_payloadMass->value();
  for (int c = 0; c < 3; ++c)
    path.payload.com(c) = m_payloadCom[static_cast<std::size_t>(c)]->value();
  if (problem.isEmpty()) {
    const std::vector<Problem> problems = validate(task);
    if (!problems.empty()) problem = problemsText(problems);
  }
  if (!problem.isEmpty()) {
    emit message(problem);
    m_summary->setText(problem);
    fillFromTask(); // back to what the project holds
    return;
  }
  if (task.path->segments.size() == m_doc->project().task.path->segments.size()) {
    // Nothing changed (a focus change without an edit): no undo step.
    const Project before{{}, m_doc->project().task, {}, {}};
    const Project after{{}, task, {}, {}};
    if (serializeProject(before) == serializeProject(after)) return;
  }
  m_doc->editTask(task, tr("Edit the path"));
}

void TrajectoryPanel::replan() {
  const Robot* robot = m_doc->robot();
  const Task& task = m_doc->project().task;
  ++m_generation;
  if (!robot || !task.path) {
    m_result.reset();
    emit sweptPathChanged({});
    m_events->clear();
    m_time->setRange(0, 0);
    m_summary->setText(!task.path ? tr("The task has no path. Add Path makes one LIN segment per "
                                       "pair of waypoints.")
                                  : tr("The project has no robot."));
    plot();
    emit planned();
    return;
  }
  if (m_watcher.isRunning()) {
    *m_cancel = true; // its answer is stale: the finished handler plans again
    return;
  }
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  TrajectoryOptions options;
  options.timeStep = m_timeStep->value();
  m_summary->setText(tr("Planning…"));
  m_watcher.setFuture(QtConcurrent::run([generation = m_generation, robot = *robot, task, options,
                                          cancel = m_cancel]() mutable {
    Outcome o;
    o.generation = generation;
    o.robot = robot;
    options.cancel = cancel.get();
    try {
      o.result = std::make_shared<const TrajectoryResult>(planTrajectory(robot, task, options));
    } catch (const ValidationError& e) {
      o.error = problemsText(e.problems());
    } catch (const std::exception& e) {
      o.error = QString::fromStdString(e.what());
    }
    return o;
  }));
}

void TrajectoryPanel::showOutcome(const Outcome& o) {
  m_events->clear();
  if (!o.error.isEmpty()) {
    m_result.reset();
    emit sweptPathChanged({});
    m_time->setRange(0, 0);
    m_summary->setText(tr("Cannot plan the path: %1").arg(o.error));
    plot();
    emit planned();
    return;
  }
  m_result = o.result;
  m_robot = o.robot;
  const TrajectoryResult& r = *m_result;
  std::vector<Eigen::Vector3d> swept;
  swept.reserve(r.samples.size());
  for (const TrajectorySample& s : r.samples)
    swept.push_back(s.target);
  emit sweptPathChanged(swept);
  QString text = tr("%1 s, %2 samples. ").arg(number(r.duration)).arg(r.samples.size());
  text += r.feasible() ? tr("Feasible: no branch jump, unreachable stretch, singularity or limit.")
                       : tr("Infeasible: %n event(s).", nullptr, static_cast<int>(r.events.size()));
  if (r.worstJoint >= 0)
    text += QLatin1Char(' ') + tr("Worst margin %1 % (%2 of joint %3 at %4 s).")
                                   .arg(number(100.0 * r.worstMargin))
                                   .arg(r.worstIsEffort ? tr("effort") : tr("speed"))
                                   .arg(r.worstJoint + 1)
                                   .arg(number(r.worstTime));
  m_summary->setText(text);
  for (const PathEvent& e : r.events)
    m_events->addItem(tr("%1 s, segment %2: %3").arg(number(e.time)).arg(e.segment + 1).arg(eventText(e)));
  {
    const QSignalBlocker block(m_time);
    m_time->setRange(0, std::max(0, static_cast<int>(r.samples.size()) - 1));
    m_time->setValue(std::min(m_time->value(), m_time->maximum()));
  }
  plot();
  emit planned();
}

QString TrajectoryPanel::eventText(const PathEvent& e) {
  const QString joint = QString::number(e.joint + 1);
  switch (e.kind) {
  case PathEvent::Kind::Unreachable: return tr("the tool cannot reach the path");
  case PathEvent::Kind::JointLimit: return tr("the joint limits keep the tool from the path");
  case PathEvent::Kind::BranchJump:
    return tr("joint %1 moves %2 in one time step: the IK changed branch or the path crosses a "
              "singularity")
        .arg(joint, number(e.value));
  case PathEvent::Kind::Singularity:
    return e.value > 0.0 || e.message.rfind("1/CN", 0) == 0
               ? tr("1/CN falls to %1: the arm is at a singularity").arg(number(e.value))
               : tr("det J changes sign: the path crosses a singularity");
  case PathEvent::Kind::VelocityLimit:
    return tr("joint %1 moves faster than its velocity limit (%2 > %3)")
        .arg(joint, number(e.value), number(e.limit));
  case PathEvent::Kind::EffortLimit:
    return tr("joint %1 needs more than its effort limit (%2 > %3)")
        .arg(joint, number(e.value), number(e.limit));
  }
  return QString::fromStdString(e.message);
}

void TrajectoryPanel::setPlot(int which) {
  m_plotChoice->setCurrentIndex(which);
}

int TrajectoryPanel::plottedSeries() const {
  return static_cast<int>(m_chart->series().size());
}

int TrajectoryPanel::shownSample() const {
  return m_time->value();
}

void TrajectoryPanel::showSample(int index) {
  updateCursor(index);
  if (!m_result || index < 0 || index >= static_cast<int>(m_result->samples.size())) return;
  const TrajectorySample& s = m_result->samples[static_cast<std::size_t>(index)];
  if (m_robot.dof() == s.q.size()) emit poseToShow(m_robot, s.q);
}

void TrajectoryPanel::updateCursor(int index) {
  if (!m_result || index < 0 || index >= static_cast<int>(m_result->samples.size())) {
    m_timeLabel->clear();
    return;
  }
  const TrajectorySample& s = m_result->samples[static_cast<std::size_t>(index)];
  m_timeLabel->setText(tr("t = %1 s").arg(QLocale().toString(s.time, 'f', 3)));
  // The cursor: the last series, a vertical line at the time shown.
  const auto all = m_chart->series();
  if (!all.isEmpty())
    if (auto* cursor = qobject_cast<QLineSeries*>(all.last()); cursor && cursor->name().isEmpty()) {
      const auto axes = m_chart->axes(Qt::Vertical);
      if (!axes.isEmpty()) {
        const auto* y = static_cast<QValueAxis*>(axes.first());
        cursor->replace(QList<QPointF>{{s.time, y->min()}, {s.time, y->max()}});
      }
    }
}

void TrajectoryPanel::plot() {
  m_chart->removeAllSeries();
  for (QAbstractAxis* a : m_chart->axes())
    m_chart->removeAxis(a);
  m_violationMarkers = 0;
  if (!m_result || m_result->samples.empty()) return;
  const TrajectoryResult& r = *m_result;
  const int which = m_plotChoice->currentIndex();
  const int n = m_robot.dof();
  const std::size_t N = r.samples.size();
  const std::size_t stride = std::max<std::size_t>(1, (N + kMaxPlotted - 1) / kMaxPlotted);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto value = [&](const TrajectorySample& s, int j) {
    switch (which) {
    case 0: return s.q(j);
    case 1: return s.qd(j);
    case 2: return s.tau(j);
    default: return s.indices.value(kAllIndices[static_cast<std::size_t>(which - 3)]);
    }
  };
  auto* x = new QValueAxis;
  x->setTitleText(tr("t [s]"));
  x->setRange(0.0, std::max(r.duration, 1e-9));
  auto* y = new QValueAxis;
  m_chart->addAxis(x, Qt::AlignBottom);
  m_chart->addAxis(y, Qt::AlignLeft);
  const auto attach = [&](QAbstractSeries* s) {
    m_chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  };
  const int curves = which < 3 ? n : 1;
  for (int j = 0; j < curves; ++j) {
    auto* series = new QLineSeries;
    series->setName(which < 3 ? tr("joint %1").arg(j + 1) : m_plotChoice->currentText());
    series->setPen(QPen(jointColour(j), 1.6));
    QList<QPointF> points;
    for (std::size_t i = 0; i < N; i += stride) {
      const double v = value(r.samples[i], j);
      if (!std::isfinite(v)) continue;
      points.append({r.samples[i].time, v});
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    series->replace(points);
    attach(series);
  }
  // Limits (dashed) and the samples beyond them (red).
  if (which >= 1 && which <= 2) {
    auto* beyond = new QScatterSeries;
    beyond->setName(tr("beyond the limit"));
    beyond->setColor(Qt::red);
    beyond->setMarkerSize(6.0);
    QList<QPointF> marks;
    for (int j = 0; j < n; ++j) {
      const Joint& joint = m_robot.joints[static_cast<std::size_t>(j)];
      const double limit = which == 1 ? joint.velocityLimit : joint.effortLimit;
      if (!std::isfinite(limit)) continue;
      for (const double side : {limit, -limit}) {
        auto* line = new QLineSeries;
        QPen pen(jointColour(j), 1.0, Qt::DashLine);
        line->setPen(pen);
        line->replace(QList<QPointF>{{0.0, side}, {r.duration, side}});
        attach(line);
        m_chart->legend()->markers(line).first()->setVisible(false);
        lo = std::min(lo, side);
        hi = std::max(hi, side);
      }
      for (const TrajectorySample& s : r.samples)
        if (std::abs(value(s, j)) > limit) marks.append({s.time, value(s, j)});
    }
    m_violationMarkers = static_cast<int>(marks.size());
    beyond->replace(marks);
    attach(beyond);
  }
  if (!(hi > lo)) {
    lo = std::isfinite(lo) ? lo - 1.0 : -1.0;
    hi = lo + 2.0;
  }
  const double pad = 0.05 * (hi - lo);
  y->setRange(lo - pad, hi + pad);
  y->setTitleText(which == 0 ? tr("q [rad | m]") : which == 1 ? tr("qd [rad/s | m/s]")
                                                  : which == 2 ? tr("τ [N m | N]")
                                                               : m_plotChoice->currentText());
  // Events that are not limits: vertical red lines at their times.
  for (const PathEvent& e : r.events) {
    if (e.kind == PathEvent::Kind::VelocityLimit || e.kind == PathEvent::Kind::EffortLimit) continue;
    auto* line = new QLineSeries;
    line->setPen(QPen(Qt::red, 1.0, Qt::DotLine));
    line->replace(QList<QPointF>{{e.time, lo - pad}, {e.time, hi + pad}});
    line->setName(QString::fromStdString(std::string(pathEventName(e.kind))));
    attach(line);
    m_chart->legend()->markers(line).first()->setVisible(false);
  }
  // The cursor at the time shown: unnamed, last.
  auto* cursor = new QLineSeries;
  cursor->setPen(QPen(QColor(90, 90, 90), 1.0));
  attach(cursor);
  m_chart->legend()->markers(cursor).first()->setVisible(false);
  updateCursor(m_time->value());
}

} // namespace ui
} // namespace ms
