#pragma once
/// \file
/// The six performance indices of the thesis (section 2.4), exactly as ARCHITECTURE.md defines
/// them.
///
/// J is the task Jacobian: the rows of the geometric Jacobian [v; omega] that the task
/// constrains (ComponentMask bits x, y, z select v rows; any of roll, pitch, yaw selects all
/// three omega rows, since omega does not map one-to-one onto roll-pitch-yaw rates). When both
/// translational and rotational rows are present, the translational rows are divided by the
/// characteristic length L so that J is dimensionally homogeneous. r = min(rows, n) and
/// sigma_1 >= ... >= sigma_r are the singular values of J; M = M(q).
///
/// | index | definition                                              | better |
/// | CN    | sigma_1 / sigma_r (infinite at a singularity)           | lower  |
/// | CN_F  | (1/r) sqrt(tr(A) tr(A^-1)), A = J J^T (or J^T J if n<rows) | lower |
/// | KM    | sigma_1 ... sigma_r (Yoshikawa)                          | higher |
/// | FM    | 1 / KM                                                   | higher |
/// | MSV   | sigma_r (Klein)                                          | higher |
/// | DM    | product of the r singular values of J M^-1 (Yoshikawa)   | higher |
/// | DI    | s = tr(M^2)/tr(M), E = (M - s 1)/s, DI = 1/2 sum_{i<=j} E_ij^2 | lower |
///
/// The product of r singular values keeps KM and DM meaningful for fewer than six joints, where
/// det(J J^T) of a 6 x n Jacobian is always zero.

#include "dynamics/dynamics.hpp"
#include "model/task.hpp"

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace ms {

enum class Index { CN, KM, FM, MSV, DM, DI };
inline constexpr std::array<Index, 6> kAllIndices = {Index::CN,  Index::KM, Index::FM,
                                                     Index::MSV, Index::DM, Index::DI};
enum class Better { Lower, Higher };

/// Short name ("CN", ...), long name and direction of an index.
std::string_view indexName(Index index);
std::string_view indexLongName(Index index);
Better indexDirection(Index index);
/// The index called `name` ("CN", "KM", ...), if any.
std::optional<Index> indexFromName(std::string_view name);

/// "lower", "higher": the spelling of a direction in files and on the command line.
std::string_view betterName(Better better);
std::optional<Better> betterFromName(std::string_view name);

/// The program's one "better than" rule, for the comparison tables, the solution choice of the
/// task analysis and MetDisc: equal values up to rounding (1e-9 relative) tie, and a tied value
/// is not better; an infinite value ties only with itself; NaN (undefined) is never better and
/// anything defined beats it.
bool tiesWith(double a, double b);
/// True when a is better than b in direction `better` under the rule above.
bool isBetter(Better better, double a, double b);
/// isBetter() in the index's own direction.
bool isBetter(Index index, double a, double b);

/// Options of an index evaluation.
struct IndexOptions {
  ComponentMask rows = ComponentMask::position(); ///< task components whose rows enter J
  double characteristicLength = 1.0;              ///< L [m], used only for mixed rows
};

/// Why some values are infinite or undefined. Never silent: a caller reports these.
struct IndexFlags {
  bool jacobianSingular = false; ///< sigma_r <= 1e-10 sigma_1: CN = inf, KM = MSV = 0, FM = inf
  bool massMatrixSingular =
      false; ///< M(q) not invertible (e.g. a point mass on a joint axis): DM undefined (NaN)
  bool massless = false; ///< tr M = 0: DI undefined (NaN)
};

/// The indices at one configuration.
struct IndexValues {
  double cn = 0.0;
  double cnFrobenius = 0.0;
  double km = 0.0;
  double fm = 0.0;
  double msv = 0.0;
  double dm = 0.0;
  double di = 0.0;
  double characteristicLength = 1.0; ///< L used (1 when the rows need none)
  int rows = 0;                      ///< rows of the task Jacobian
  int rank = 0;                      ///< r = min(rows, n)
  IndexFlags flags;

  double value(Index index) const;
};

/// Task Jacobian type: at most 6 rows, at most kMaxJoints columns, on the stack.
using TaskJacobian =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

/// Workspace of evaluateIndices(); holds J, M and singular values of the last call.
struct IndexData {
  DynamicsData dyn;
  Jacobian J;      ///< geometric Jacobian [v; omega]
  TaskJacobian Jt; ///< task rows, scaled by 1/L where needed
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1> sigma; ///< singular values of Jt
};

/// True when the rows mix translation and rotation, so that L matters.
bool needsCharacteristicLength(ComponentMask rows);

/// Copies the rows of J that `rows` selects into Jt, dividing the translational ones by L when
/// needsCharacteristicLength(rows).
void taskJacobian(const Jacobian& J, ComponentMask rows, double L, TaskJacobian& Jt);

/// All six indices at q. Does not allocate.
/// \throws std::invalid_argument for a q of the wrong size, no rows, or L <= 0.
IndexValues evaluateIndices(const Robot& robot, IndexData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const IndexOptions& options);

/// Condition number (2-norm) of the task Jacobian at the J already in data.J, for a given L.
double conditionNumber(IndexData& data, ComponentMask rows, double L);

/// The characteristic length (Angeles) that minimises the mean 2-norm condition number over the
/// configurations qs, found by a scan over log L followed by golden-section refinement. Returns
/// 1 when the rows need no L.
double optimalCharacteristicLength(const Robot& robot, IndexData& data,
                                   std::span<const Eigen::VectorXd> qs, ComponentMask rows);

} // namespace ms
