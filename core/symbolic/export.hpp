#pragma once
/// \file
/// Exports of a symbolic model: LaTeX equations for a report, a plain C99 function, plain text.

#include "symbolic/symbolic_model.hpp"

#include <string>

namespace ms::symbolic {

enum class Format { Latex, C, Text };

/// "latex", "c", "text" -> Format. \throws std::invalid_argument naming the accepted words.
Format formatFromName(const std::string& name);

/// `ms_<robot>_<what>` with every character that is not a letter or digit replaced by '_'.
std::string defaultFunctionName(const Model& model);

/// An amsmath `align*` environment per output, one equation per entry (the upper triangle of M),
/// long sums broken over lines, with comments naming the robot, variables and constants. Meant
/// for \input into a document that loads amsmath (and allows display breaks).
std::string toLatex(const Model& model);

/// A self-contained C99 translation unit (only <math.h>) defining
///
///     void NAME(const double q[n], [const double qd[n], const double qdd[n],]
///               [const double c[k],] double out[N]);
///
/// which writes the outputs row by row into `out`; a comment above it documents every input and
/// the layout of `out`. Shared subexpressions are computed once into `const double t<i>`
/// temporaries. \param functionName empty for defaultFunctionName().
/// \throws std::invalid_argument when functionName is not a C identifier (or is a keyword).
std::string toC(const Model& model, const std::string& functionName = "");
/// Throws std::invalid_argument unless `name` can name a C function.
void requireCIdentifier(const std::string& name);

/// One `NAME(i,j) = expression` line per entry (GiNaC's notation: q1, qd1, sin(q1), x^2), after
/// `#` comment lines naming the robot, variables and constants.
std::string toText(const Model& model);

/// The export in `format`.
std::string exportModel(const Model& model, Format format, const std::string& functionName = "");

} // namespace ms::symbolic
