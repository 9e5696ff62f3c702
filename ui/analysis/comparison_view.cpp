#include "ui/analysis/comparison_view.hpp"
#include "ui/common/file_dialogs.hpp"

#include "io/project_file.hpp"
#include "search/run_control.hpp"
#include "trajectory/trajectory.hpp"
#include "ui/analysis/analysis_model.hpp"
#include "ui/analysis/analysis_settings.hpp"
#include "ui/common/units.hpp"
#include "ui/common/project_document.hpp"

#include <QBrush>
#include <QColor>
#include <QFileDialog>
#include <QFont>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace ms {
namespace ui {

namespace {

QString latin1(std::string_view s) {
  return QString::fromLatin1(s.data(), static_cast<int>(s.size()));
}

} // namespace

ComparisonModel::ComparisonModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonModel::setAnalyses(std::vector<TaskAnalysis> analyses,
                                  std::vector<std::optional<TrajectoryResult>> plans) {
  // Throws before anything changes. The comparison points into the vector's elements, which
  // moving the vector keeps where they are.
  Comparison c = compareAnalyses(analyses);
  if (plans.size() != analyses.size()) plans.clear();
  beginResetModel();
  m_analyses = std::move(analyses);
  m_comparison = std::move(c);
  m_plans = std::move(plans);
  std::vector<const TrajectoryResult*> pointers;
  for (const auto& p : m_plans)
    pointers.push_back(p ? &*p : nullptr);
  m_paths = comparePaths(pointers);
  endResetModel();
}

int ComparisonModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || m_analyses.empty()
             ? 0
             : waypointRows() + kRows + (m_plans.empty() ? 0 : kPathRows);
}

int ComparisonModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : FirstRobot + static_cast<int>(m_analyses.size());
}

bool ComparisonModel::isBest(int row, int column) const {
  const int r = column - FirstRobot;
  if (r < 0 || r >= static_cast<int>(m_analyses.size()) || row < 0 || row >= rowCount())
    return false;
  const std::size_t robot = static_cast<std::size_t>(r);
  if (row >= waypointRows() + kRows) { // the path rows
    const int p = row - waypointRows() - kRows;
    if (p == 0) return false;
    if (p == 1) return m_paths.bestDuration[robot];
    return m_paths.bestMean[static_cast<std::size_t>(p - 2)][robot];
  }
  const std::size_t k = static_cast<std::size_t>(row % kRows);
  if (row >= waypointRows()) return m_comparison.bestMean[k][robot];
  return m_comparison.best[static_cast<std::size_t>(row / kRows)][k][robot];
}

QVariant ComparisonModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (section >= FirstRobot && section < columnCount()) {
    const TaskAnalysis& a = m_analyses[static_cast<std::size_t>(section - FirstRobot)];
    if (role == Qt::DisplayRole)
      return tr("%1\n(%2 of %3 reached)")
          .arg(QString::fromStdString(a.robot))
          .arg(a.reachedCount)
          .arg(a.waypoints.size());
    return {};
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
  case WaypointColumn: return tr("Waypoint");
  case IndexColumn: return tr("Index");
  case BetterColumn: return tr("Better");
  }
  return {};
}

QVariant ComparisonModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || m_analyses.empty()) return {};
  const int row = index.row(), column = index.column();
  if (row >= waypointRows() + kRows) return pathData(row - waypointRows() - kRows, column, role);
  const bool mean = row >= waypointRows();
  const Index k = kAllIndices[static_cast<std::size_t>(row % kRows)];
  if (role == Qt::ToolTipRole && column <= BetterColumn) return AnalysisModel::indexText(k);
  if (column == WaypointColumn) {
    if (role != Qt::DisplayRole) return {};
    if (row % kRows != 0) return {};
    return mean ? tr("mean") : QString::number(row / kRows + 1);
  }
  if (column == IndexColumn) return role == Qt::DisplayRole ? latin1(indexName(k)) : QVariant{};
  if (column == BetterColumn) {
    if (role != Qt::DisplayRole) return {};
    return indexDirection(k) == Better::Lower ? tr("lower ↓") : tr("higher ↑");
  }
  const TaskAnalysis& a = m_analyses[static_cast<std::size_t>(column - FirstRobot)];
  const bool best = isBest(row, column);
  switch (role) {
  case Qt::DisplayRole: {
    if (mean) {
      const IndexSummary& s = a.summary[static_cast<std::size_t>(row % kRows)];
      return s.count ? displayNumber(s.mean) : tr("none");
    }
    const WaypointAnalysis& w = a.waypoints[static_cast<std::size_t>(row / kRows)];
    if (w.status != IkStatus::Converged) return AnalysisModel::statusText(w.status);
    return displayNumber(w.indices.value(k));
  }
  case Qt::FontRole: {
    if (!best) return {};
    QFont f;
    f.setBold(true);
    return f;
  }
  case Qt::BackgroundRole: return best ? QBrush(QColor(198, 239, 206)) : QVariant{};
  case Qt::TextAlignmentRole: return int(Qt::AlignRight | Qt::AlignVCenter);
  case Qt::AccessibleDescriptionRole: return best ? tr("best of the robots") : QVariant{};
  }
  return {};
}

