#include "ui/design/design_plots.hpp"

#include "ui/common/file_dialogs.hpp"
#include "ui/common/live_plot.hpp"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineF>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {
namespace ui {
namespace {

constexpr std::size_t kPlotColumns = 4; // the criteria's plots of the best design, per row

QString indexLabel(std::size_t k) {
  const std::string_view name = indexName(kAllIndices[k]);
  return QString::fromLatin1(name.data(), static_cast<int>(name.size()));
}

} // namespace

DesignPlots::DesignPlots(QWidget* parent) : QTabWidget(parent) {
  setObjectName("designPlots");
  auto* convergence = new QWidget(this);
  auto* convergenceLayout = new QVBoxLayout(convergence);
  m_convergence = std::make_unique<LivePlot>(
      tr("Best fitness and its QEP per generation"),
      QStringList{tr("best fitness"), tr("QEP of the best [m²]")}, true, convergence);
  m_convergence->view->setObjectName("designConvergence");
  m_logScale = new QCheckBox(tr("Logarithmic scale"), convergence);
  m_logScale->setObjectName("designLogScale");
  m_logScale->setChecked(true);
  m_convergence->setLog(true);
  convergenceLayout->addWidget(m_convergence->view, 1);
  convergenceLayout->addWidget(m_logScale);
  addTab(convergence, tr("Convergence"));

  auto* indices = new QWidget(this);
  auto* grid = new QGridLayout(indices);
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    m_indexPlots[k] = std::make_unique<LivePlot>(
        QStringLiteral("%1 (%2)").arg(indexLabel(k), indexDirection(kAllIndices[k]) == Better::Lower
                                                         ? tr("lower is better")
                                                         : tr("higher is better")),
        QStringList{indexLabel(k)}, false, indices);
    grid->addWidget(m_indexPlots[k]->view, static_cast<int>(k / kPlotColumns),
                    static_cast<int>(k % kPlotColumns));
  }
  addTab(indices, tr("Indices of the best"));

  m_population =
      std::make_unique<LivePlot>(tr("Fitness of each generation"),
                                 QStringList{tr("mean"), tr("standard deviation")}, false, this);
  addTab(m_population->view, tr("Population"));

  auto* pareto = new QWidget(this);
  auto* paretoLayout = new QVBoxLayout(pareto);
  m_frontView = new QChartView(new QChart, pareto);
  m_frontView->setObjectName("designParetoView");
  m_frontView->chart()->setTitle(tr("NSGA-II: the non-dominated designs of the last generation"));
  m_frontView->chart()->legend()->hide();
  m_frontView->setRenderHint(QPainter::Antialiasing);
  m_frontSeries = new QScatterSeries;
  m_frontSeries->setMarkerSize(9);
  m_frontView->chart()->addSeries(m_frontSeries);
  m_chosenSeries = new QScatterSeries; // the chosen design, drawn over its point
  m_chosenSeries->setMarkerSize(15);
  m_chosenSeries->setColor(QColor(230, 120, 20));
  m_chosenSeries->setBorderColor(Qt::black);
  m_frontView->chart()->addSeries(m_chosenSeries);
  m_frontX = new QComboBox(pareto);
  m_frontY = new QComboBox(pareto);
  m_frontX->setObjectName("designParetoX");
  m_frontY->setObjectName("designParetoY");
  for (QComboBox* c : {m_frontX, m_frontY}) {
    c->addItem(tr("QEP"), -1);
    for (std::size_t k = 0; k < kIndexCount; ++k)
      c->addItem(indexLabel(k), static_cast<int>(k));
  }
  m_frontY->setCurrentIndex(1);
  m_frontInfo = new QLabel(tr("Click a point to show that design in 3D."), pareto);
  m_frontInfo->setWordWrap(true);
  auto* axes = new QHBoxLayout;
  axes->addWidget(new QLabel(tr("x:"), pareto));
  axes->addWidget(m_frontX);
  axes->addWidget(new QLabel(tr("y:"), pareto));
  axes->addWidget(m_frontY);
  axes->addStretch();
  paretoLayout->addLayout(axes);
  paretoLayout->addWidget(m_frontView, 1);
  paretoLayout->addWidget(m_frontInfo);
  addTab(pareto, tr("Pareto front"));

  auto* exportButton = new QPushButton(tr("Export Plot…"), this);
  exportButton->setObjectName("designExportPlot");
  setCornerWidget(exportButton);

