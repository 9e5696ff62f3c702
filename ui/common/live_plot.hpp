#pragma once
// A chart that follows a run: every point is kept, and the series show every `stride`-th
// generation (at most about kMaxShown points), appended incrementally on sync(). Axes are made
// once; only their ranges change, and the y range widens to every point shown, so no line
// leaves the plot. Optionally logarithmic (then only positive values show).

#include <QList>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <vector>

class QChartView;
class QLineSeries;
class QValueAxis;
class QWidget;

namespace ms {
namespace ui {

class LivePlot {
public:
  static constexpr int kMaxShown = 800;

  /// One series per name; `withLog` offers setLog().
  LivePlot(const QString& title, const QStringList& names, bool withLog, QWidget* parent);

  /// Forgets every point; the x axis spans `generations`.
  void reset(int generations);
  void setGenerations(int generations);
  /// Records a point of series `s` (shown at the next sync()).
  void add(std::size_t s, double generation, double value);
  /// Appends the points recorded since the last sync.
  void sync();
  /// Switches the y axis between linear and logarithmic. On the logarithmic scale the series
  /// hold log10 of the values on the same linear axis, labelled as powers of ten (Qt's own
  /// logarithmic axis lost lines of values near 1e-12 in long runs); values <= 0 are not shown.
  void setLog(bool on);
  /// A further series after the fixed ones (drawn dashed, e.g. an earlier run for comparison);
  /// returns its index for add(). reset() keeps it, emptied; removeExtraSeries() drops them all.
  std::size_t addExtraSeries(const QString& name);
  void removeExtraSeries();
  /// Series made by the constructor (the extra ones follow them).
  std::size_t fixedSeries = 0;

  /// Points recorded in the first series.
  int size() const { return data.empty() ? 0 : static_cast<int>(data.front().size()); }

  QChartView* view;
  QValueAxis* x = nullptr;
  QValueAxis* linear = nullptr; ///< the y axis, on either scale
  bool logOffered = false;
  std::vector<QLineSeries*> series;
  std::vector<QList<QPointF>> data;
  std::vector<qsizetype> consumed;
  bool log = false;
  int stride = 1;
  double lo = 0, hi = 0;

private:
  bool shows(const QPointF& p) const;
  /// Clears the drawn points and the y range and draws every recorded point again.
  void redraw();
  void fitY();
};

} // namespace ui
} // namespace ms
