#pragma once
/// \file
/// The comparison table (robot x waypoint x index, best cells marked) as plain text, CSV,
/// Markdown or a LaTeX booktabs tabular, and the per-waypoint analysis of one robot.
///
/// Layout: one row per waypoint and index, one column per robot, then the mean over each
/// robot's reached waypoints. Best cells: '*' in text, a "best" column in CSV, bold in Markdown
/// and LaTeX. The direction of each index is in its own column. A robot that does not reach a
/// waypoint shows "unreached" there (in CSV: empty); an undefined index shows "undefined".

#include "analysis/task_analysis.hpp"
#include "trajectory/trajectory.hpp"

#include <string>
#include <vector>

namespace ms {

enum class TableFormat { Text, Csv, Markdown, Latex };

/// Parses "text", "csv", "md" / "markdown", "tex" / "latex"; throws std::invalid_argument.
TableFormat tableFormatFromName(const std::string& name);

/// With `paths` (the same robots' plans of the task's timed path), a last group of rows "path":
/// feasible (or the number of events), duration [s] and each index's time mean, the best of the
/// feasible paths marked.
std::string comparisonTable(const Comparison& comparison, TableFormat format,
                            const PathComparison* paths = nullptr);

/// Per-waypoint table of one analysis: status, residuals, q, and the six indices.
std::string analysisTable(const Robot& robot, const TaskAnalysis& analysis, TableFormat format,
                          bool degrees);

/// A table of texts with nothing marked best, in any format; the first `alignLeft` columns are
/// left-aligned (text, Markdown, LaTeX), the others right-aligned.
std::string plainTable(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows, TableFormat format,
                       int alignLeft = 1);

/// A table of texts whose cells with `best` set (rows x columns, missing entries false) are
/// marked as comparisonTable() marks them; the text format ends with `footnote`.
std::string markedTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<std::vector<bool>>& best, TableFormat format,
                        int alignLeft, const std::string& footnote);

/// A CSV field: quoted (with its quotes doubled) when it holds a comma, a quote or a newline.
std::string csvField(const std::string& text);

/// A number as the tables print it: 6 significant digits, "inf", "undefined".
std::string formatNumber(double value, int digits = 6);

} // namespace ms
