#pragma once
// Save dialogs that do what their file type says: a name typed without an extension gets the
// chosen filter's ("cmp2" with "Markdown (*.md)" chosen becomes "cmp2.md").

#include "io/table_export.hpp"

#include <QString>

#include <functional>
#include <string>

class QWidget;

namespace ms::ui {

/// `path` with the first extension of `filter` ("Markdown (*.md *.markdown)") appended when
/// the file name has no extension; unchanged when it has one or the filter gives none.
QString withFilterSuffix(const QString& path, const QString& filter);

/// QFileDialog::getSaveFileName, then withFilterSuffix() with the filter the user chose.
QString saveFileName(QWidget* parent, const QString& title, const QString& suggested,
                     const QString& filters);

/// The table format a file name asks for: .csv, .md, .tex or .latex; text otherwise.
TableFormat tableFormatOfSuffix(const QString& path);

/// The filters of every Export Table… dialog: CSV, Markdown, LaTeX, text.
QString tableFileFilters();

/// What every export does: writes `text()` to `path` atomically; false, with "Cannot write PATH:
/// why" in `error`, when text() throws (nothing to export) or the file cannot be written.
bool writeExport(const QString& path, const std::function<std::string()>& text, QString* error);

/// An export button's action: saveFileName() with `title` and `filters`, then `write`; a failure
/// is shown in a message box of that title.
void exportWithDialog(QWidget* parent, const QString& title, const QString& filters,
                      const std::function<bool(const QString& path, QString* error)>& write);

} // namespace ms::ui
