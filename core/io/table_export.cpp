#include "io/table_export.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace ms {
namespace {

struct Cell {
  std::string text;
  bool best = false;
  bool latexReady = false; ///< already LaTeX (not escaped)
};
using Row = std::vector<Cell>;

std::string escapeLatex(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '_': out += "\\_"; break;
    case '%': out += "\\%"; break;
    case '&': out += "\\&"; break;
    case '#': out += "\\#"; break;
    case '$': out += "\\$"; break;
    case '{': out += "\\{"; break;
    case '}': out += "\\}"; break;
    case '~': out += "\\textasciitilde{}"; break;
    case '^': out += "\\textasciicircum{}"; break;
    case '\\': out += "\\textbackslash{}"; break;
    default: out += c;
    }
  }
  return out;
}

std::string escapeMarkdown(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

/// Renders header + rows in a format. `groupBreaks` are row indices before which LaTeX puts a
/// \midrule and text a blank line; `alignLeft` are the leading text columns.
/// Without `bests` no cell is marked: CSV has no "best" column, text no footnote.
std::string render(const Row& header, const std::vector<Row>& rows, TableFormat format,
                   int alignLeft, const std::vector<std::size_t>& groupBreaks, bool bests = true,
                   const std::string& footnote = "(* best of the robots on that row)") {
  std::ostringstream out;
  auto isBreak = [&](std::size_t i) {
    return std::find(groupBreaks.begin(), groupBreaks.end(), i) != groupBreaks.end();
  };
  switch (format) {
  case TableFormat::Csv: {
    auto line = [&](const Row& r, bool head) {
      std::string best;
      for (std::size_t c = 0; c < r.size(); ++c) {
        out << (c ? "," : "") << csvField(r[c].text);
        if (r[c].best) best += (best.empty() ? "" : ";") + header[c].text;
      }
      if (bests) out << "," << (head ? std::string("best") : csvField(best));
      out << "\n";
    };
    line(header, true);
    for (const Row& r : rows)
      line(r, false);
    break;
  }
  case TableFormat::Markdown: {
    out << "|";
    for (const Cell& c : header)
      out << " " << escapeMarkdown(c.text) << " |";
    out << "\n|";
    for (std::size_t c = 0; c < header.size(); ++c)
      out << (static_cast<int>(c) < alignLeft ? "---|" : "---:|");
    out << "\n";
    for (const Row& r : rows) {
      out << "|";
      for (const Cell& c : r)
        out << " " << (c.best ? "**" + escapeMarkdown(c.text) + "**" : escapeMarkdown(c.text))
            << " |";
      out << "\n";
    }
    break;
  }
  case TableFormat::Latex: {
    out << "% requires \\usepackage{booktabs}\n\\begin{tabular}{"
        << std::string(static_cast<std::size_t>(alignLeft), 'l')
        << std::string(header.size() - static_cast<std::size_t>(alignLeft), 'r')
        << "}\n\\toprule\n";
    for (std::size_t c = 0; c < header.size(); ++c)
      out << (c ? " & " : "") << escapeLatex(header[c].text);
    out << " \\\\\n\\midrule\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && isBreak(i)) out << "\\midrule\n";
      for (std::size_t c = 0; c < rows[i].size(); ++c) {
        const std::string t =
            rows[i][c].latexReady ? rows[i][c].text : escapeLatex(rows[i][c].text);
        out << (c ? " & " : "") << (rows[i][c].best ? "\\textbf{" + t + "}" : t);
      }
      out << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n";
    break;
  }
  case TableFormat::Text: {
    std::vector<std::size_t> width(header.size(), 0);
    auto shown = [](const Cell& c) { return c.best ? c.text + " *" : c.text; };
    for (std::size_t c = 0; c < header.size(); ++c)
      width[c] = header[c].text.size();
    for (const Row& r : rows)
      for (std::size_t c = 0; c < r.size(); ++c)
        width[c] = std::max(width[c], shown(r[c]).size());
    auto line = [&](const Row& r, bool head) {
      std::string s;
      for (std::size_t c = 0; c < r.size(); ++c) {
        const std::string t = head ? r[c].text : shown(r[c]);
        const std::string pad(width[c] - t.size(), ' ');
        if (c) s += "  ";
        s += static_cast<int>(c) < alignLeft ? t + pad : pad + t;
      }
      while (!s.empty() && s.back() == ' ')
        s.pop_back();
      out << s << "\n";
    };
    line(header, true);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && isBreak(i)) out << "\n";
      line(rows[i], false);
    }
    if (bests) out << footnote << "\n";
    break;
  }
  }
  return out.str();
}

