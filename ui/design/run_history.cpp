#include "ui/design/run_history.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace ms {
namespace ui {

RunHistory::RunHistory(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_table = new QTableWidget(0, 7, this);
  m_table->setObjectName("designRuns");
  m_table->setHorizontalHeaderLabels({tr("Run"), tr("Algorithm"), tr("Template"),
                                      tr("Generations"), tr("Best fitness"), tr("QEP [m²]"),
                                      tr("Designed robot")});
  m_table->horizontalHeaderItem(0)->setToolTip(
      tr("Tick a run to draw its best fitness in the convergence plot over the shown run's"));
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_compare = new QPushButton(tr("Compare"), this);
  m_compare->setObjectName("designCompareRuns");
  m_compare->setToolTip(tr("Compare the selected runs' designed robots and their templates "
                           "in the Comparison dock"));
  m_delete = new QPushButton(tr("Delete"), this);
  m_delete->setObjectName("designDeleteRun");
  m_delete->setToolTip(tr("Remove the selected runs from the project (their robots stay)"));
  auto* buttons = new QHBoxLayout;
  buttons->addStretch();
  buttons->addWidget(m_compare);
  buttons->addWidget(m_delete);
  layout->addWidget(m_table, 1);
  layout->addLayout(buttons);

  connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
    if (m_filling) return;
    const QList<int> chosen = selected();
    if (chosen.size() == 1) emit runChosen(chosen.front());
    emit selectionChanged();
  });
  connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (m_filling || item->column() != 0) return;
    QList<int> ticked;
    for (int r = 0; r < m_table->rowCount(); ++r)
      if (m_table->item(r, 0)->checkState() == Qt::Checked) ticked << r;
    emit overlaidChanged(ticked);
  });
  connect(m_compare, &QPushButton::clicked, this, [this] { emit compareRequested(selected()); });
  connect(m_delete, &QPushButton::clicked, this, [this] {
    QList<int> chosen = selected();
    std::sort(chosen.begin(), chosen.end(), std::greater<>());
    emit deleteRequested(chosen);
  });
}

void RunHistory::fill(const std::vector<DesignRun>& runs, const QList<int>& overlaid, int shown) {
  m_filling = true;
  const QLocale locale;
  m_table->setRowCount(static_cast<int>(runs.size()));
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    const DesignRun& run = runs[static_cast<std::size_t>(i)];
    const bool ran = !run.history.empty();
    const QString generations =
        ran ? QString::number(generationsRun(run.history)) +
                  (run.stopped ? tr(" (stopped)") : QString())
            : tr("not run");
    const std::string_view algorithm = algorithmTitle(run.settings.algorithm);
    const QStringList cells{
        QString::number(i + 1),
        QString::fromLatin1(algorithm.data(), static_cast<int>(algorithm.size())),
        QString::fromStdString(run.settings.templateRobot),
        generations,
        ran ? locale.toString(run.bestFitness, 'g', 4) : QString(),
        ran ? locale.toString(run.best.qep, 'g', 3) : QString(),
        QString::fromStdString(run.resultRobot)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == 0) {
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(overlaid.contains(i) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(tr("Run %1: tick to overlay its convergence")
                             .arg(QString::fromStdString(run.id)));
      }
      m_table->setItem(i, c, item);
    }
  }
  if (shown >= 0 && shown < m_table->rowCount()) m_table->selectRow(shown);
  m_filling = false;
}

void RunHistory::select(int index) {
  const QSignalBlocker block(m_table);
  m_filling = true;
  m_table->selectRow(index);
  m_filling = false;
}

void RunHistory::clearSelection() {
  m_table->clearSelection();
}

QList<int> RunHistory::selected() const {
  QList<int> rows;
  for (const QModelIndex& i : m_table->selectionModel()->selectedRows())
    rows << i.row();
  std::sort(rows.begin(), rows.end());
  return rows;
}

void RunHistory::updateButtons(int runningRun) {
  const QList<int> chosen = selected();
  m_compare->setEnabled(!chosen.isEmpty());
  m_delete->setEnabled(!chosen.isEmpty() && !(runningRun >= 0 && chosen.contains(runningRun)));
  m_table->setEnabled(true);
}

} // namespace ui
} // namespace ms
