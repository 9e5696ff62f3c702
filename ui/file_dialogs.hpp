#pragma once
// Save dialogs that do what their file type says: a name typed without an extension gets the
// chosen filter's ("cmp2" with "Markdown (*.md)" chosen becomes "cmp2.md").

#include "io/table_export.hpp"

#include <QString>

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

} // namespace ms::ui