  connect(m_logScale, &QCheckBox::toggled, this, [this](bool on) { m_convergence->setLog(on); });
  connect(this, &QTabWidget::currentChanged, this, &DesignPlots::syncVisible);
  for (QComboBox* c : {m_frontX, m_frontY})
    connect(c, &QComboBox::currentIndexChanged, this, &DesignPlots::drawFront);
  connect(m_frontSeries, &QScatterSeries::clicked, this, [this](const QPointF& p) {
    // The nearest point on screen.
    const QPointF at = m_frontView->chart()->mapToPosition(p, m_frontSeries);
    int best = -1;
    double bestDistance = 0.0;
    const auto points = m_frontSeries->points();
    for (int i = 0; i < points.size(); ++i) {
      const QPointF q = m_frontView->chart()->mapToPosition(points[i], m_frontSeries);
      const double d = QLineF(at, q).length();
      if (best < 0 || d < bestDistance) {
        best = i;
        bestDistance = d;
      }
    }
    if (best >= 0) emit frontPointClicked(best);
  });
  connect(exportButton, &QPushButton::clicked, this, [this] {
    const QString path = saveFileName(this, tr("Export Plot"), "plot.png",
                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty()) return;
    QString error;
    if (!exportPlot(path, &error)) QMessageBox::warning(this, tr("Export Plot"), error);
  });
}

DesignPlots::~DesignPlots() = default;

void DesignPlots::clear(int generations) {
  resetCurves(generations);
  m_plotted = 0;
  m_chosen = -1;
  setFront({});
}

void DesignPlots::resetCurves(int generations) {
  m_total = generations;
  m_convergence->reset(generations);
  for (auto& p : m_indexPlots)
    p->reset(generations);
  m_population->reset(generations);
  drawOverlays();
}

void DesignPlots::setOverlays(std::vector<std::pair<QString, std::vector<GenerationReport>>> runs) {
  m_overlays = std::move(runs);
  drawOverlays();
}

void DesignPlots::drawOverlays() {
  m_convergence->removeExtraSeries();
  int longest = m_total;
  for (const auto& [label, history] : m_overlays) {
    const std::size_t s = m_convergence->addExtraSeries(label);
    for (const GenerationReport& r : history)
      m_convergence->add(s, r.generation, r.bestFitness);
    if (!history.empty()) longest = std::max(longest, history.back().generation + 1);
  }
  m_convergence->setGenerations(longest);
  m_convergence->sync();
}

void DesignPlots::syncVisible() {
  QWidget* page = currentWidget();
  if (page && page->isAncestorOf(m_convergence->view)) m_convergence->sync();
  if (page && page->isAncestorOf(m_indexPlots[0]->view))
    for (auto& p : m_indexPlots)
      p->sync();
  if (page == m_population->view) m_population->sync();
}

void DesignPlots::append(const QVector<GenerationReport>& batch, int total) {
  if (batch.isEmpty()) return;
  if (m_plotted == 0) {
    resetCurves(total);
  } else if (total != m_total) {
    m_total = total;
    for (auto& p : m_indexPlots)
      p->setGenerations(total);
    m_population->setGenerations(total);
    drawOverlays(); // the convergence plot spans the overlaid runs too
  }
  // A logarithmic axis cannot show the weighted fitness once it turns negative.
  if (m_logScale->isChecked() &&
      std::any_of(batch.begin(), batch.end(),
                  [](const GenerationReport& r) { return !(r.bestFitness > 0); })) {
    m_logScale->setChecked(false);
    emit message(tr("The best fitness is not positive: the convergence plot is now linear."));
  }
  for (const GenerationReport& r : batch) {
    const double g = r.generation;
    m_convergence->add(0, g, r.bestFitness);
    m_convergence->add(1, g, r.best.qep);
    for (std::size_t k = 0; k < kIndexCount; ++k)
      m_indexPlots[k]->add(0, g, r.best.indices[k]);
    m_population->add(0, g, r.meanFitness);
    m_population->add(1, g, r.spread);
  }
  m_plotted += static_cast<int>(batch.size());
  syncVisible();
  if (!batch.back().pareto.empty()) setFront(batch.back().pareto);
}

