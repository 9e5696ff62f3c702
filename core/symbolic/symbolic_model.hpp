#pragma once
/// \file
/// Symbolic kinematic and dynamic models of a robot with GiNaC: the tool's homogeneous transform,
/// position and roll-pitch-yaw angles, the geometric Jacobian, the mass matrix M(q), the gravity
/// torques G(q) and the inverse dynamics tau(q, qd, qdd) by symbolic Newton-Euler.
///
/// The models follow the numeric core exactly (see model/robot.hpp): the robot's DH convention,
/// joint types, signs and offsets, base and tool transforms, gravity vector, link centres of mass
/// and inertias. The joint variables are the symbols q1 ... qn (qd1 ..., qdd1 ... for rates),
/// whatever the joints are called. Constants are exact numbers (see exact.hpp), or, on request,
/// symbols: a_i, d_i (revolute), theta_i (prismatic), alpha_i and m_i for every non-zero DH
/// constant and link mass, with the modified convention's a and alpha named a_{i-1}, alpha_{i-1}
/// as Craig writes them. Angles that are multiples of 90 degrees (the twists that fix the arm's
/// structure), joint signs and offsets, centres of mass and inertias stay numbers.
///
/// Generation can run on a worker thread: it reads only its arguments, reports progress through a
/// callback and stops with Cancelled when its cancel flag is set (checked between steps and inside
/// simplification). GiNaC expressions are reference counted without locks, so a Model must be
/// used by one thread at a time (hand it over when generation is done).

#include "model/robot.hpp"
#include "symbolic/simplify.hpp"

#include <ginac/ginac.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace ms::symbolic {

/// What to generate.
enum class Quantity {
  ForwardKinematics, ///< T (4x4, world pose of the tool), p (3x1), rpy (3x1: roll, pitch, yaw)
  Jacobian,          ///< J (6 x n), rows [v; omega] of the tool point in the world frame
  MassMatrix,        ///< M (n x n)
  Gravity,           ///< G (n x 1), the torques that hold the arm still
  Torques,           ///< tau (n x 1) = M(q) qdd + C(q, qd) qd + G(q), from Newton-Euler
};

/// "fk", "jacobian", "mass", "gravity", "tau".
const char* quantityName(Quantity what);
/// Inverse of quantityName. \throws std::invalid_argument naming the accepted words.
Quantity quantityFromName(const std::string& name);

/// Progress: the fraction done in [0, 1] and the step that starts ("link 3 of 6: forward pass").
using ProgressCallback = std::function<void(double fraction, const std::string& step)>;

struct Options {
  /// Keep the non-zero DH lengths, the angles that are not multiples of 90 degrees and the
  /// non-zero link masses as symbols (see the file comment).
  bool symbolicConstants = false;
  /// Run simplifyTrig() on every intermediate and final expression (off: plain expansion).
  bool simplify = true;
  /// When set (by another thread), generation stops with Cancelled at the next check.
  const std::atomic<bool>* cancel = nullptr;
  /// Called from the generating thread at each step; may be empty.
  ProgressCallback progress;
};

/// A constant kept as a symbol, with the robot's value for it.
struct Constant {
  GiNaC::symbol symbol;
  double value = 0.0;
  std::string meaning; ///< e.g. "a of joint 2 [m]"
};

/// One group of inputs of the model: "q", "qd", "qdd" or "c" (the symbolic constants).
struct InputGroup {
  std::string name;
  std::vector<GiNaC::symbol> symbols;
};

/// One result matrix; vectors are n x 1.
struct Output {
  std::string name;      ///< "T", "p", "rpy", "J", "M", "G", "tau"
  std::string latexName; ///< "T", "p", "\\mathrm{rpy}", "J", "M", "G", "\\tau"
  GiNaC::matrix value;
  bool symmetric = false; ///< M: exporters print the upper triangle only
  /// Names of the entries of a vector output (p: px, py, pz); empty: indexed names.
  std::vector<std::string> entryNames;
  std::vector<std::string> entryLatexNames;
};

/// A generated model.
struct Model {
  std::string robotName;
  Quantity what = Quantity::ForwardKinematics;
  int dof = 0;
  DhConvention convention = DhConvention::Standard;
  std::vector<InputGroup> inputs; ///< q; qd and qdd for tau; c when there are constants
  std::vector<Constant> constants;
  std::vector<Output> outputs;
  double seconds = 0.0; ///< wall time of generate()
  /// Total number of terms of the outputs' entries (expanded), a size measure.
  std::size_t terms() const;
  /// Values of the inputs in the order of `inputs`, as a GiNaC substitution list; `values[k]` has
  /// one entry per symbol of inputs[k].
  GiNaC::exmap substitution(const std::vector<std::vector<double>>& values) const;
  /// The values of the constants, in the order of the "c" input group.
  std::vector<double> constantValues() const;
};

/// Generates the symbolic model of `what` for `robot`.
/// \param[in] robot a valid robot (see validate()).
/// \throws Cancelled when options.cancel is set; std::invalid_argument for a robot with no joints
///         or non-finite constants.
Model generate(const Robot& robot, Quantity what, const Options& options = {});

} // namespace ms::symbolic