Cell directionCell(Index index, TableFormat format) {
  const bool lower = indexDirection(index) == Better::Lower;
  if (format == TableFormat::Latex)
    return {lower ? "lower $\\downarrow$" : "higher $\\uparrow$", false, true};
  return {lower ? "lower" : "higher"};
}

} // namespace

std::string formatNumber(double v, int digits) {
  if (std::isnan(v)) return "undefined";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // to_chars: printf's %g, but always in the C locale (a GUI has called setlocale()).
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  const std::string out(buf, r.ptr);
  return out == "-0" ? "0" : out;
}

std::string plainTable(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows, TableFormat format,
                       int alignLeft) {
  const auto row = [](const std::vector<std::string>& texts) {
    Row r;
    for (const std::string& t : texts)
      r.push_back({t});
    return r;
  };
  std::vector<Row> body;
  for (const auto& r : rows)
    body.push_back(row(r));
  return render(row(header), body, format, alignLeft, {}, false);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string markedTable(const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::vector<std::vector<bool>>& best, TableFormat format,
                        int alignLeft, const std::string& footnote) {
  Row head;
  for (const std::string& t : header)
    head.push_back({t});
  std::vector<Row> body;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Row r;
    for (std::size_t c = 0; c < rows[i].size(); ++c)
      r.push_back({rows[i][c], i < best.size() && c < best[i].size() && best[i][c]});
    body.push_back(std::move(r));
  }
  return render(head, body, format, alignLeft, {}, true, footnote);
}

TableFormat tableFormatFromName(const std::string& name) {
  if (name == "text") return TableFormat::Text;
  if (name == "csv") return TableFormat::Csv;
  if (name == "md" || name == "markdown") return TableFormat::Markdown;
  if (name == "tex" || name == "latex") return TableFormat::Latex;
  throw std::invalid_argument("unknown table format '" + name + "' (text, csv, md, tex)");
}

