#include "ui/robot/urdf_import_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFont>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QLocale>
#include <QTableWidget>
#include <QTreeWidget>

#include <limits>
#include <set>
#include <QVBoxLayout>

namespace ms::ui {

UrdfImportDialog::UrdfImportDialog(const std::string& xml, const QString& source, QWidget* parent)
    : QDialog(parent), m_xml(xml), m_source(source), m_tree(urdfTree(xml, source.toStdString())) {
  setWindowTitle(tr("Import URDF: %1").arg(source));
  setObjectName("urdfImportDialog");

  m_view = new QTreeWidget(this);
  m_view->setObjectName("urdfTree");
  m_view->setHeaderLabels({tr("Link"), tr("Joint from parent"), tr("Type"), tr("Mass [kg]")});
  for (const UrdfTreeLink& l : m_tree.links) {
    auto* it = l.parent < 0 ? new QTreeWidgetItem(m_view) : new QTreeWidgetItem(item(l.parent));
    it->setText(0, QString::fromStdString(l.name));
    it->setText(1, QString::fromStdString(l.joint));
    it->setText(2, QString::fromStdString(l.jointType) + (l.mimic ? tr(" (mimic)") : QString()));
    it->setText(3, l.hasInertial ? QString::number(l.mass, 'g', 4) : tr("none"));
    m_items.push_back(it);
  }
  m_view->expandAll();
  m_view->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_view->setMinimumSize(420, 240);

  m_root = new QComboBox(this);
  m_root->setObjectName("urdfRoot");
  m_tip = new QComboBox(this);
  m_tip->setObjectName("urdfTip");
  for (const UrdfTreeLink& l : m_tree.links) {
    m_root->addItem(QString::fromStdString(l.name));
    m_tip->addItem(QString::fromStdString(l.name));
  }
  m_carry = new QCheckBox(tr("Carry moving side branches (fingers) as fixed bodies, held at:"),
                          this);
  m_carry->setObjectName("urdfCarry");
  m_positions = new QTableWidget(0, 2, this);
  m_positions->setObjectName("urdfBranchPositions");
  m_positions->setHorizontalHeaderLabels({tr("Joint"), tr("Position [rad | m]")});
  m_positions->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  m_positions->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  m_positions->verticalHeader()->hide();
  for (const UrdfTreeLink& l : m_tree.links) {
    if (l.parent < 0 || l.jointType == "fixed") continue;
    const int row = m_positions->rowCount();
    m_positions->insertRow(row);
    auto* name = new QTableWidgetItem(QString::fromStdString(l.joint));
    name->setFlags(name->flags() & ~Qt::ItemIsEditable);
    m_positions->setItem(row, 0, name);
    m_positions->setItem(row, 1, new QTableWidgetItem("0"));
  }
  m_positions->setMaximumHeight(110);
  m_positions->setEnabled(false);
  m_preview = new QLabel(this);
  m_preview->setObjectName("urdfPreview");
  m_preview->setWordWrap(true);
  m_preview->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));

  auto* form = new QFormLayout;
  form->addRow(tr("Root link:"), m_root);
  form->addRow(tr("Tip link (tool frame):"), m_tip);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Choose the chain to import; clicking a link makes it the tip."),
                               this));
  layout->addWidget(m_view, 1);
  layout->addLayout(form);
  layout->addWidget(m_carry);
  layout->addWidget(m_positions);
  layout->addWidget(m_preview);
  layout->addWidget(m_buttons);

  // The proposed chain (none when the tip is ambiguous: the preview says why).
  try {
    const UrdfChain proposed = chooseUrdfChain(m_xml, "", m_source.toStdString());
    m_root->setCurrentText(QString::fromStdString(proposed.root));
    m_tip->setCurrentText(QString::fromStdString(proposed.tip));
  } catch (const UrdfAmbiguousTip& e) {
    if (!e.candidates.empty()) m_tip->setCurrentText(QString::fromStdString(e.candidates.front()));
  } catch (const UrdfError&) {
  }

  connect(m_view, &QTreeWidget::itemClicked, this,
          [this](QTreeWidgetItem* item) { m_tip->setCurrentText(item->text(0)); });
  connect(m_root, &QComboBox::currentTextChanged, this, &UrdfImportDialog::preview);
  connect(m_tip, &QComboBox::currentTextChanged, this, &UrdfImportDialog::preview);
  connect(m_carry, &QCheckBox::toggled, this, [this](bool on) {
    m_positions->setEnabled(on);
    preview();
  });
  connect(m_positions, &QTableWidget::itemChanged, this, [this] { preview(); });
  connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  preview();
}

