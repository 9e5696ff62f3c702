#include "ui/common/file_dialogs.hpp"

#include "io/atomic_file.hpp"

#include <QCoreApplication>
#include <QFileDialog>
#include <QMessageBox>
#include <QFileInfo>
#include <QRegularExpression>

namespace ms::ui {

QString withFilterSuffix(const QString& path, const QString& filter) {
  if (path.isEmpty() || !QFileInfo(path).suffix().isEmpty()) return path;
  static const QRegularExpression pattern(QStringLiteral("\\*\\.([A-Za-z0-9_]+)"));
  const QRegularExpressionMatch m = pattern.match(filter);
  return m.hasMatch() ? path + "." + m.captured(1) : path;
}

QString saveFileName(QWidget* parent, const QString& title, const QString& suggested,
                     const QString& filters) {
  QString chosen;
  const QString path = QFileDialog::getSaveFileName(parent, title, suggested, filters, &chosen);
  return withFilterSuffix(path, chosen.isEmpty() ? filters.section(";;", 0, 0) : chosen);
}

TableFormat tableFormatOfSuffix(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix == "csv"                        ? TableFormat::Csv
         : suffix == "md"                       ? TableFormat::Markdown
         : suffix == "tex" || suffix == "latex" ? TableFormat::Latex
                                                : TableFormat::Text;
}

QString tableFileFilters() {
  return QCoreApplication::translate("Export",
                                     "CSV (*.csv);;Markdown (*.md);;LaTeX (*.tex);;Text (*.txt)");
}

bool writeExport(const QString& path, const std::function<std::string()>& text, QString* error) {
  try {
    writeFileAtomically(path.toStdString(), text());
    return true;
  } catch (const std::exception& e) {
    if (error)
      *error = QCoreApplication::translate("Export", "Cannot write %1: %2")
                   .arg(path, QString::fromStdString(e.what()));
    return false;
  }
}

void exportWithDialog(QWidget* parent, const QString& title, const QString& filters,
                      const std::function<bool(const QString& path, QString* error)>& write) {
  const QString path = saveFileName(parent, title, QString(), filters);
  if (path.isEmpty()) return;
  QString error;
  if (!write(path, &error)) QMessageBox::warning(parent, title, error);
}

} // namespace ms::ui
