#pragma once
/// \file
/// A symbolic model flattened into straight-line code: every distinct subexpression is one node,
/// computed once (common-subexpression elimination). The C export prints it; CompiledModel
/// evaluates it in double precision, fast enough to check a 6-DOF tau at many points.

#include "symbolic/symbolic_model.hpp"

#include <vector>

namespace ms::symbolic {

/// Straight-line code of a model's outputs. Nodes are in evaluation order (arguments first).
struct Program {
  enum class Op { Input, Constant, Add, Mul, PowInt, Sqrt, PowReal, Sin, Cos, Atan2, Abs };
  struct Node {
    Op op = Op::Constant;
    std::vector<int> args;
    double value = 0.0; ///< Constant
    int group = 0;      ///< Input: index into Model::inputs
    int index = 0;      ///< Input: index into the group's symbols
    int exponent = 0;   ///< PowInt
    int uses = 0;       ///< how many nodes and outputs use this one
  };
  std::vector<Node> nodes;
  /// One node per output entry: the model's outputs in order, each matrix row by row.
  std::vector<int> outputs;
};

/// Flattens the model. Parts without symbols (cos(1.9951), sqrt(2)) become constants.
/// \throws std::invalid_argument for a function that has no C equivalent.
Program flatten(const Model& model);

/// Number of doubles the model's outputs fill: the sum of rows x cols over Model::outputs.
std::size_t outputSize(const Model& model);

/// A model compiled for numeric evaluation.
class CompiledModel {
public:
  explicit CompiledModel(const Model& model);
  /// The outputs at `inputs` (one vector per Model::inputs group, each of the group's size),
  /// in the order of Program::outputs. \throws std::invalid_argument for wrong sizes.
  std::vector<double> evaluate(const std::vector<std::vector<double>>& inputs) const;
  const Program& program() const { return m_program; }

private:
  Program m_program;
  std::vector<std::size_t> m_groupSizes;
};

} // namespace ms::symbolic
