#pragma once
// File > Import URDF: the file's link tree, the chain the importer proposes (root and tip,
// editable; clicking a link makes it the tip), whether moving side branches are carried and at
// which joint positions, and a
// preview of the import with its notes or its error; the chain is shown in bold in the tree. OK is enabled only for a chain that
// imports.

#include "urdf/urdf_import.hpp"

#include <QDialog>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLabel;
class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace ms::ui {

class UrdfImportDialog : public QDialog {
  Q_OBJECT
public:
  /// `xml` is the file's text; `source` names it in messages.
  /// \throws UrdfError when the text is no URDF at all (nothing to choose from).
  UrdfImportDialog(const std::string& xml, const QString& source, QWidget* parent = nullptr);

  /// The chain and options chosen so far; the robot they give, if they import.
  UrdfImportOptions options() const;
  const std::optional<UrdfImport>& result() const { return m_result; }
  /// The preview line: what the import gives, or why it fails.
  QString previewText() const;

  void setRoot(const QString& link);
  void setTip(const QString& link);
  void setCarryBranches(bool carry);
  /// The position [rad or m] at which a carried side branch's joint is held.
  void setBranchPosition(const QString& joint, double value);

private:
  void preview();

  std::string m_xml;
  QString m_source;
  UrdfTree m_tree;
  QTreeWidget* m_view = nullptr;
  std::vector<QTreeWidgetItem*> m_items; ///< one per link of m_tree
  QTreeWidgetItem* item(int link) const;
  QComboBox* m_root = nullptr;
  QComboBox* m_tip = nullptr;
  QCheckBox* m_carry = nullptr;
  QTableWidget* m_positions = nullptr; ///< every moving joint of the tree and its held position
  QLabel* m_preview = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
  std::optional<UrdfImport> m_result;
};

} // namespace ms::ui
