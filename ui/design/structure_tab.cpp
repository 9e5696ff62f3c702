#include "ui/design/structure_tab.hpp"

#include "design/design_request.hpp"
#include "ui/common/units.hpp"
#include "ui/design/settings_form.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ms {
namespace ui {

StructureTab::StructureTab(SettingsForm* form, QWidget* parent) : QWidget(parent) {
  const auto checkBox = [this](const QString& text, const char* name, const QString& tip) {
    auto* box = new QCheckBox(text, this);
    box->setObjectName(name);
    box->setToolTip(tip);
    return box;
  };
  const auto joints = [this](const char* name, int value, const QString& prefix) {
    auto* box = new QSpinBox(this);
    box->setObjectName(name);
    box->setRange(1, kMaxJoints);
    box->setValue(value);
    box->setPrefix(prefix);
    return box;
  };
  m_free = checkBox(tr("Choose the structure"), "designStructureFree",
                    tr("The search chooses the number of joints, each joint's type and twist, "
                       "and whether a free length is exactly 0 (EvoNorm or NSGA-II); the "
                       "template needs the most joints"));
  m_minJoints = joints("designMinJoints", 3, tr("joints "));
  m_maxJoints = joints("designMaxJoints", 6, tr("to "));
  m_chooseTypes = checkBox(tr("revolute or prismatic"), "designChooseTypes",
                           tr("Each joint's type is chosen too"));
  m_chooseTypes->setChecked(true);
  m_twists = new QLineEdit(QStringLiteral("0, 90, -90"), this);
  m_twists->setObjectName("designTwists");
  m_twists->setToolTip(tr("The twists a joint may take, in degrees, comma separated; \"free\" "
                          "lets the twist be any value the design space allows"));
  m_reach = new QDoubleSpinBox(this);
  m_reach->setObjectName("designReach");
  m_reach->setRange(0.01, 100.0);
  m_reach->setDecimals(3);
  m_reach->setValue(1.0);
  m_reach->setPrefix(tr("reach "));
  m_reach->setSuffix(tr(" m"));
  m_reach->setToolTip(tr("A generic arm's reach; also the stroke of a joint made prismatic"));
  m_newGeneric = new QPushButton(tr("New Generic Arm"), this);
  m_newGeneric->setObjectName("designNewGeneric");
  m_newGeneric->setToolTip(tr("Add a template of the most joints, all revolute, and free its "
                              "lengths and masses"));
  m_fewerJoints = form->check("structure.joints", "designFewerJoints");
  m_fewerJoints->setToolTip(tr("The number of joints as a term of the weighted fitness or an "
                               "objective of NSGA-II"));
  m_preferClosedForm = form->check("structure.closed_form", "designPreferClosedForm");
  m_preferClosedForm->setToolTip(tr("A design whose IK for the task is not closed form scores 1 "
                                    "more (weighted fitness) or is dominated (NSGA-II)"));
  auto* row1 = new QHBoxLayout;
  row1->addWidget(m_free);
  row1->addWidget(m_minJoints);
  row1->addWidget(m_maxJoints);
  row1->addWidget(m_chooseTypes);
  row1->addStretch();
  auto* row2 = new QHBoxLayout;
  row2->addWidget(new QLabel(tr("Twists [°]:"), this));
  row2->addWidget(m_twists, 1);
  row2->addWidget(m_reach);
  row2->addWidget(m_newGeneric);
  auto* row3 = new QHBoxLayout;
  row3->addWidget(m_fewerJoints);
  row3->addWidget(m_preferClosedForm);
  row3->addStretch();
  m_table = new QTableWidget(0, 6, this);
  m_table->setObjectName("designStructures");
  m_table->setHorizontalHeaderLabels(
      {tr("Structure"), tr("Joints"), tr("IK"), tr("Designs"), tr("Fitness"), tr("Reached")});
  m_table->verticalHeader()->hide();
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_add = new QPushButton(tr("Add to Project"), this);
  m_add->setObjectName("designAddStructure");
  m_add->setToolTip(tr("Add the selected structure's best design as a robot"));
  m_export = new QPushButton(tr("Export Table…"), this);
  m_export->setObjectName("designExportStructures");
  auto* buttons = new QHBoxLayout;
  buttons->addStretch();
  buttons->addWidget(m_add);
  buttons->addWidget(m_export);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row1);
  layout->addLayout(row2);
  layout->addLayout(row3);
  layout->addWidget(m_table, 1);
  layout->addLayout(buttons);

  connect(m_free, &QCheckBox::toggled, this, &StructureTab::changed);
  connect(m_chooseTypes, &QCheckBox::toggled, this, &StructureTab::changed);
  connect(m_twists, &QLineEdit::editingFinished, this, &StructureTab::changed);
  for (QSpinBox* box : {m_minJoints, m_maxJoints})
    connect(box, &QSpinBox::valueChanged, this, &StructureTab::changed);
  connect(m_newGeneric, &QPushButton::clicked, this, &StructureTab::newGenericArmRequested);
  connect(m_add, &QPushButton::clicked, this, [this] {
    const auto rows = m_table->selectionModel()->selectedRows();
    emit addRequested(rows.isEmpty() ? 0 : rows.front().row());
  });
  connect(m_export, &QPushButton::clicked, this, &StructureTab::exportRequested);
  connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = m_table->selectionModel()->selectedRows();
    if (!rows.isEmpty()) emit structureSelected(rows.front().row());
  });
  fillStructures({});
}

