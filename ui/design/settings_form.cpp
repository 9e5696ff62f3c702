#include "ui/design/settings_form.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ms {
namespace ui {
namespace {

/// The table's labels are translated in the design panel's context (they are its words).
QString translated(std::string_view text) {
  return QCoreApplication::translate("ms::ui::DesignPanel", std::string(text).c_str());
}

constexpr double kMaxShown = 1e9; // a number box needs a finite range
constexpr int kRealDecimals = 3;

} // namespace

SettingsForm::SettingsForm(QWidget* parent) : QObject(parent), m_parent(parent) {}

const SettingsField& SettingsForm::field(std::string_view name, FieldKind kind) const {
  const SettingsField* f = settingsField(name);
  if (!f || f->kind != kind)
    throw std::logic_error("the design settings have no field '" + std::string(name) +
                           "' of that kind");
  return *f;
}

template <typename W> W* SettingsForm::existing(const SettingsField& f) const {
  for (const auto& [field, editor] : m_editors)
    if (field == &f) return static_cast<W*>(editor);
  return nullptr;
}

QCheckBox* SettingsForm::check(std::string_view name, const char* objectName) {
  const SettingsField& f = field(name, FieldKind::Flag);
  if (auto* w = existing<QCheckBox>(f)) return w;
  auto* box = new QCheckBox(translated(f.label), m_parent);
  box->setObjectName(objectName);
  box->setChecked(std::get<bool>(f.get(m_settings)));
  connect(box, &QCheckBox::toggled, this, &SettingsForm::changed);
  m_editors.emplace_back(&f, box);
  return box;
}

QSpinBox* SettingsForm::whole(std::string_view name, const char* objectName) {
  const SettingsField& f = field(name, FieldKind::Integer);
  if (auto* w = existing<QSpinBox>(f)) return w;
  auto* box = new QSpinBox(m_parent);
  box->setObjectName(objectName);
  constexpr double kIntMax = std::numeric_limits<int>::max();
  box->setRange(static_cast<int>(std::min(f.lower, kIntMax)),
                static_cast<int>(std::min(f.upper, kIntMax)));
  box->setValue(static_cast<int>(
      std::min<std::uint64_t>(std::get<std::uint64_t>(f.get(m_settings)), box->maximum())));
  connect(box, &QSpinBox::valueChanged, this, &SettingsForm::changed);
  m_editors.emplace_back(&f, box);
  return box;
}

QDoubleSpinBox* SettingsForm::real(std::string_view name, const char* objectName) {
  const SettingsField& f = field(name, FieldKind::Real);
  if (auto* w = existing<QDoubleSpinBox>(f)) return w;
  auto* box = new QDoubleSpinBox(m_parent);
  box->setObjectName(objectName);
  box->setDecimals(kRealDecimals);
  const double step = std::pow(10.0, -kRealDecimals); // the least value above an open bound
  box->setRange(std::max(f.lower, -kMaxShown) + (f.lowerOpen ? step : 0.0),
                std::min(f.upper, kMaxShown));
  box->setValue(std::get<double>(f.get(m_settings)));
  connect(box, &QDoubleSpinBox::valueChanged, this, &SettingsForm::changed);
  m_editors.emplace_back(&f, box);
  return box;
}

QComboBox* SettingsForm::choice(std::string_view name, const char* objectName) {
  const SettingsField& f = field(name, FieldKind::Word);
  if (auto* w = existing<QComboBox>(f)) return w;
  auto* box = new QComboBox(m_parent);
  box->setObjectName(objectName);
  for (const FieldWord& w : f.words)
    box->addItem(translated(w.label.empty() ? w.name : w.label), QString::fromUtf8(w.name.data(),
                                                                        static_cast<int>(w.name.size())));
  box->setCurrentIndex(
      box->findData(QString::fromStdString(std::get<std::string>(f.get(m_settings)))));
  connect(box, &QComboBox::currentIndexChanged, this, &SettingsForm::changed);
  m_editors.emplace_back(&f, box);
  return box;
}

DesignSettings SettingsForm::read() const {
  DesignSettings s = m_settings;
  for (const auto& [f, editor] : m_editors) {
    switch (f->kind) {
    case FieldKind::Flag: f->set(s, static_cast<QCheckBox*>(editor)->isChecked()); break;
    case FieldKind::Integer:
      f->set(s, static_cast<std::uint64_t>(static_cast<QSpinBox*>(editor)->value()));
      break;
    case FieldKind::Real: f->set(s, static_cast<QDoubleSpinBox*>(editor)->value()); break;
    case FieldKind::Word:
      f->set(s, static_cast<QComboBox*>(editor)->currentData().toString().toStdString());
      break;
    case FieldKind::Text: break; // no text editors (yet)
    }
  }
  return s;
}

void SettingsForm::write(const DesignSettings& s) {
  m_settings = s;
  for (const auto& [f, editor] : m_editors) {
    const FieldValue v = f->get(s);
    switch (f->kind) {
    case FieldKind::Flag: static_cast<QCheckBox*>(editor)->setChecked(std::get<bool>(v)); break;
    case FieldKind::Integer: {
      auto* box = static_cast<QSpinBox*>(editor);
      box->setValue(static_cast<int>(std::min<std::uint64_t>(
          std::get<std::uint64_t>(v), static_cast<std::uint64_t>(box->maximum()))));
      break;
    }
    case FieldKind::Real: static_cast<QDoubleSpinBox*>(editor)->setValue(std::get<double>(v)); break;
    case FieldKind::Word: {
      auto* box = static_cast<QComboBox*>(editor);
      box->setCurrentIndex(box->findData(QString::fromStdString(std::get<std::string>(v))));
      break;
    }
    case FieldKind::Text: break;
    }
  }
}

} // namespace ui
} // namespace ms
