#include "ui/file_dialogs.hpp"

#include <QFileDialog>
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

} // namespace ms::ui
