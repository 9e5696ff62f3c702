#include "ui/design/campaign_dialog.hpp"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <filesystem>
#include <set>

namespace ms {
namespace ui {
namespace {

/// Sorts by the number in Qt::UserRole (NaN and empty last), whatever its text.
class NumberItem : public QTableWidgetItem {
public:
  NumberItem(const QString& text, double value) : QTableWidgetItem(text) {
    setData(Qt::UserRole, value);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    const double a = data(Qt::UserRole).toDouble(), b = other.data(Qt::UserRole).toDouble();
    if (std::isnan(a) || std::isnan(b)) return !std::isnan(a) && std::isnan(b);
    return a < b;
  }
};

constexpr int kRowRole = Qt::UserRole + 1; // the summary row of a table row (column 0)
constexpr int kAutoRefreshMs = 5000;

QString stateText(JobState state) {
  switch (state) {
  case JobState::Pending: return CampaignDialog::tr("pending");
  case JobState::Running: return CampaignDialog::tr("running");
  case JobState::Interrupted: return CampaignDialog::tr("interrupted");
  case JobState::Finished: return CampaignDialog::tr("finished");
  case JobState::Failed: return CampaignDialog::tr("failed");
  }
  return {};
}

QString number(double v) {
  return std::isfinite(v) ? QString::number(v, 'g', 5) : CampaignDialog::tr("undefined");
}

} // namespace

CampaignDialog::CampaignDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("campaignDialog");
  setWindowTitle(tr("Design Campaign"));
  m_status = new QLabel(this);
  m_status->setObjectName("campaignStatus");
  m_status->setWordWrap(true);
  m_table = new QTableWidget(this);
  m_table->setObjectName("campaignTable");
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->hide();
  m_table->setSortingEnabled(true);
  m_table->horizontalHeader()->setSortIndicator(0, Qt::AscendingOrder); // the plan's order
  m_refresh = new QPushButton(tr("&Refresh"), this);
  m_refresh->setObjectName("campaignRefresh");
  m_add = new QPushButton(tr("&Add to Project and Compare"), this);
  m_add->setObjectName("campaignAdd");
  m_add->setToolTip(tr("Adds the selected finished jobs' designed robots to the project (one "
                       "undo step) and compares them in the Comparison dock, on the "
                       "project's task"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  buttons->addButton(m_refresh, QDialogButtonBox::ActionRole);
  buttons->addButton(m_add, QDialogButtonBox::ActionRole);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_refresh, &QPushButton::clicked, this, &CampaignDialog::refresh);
  connect(m_add, &QPushButton::clicked, this, [this] {
    if (!chosenDesigns().empty()) emit addRequested();
  });
  connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &CampaignDialog::updateButtons);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_status);
  layout->addWidget(m_table, 1);
  layout->addWidget(buttons);
  m_timer = new QTimer(this);
  m_timer->setInterval(kAutoRefreshMs);
  connect(m_timer, &QTimer::timeout, this, &CampaignDialog::refresh);
  resize(1000, 520);
  updateButtons();
}

