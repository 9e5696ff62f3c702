#pragma once
// The design settings' editors, made from the core's field table (design/design_fields.hpp):
// a check box for a switch, a spin box for a whole number, a number box for a real, a combo
// box of its words for a choice, each with the table's range, label and words. The panel lays
// them out; read() and write() walk the table, so no setting is mapped to a widget by hand.
// A field without an editor keeps the value last written (the drives' margin, the structure's
// share: set in files or on the command line, kept by the window).

#include "design/design_fields.hpp"

#include <QObject>

#include <string_view>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QWidget;

namespace ms {
namespace ui {

class SettingsForm : public QObject {
  Q_OBJECT
public:
  explicit SettingsForm(QWidget* parent);

  /// The editor of the field `name` (made on the first call, named `objectName`); the kind of
  /// editor follows the field's kind. Asking for a field of another kind, or one the table does
  /// not have, is a programming error (std::logic_error).
  QCheckBox* check(std::string_view name, const char* objectName);
  QSpinBox* whole(std::string_view name, const char* objectName);
  QDoubleSpinBox* real(std::string_view name, const char* objectName);
  QComboBox* choice(std::string_view name, const char* objectName);

  /// The settings last written, with every field that has an editor read from it.
  DesignSettings read() const;
  /// Shows `settings` in the editors and keeps them for the fields without one.
  void write(const DesignSettings& settings);

signals:
  /// An editor's value changed (by the user or by write()).
  void changed();

private:
  const SettingsField& field(std::string_view name, FieldKind kind) const;
  template <typename W> W* existing(const SettingsField& f) const;

  QWidget* m_parent;
  std::vector<std::pair<const SettingsField*, QWidget*>> m_editors;
  DesignSettings m_settings;
};

} // namespace ui
} // namespace ms
