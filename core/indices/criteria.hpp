#pragma once
/// \file
/// The criteria table: one descriptor per performance criterion, the one place that says which
/// criteria exist, what they are called in tables, files and on the command line, which way is
/// better and how each is read from an evaluation (IndexValues, indices/indices.hpp).
///
/// Every array of per-criterion values (PerIndex), every loop, table column, plot choice, JSON
/// key and CLI list of the program derives from this table; nothing else lists the criteria.
/// The table itself, kCriteria, is in indices/indices.hpp beside IndexValues, whose fields its
/// entries read. Adding a criterion is one enumerator of Index, one entry of kCriteria, and
/// its computation (a field of IndexValues filled by evaluateIndices(), or a function of the
/// fields already there). docs/development.md walks through it.
///
/// A criterion's `name` is its key in every file ("CN", "CN_F", ...), so values are written by
/// name and a file written before a criterion existed still reads (the new one is undefined).
/// `thesis` marks the six indices of the thesis (section 2.4): a fitness uses these unless told
/// otherwise, and the thesis' fitness divides its penalty by their number (six), not by the
/// size of this table.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ms {

enum class Better { Lower, Higher };

/// The criteria, in table order (the order of every column and array).
enum class Index : unsigned char {
  CN,  ///< condition number (2-norm)
  KM,  ///< kinematic manipulability
  FM,  ///< force manipulability
  MSV, ///< minimum singular value
  DM,  ///< dynamic manipulability
  DI,  ///< dynamic isotropy
  CNF, ///< condition number, Frobenius form
  ICN, ///< inverse condition number "1/CN" (local conditioning index)
};

inline constexpr std::size_t kIndexCount = 8;
inline constexpr std::array<Index, kIndexCount> kAllIndices = {
    Index::CN, Index::KM, Index::FM, Index::MSV, Index::DM, Index::DI, Index::CNF, Index::ICN};

/// One value (or flag, weight, statistic) per criterion, in table order.
template <typename T> using PerIndex = std::array<T, kIndexCount>;

/// The position of a criterion in the table and in every PerIndex array.
constexpr std::size_t slot(Index index) { return static_cast<std::size_t>(index); }

/// Where a criterion has a value (bits of Criterion::appliesTo).
enum CriterionScope : unsigned {
  kAtWaypoint = 1u << 0,  ///< task analysis, the comparison tables, `indices`
  kAlongPath = 1u << 1,   ///< timed paths: statistics over time
  kOverWorkspace = 1u << 2, ///< workspace analysis: global statistics over joint space
  kInDesign = 1u << 3,    ///< a term of a design run's fitness, an objective of NSGA-II
};

struct IndexValues;

struct Criterion {
  Index id;
  std::string_view name;       ///< short name and key in files and on the command line
  std::string_view longName;   ///< English long name (the GUI translates it)
  std::string_view unit;       ///< "1" when dimensionless; see docs/conventions.md
  std::string_view definition; ///< one line, as docs/conventions.md gives it
  Better better;               ///< which way is better
  bool thesis;                 ///< one of the thesis' six indices (on by default in a fitness)
  unsigned appliesTo;          ///< CriterionScope bits
  double (*value)(const IndexValues&); ///< the value at one configuration
};

/// The table (kCriteria), in Index order.
const PerIndex<Criterion>& criteria();
const Criterion& criterion(Index index);

/// The number of the thesis' indices (six): the divisor of the thesis' MetDisc penalty.
inline constexpr std::size_t kThesisIndexCount = 6;

/// Short name ("CN", ...), long name and direction of a criterion (from the table).
std::string_view indexName(Index index);
std::string_view indexLongName(Index index);
Better indexDirection(Index index);
/// The criterion called `name` ("CN", "CN_F", ...), if any.
std::optional<Index> indexFromName(std::string_view name);

/// "lower", "higher": the spelling of a direction in files and on the command line.
std::string_view betterName(Better better);
std::optional<Better> betterFromName(std::string_view name);

/// The names of every criterion, "CN, KM, ...", for messages.
std::string indexNameList();

/// The table's values of one field, for the defaults of settings structs.
PerIndex<Better> defaultDirections();
/// True for the thesis' six, false for the others: the criteria a fitness uses by default.
PerIndex<bool> defaultUse();

} // namespace ms