bool CampaignDialog::open(const QString& folder, QString* error) {
  const std::filesystem::path dir = folder.toStdString();
  try {
    if (QFileInfo::exists(QDir(folder).filePath("manifest.json"))) {
      m_plan = loadPlan(dir);
      m_summary = summarizeCampaign(dir, m_plan);
      m_live = true;
    } else if (QFileInfo::exists(QDir(folder).filePath("summary.json"))) {
      m_summary = readSummary(dir);
      m_plan = CampaignPlan{};
      m_live = false;
    } else {
      if (error)
        *error = tr("%1 is neither a campaign folder (with manifest.json) nor a merged summary "
                    "(with summary.json).")
                     .arg(folder);
      return false;
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  m_folder = folder;
  setWindowTitle(tr("Design Campaign %1").arg(QString::fromStdString(m_summary.campaign)));
  m_refresh->setEnabled(m_live);
  fill();
  return true;
}

void CampaignDialog::refresh() {
  if (!m_live) return;
  try {
    // Only the unfinished jobs: a finished job's result never changes.
    refreshSummary(m_summary, m_folder.toStdString(), m_plan);
  } catch (const std::exception& e) {
    m_status->setText(tr("Cannot read the campaign again: %1").arg(QString::fromStdString(e.what())));
    m_timer->stop();
    return;
  }
  fill();
}

QString CampaignDialog::statusText() const { return m_status->text(); }

void CampaignDialog::fill() {
  // Keep the selection (by job) and the sort across a refresh.
  std::set<std::string> selected;
  for (const QModelIndex& i : m_table->selectionModel()->selectedRows())
    selected.insert(i.data(Qt::DisplayRole).toString().toStdString());
  const int sortColumn = m_table->horizontalHeader()->sortIndicatorSection();
  const Qt::SortOrder sortOrder = m_table->horizontalHeader()->sortIndicatorOrder();
  m_table->setSortingEnabled(false);
  m_table->clear();

  QStringList header{tr("Job")};
  for (const std::string& axis : m_summary.varying) {
    QString name = QString::fromStdString(axis);
    header << name.left(1).toUpper() + name.mid(1);
  }
  const int first = static_cast<int>(header.size());
  header << tr("State") << tr("Generations") << tr("Reached") << tr("QEP") << tr("Fitness");
  for (Index i : kAllIndices)
    header << QString::fromStdString(std::string(indexName(i)));
  header << tr("Message");
  m_table->setColumnCount(static_cast<int>(header.size()));
  m_table->setHorizontalHeaderLabels(header);
  m_table->setRowCount(static_cast<int>(m_summary.rows.size()));

  const std::vector<RowBests> bests = rowBests(m_summary); // as the merged tables mark them
  QFont bold = m_table->font();
  bold.setBold(true);

  for (int row = 0; row < static_cast<int>(m_summary.rows.size()); ++row) {
    const CampaignRow& r = m_summary.rows[static_cast<std::size_t>(row)];
    auto* job = new QTableWidgetItem(QString::fromStdString(r.job));
    job->setData(kRowRole, row);
    m_table->setItem(row, 0, job);
    for (std::size_t a = 0; a < m_summary.varying.size(); ++a) {
      QString value;
      for (const auto& [axis, v] : r.labels)
        if (axis == m_summary.varying[a]) value = QString::fromStdString(v);
      m_table->setItem(row, 1 + static_cast<int>(a), new QTableWidgetItem(value));
    }
    auto* state = new QTableWidgetItem(stateText(r.state));
    if (r.state == JobState::Failed) state->setForeground(Qt::red);
    m_table->setItem(row, first, state);
    m_table->setItem(row, first + 1,
                     new NumberItem(QString("%1/%2").arg(r.generationsDone).arg(r.generations),
                                    r.generations > 0 ? double(r.generationsDone) / r.generations
                                                      : 0.0));
    const bool done = r.state == JobState::Finished;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto put = [&](int column, const QString& text, double key, bool best) {
      auto* item = new NumberItem(text, key);
      if (best) item->setFont(bold);
      m_table->setItem(row, column, item);
    };
    const RowBests& b = bests[static_cast<std::size_t>(row)];
    put(first + 2, done ? QString("%1/%2").arg(r.reached).arg(r.waypoints) : QString(),
        done ? r.reached : nan, b.reached);
    put(first + 3, done ? number(r.qep) : QString(), done ? r.qep : nan, b.qep);
    put(first + 4, done ? number(r.fitness) : QString(), done ? r.fitness : nan, b.fitness);
    for (std::size_t k = 0; k < kIndexCount; ++k)
      put(first + 5 + static_cast<int>(k), done ? number(r.indices[k]) : QString(),
          done ? r.indices[k] : nan, b.indices[k]);
    auto* message = new QTableWidgetItem(QString::fromStdString(r.message));
    message->setToolTip(QString::fromStdString(r.message));
    m_table->setItem(row, first + 5 + static_cast<int>(kIndexCount), message);
  }
  m_table->setSortingEnabled(true);
  if (sortColumn >= 0 && sortColumn < m_table->columnCount())
    m_table->sortItems(sortColumn, sortOrder);
  m_table->resizeColumnsToContents();
  for (int row = 0; row < m_table->rowCount(); ++row)
    if (selected.count(m_table->item(row, 0)->text().toStdString()))
      m_table->selectRow(row);

  QStringList counts;
  for (JobState s : {JobState::Finished, JobState::Running, JobState::Interrupted,
                     JobState::Failed, JobState::Pending})
    if (const std::size_t n = m_summary.count(s)) counts << QString("%1 %2").arg(n).arg(stateText(s));
  m_status->setText(tr("Campaign '%1' in %2 (%3): %4 jobs, %5. The best finished value of each "
                       "column is bold.")
                        .arg(QString::fromStdString(m_summary.campaign), m_folder,
                             m_live ? tr("campaign folder") : tr("merged summary"))
                        .arg(m_summary.rows.size())
                        .arg(counts.join(", ")));
  const bool unfinished = m_summary.count(JobState::Finished) < m_summary.rows.size();
  if (m_live && unfinished)
    m_timer->start();
  else
    m_timer->stop();
  updateButtons();
}

void CampaignDialog::selectJobs(const QStringList& jobs) {
  m_table->clearSelection();
  for (int row = 0; row < m_table->rowCount(); ++row)
    if (jobs.contains(m_table->item(row, 0)->text()))
      m_table->selectionModel()->select(m_table->model()->index(row, 0),
                                        QItemSelectionModel::Select | QItemSelectionModel::Rows);
}

std::vector<CampaignDialog::Chosen> CampaignDialog::chosenDesigns() const {
  std::vector<Chosen> out;
  for (int row = 0; row < m_table->rowCount(); ++row) {
    if (!m_table->selectionModel()->isRowSelected(row, {})) continue;
    const int index = m_table->item(row, 0)->data(kRowRole).toInt();
    const CampaignRow& r = m_summary.rows[static_cast<std::size_t>(index)];
    if (r.state == JobState::Finished && r.designed) out.push_back({*r.designed, r.task});
  }
  return out;
}

void CampaignDialog::updateButtons() {
  const std::size_t n = chosenDesigns().size();
  m_add->setEnabled(n > 0);
  m_add->setText(n > 1 ? tr("&Add %1 to Project and Compare").arg(n)
                       : tr("&Add to Project and Compare"));
}

} // namespace ui
} // namespace ms
