#include "ui/analysis/analysis_panel.hpp"

#include "ui/analysis/analysis_model.hpp"
#include "ui/robot/table_models.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QTableView>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

namespace ms {
namespace ui {

AnalysisPanel::AnalysisPanel(AnalysisModel* model, QWidget* parent)
    : QWidget(parent), m_model(model) {
  auto* al = new QVBoxLayout(this);
  m_status = new QLabel(tr("No analysis yet."));
  m_status->setWordWrap(true);
  al->addWidget(m_status);
  auto* sl = new QHBoxLayout;
  sl->addWidget(new QLabel(tr("Pose at waypoint:")));
  m_slider = new QSlider(Qt::Horizontal);
  m_slider->setRange(0, 0);
  connect(m_slider, &QSlider::valueChanged, this, &AnalysisPanel::waypointChanged);
  sl->addWidget(m_slider);
  m_waypointLabel = new QLabel;
  m_waypointLabel->setObjectName("waypointNumber");
  sl->addWidget(m_waypointLabel);
  al->addLayout(sl);
  auto showNumber = [this] {
    const int n = m_model->result() ? static_cast<int>(m_model->result()->analysis.waypoints.size()) : 0;
    m_waypointLabel->setText(n > 0 ? tr("%1 of %2").arg(m_slider->value() + 1).arg(n) : QString());
  };
  connect(m_slider, &QSlider::valueChanged, this, showNumber);
  connect(m_slider, &QSlider::rangeChanged, this, showNumber);
  m_table = makeTableView(m_model, this);
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& i) {
            if (i.isValid()) m_slider->setValue(i.row());
          });
  al->addWidget(m_table);
  auto* pl = new QHBoxLayout;
  pl->addWidget(new QLabel(tr("Plot:")));
  m_plotIndex = new QComboBox;
  for (Index k : kAllIndices)
    m_plotIndex->addItem(AnalysisModel::indexText(k));
  pl->addWidget(m_plotIndex, 1);
  al->addLayout(pl);
  m_plot = new QChartView;
  m_plot->setMinimumHeight(180);
  m_plot->setRenderHint(QPainter::Antialiasing);
  al->addWidget(m_plot);
  connect(m_plotIndex, &QComboBox::currentIndexChanged, this, [this] {
    if (const AnalysisResult* r = m_model->result()) plot(*r);
  });
}

void AnalysisPanel::showBusy() {
  m_status->setText(tr("Analysing…"));
}

QString AnalysisPanel::showResult(const std::shared_ptr<const AnalysisResult>& result) {
  if (result) m_model->setResult(result);
  const AnalysisResult* r = m_model->result();
  if (!r) return {};
  if (!r->error.isEmpty()) {
    m_status->setText(tr("Analysis failed: %1").arg(r->error));
  } else if (r->task.waypoints.empty()) {
    m_status->setText(tr("The task has no waypoints: add some in the Task dock."));
  } else {
    const TaskAnalysis& ta = r->analysis;
    QString text = tr("%1: %2 of %3 waypoints reached.")
                       .arg(QString::fromStdString(ta.robot))
                       .arg(ta.reachedCount)
                       .arg(ta.waypoints.size());
    if (ta.lengthNeeded)
      text += ' ' + tr("Characteristic length L = %1 m.").arg(ta.characteristicLength, 0, 'g', 4);
    const int n = static_cast<int>(ta.waypoints.size());
    if (ta.closedFormCount == n)
      text += ' ' + tr("IK in closed form, every branch (%1).").arg(QString::fromStdString(ta.ikFamily));
    else if (ta.closedFormCount > 0)
      text += ' ' + tr("IK in closed form at %1 of %2 waypoints (%3), numeric at the others.")
                        .arg(ta.closedFormCount)
                        .arg(n)
                        .arg(QString::fromStdString(ta.ikFamily));
    else if (!ta.ikFamily.empty())
      text += ' ' + tr("Numeric IK: these waypoints' rows have no finite solution set for this "
                       "arm (redundant).");
    else
      text += ' ' + tr("Numeric IK (no closed form for this structure).");
    int singular = 0;
    for (const WaypointAnalysis& w : ta.waypoints)
      singular += w.indices.flags.jacobianSingular;
    if (singular > 0)
      text +=
          ' ' + tr("The task Jacobian is singular at %1 of the waypoints (CN infinite, KM zero).")
                    .arg(singular);
    bool massSingular = false;
    for (const WaypointAnalysis& w : ta.waypoints)
      massSingular = massSingular || w.indices.flags.massMatrixSingular;
    if (massSingular)
      text += ' ' + tr("DM is undefined: M(q) is singular (a joint moves no inertia).");
    m_status->setText(text);
  }
  plot(*r);
  m_slider->setRange(0, std::max(0, static_cast<int>(r->analysis.waypoints.size()) - 1));
  return m_status->text();
}

void AnalysisPanel::plot(const AnalysisResult& result) {
  const AnalysisResult* r = &result;
  auto* chart = new QChart;
  chart->legend()->hide();
  const Index k = kAllIndices[static_cast<std::size_t>(std::max(m_plotIndex->currentIndex(), 0))];
  auto* series = new QLineSeries;
  series->setPointsVisible(true);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t w = 0; w < r->analysis.waypoints.size(); ++w) {
    const double v = r->analysis.waypoints[w].indices.value(k);
    if (!std::isfinite(v)) continue;
    series->append(static_cast<double>(w + 1), v);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (series->count() == 0)
    chart->setTitle(
        tr("Nothing to plot: %1 is infinite or undefined at every waypoint.")
            .arg(QString::fromLatin1(indexName(k).data(), static_cast<int>(indexName(k).size()))));
  chart->addSeries(series);
  auto* ax = new QValueAxis;
  ax->setTitleText(tr("waypoint"));
  ax->setLabelFormat("%d");
  ax->setRange(1, std::max<double>(2, static_cast<double>(r->analysis.waypoints.size())));
  ax->setTickCount(std::clamp(static_cast<int>(r->analysis.waypoints.size()), 2, 11));
  auto* ay = new QValueAxis;
  ay->setLabelFormat("%.4g"); // not Qt's default, which prints 699382798.2
  ay->setTitleText(QString::fromLatin1(indexName(k).data(), static_cast<int>(indexName(k).size())));
  if (std::isfinite(lo)) ay->setRange(lo - 0.05 * (hi - lo + 1e-12), hi + 0.05 * (hi - lo + 1e-12));
  chart->addAxis(ax, Qt::AlignBottom);
  chart->addAxis(ay, Qt::AlignLeft);
  series->attachAxis(ax);
  series->attachAxis(ay);
  QChart* old = m_plot->chart();
  m_plot->setChart(chart);
  delete old;

}

int AnalysisPanel::waypoint() const {
  return m_slider->value();
}

void AnalysisPanel::setWaypoint(int index) {
  m_slider->setValue(index);
}

void AnalysisPanel::stepWaypoint() {
  const int n = m_slider->maximum() + 1;
  if (n > 0) m_slider->setValue((m_slider->value() + 1) % n);
}

int AnalysisPanel::waypointCount() const {
  const AnalysisResult* r = m_model->result();
  return r ? static_cast<int>(r->analysis.waypoints.size()) : 0;
}

} // namespace ui
} // namespace ms