bool StructureTab::structureFree() const {
  return m_free->isChecked();
}

void StructureTab::setStructureFree(bool on) {
  m_free->setChecked(on);
}

int StructureTab::mostJoints() const {
  return m_maxJoints->value();
}

double StructureTab::reach() const {
  return m_reach->value();
}

DesignSettings StructureTab::genericSettings() const {
  return structureSettings(m_minJoints->value(), m_maxJoints->value(), m_reach->value(),
                           m_chooseTypes->isChecked(), {});
}

std::vector<DesignChoice> StructureTab::choices(const Robot* templ,
                                                const std::vector<DesignParameter>& free) const {
  if (!templ) throw std::invalid_argument(tr("Choose a template robot first.").toStdString());
  const int lo = m_minJoints->value(), hi = m_maxJoints->value();
  if (lo > hi)
    throw std::invalid_argument(
        tr("structure: the fewest joints (%1) exceed the most (%2)").arg(lo).arg(hi).toStdString());
  if (hi > templ->dof())
    throw std::invalid_argument(tr("structure: the template '%1' has %2 joints, fewer than the "
                                   "%3 asked; New Generic Arm makes a template with %3")
                                    .arg(QString::fromStdString(templ->name))
                                    .arg(templ->dof())
                                    .arg(hi)
                                    .toStdString());
  std::vector<double> twists;
  try {
    twists = parseTwistList(m_twists->text().toStdString());
  } catch (const BadTwist& e) {
    throw std::invalid_argument(tr("structure: the twist '%1' is not a number of degrees or \"free\"")
                                    .arg(QString::fromStdString(e.item))
                                    .toStdString());
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(
        tr("structure: a twist is listed twice; each twist is one option").toStdString());
  }
  const DesignSettings st =
      structureSettings(lo, hi, m_reach->value(), m_chooseTypes->isChecked(), twists);
  auto isFree = [&](int joint, DesignQuantity q) {
    return std::any_of(free.begin(), free.end(), [&](const DesignParameter& p) {
      return p.joint == joint && p.quantity == q;
    });
  };
  std::vector<DesignChoice> out;
  for (DesignChoice c : st.choices) {
    const auto q = choiceQuantity(c.kind);
    if (q && !isFree(c.joint, *q)) {
      // A "free" option needs the quantity free in the design space table: without it, the
      // length keeps the template's value and a twist takes only the listed values.
      std::erase_if(c.values, [](double v) { return std::isnan(v); });
      if (c.kind != ChoiceKind::Alpha || c.values.empty()) continue;
    }
    out.push_back(std::move(c));
  }
  return out;
}

void StructureTab::show(const DesignSettings& s, const Robot* templ) {
  {
    const QSignalBlocker block(m_free);
    m_free->setChecked(std::any_of(s.choices.begin(), s.choices.end(), [](const DesignChoice& c) {
      return c.kind != ChoiceKind::Drive;
    }));
  }
  if (s.choices.empty()) return;
  int lo = templ ? templ->dof() : 1, hi = lo;
  bool types = false;
  QStringList twists;
  for (const DesignChoice& c : s.choices) {
    if (c.kind == ChoiceKind::Joints && !c.values.empty()) {
      lo = static_cast<int>(*std::min_element(c.values.begin(), c.values.end()));
      hi = static_cast<int>(*std::max_element(c.values.begin(), c.values.end()));
    }
    types = types || c.kind == ChoiceKind::Type;
    if (c.kind == ChoiceKind::Alpha && twists.isEmpty())
      for (double v : c.values)
        twists << (std::isnan(v) ? QStringLiteral("free")
                                 : QLocale::c().toString(v * 180.0 / M_PI, 'g', 6));
  }
  const QSignalBlocker b1(m_minJoints), b2(m_maxJoints), b3(m_chooseTypes), b4(m_twists),
      b5(m_reach);
  m_minJoints->setValue(lo);
  m_maxJoints->setValue(hi);
  m_chooseTypes->setChecked(types);
  if (!twists.isEmpty()) m_twists->setText(twists.join(QStringLiteral(", ")));
  m_reach->setValue(s.prismaticUpper);
}

void StructureTab::fillStructures(const std::vector<StructureBest>& structures) {
  m_list = structures;
  const QSignalBlocker block(m_table);
  m_table->setRowCount(static_cast<int>(structures.size()));
  for (int r = 0; r < static_cast<int>(structures.size()); ++r) {
    const StructureBest& b = structures[static_cast<std::size_t>(r)];
    const QStringList cells = {QString::fromStdString(b.key),
                               QString::number(b.joints),
                               b.family.empty() ? tr("numeric") : QString::fromStdString(b.family),
                               QString::number(b.evaluations),
                               displayNumber(b.fitness),
                               QString::number(b.evaluation.reached)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == 2) item->setToolTip(cells[c]);
      m_table->setItem(r, c, item);
    }
  }
  m_add->setEnabled(!structures.empty());
  m_export->setEnabled(!structures.empty());
}

void StructureTab::setEditable(bool editable) {
  for (QWidget* w : std::initializer_list<QWidget*>{m_free, m_minJoints, m_maxJoints,
                                                     m_chooseTypes, m_twists, m_reach,
                                                     m_newGeneric, m_fewerJoints,
                                                     m_preferClosedForm})
    w->setEnabled(editable);
}

} // namespace ui
} // namespace ms
