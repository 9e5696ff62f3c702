#pragma once
// Read-only table of the latest analysis: per waypoint the status, residual, q and six indices.

#include "ui/analysis/analysis_runner.hpp"
#include "ui/common/units.hpp"

#include <QAbstractTableModel>

namespace ms {
namespace ui {

class AnalysisModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { Status, PositionError, OrientationError, FirstIndex };
  explicit AnalysisModel(QObject* parent = nullptr);

  void setResult(std::shared_ptr<const AnalysisResult> result);
  const AnalysisResult* result() const { return m_result.get(); }
  void setUnits(const Units& units);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  /// Translated status text.
  static QString statusText(IkStatus status);
  /// Translated long name of an index ("condition number", ...).
  static QString indexText(Index index);

private:
  int dof() const;
  std::shared_ptr<const AnalysisResult> m_result;
  Units m_units;
};

} // namespace ui
} // namespace ms
