#pragma once
/// \file
/// A workspace analysis (workspace/workspace.hpp) as files: the sampled cloud as CSV or VTK XML
/// PolyData, and the estimates as a table (text, CSV, Markdown, LaTeX).

#include "io/table_export.hpp"
#include "workspace/workspace.hpp"

#include <optional>
#include <string>

namespace ms {

/// The cloud's column and array names: "CN", "KM", "FM", "MSV", "DM", "DI", "inverse_CN".
std::string workspaceColumnName(int quantity);

/// The cloud as CSV: a header "x,y,z,CN,...,inverse_CN", then one line per point; an undefined
/// value is "nan", an infinite one "inf".
std::string workspaceCloudCsv(const WorkspaceCloud& cloud);

/// The cloud as VTK XML PolyData (ASCII, readable by vtkXMLPolyDataReader and ParaView): one
/// vertex per point and a point-data array per quantity. VTK's ASCII reader takes neither inf
/// nor nan: those are written as the largest float (inf) and 0 (nan), and the UInt8 array
/// "undefined" is 1 at the points where any quantity was either.
std::string workspaceCloudVtp(const WorkspaceCloud& cloud);

/// "1.234 +- 0.05": an estimate and its 95 % half-width (the value alone when it has none).
std::string formatEstimate(const Estimate& e);

/// The estimates as a table: per quantity its mean with the 95 % interval, minimum,
/// percentiles and maximum; then the two GCIs, the reachable volume (area) with its
/// resolution interval and, when given, the dexterous one.
std::string workspaceTable(const WorkspaceResult& result, TableFormat format,
                           const std::optional<DexterityResult>& dexterity = std::nullopt);

} // namespace ms
