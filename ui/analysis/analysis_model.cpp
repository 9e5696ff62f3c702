#include "ui/analysis/analysis_model.hpp"

#include "ui/common/units.hpp"

#include <QBrush>
#include <QCoreApplication>
#include <QColor>
#include <QLocale>

#include <cmath>

namespace ms {
namespace ui {

AnalysisModel::AnalysisModel(QObject* parent) : QAbstractTableModel(parent) {}

QString AnalysisModel::statusText(IkStatus status) {
  switch (status) {
  case IkStatus::Converged: return tr("reached");
  case IkStatus::Unreachable: return tr("unreachable");
  case IkStatus::JointLimit: return tr("joint limit");
  case IkStatus::Singular: return tr("singular");
  }
  return {};
}

QString AnalysisModel::indexText(Index index) {
  const std::string name(indexLongName(index));
  return QCoreApplication::translate("ms::ui::AnalysisModel", name.c_str());
}

void AnalysisModel::setResult(std::shared_ptr<const AnalysisResult> result) {
  beginResetModel();
  m_result = std::move(result);
  endResetModel();
}

void AnalysisModel::setUnits(const Units& units) {
  m_units = units;
  emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

int AnalysisModel::dof() const {
  return m_result ? m_result->robot.dof() : 0;
}

int AnalysisModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !m_result ? 0 : static_cast<int>(m_result->analysis.waypoints.size());
}

int AnalysisModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : FirstIndex + dof() + static_cast<int>(kIndexCount);
}

QVariant AnalysisModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  if (section == Status) return tr("Status");
  if (section == PositionError) return tr("Position error [%1]").arg(m_units.lengthUnit());
  if (section == OrientationError) return tr("Orientation error [%1]").arg(m_units.angleUnit());
  const int j = section - FirstIndex;
  if (j < dof()) {
    const Joint& joint = m_result->robot.joints[j];
    return QStringLiteral("%1 [%2]").arg(QString::fromStdString(joint.name),
                                         joint.isRevolute() ? m_units.angleUnit()
                                                            : m_units.lengthUnit());
  }
  const Index k = kAllIndices[static_cast<std::size_t>(j - dof())];
  return QString::fromLatin1(indexName(k).data(), static_cast<int>(indexName(k).size())) +
         (indexDirection(k) == Better::Lower ? QStringLiteral(" ↓") : QStringLiteral(" ↑"));
}

QVariant AnalysisModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !m_result) return {};
  const WaypointAnalysis& w = m_result->analysis.waypoints.at(index.row());
  const int c = index.column();
  if (role == Qt::ForegroundRole && c == Status && w.status != IkStatus::Converged)
    return QBrush(QColor(180, 30, 30));
  if (role == Qt::TextAlignmentRole)
    return c == Status ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                       : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::UserRole) return {};
  auto num = [&](double v) -> QVariant {
    if (role == Qt::UserRole) return v;
    return displayNumber(v);
  };
  if (c == Status) return statusText(w.status);
  if (c == PositionError) return num(w.positionError * m_units.lengthFactor());
  if (c == OrientationError) return num(w.orientationError * m_units.angleFactor());
  const int j = c - FirstIndex;
  if (j < dof()) {
    const bool rev = m_result->robot.joints[j].isRevolute();
    return num(w.q(j) * (rev ? m_units.angleFactor() : m_units.lengthFactor()));
  }
  return num(w.indices.value(kAllIndices[static_cast<std::size_t>(j - dof())]));
}

} // namespace ui
} // namespace ms
