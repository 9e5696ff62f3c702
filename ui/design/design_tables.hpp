#pragma once
// The two tables of a design run's settings, as models (checked with QAbstractItemModelTester):
// the design space (every quantity of the template a design can free, its value, whether it is
// free, and its bounds) and the indices of the fitness (use, weight, direction). Numbers show
// and are read in the user's locale (a dot is read as well); a bad cell is refused with the
// reason (rejected()), never stored.

#include "design/design_service.hpp"

#include "ui/common/units.hpp"

#include <QAbstractTableModel>
#include <QStyledItemDelegate>

#include <array>
#include <optional>
#include <vector>

namespace ms {
namespace ui {

class DesignSpaceModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { Quantity, Value, Free, Lower, Upper, Choices, ColumnCount };
  using QAbstractTableModel::QAbstractTableModel;

  /// Every freeable quantity of `templ`; those in `chosen` (empty: the thesis' choice) free
  /// with their bounds, the others with the default bounds. Then the structure's rows: the
  /// number of joints and each joint's type. The Choices column holds `choices` (structure-free
  /// design): a set of values for a, d and alpha ("free" for the free option), of joint counts,
  /// of types ("revolute; prismatic"), separated by ';'.
  void setTemplate(const Robot& templ, const std::vector<DesignParameter>& chosen,
                   const std::vector<DesignChoice>& choices = {});
  /// The free quantities with their bounds (SI).
  std::vector<DesignParameter> freeParameters() const;
  /// The choices of the Choices column (SI), in the table's order.
  std::vector<DesignChoice> choices() const;
  /// Replaces every choice by these (a choice of a quantity the table has no row for is left
  /// out).
  void setChoices(const std::vector<DesignChoice>& choices);
  /// The row of a quantity such as "a2", or -1.
  int rowOf(const std::string& name) const;
  /// Lengths in m or mm, angles in rad or deg (the Edit menu's choice); the model keeps SI.
  void setUnits(const Units& units);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

signals:
  /// A cell was not changed, and why ("a2 [m], lower: 'abc' is not a number").
  void rejected(const QString& reason);

private:
  struct Row {
    DesignParameter parameter;
    double value = 0.0;
    bool free = false;
    QString name;        // "a2"
    bool length = false; // else an angle, or a mass
    /// The choice this row takes: Alpha, A, D for those quantities' rows, Joints and Type for
    /// the structure's rows (which have no bounds); nullopt for the others.
    std::optional<ChoiceKind> choiceKind;
    std::vector<double> choices; ///< SI; NaN: free; empty: no choice
  };
  double factor(const Row& r) const; ///< shown = SI * factor
  QString label(const Row& r) const; ///< "a2 [mm]"
  QString choicesText(const Row& r) const;
  /// Reads a Choices cell; false (after rejected()) when a value is not one the row takes.
  bool readChoices(const Row& r, const QString& text, std::vector<double>& out);
  std::vector<Row> m_rows;
  Units m_units;
};

class IndexWeightsModel : public QAbstractTableModel {
  Q_OBJECT
public:
  enum Column { Name, Use, Weight, Direction, ColumnCount };
  explicit IndexWeightsModel(QObject* parent = nullptr);

  /// Shows the index part of `settings` (use, weights, directions).
  void setSettings(const DesignSettings& settings);
  /// Writes the index part into `settings`.
  void apply(DesignSettings& settings) const;
  /// "lower ↓" / "higher ↑".
  static QString directionText(Better better);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

signals:
  void rejected(const QString& reason);

private:
  PerIndex<bool> m_use{};
  PerIndex<double> m_weights{};
  PerIndex<Better> m_directions{};
};

/// The direction column's editor: a combo box of "lower ↓" and "higher ↑".
class DirectionDelegate : public QStyledItemDelegate {
  Q_OBJECT
public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model,
                    const QModelIndex& index) const override;
};

/// A number typed in the user's locale, or with a dot.
bool readLocaleNumber(const QString& text, double& out);

} // namespace ui
} // namespace ms