QVariant ComparisonModel::pathData(int p, int column, int role) const {
  if (column == WaypointColumn)
    return role == Qt::DisplayRole && p == 0 ? tr("path") : QVariant{};
  const bool indexRow = p >= 2;
  const Index k = kAllIndices[static_cast<std::size_t>(std::max(p - 2, 0))];
  if (column == IndexColumn) {
    if (role == Qt::ToolTipRole && indexRow) return tr("%1: its time mean along the path").arg(AnalysisModel::indexText(k));
    if (role != Qt::DisplayRole) return {};
    return p == 0 ? tr("feasible") : p == 1 ? tr("duration [s]") : tr("%1 mean").arg(latin1(indexName(k)));
  }
  if (column == BetterColumn) {
    if (role != Qt::DisplayRole || p == 0) return {};
    return p == 1 || indexDirection(k) == Better::Lower ? tr("lower ↓") : tr("higher ↑");
  }
  const std::size_t robot = static_cast<std::size_t>(column - FirstRobot);
  const TrajectoryResult* t = m_paths.results[robot];
  const bool best = isBest(waypointRows() + kRows + p, column);
  switch (role) {
  case Qt::DisplayRole:
    if (!t) return tr("not planned");
    if (p == 0) return t->feasible() ? tr("yes") : tr("no: %n event(s)", nullptr, static_cast<int>(t->events.size()));
    if (p == 1) return displayNumber(t->duration);
    return displayNumber(t->indices[static_cast<std::size_t>(p - 2)].mean);
  case Qt::ToolTipRole:
    if (t && p == 0 && !t->feasible()) return QString::fromStdString(t->events.front().message);
    return {};
  case Qt::FontRole: {
    if (!best) return {};
    QFont f;
    f.setBold(true);
    return f;
  }
  case Qt::BackgroundRole: return best ? QBrush(QColor(198, 239, 206)) : QVariant{};
  case Qt::TextAlignmentRole: return int(Qt::AlignRight | Qt::AlignVCenter);
  case Qt::AccessibleDescriptionRole: return best ? tr("best of the robots") : QVariant{};
  }
  return {};
}

ComparisonView::ComparisonView(ProjectDocument* doc, QWidget* parent)
    : QWidget(parent), m_doc(doc), m_model(new ComparisonModel(this)),
      m_robots(new QListWidget(this)), m_table(new QTableView(this)), m_status(new QLabel(this)) {
  setObjectName("comparisonView");
  m_robots->setObjectName("comparisonRobots");
  m_table->setObjectName("comparisonTable");
  m_table->setModel(m_model);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_status->setWordWrap(true);
  auto* exportButton = new QPushButton(tr("Export Table…"), this);
  exportButton->setObjectName("exportComparison");
  auto* side = new QWidget(this);
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  sideLayout->addWidget(new QLabel(tr("Robots to compare:"), side));
  sideLayout->addWidget(m_robots);
  sideLayout->addWidget(exportButton);
  auto* splitter = new QSplitter(this);
  splitter->addWidget(side);
  splitter->addWidget(m_table);
  splitter->setStretchFactor(1, 4);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(splitter);
  layout->addWidget(m_status);

  connect(&m_watcher, &QFutureWatcherBase::finished, this, &ComparisonView::onFinished);
  connect(m_robots, &QListWidget::itemChanged, this, [this] { refresh(); });
  connect(exportButton, &QPushButton::clicked, this, [this] {
    exportWithDialog(this, tr("Export Comparison"), tableFileFilters(),
                     [this](const QString& path, QString* error) { return exportTable(path, error); });
  });
  auto changed = [this] {
    fillRobotList();
    refresh();
  };
  connect(doc, &ProjectDocument::projectReset, this, [this, changed] {
    m_known.clear(); // a new project: every robot starts ticked
    m_robots->clear();
    changed();
  });
  connect(doc, &ProjectDocument::robotsChanged, this, changed);
  connect(doc, &ProjectDocument::robotChanged, this, [this] { refresh(); });
  connect(doc, &ProjectDocument::taskChanged, this, [this] { refresh(); });
  fillRobotList();
}

