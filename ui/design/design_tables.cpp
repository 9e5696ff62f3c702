#include "ui/design/design_tables.hpp"

#include "ui/analysis/analysis_model.hpp"
#include "ui/common/units.hpp"

#include <QComboBox>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {
namespace ui {

namespace {

QString latin1(std::string_view s) {
  return QString::fromLatin1(s.data(), static_cast<int>(s.size()));
}

} // namespace

bool readLocaleNumber(const QString& text, double& out) {
  bool ok = false;
  double v = QLocale().toDouble(text.trimmed(), &ok);
  if (!ok) v = QLocale::c().toDouble(text.trimmed(), &ok);
  if (!ok || !std::isfinite(v)) return false;
  out = v;
  return true;
}

// --- design space ---------------------------------------------------------------------------

void DesignSpaceModel::setTemplate(const Robot& templ, const std::vector<DesignParameter>& chosen,
                                   const std::vector<DesignChoice>& choices) {
  const std::vector<DesignParameter> free =
      chosen.empty() ? DesignSpace::thesisDefault(templ).parameters : chosen;
  beginResetModel();
  m_rows.clear();
  for (const DesignParameter& q : DesignSpace::freeableQuantities(templ)) {
    const auto found = std::find_if(free.begin(), free.end(), [&](const DesignParameter& f) {
      return f.joint == q.joint && f.quantity == q.quantity;
    });
    // A free quantity keeps its bounds; the others offer the default ones.
    Row row;
    row.parameter =
        found != free.end() ? *found : DesignSpace::withDefaultBounds(templ, q.joint, q.quantity);
    row.value = DesignSpace::valueOf(templ, row.parameter);
    row.free = found != free.end();
    row.name = QString::fromStdString(row.parameter.name());
    row.length = DesignSpace::isLength(templ, row.parameter);
    switch (q.quantity) {
    case DesignQuantity::A: row.choiceKind = ChoiceKind::A; break;
    case DesignQuantity::D: row.choiceKind = ChoiceKind::D; break;
    case DesignQuantity::Alpha: row.choiceKind = ChoiceKind::Alpha; break;
    default: break;
    }
    m_rows.push_back(row);
  }
  // The structure: the number of joints, then each joint's type.
  Row joints;
  joints.choiceKind = ChoiceKind::Joints;
  joints.name = QStringLiteral("joints");
  joints.value = templ.dof();
  m_rows.push_back(joints);
  for (int i = 0; i < templ.dof(); ++i) {
    Row type;
    type.choiceKind = ChoiceKind::Type;
    type.parameter.joint = i;
    type.name = QStringLiteral("type%1").arg(i + 1);
    type.value = templ.joints[static_cast<std::size_t>(i)].isRevolute() ? 0.0 : 1.0;
    m_rows.push_back(type);
  }
  endResetModel();
  setChoices(choices);
}

std::vector<DesignParameter> DesignSpaceModel::freeParameters() const {
  std::vector<DesignParameter> out;
  for (const Row& r : m_rows)
    if (r.free && r.choiceKind != ChoiceKind::Joints && r.choiceKind != ChoiceKind::Type)
      out.push_back(r.parameter);
  return out;
}

std::vector<DesignChoice> DesignSpaceModel::choices() const {
  std::vector<DesignChoice> out;
  for (const Row& r : m_rows)
    if (r.choiceKind && !r.choices.empty())
      out.push_back({*r.choiceKind, r.parameter.joint, r.choices});
  return out;
}

void DesignSpaceModel::setChoices(const std::vector<DesignChoice>& choices) {
  for (Row& r : m_rows) {
    r.choices.clear();
    for (const DesignChoice& c : choices)
      if (r.choiceKind == c.kind && (c.kind == ChoiceKind::Joints || c.joint == r.parameter.joint))
        r.choices = c.values;
  }
  if (!m_rows.empty()) emit dataChanged(index(0, Choices), index(rowCount() - 1, Choices));
}

QString DesignSpaceModel::choicesText(const Row& r) const {
  QStringList parts;
  for (double v : r.choices) {
    if (r.choiceKind == ChoiceKind::Type)
      parts << (v > 0.5 ? tr("prismatic") : tr("revolute"));
    else if (std::isnan(v))
      parts << tr("free");
    else
      parts << displayNumber(r.choiceKind == ChoiceKind::Joints ? v : v * factor(r), kEditDigits);
  }
  return parts.join(QStringLiteral("; "));
}

bool DesignSpaceModel::readChoices(const Row& r, const QString& text, std::vector<double>& out) {
  out.clear();
  // Values are separated by ';' (a comma may be the decimal separator), or by ',' when the
  // text has no ';' and the locale's decimal point is not a comma.
  const QChar separator = text.contains(QLatin1Char(';')) || QLocale().decimalPoint() == QLatin1String(",")
                              ? QLatin1Char(';')
                              : QLatin1Char(',');
  for (const QString& item : text.split(separator, Qt::SkipEmptyParts)) {
    const QString t = item.trimmed();
    if (t.isEmpty()) continue;
    const auto is = [&](const QString& word, const char* english) {
      return t.compare(word, Qt::CaseInsensitive) == 0 ||
             t.compare(QLatin1String(english), Qt::CaseInsensitive) == 0;
    };
    double v = 0.0;
    if (r.choiceKind == ChoiceKind::Type) {
      if (is(tr("revolute"), "revolute") || is(QStringLiteral("R"), "R")) v = 0.0;
      else if (is(tr("prismatic"), "prismatic") || is(QStringLiteral("P"), "P")) v = 1.0;
      else {
        emit rejected(tr("%1, choices: '%2' is not revolute or prismatic").arg(r.name, t));
        return false;
      }
    } else if (r.choiceKind != ChoiceKind::Joints && is(tr("free"), "free")) {
      v = std::numeric_limits<double>::quiet_NaN();
    } else if (!readLocaleNumber(t, v)) {
      emit rejected(tr("%1, choices: '%2' is not a number").arg(label(r), t));
      return false;
    } else if (r.choiceKind == ChoiceKind::Joints) {
      if (v != std::round(v) || v < 1 || v > r.value) {
        emit rejected(tr("%1, choices: %2 is not a number of joints from 1 to %3")
                          .arg(r.name, t)
                          .arg(r.value));
        return false;
      }
    } else {
      v /= factor(r); // to SI
    }
    out.push_back(v);
  }
  if (static_cast<int>(out.size()) > kMaxChoiceLevels) {
    emit rejected(tr("%1, choices: at most %2 values").arg(r.name).arg(kMaxChoiceLevels));
    return false;
  }
  return true;
}

int DesignSpaceModel::rowOf(const std::string& name) const {
  for (std::size_t i = 0; i < m_rows.size(); ++i)
    if (m_rows[i].name.toStdString() == name) return static_cast<int>(i);
  return -1;
}

void DesignSpaceModel::setUnits(const Units& units) {
  m_units = units;
  if (!m_rows.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

double DesignSpaceModel::factor(const Row& r) const {
  if (r.parameter.quantity == DesignQuantity::Mass) return 1.0;
  return r.length ? m_units.lengthFactor() : m_units.angleFactor();
}

QString DesignSpaceModel::label(const Row& r) const {
  const QString unit = r.parameter.quantity == DesignQuantity::Mass ? QStringLiteral("kg")
                       : r.length ? m_units.lengthUnit()
                                  : m_units.angleUnit();
  return QStringLiteral("%1 [%2]").arg(r.name, unit);
}

int DesignSpaceModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int DesignSpaceModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant DesignSpaceModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Row& r = m_rows[static_cast<std::size_t>(index.row())];
  const int c = index.column();
  const bool structural = r.choiceKind == ChoiceKind::Joints || r.choiceKind == ChoiceKind::Type;
  if (role == Qt::ToolTipRole && c == Choices && r.choiceKind)
    return tr("Structure-free design: the values the search chooses from, separated by ';' "
              "(\"free\": the free quantity's bounds); empty: no choice");
  if (structural) {
    if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
    if (c == Quantity) return r.name;
    if (c == Value)
      return r.choiceKind == ChoiceKind::Joints ? QString::number(static_cast<int>(r.value))
             : r.value > 0.5                    ? tr("prismatic")
                                                : tr("revolute");
    if (c == Choices) return choicesText(r);
    return {};
  }
  if (role == Qt::CheckStateRole && c == Free) return r.free ? Qt::Checked : Qt::Unchecked;
  if (role == Qt::TextAlignmentRole && (c == Value || c == Lower || c == Upper))
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  switch (c) {
  case Choices: return r.choiceKind ? choicesText(r) : QString();
  case Quantity: return label(r);
  case Value: return displayNumber(r.value * factor(r), kEditDigits);
  case Lower: return displayNumber(r.parameter.lower * factor(r), kEditDigits);
  case Upper: return displayNumber(r.parameter.upper * factor(r), kEditDigits);
  default: return {};
  }
}

bool DesignSpaceModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.row() >= rowCount()) return false;
  Row& r = m_rows[static_cast<std::size_t>(index.row())];
  const int c = index.column();
  if (c == Choices && role == Qt::EditRole && r.choiceKind) {
    std::vector<double> values;
    if (!readChoices(r, value.toString(), values)) return false;
    r.choices = std::move(values);
    emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole});
    return true;
  }
  if (r.choiceKind == ChoiceKind::Joints || r.choiceKind == ChoiceKind::Type) return false;
  if (c == Free && role == Qt::CheckStateRole) {
    r.free = value.toInt() == Qt::Checked;
    emit dataChanged(index, index, {Qt::CheckStateRole});
    return true;
  }
  if ((c != Lower && c != Upper) || role != Qt::EditRole) return false;
  double v = 0.0;
  const QString what = label(r) + QStringLiteral(", ") + (c == Lower ? tr("lower") : tr("upper"));
  if (!readLocaleNumber(value.toString(), v)) {
    emit rejected(tr("%1: '%2' is not a number").arg(what, value.toString()));
    return false;
  }
  v /= factor(r); // to SI
  const double lower = c == Lower ? v : r.parameter.lower;
  const double upper = c == Upper ? v : r.parameter.upper;
  if (lower > upper) {
    emit rejected(tr("%1: the lower bound %2 is above the upper bound %3")
                      .arg(what, displayNumber(lower * factor(r), kEditDigits),
                           displayNumber(upper * factor(r), kEditDigits)));
    return false;
  }
  if (r.parameter.quantity == DesignQuantity::Mass && lower < 0.0) {
    emit rejected(tr("%1: a mass cannot be negative").arg(what));
    return false;
  }
  r.parameter.lower = lower;
  r.parameter.upper = upper;
  emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole});
  return true;
}

