#include "ui/robot/symbolic_dialog.hpp"

#include "io/atomic_file.hpp"
#include "io/project_file.hpp"
#include "symbolic/export.hpp"
#include "symbolic/symbolic_model.hpp"

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace ms {
namespace ui {

SymbolicDialog::SymbolicDialog(const Robot& robot, QWidget* parent)
    : QDialog(parent), m_robot(robot), m_what(new QComboBox(this)), m_format(new QComboBox(this)),
      m_constants(new QCheckBox(tr("Keep DH lengths and masses as symbols"), this)),
      m_generate(new QPushButton(tr("Generate"), this)),
      m_cancel(new QPushButton(tr("Cancel"), this)), m_export(new QPushButton(tr("Export…"), this)),
      m_progress(new QProgressBar(this)), m_status(new QLabel(this)),
      m_text(new QPlainTextEdit(this)), m_cancelFlag(std::make_shared<std::atomic<bool>>(false)),
      m_permille(std::make_shared<std::atomic<int>>(0)) {
  setObjectName("symbolicDialog");
  setWindowTitle(tr("Symbolic Model of %1").arg(QString::fromStdString(robot.name)));
  resize(820, 600);
  m_what->setObjectName("symbolicWhat");
  m_format->setObjectName("symbolicFormat");
  m_what->addItem(tr("Forward kinematics: T, p, roll-pitch-yaw"), "fk");
  m_what->addItem(tr("Geometric Jacobian J"), "jacobian");
  m_what->addItem(tr("Mass matrix M(q)"), "mass");
  m_what->addItem(tr("Gravity torques G(q)"), "gravity");
  m_what->addItem(tr("Torques tau(q, qd, qdd), Newton-Euler"), "tau");
  m_format->addItem(tr("LaTeX"), "latex");
  m_format->addItem(tr("C function"), "c");
  m_format->addItem(tr("Text"), "text");
  m_text->setReadOnly(true);
  m_text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  m_text->setLineWrapMode(QPlainTextEdit::NoWrap);
  m_progress->setRange(0, 1000);
  m_progress->setTextVisible(false);
  m_status->setWordWrap(true);
  m_status->setText(tr("Choose what to generate and press Generate."));

  auto* top = new QHBoxLayout;
  top->addWidget(m_what, 2);
  top->addWidget(m_format, 1);
  top->addWidget(m_constants);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_generate);
  buttons->addWidget(m_cancel);
  buttons->addWidget(m_progress, 1);
  buttons->addWidget(m_export);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(buttons);
  layout->addWidget(m_status);
  layout->addWidget(m_text, 1);

  m_cancel->setEnabled(false);
  m_export->setEnabled(false);
  connect(m_generate, &QPushButton::clicked, this, &SymbolicDialog::generate);
  connect(m_cancel, &QPushButton::clicked, this, &SymbolicDialog::cancel);
  connect(m_format, &QComboBox::currentIndexChanged, this, &SymbolicDialog::showOutput);
  connect(m_what, &QComboBox::currentIndexChanged, this, [this] {
    m_output.reset();
    showOutput();
  });
  connect(m_constants, &QCheckBox::toggled, this, [this] {
    m_output.reset();
    showOutput();
  });
  connect(&m_watcher, &QFutureWatcherBase::finished, this, &SymbolicDialog::onFinished);
  connect(&m_poll, &QTimer::timeout, this, [this] { m_progress->setValue(m_permille->load()); });
  m_poll.setInterval(100);
  connect(m_export, &QPushButton::clicked, this, [this] {
    const QString format = m_format->currentData().toString();
    const QString suffix = format == "latex" ? "tex" : format == "c" ? "c" : "txt";
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Symbolic Model"),
        QStringLiteral("%1-%2.%3")
            .arg(QString::fromStdString(m_robot.name), m_what->currentData().toString(), suffix));
    if (path.isEmpty()) return;
    QString error;
    if (!exportTo(path, &error)) QMessageBox::warning(this, tr("Export Symbolic Model"), error);
  });
}

