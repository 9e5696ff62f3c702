#pragma once
// The Optimisation dock's Structure tab, for structure-free design: the range of the number of
// joints, whether each joint's type is chosen, the twists a joint may take, a generic arm's
// reach, the structure terms (through the settings form), and the table of the structures a
// run met, best first. The tab turns its values into the design's choices; adding a generic
// arm or a structure's robot, and exporting the table, are the panel's.

#include "design/design_service.hpp"

#include <QWidget>

#include <vector>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace ms {
namespace ui {

class SettingsForm;

class StructureTab : public QWidget {
  Q_OBJECT
public:
  /// The structure terms' editors come from `form`.
  StructureTab(SettingsForm* form, QWidget* parent = nullptr);

  /// Whether the search chooses the structure (the tab's box).
  bool structureFree() const;
  void setStructureFree(bool on);
  int mostJoints() const;
  double reach() const;
  /// The settings of a generic arm's structure-free run from the tab's values (no twists).
  DesignSettings genericSettings() const;
  /// The tab's choices over `templ` where `free` are the design space's free quantities: a
  /// "free" option of a length or twist needs that quantity free.
  /// \throws std::invalid_argument saying what is wrong (no template, a range the template
  /// cannot have, a twist that is not a number).
  std::vector<DesignChoice> choices(const Robot* templ,
                                    const std::vector<DesignParameter>& free) const;
  /// Shows the structure of settings `s` on `templ` (null: none) without signalling.
  void show(const DesignSettings& s, const Robot* templ);

  /// The structures of a run, best first, one row each.
  void fillStructures(const std::vector<StructureBest>& structures);
  const std::vector<StructureBest>& structures() const { return m_list; }
  QTableWidget* table() const { return m_table; }
  QCheckBox* freeBox() const { return m_free; }
  /// Everything but the table is editable only between runs.
  void setEditable(bool editable);

signals:
  /// The choices changed (the box, the joints, the types, the twists).
  void changed();
  void newGenericArmRequested();
  /// Add to Project: the selected structure (0 when none is selected).
  void addRequested(int row);
  void exportRequested();
  /// The user selected structure `row` in the table.
  void structureSelected(int row);

private:
  QCheckBox* m_free = nullptr;
  QSpinBox* m_minJoints = nullptr;
  QSpinBox* m_maxJoints = nullptr;
  QCheckBox* m_chooseTypes = nullptr;
  QLineEdit* m_twists = nullptr;
  QDoubleSpinBox* m_reach = nullptr;
  QPushButton* m_newGeneric = nullptr;
  QCheckBox* m_fewerJoints = nullptr;
  QCheckBox* m_preferClosedForm = nullptr;
  QTableWidget* m_table = nullptr;
  QPushButton* m_add = nullptr;
  QPushButton* m_export = nullptr;
  std::vector<StructureBest> m_list;
};

} // namespace ui
} // namespace ms
