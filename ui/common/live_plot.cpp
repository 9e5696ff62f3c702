#include "ui/common/live_plot.hpp"

#include <QPainter>
#include <QPen>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {
namespace ui {

LivePlot::LivePlot(const QString& title, const QStringList& names, bool withLog, QWidget* parent)
    : view(new QChartView(new QChart, parent)) {
  QChart* chart = view->chart();
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(names.size() > 1);
  // No antialiasing: these redraw many times a second, and software rasterisers pay for it.
  view->setRenderHint(QPainter::Antialiasing, false);
  view->setMinimumSize(220, 160);
  x = new QValueAxis;
  x->setLabelFormat("%d");
  x->setTitleText(QObject::tr("generation"));
  chart->addAxis(x, Qt::AlignBottom);
  linear = new QValueAxis;
  linear->setLabelFormat("%.3g");
  chart->addAxis(linear, Qt::AlignLeft);
  logOffered = withLog;
  for (const QString& name : names) {
    auto* s = new QLineSeries;
    s->setName(name);
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(linear);
    series.push_back(s);
  }
  fixedSeries = series.size();
  data.resize(series.size());
  consumed.assign(series.size(), 0);
  reset(1);
}

std::size_t LivePlot::addExtraSeries(const QString& name) {
  auto* s = new QLineSeries;
  s->setName(name);
  view->chart()->addSeries(s);
  QPen pen = s->pen();
  pen.setStyle(Qt::DashLine);
  pen.setWidthF(1.5);
  s->setPen(pen);
  s->attachAxis(x);
  s->attachAxis(linear);
  series.push_back(s);
  data.emplace_back();
  consumed.push_back(0);
  view->chart()->legend()->setVisible(true);
  return series.size() - 1;
}

void LivePlot::removeExtraSeries() {
  while (series.size() > fixedSeries) {
    view->chart()->removeSeries(series.back());
    delete series.back();
    series.pop_back();
    data.pop_back();
    consumed.pop_back();
  }
  view->chart()->legend()->setVisible(fixedSeries > 1);
  redraw(); // the y range is that of the remaining points
}

void LivePlot::reset(int generations) {
  for (auto& d : data)
    d.clear();
  consumed.assign(series.size(), 0);
  for (QLineSeries* s : series)
    s->clear();
  stride = std::max(1, (generations + kMaxShown - 1) / kMaxShown);
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  x->setRange(0, std::max(1, generations));
}

void LivePlot::setGenerations(int generations) {
  x->setRange(0, std::max(1, generations));
}

void LivePlot::add(std::size_t s, double generation, double value) {
  data[s].append(QPointF(generation, value));
}

bool LivePlot::shows(const QPointF& p) const {
  return std::isfinite(p.y()) && (!log || p.y() > 0) && static_cast<long>(p.x()) % stride == 0;
}

namespace {

/// A recorded point as drawn: log10 of its value on the logarithmic scale.
QPointF drawn(const QPointF& p, bool log) {
  return log ? QPointF(p.x(), std::log10(p.y())) : p;
}

} // namespace

void LivePlot::sync() {
  bool widened = false;
  for (std::size_t s = 0; s < series.size(); ++s) {
    QList<QPointF> tail;
    for (qsizetype i = consumed[s]; i < data[s].size(); ++i) {
      const QPointF& p = data[s][i];
      if (!shows(p)) continue;
      const QPointF d = drawn(p, log);
      tail.append(d);
      if (d.y() < lo) lo = d.y(), widened = true;
      if (d.y() > hi) hi = d.y(), widened = true;
    }
    consumed[s] = data[s].size();
    if (!tail.isEmpty()) series[s]->append(tail);
  }
  if (widened) fitY();
}

void LivePlot::setLog(bool on) {
  if (!logOffered || on == log) return;
  log = on;
  if (on) {
    linear->setLabelFormat("1e%.0f"); // the drawn values are exponents
    linear->setTickType(QValueAxis::TicksDynamic);
    linear->setTickAnchor(0.0);
  } else {
    linear->setLabelFormat("%.3g");
    linear->setTickType(QValueAxis::TicksFixed);
  }
  redraw(); // the shown points under the new rule
}

void LivePlot::redraw() {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  consumed.assign(series.size(), 0);
  for (QLineSeries* s : series)
    s->clear();
  sync();
}

void LivePlot::fitY() {
  if (!std::isfinite(lo)) return;
  if (log) {
    // Whole decades around the values, ticks every decade (or every few, up to about eight).
    const double bottom = std::floor(lo), top = std::max(std::ceil(hi), bottom + 1.0);
    linear->setTickInterval(std::max(1.0, std::ceil((top - bottom) / 8.0)));
    linear->setRange(bottom, top);
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : std::abs(hi) * 0.05 + 1e-12;
    linear->setRange(lo - pad, hi + pad);
  }
}

} // namespace ui
} // namespace ms