SymbolicDialog::~SymbolicDialog() {
  m_cancelFlag->store(true);
  m_watcher.waitForFinished();
}

void SymbolicDialog::choose(const QString& what, const QString& format, bool symbolicConstants) {
  m_what->setCurrentIndex(m_what->findData(what));
  m_format->setCurrentIndex(m_format->findData(format));
  m_constants->setChecked(symbolicConstants);
}

void SymbolicDialog::generate() {
  if (m_watcher.isRunning()) {
    cancel();
    m_watcher.waitForFinished();
  }
  m_output.reset();
  m_text->clear();
  m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
  m_permille = std::make_shared<std::atomic<int>>(0);
  const Robot robot = m_robot;
  const std::string what = m_what->currentData().toString().toStdString();
  const bool constants = m_constants->isChecked();
  auto cancelFlag = m_cancelFlag;
  auto permille = m_permille;
  m_status->setText(tr("Generating %1…").arg(m_what->currentText()));
  m_generate->setEnabled(false);
  m_cancel->setEnabled(true);
  m_export->setEnabled(false);
  m_progress->setValue(0);
  m_poll.start();
  // The GiNaC model lives and dies on the worker; only the exported texts come back.
  m_watcher.setFuture(QtConcurrent::run([robot, what, constants, cancelFlag, permille] {
    auto out = std::make_shared<SymbolicOutput>();
    try {
      symbolic::Options o;
      o.symbolicConstants = constants;
      o.cancel = cancelFlag.get();
      o.progress = [permille](double fraction, const std::string&) {
        permille->store(static_cast<int>(1000.0 * fraction));
      };
      const symbolic::Model model = symbolic::generate(robot, symbolic::quantityFromName(what), o);
      out->latex = QString::fromStdString(symbolic::exportModel(model, symbolic::Format::Latex));
      out->c = QString::fromStdString(symbolic::exportModel(model, symbolic::Format::C));
      out->text = QString::fromStdString(symbolic::exportModel(model, symbolic::Format::Text));
      out->seconds = model.seconds;
      out->terms = model.terms();
    } catch (const symbolic::Cancelled&) {
      out->cancelled = true;
    } catch (const std::exception& e) {
      out->error = QString::fromStdString(e.what());
    }
    return std::shared_ptr<const SymbolicOutput>(out);
  }));
}

void SymbolicDialog::cancel() {
  m_cancelFlag->store(true);
}

void SymbolicDialog::onFinished() {
  m_poll.stop();
  m_output = m_watcher.result();
  m_generate->setEnabled(true);
  m_cancel->setEnabled(false);
  if (m_output->cancelled)
    m_status->setText(tr("Cancelled."));
  else if (!m_output->error.isEmpty())
    m_status->setText(tr("Cannot generate: %1").arg(m_output->error));
  else {
    m_progress->setValue(1000);
    m_status->setText(tr("Generated in %1 s; %2 terms after simplification.")
                          .arg(m_output->seconds, 0, 'f', 2)
                          .arg(m_output->terms));
  }
  showOutput();
  emit generated();
}

void SymbolicDialog::showOutput() {
  const bool have = m_output && !m_output->cancelled && m_output->error.isEmpty();
  m_export->setEnabled(have);
  if (!have) {
    m_text->clear();
    return;
  }
  const QString format = m_format->currentData().toString();
  m_text->setPlainText(format == "latex" ? m_output->latex
                       : format == "c"   ? m_output->c
                                         : m_output->text);
}

QString SymbolicDialog::statusText() const {
  return m_status->text();
}

QString SymbolicDialog::shownText() const {
  return m_text->toPlainText();
}

bool SymbolicDialog::exportTo(const QString& path, QString* error) const {
  try {
    if (shownText().isEmpty()) throw std::invalid_argument("there is nothing to export");
    writeFileAtomically(path.toStdString(), shownText().toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = tr("Cannot write %1: %2").arg(path, QString::fromStdString(e.what()));
    return false;
  }
}

void SymbolicDialog::closeEvent(QCloseEvent* event) {
  cancel();
  QDialog::closeEvent(event);
}

} // namespace ui
} // namespace ms