void DesignPlots::setFront(const std::vector<ParetoPoint>& front) {
  m_front = front;
  if (m_chosen >= static_cast<int>(front.size())) m_chosen = -1;
  drawFront();
}

void DesignPlots::drawFront() {
  const int xi = m_frontX->currentData().toInt(), yi = m_frontY->currentData().toInt();
  auto value = [](const ParetoPoint& p, int i) {
    return i < 0 ? p.evaluation.qep : p.evaluation.indices[static_cast<std::size_t>(i)];
  };
  QList<QPointF> points;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const ParetoPoint& p : m_front) {
    const double x = value(p, xi), y = value(p, yi);
    points.append(QPointF(x, y));
    if (std::isfinite(x) && std::isfinite(y)) {
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  QChart* chart = m_frontView->chart();
  for (QAbstractAxis* axis : chart->axes())
    chart->removeAxis(axis), delete axis;
  m_frontSeries->replace(points);
  auto* x = new QValueAxis;
  auto* y = new QValueAxis;
  x->setTitleText(m_frontX->currentText());
  y->setTitleText(m_frontY->currentText());
  x->setLabelFormat("%.3g");
  y->setLabelFormat("%.3g");
  if (std::isfinite(x0)) {
    // A margin around the points, not below zero: QEP and every index are >= 0.
    const auto range = [](QValueAxis* axis, double lo, double hi) {
      const double pad = hi > lo ? 0.05 * (hi - lo) : std::abs(lo) * 0.05 + 1e-12;
      axis->setRange(lo >= 0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad);
    };
    range(x, x0, x1);
    range(y, y0, y1);
  }
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (QScatterSeries* series : {m_frontSeries, m_chosenSeries}) {
    series->attachAxis(x);
    series->attachAxis(y);
  }
  highlight();
}

void DesignPlots::highlight() {
  const auto points = m_frontSeries->points();
  if (m_chosen >= 0 && m_chosen < points.size())
    m_chosenSeries->replace(QList<QPointF>{points[m_chosen]});
  else
    m_chosenSeries->clear();
}

std::optional<QPointF> DesignPlots::highlighted() const {
  if (m_chosenSeries->count() == 0) return std::nullopt;
  return m_chosenSeries->at(0);
}

int DesignPlots::frontPoints() const {
  return static_cast<int>(m_frontSeries->count());
}

bool DesignPlots::choose(int i, std::size_t waypoints) {
  if (i < 0 || i >= static_cast<int>(m_front.size())) return false;
  m_chosen = i;
  highlight();
  const ParetoPoint& p = m_front[static_cast<std::size_t>(i)];
  QStringList values;
  values << tr("QEP %1").arg(p.evaluation.qep, 0, 'g', 3)
         << tr("%1 of %2 waypoints").arg(p.evaluation.reached).arg(waypoints);
  for (std::size_t k = 0; k < kIndexCount; ++k)
    values << QStringLiteral("%1 %2").arg(indexLabel(k)).arg(p.evaluation.indices[k], 0, 'g', 4);
  if (p.evaluation.gci && !std::isnan(*p.evaluation.gci))
    values << QStringLiteral("GCI %1").arg(*p.evaluation.gci, 0, 'g', 4);
  if (p.evaluation.pathEvents)
    values << tr("%n path event(s)", nullptr, *p.evaluation.pathEvents);
  m_frontInfo->setText(
      tr("Design %1 of the front: %2.").arg(i + 1).arg(values.join(QStringLiteral(", "))));
  return true;
}

bool DesignPlots::exportPlot(const QString& path, QString* error) const {
  QWidget* page = currentWidget();
  const bool svg = QFileInfo(path).suffix().compare("svg", Qt::CaseInsensitive) == 0;
  bool ok = false;
  if (svg) {
    QSvgGenerator generator;
    generator.setFileName(path + ".part");
    generator.setSize(page->size());
    generator.setViewBox(QRect(QPoint(0, 0), page->size()));
    generator.setTitle(tabText(currentIndex()));
    {
      QPainter painter;
      ok = painter.begin(&generator);
      if (ok) page->render(&painter);
    }
    ok = ok && (!QFileInfo::exists(path) || QFile::remove(path)) &&
         QFile::rename(path + ".part", path);
  } else {
    ok = page->grab().save(path, "PNG");
  }
  if (!ok && error) *error = tr("Cannot write %1").arg(path);
  return ok;
}

} // namespace ui
} // namespace ms