QVariant DesignSpaceModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole || orientation != Qt::Horizontal) return {};
  switch (section) {
  case Quantity: return tr("Quantity");
  case Value: return tr("Value");
  case Free: return tr("Free");
  case Lower: return tr("Lower");
  case Upper: return tr("Upper");
  case Choices: return tr("Choices");
  default: return {};
  }
}

Qt::ItemFlags DesignSpaceModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  const Row& r = m_rows[static_cast<std::size_t>(index.row())];
  if (index.column() == Choices && r.choiceKind) return f | Qt::ItemIsEditable;
  if (r.choiceKind == ChoiceKind::Joints || r.choiceKind == ChoiceKind::Type) return f;
  if (index.column() == Free) f |= Qt::ItemIsUserCheckable;
  if (index.column() == Lower || index.column() == Upper) f |= Qt::ItemIsEditable;
  return f;
}

// --- indices --------------------------------------------------------------------------------

IndexWeightsModel::IndexWeightsModel(QObject* parent) : QAbstractTableModel(parent) {
  const FitnessSettings defaults;
  m_use = defaults.useIndex;
  m_weights = defaults.weights;
  m_directions = defaults.directions;
}

void IndexWeightsModel::setSettings(const DesignSettings& s) {
  m_use = s.useIndex;
  m_weights = s.weights;
  m_directions = s.directions;
  emit dataChanged(index(0, 0), index(5, ColumnCount - 1));
}