ComparisonView::~ComparisonView() {
  *m_cancel = true; // stops within a waypoint or a path sample
  m_watcher.waitForFinished();
}

void ComparisonView::fillRobotList() {
  const QStringList previous = chosenRobots();
  QSignalBlocker block(m_robots);
  m_robots->clear();
  QStringList known;
  for (const Robot& r : m_doc->project().robots) {
    const QString name = QString::fromStdString(r.name);
    auto* item = new QListWidgetItem(name, m_robots);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    const bool chosen = previous.contains(name) || !m_known.contains(name);
    item->setCheckState(chosen ? Qt::Checked : Qt::Unchecked);
    known << name;
  }
  m_known = known;
}

QStringList ComparisonView::chosenRobots() const {
  QStringList names;
  for (int i = 0; i < m_robots->count(); ++i)
    if (m_robots->item(i)->checkState() == Qt::Checked) names << m_robots->item(i)->text();
  return names;
}

void ComparisonView::setChosenRobots(const QStringList& names) {
  QSignalBlocker block(m_robots);
  for (int i = 0; i < m_robots->count(); ++i)
    m_robots->item(i)->setCheckState(names.contains(m_robots->item(i)->text()) ? Qt::Checked
                                                                               : Qt::Unchecked);
  refresh();
}

bool ComparisonView::busy() const {
  return m_watcher.isRunning();
}

void ComparisonView::refresh() {
  if (m_watcher.isRunning()) {
    m_pending = true;
    *m_cancel = true; // its answer is stale: onFinished() compares again
    return;
  }
  m_pending = false;
  std::vector<Robot> robots;
  const QStringList names = chosenRobots();
  for (const Robot& r : m_doc->project().robots)
    if (names.contains(QString::fromStdString(r.name))) robots.push_back(r);
  const Task task = m_doc->project().task;
  if (robots.empty() || task.waypoints.empty()) {
    m_model->setAnalyses({});
    m_status->setText(task.waypoints.empty() ? tr("The task has no waypoints.")
                                             : tr("Tick the robots to compare."));
    emit updated();
    return;
  }
  m_status->setText(tr("Analysing %n robot(s)…", nullptr, static_cast<int>(robots.size())));
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  AnalysisOptions options = windowAnalysisOptions();
  options.cancel = m_cancel.get();
  m_watcher.setFuture(QtConcurrent::run([robots, task, options, cancel = m_cancel] {
    auto out = std::make_shared<ComparisonResult>();
    for (const Robot& r : robots) {
      try {
        out->analyses.push_back(analyzeTask(r, task, options));
      } catch (const Cancelled&) { // a newer comparison, or the window closing, replaces it
        out->analyses.clear();
        return std::shared_ptr<const ComparisonResult>(out);
      } catch (const std::exception& e) {
        out->error = QObject::tr("robot '%1': %2")
                         .arg(QString::fromStdString(r.name), QString::fromStdString(e.what()));
        out->analyses.clear();
        break;
      }
    }
    // The task's timed path, when it has one: a plan per robot (nullopt where it cannot be made).
    if (task.path && !out->analyses.empty())
      for (const Robot& r : robots) {
        try {
          TrajectoryOptions planOptions;
          planOptions.cancel = cancel.get();
          out->plans.emplace_back(planTrajectory(r, task, planOptions));
        } catch (const Cancelled&) {
          out->plans.clear();
          out->analyses.clear();
          return std::shared_ptr<const ComparisonResult>(out);
        } catch (const std::exception&) {
          out->plans.emplace_back(std::nullopt);
        }
      }
    return std::shared_ptr<const ComparisonResult>(out);
  }));
}

void ComparisonView::onFinished() {
  const auto result = m_watcher.result();
  if (m_pending) {
    refresh();
    return;
  }
  m_model->setAnalyses(result->analyses, result->plans);
  m_status->setText(
      !result->error.isEmpty()
          ? tr("Cannot compare: %1").arg(result->error)
          : tr("The best value of each row is in bold on green; only robots that reach a waypoint "
               "compete there. Means are over the reached waypoints."));
  emit updated();
}

bool ComparisonView::exportTable(const QString& path, QString* error) const {
  return writeExport(path, [&] {
    if (m_model->analyses().empty()) throw std::invalid_argument("there is nothing to export");
    return comparisonTable(m_model->comparison(), tableFormatOfSuffix(path),
                           m_model->pathComparison());
  }, error);
}

} // namespace ui
} // namespace ms