QTreeWidgetItem* UrdfImportDialog::item(int link) const {
  return m_items[static_cast<std::size_t>(link)];
}

UrdfImportOptions UrdfImportDialog::options() const {
  UrdfImportOptions o;
  o.root = m_root->currentText().toStdString();
  o.tip = m_tip->currentText().toStdString();
  o.carryBranches = m_carry->isChecked();
  for (int row = 0; row < m_positions->rowCount(); ++row) {
    bool ok = false;
    const QString text = m_positions->item(row, 1) ? m_positions->item(row, 1)->text() : QString();
    double v = QLocale().toDouble(text, &ok);
    if (!ok) v = text.toDouble(&ok);
    // A cell that is not a number is passed on as NaN, which the import refuses by name.
    o.branchPositions[m_positions->item(row, 0)->text().toStdString()] =
        ok ? v : std::numeric_limits<double>::quiet_NaN();
  }
  return o;
}

QString UrdfImportDialog::previewText() const {
  return m_preview->text();
}

void UrdfImportDialog::setRoot(const QString& link) {
  m_root->setCurrentText(link);
}

void UrdfImportDialog::setTip(const QString& link) {
  m_tip->setCurrentText(link);
}

void UrdfImportDialog::setCarryBranches(bool carry) {
  m_carry->setChecked(carry);
}

void UrdfImportDialog::setBranchPosition(const QString& joint, double value) {
  for (int row = 0; row < m_positions->rowCount(); ++row)
    if (m_positions->item(row, 0)->text() == joint)
      m_positions->item(row, 1)->setText(QLocale().toString(value, 'g', 17));
}

void UrdfImportDialog::preview() {
  // Only the joints off the chosen chain can be held: the chain's own rows are hidden.
  std::set<QString> onChain;
  const int chainRoot = m_tree.find(m_root->currentText().toStdString());
  for (int i = m_tree.find(m_tip->currentText().toStdString()); i >= 0 && i != chainRoot;
       i = m_tree.links[static_cast<std::size_t>(i)].parent)
    onChain.insert(QString::fromStdString(m_tree.links[static_cast<std::size_t>(i)].joint));
  for (int row = 0; row < m_positions->rowCount(); ++row)
    m_positions->setRowHidden(row, onChain.count(m_positions->item(row, 0)->text()) > 0);

  m_result.reset();
  QString text;
  try {
    m_result = importUrdf(m_xml, options(), m_source.toStdString());
    const Robot& r = m_result->robot;
    QString types;
    for (const Joint& j : r.joints)
      types += j.isRevolute() ? 'R' : 'P';
    text = tr("%n joint(s) (%1) from '%2' to '%3'.", nullptr, r.dof())
               .arg(types, QString::fromStdString(m_result->root),
                    QString::fromStdString(m_result->tip));
    for (const std::string& note : m_result->notes)
      text += "\n• " + QString::fromStdString(note);
    m_preview->setStyleSheet(QString());
  } catch (const std::exception& e) {
    text = QString::fromStdString(e.what());
    m_preview->setStyleSheet("color: #b00020;");
  }
  m_preview->setText(text);
  m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_result.has_value());
  // The chain in bold: the links from the tip up to the root, when it imports.
  for (QTreeWidgetItem* it : m_items)
    for (int c = 0; c < it->columnCount(); ++c) {
      QFont f = it->font(c);
      f.setBold(false);
      it->setFont(c, f);
    }
  if (!m_result) return;
  const int root = m_tree.find(m_result->root);
  for (int i = m_tree.find(m_result->tip); i >= 0; i = m_tree.links[static_cast<std::size_t>(i)].parent) {
    for (int c = 0; c < item(i)->columnCount(); ++c) {
      QFont f = item(i)->font(c);
      f.setBold(true);
      item(i)->setFont(c, f);
    }
    if (i == root) break;
  }
}

} // namespace ms::ui