void IndexWeightsModel::apply(DesignSettings& s) const {
  s.useIndex = m_use;
  s.weights = m_weights;
  s.directions = m_directions;
}

QString IndexWeightsModel::directionText(Better better) {
  return better == Better::Lower ? tr("lower ↓") : tr("higher ↑");
}

int IndexWeightsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(kIndexCount);
}

int IndexWeightsModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant IndexWeightsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(kIndexCount)) return {};
  const auto k = static_cast<std::size_t>(index.row());
  const int c = index.column();
  if (role == Qt::CheckStateRole && c == Use) return m_use[k] ? Qt::Checked : Qt::Unchecked;
  if (role == Qt::ToolTipRole && c == Name) return AnalysisModel::indexText(kAllIndices[k]);
  if (role == Qt::EditRole && c == Direction) return static_cast<int>(m_directions[k]);
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  switch (c) {
  case Name: return latin1(indexName(kAllIndices[k]));
  case Weight: return displayNumber(m_weights[k], kEditDigits);
  case Direction: return directionText(m_directions[k]);
  default: return {};
  }
}

bool IndexWeightsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.row() >= static_cast<int>(kIndexCount)) return false;
  const auto k = static_cast<std::size_t>(index.row());
  const int c = index.column();
  if (c == Use && role == Qt::CheckStateRole) {
    m_use[k] = value.toInt() == Qt::Checked;
  } else if (c == Weight && role == Qt::EditRole) {
    double v = 0.0;
    if (!readLocaleNumber(value.toString(), v) || v < 0.0) {
      emit rejected(tr("%1, weight: '%2' is not a number >= 0")
                        .arg(latin1(indexName(kAllIndices[k])), value.toString()));
      return false;
    }
    m_weights[k] = v;
  } else if (c == Direction && role == Qt::EditRole) {
    const int d = value.toInt();
    if (d != static_cast<int>(Better::Lower) && d != static_cast<int>(Better::Higher)) return false;
    m_directions[k] = static_cast<Better>(d);
  } else {
    return false;
  }
  emit dataChanged(index, index);
  return true;
}

QVariant IndexWeightsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole || orientation != Qt::Horizontal) return {};
  switch (section) {
  case Name: return tr("Index");
  case Use: return tr("Use");
  case Weight: return tr("Weight");
  case Direction: return tr("Better");
  default: return {};
  }
}

Qt::ItemFlags IndexWeightsModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (index.column() == Use) f |= Qt::ItemIsUserCheckable;
  if (index.column() == Weight || index.column() == Direction) f |= Qt::ItemIsEditable;
  return f;
}

// --- direction editor -----------------------------------------------------------------------

QWidget* DirectionDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&,
                                         const QModelIndex&) const {
  auto* box = new QComboBox(parent);
  box->addItem(IndexWeightsModel::directionText(Better::Lower), static_cast<int>(Better::Lower));
  box->addItem(IndexWeightsModel::directionText(Better::Higher), static_cast<int>(Better::Higher));
  return box;
}

void DirectionDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  auto* box = static_cast<QComboBox*>(editor);
  box->setCurrentIndex(box->findData(index.data(Qt::EditRole).toInt()));
}

void DirectionDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                     const QModelIndex& index) const {
  model->setData(index, static_cast<QComboBox*>(editor)->currentData(), Qt::EditRole);
}

} // namespace ui
} // namespace ms