std::string comparisonTable(const Comparison& c, TableFormat format, const PathComparison* paths) {
  Row header{{"Waypoint"}, {"Index"}, {"Better"}};
  for (const TaskAnalysis* a : c.analyses)
    header.push_back({a->robot});
  std::vector<Row> rows;
  std::vector<std::size_t> breaks;
  const bool csv = format == TableFormat::Csv;
  for (int w = 0; w <= c.waypoints; ++w) {
    breaks.push_back(rows.size());
    for (std::size_t k = 0; k < kIndexCount; ++k) {
      const Index index = kAllIndices[k];
      Row r{{w < c.waypoints ? std::to_string(w + 1) : std::string("mean")},
            {std::string(indexName(index))},
            directionCell(index, format)};
      for (std::size_t i = 0; i < c.analyses.size(); ++i) {
        const TaskAnalysis& a = *c.analyses[i];
        if (w == c.waypoints) {
          const IndexSummary& s = a.summary[k];
          r.push_back({s.count ? formatNumber(s.mean) : (csv ? "" : "none"), c.bestMean[k][i]});
        } else if (a.waypoints[w].status != IkStatus::Converged) {
          r.push_back({csv ? "" : "unreached"});
        } else {
          const double v = a.waypoints[w].indices.value(index);
          // CSV: an empty cell is a waypoint not reached, NaN an index undefined where it is
          // (both read as missing by spreadsheets and data tools, and told apart).
          r.push_back({csv && std::isnan(v) ? "NaN" : formatNumber(v), c.best[w][k][i]});
        }
      }
      rows.push_back(std::move(r));
    }
  }
  if (paths && paths->results.size() == c.analyses.size()) {
    breaks.push_back(rows.size());
    const auto pathRow = [&](const std::string& what, Cell better) {
      return Row{{"path"}, {what}, std::move(better)};
    };
    Row feasible = pathRow("feasible", {""});
    Row duration = pathRow("duration [s]", format == TableFormat::Latex
                                               ? Cell{"lower $\\downarrow$", false, true}
                                               : Cell{"lower"});
    for (std::size_t i = 0; i < paths->results.size(); ++i) {
      const TrajectoryResult* r = paths->results[i];
      feasible.push_back({!r ? std::string("not planned")
                             : r->feasible() ? std::string("yes")
                                             : "no: " + std::to_string(r->events.size()) + " events"});
      duration.push_back({r ? formatNumber(r->duration) : std::string(), paths->bestDuration[i]});
    }
    rows.push_back(std::move(feasible));
    rows.push_back(std::move(duration));
    for (std::size_t k = 0; k < kIndexCount; ++k) {
      const Index index = kAllIndices[k];
      Row r = pathRow(std::string(indexName(index)) + " mean", directionCell(index, format));
      for (std::size_t i = 0; i < paths->results.size(); ++i) {
        const TrajectoryResult* t = paths->results[i];
        r.push_back({t ? formatNumber(t->indices[k].mean) : std::string(), paths->bestMean[k][i]});
      }
      rows.push_back(std::move(r));
    }
  }
  return render(header, rows, format, 3, breaks);
}

std::string analysisTable(const Robot& robot, const TaskAnalysis& a, TableFormat format,
                          bool degrees) {
  Row header{{"Waypoint"}, {"Status"}, {"Position error [m]"}, {"Orientation error [rad]"}};
  for (int i = 0; i < robot.dof(); ++i) {
    const bool rev = robot.joints[i].isRevolute();
    header.push_back({robot.joints[i].name + (rev ? (degrees ? " [deg]" : " [rad]") : " [m]")});
  }
  for (Index k : kAllIndices)
    header.push_back({std::string(indexName(k))});
  std::vector<Row> rows;
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
    const WaypointAnalysis& wa = a.waypoints[w];
    Row r{{std::to_string(w + 1)},
          {std::string(ikStatusName(wa.status))},
          {formatNumber(wa.positionError, 3)},
          {formatNumber(wa.orientationError, 3)}};
    for (int i = 0; i < robot.dof(); ++i) {
      const double f = degrees && robot.joints[i].isRevolute() ? 180.0 / M_PI : 1.0;
      r.push_back({formatNumber(wa.q(i) * f)});
    }
    for (Index k : kAllIndices)
      r.push_back({formatNumber(wa.indices.value(k))});
    rows.push_back(std::move(r));
  }
  Row min{{"min"}, {""}, {""}, {""}}, mean{{"mean"}, {""}, {""}, {""}},
      max{{"max"}, {""}, {""}, {""}};
  for (int i = 0; i < robot.dof(); ++i) {
    min.push_back({""});
    mean.push_back({""});
    max.push_back({""});
  }
  for (std::size_t k = 0; k < kIndexCount; ++k) {
    min.push_back({formatNumber(a.summary[k].min)});
    mean.push_back({formatNumber(a.summary[k].mean)});
    max.push_back({formatNumber(a.summary[k].max)});
  }
  const std::size_t summaryStart = rows.size();
  rows.push_back(min);
  rows.push_back(mean);
  rows.push_back(max);
  std::string out = render(header, rows, format, 2, {summaryStart});
  if (format == TableFormat::Text) out.erase(out.rfind("(* best"));
  return out;
}

} // namespace ms
