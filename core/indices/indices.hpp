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
#include "indices/criteria.hpp"
#include "model/task.hpp"
#include "model/ui_text.hpp"

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace ms {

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

  /// The criterion's value (criterion(index).value).
  double value(Index index) const;
};

/// The criteria table (indices/criteria.hpp), in Index order: name, long name, unit, definition,
/// better direction, thesis index, where it applies, and its value at one configuration. Units
/// are those of position rows and revolute joints (J in m/rad); with mixed rows J is made
/// homogeneous by the characteristic length and its singular values are in 1/rad. A new
/// criterion is one entry here (and its Index enumerator) plus its computation in
/// evaluateIndices() when it needs a field of its own.
inline constexpr unsigned kEverywhere = kAtWaypoint | kAlongPath | kOverWorkspace | kInDesign;
inline constexpr PerIndex<Criterion> kCriteria = {{
    {Index::CN, "CN", MS_UI_TEXT("ms::ui::AnalysisModel", "condition number"), "1", "sigma_1 / sigma_r (infinite at a singularity)",
     Better::Lower, true, kEverywhere, [](const IndexValues& v) { return v.cn; }},
    {Index::KM, "KM", MS_UI_TEXT("ms::ui::AnalysisModel", "kinematic manipulability"), "(m/rad)^r",
     "sigma_1 ... sigma_r (Yoshikawa)", Better::Higher, true, kEverywhere,
     [](const IndexValues& v) { return v.km; }},
    {Index::FM, "FM", MS_UI_TEXT("ms::ui::AnalysisModel", "force manipulability"), "(rad/m)^r", "1 / KM", Better::Higher, true,
     kEverywhere, [](const IndexValues& v) { return v.fm; }},
    {Index::MSV, "MSV", MS_UI_TEXT("ms::ui::AnalysisModel", "minimum singular value"), "m/rad", "sigma_r (Klein)", Better::Higher,
     true, kEverywhere, [](const IndexValues& v) { return v.msv; }},
    {Index::DM, "DM", MS_UI_TEXT("ms::ui::AnalysisModel", "dynamic manipulability"), "(kg m rad)^-r",
     "product of the r singular values of J M^-1 (Yoshikawa)", Better::Higher, true, kEverywhere,
     [](const IndexValues& v) { return v.dm; }},
    {Index::DI, "DI", MS_UI_TEXT("ms::ui::AnalysisModel", "dynamic isotropy"), "1",
     "s = tr(M^2)/tr(M), E = (M - s 1)/s, DI = 1/2 sum_{i<=j} E_ij^2", Better::Lower, true,
     kEverywhere, [](const IndexValues& v) { return v.di; }},
    {Index::CNF, "CN_F", MS_UI_TEXT("ms::ui::AnalysisModel", "condition number (Frobenius)"), "1",
     "(1/r) sqrt(tr(A) tr(A^-1)), A = J J^T (J^T J if n < rows)", Better::Lower, false,
     kAtWaypoint | kAlongPath | kInDesign, [](const IndexValues& v) { return v.cnFrobenius; }},
    {Index::ICN, "1/CN", MS_UI_TEXT("ms::ui::AnalysisModel", "inverse condition number"), "1",
     "1 / CN, 0 at a singularity (CN infinite; the local conditioning index, whose workspace "
     "mean is the GCI)",
     Better::Higher, false, kEverywhere,
     [](const IndexValues& v) { return 1.0 / v.cn; }},
}};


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
