#include "symbolic/program.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ms::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

bool hasSymbol(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (is_a<GiNaC::symbol>(*it)) return true;
  return false;
}

class Flattener {
public:
  explicit Flattener(const Model& model) {
    for (std::size_t g = 0; g < model.inputs.size(); ++g)
      for (std::size_t i = 0; i < model.inputs[g].symbols.size(); ++i)
        m_inputs.emplace(model.inputs[g].symbols[i],
                         std::make_pair(static_cast<int>(g), static_cast<int>(i)));
  }

  int node(const ex& e) {
    const auto found = m_memo.find(e);
    if (found != m_memo.end()) return found->second;
    Program::Node n;
    if (is_a<GiNaC::numeric>(e) || !hasSymbol(e)) {
      const ex v = e.evalf();
      if (!is_a<GiNaC::numeric>(v) || !ex_to<GiNaC::numeric>(v).is_real())
        throw std::invalid_argument("C export: constant part has no real value");
      n.op = Program::Op::Constant;
      n.value = ex_to<GiNaC::numeric>(v).to_double();
    } else if (is_a<GiNaC::symbol>(e)) {
      const auto in = m_inputs.find(e);
      if (in == m_inputs.end())
        throw std::invalid_argument("C export: the expression has an unknown symbol");
      n.op = Program::Op::Input;
      n.group = in->second.first;
      n.index = in->second.second;
    } else if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
      n.op = is_a<GiNaC::add>(e) ? Program::Op::Add : Program::Op::Mul;
      for (std::size_t i = 0; i < e.nops(); ++i)
        n.args.push_back(node(e.op(i)));
    } else if (is_a<GiNaC::power>(e)) {
      const ex expo = e.op(1);
      n.args.push_back(node(e.op(0)));
      if (is_a<GiNaC::numeric>(expo) && ex_to<GiNaC::numeric>(expo).is_integer()) {
        n.op = Program::Op::PowInt;
        n.exponent = ex_to<GiNaC::numeric>(expo).to_int();
      } else if (expo.is_equal(GiNaC::numeric(1, 2))) {
        n.op = Program::Op::Sqrt;
      } else {
        n.op = Program::Op::PowReal;
        n.args.push_back(node(expo));
      }
    } else if (is_ex_the_function(e, GiNaC::sin) || is_ex_the_function(e, GiNaC::cos) ||
               is_ex_the_function(e, GiNaC::abs)) {
      n.op = is_ex_the_function(e, GiNaC::sin)   ? Program::Op::Sin
             : is_ex_the_function(e, GiNaC::cos) ? Program::Op::Cos
                                                 : Program::Op::Abs;
      n.args.push_back(node(e.op(0)));
    } else if (is_ex_the_function(e, GiNaC::atan2)) {
      n.op = Program::Op::Atan2;
      n.args.push_back(node(e.op(0)));
      n.args.push_back(node(e.op(1)));
    } else {
      std::ostringstream s;
      s << e;
      throw std::invalid_argument("C export: no C form for '" + s.str() + "'");
    }
    for (int a : n.args)
      ++m_program.nodes[a].uses;
    const int id = static_cast<int>(m_program.nodes.size());
    m_program.nodes.push_back(std::move(n));
    m_memo.emplace(e, id);
    return id;
  }

  Program take() { return std::move(m_program); }
  Program& program() { return m_program; }

private:
  std::map<ex, std::pair<int, int>, GiNaC::ex_is_less> m_inputs;
  std::map<ex, int, GiNaC::ex_is_less> m_memo;
  Program m_program;
};

} // namespace

Program flatten(const Model& model) {
  Flattener f(model);
  for (const Output& o : model.outputs)
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j) {
        const int id = f.node(o.value(i, j));
        ++f.program().nodes[id].uses;
        f.program().outputs.push_back(id);
      }
  return f.take();
}

std::size_t outputSize(const Model& model) {
  std::size_t n = 0;
  for (const Output& o : model.outputs)
    n += o.value.rows() * o.value.cols();
  return n;
}

CompiledModel::CompiledModel(const Model& model) : m_program(flatten(model)) {
  for (const InputGroup& g : model.inputs)
    m_groupSizes.push_back(g.symbols.size());
}

std::vector<double> CompiledModel::evaluate(const std::vector<std::vector<double>>& inputs) const {
  if (inputs.size() != m_groupSizes.size())
    throw std::invalid_argument("CompiledModel: " + std::to_string(inputs.size()) +
                                " input vectors for " + std::to_string(m_groupSizes.size()) +
                                " inputs");
  for (std::size_t g = 0; g < inputs.size(); ++g)
    if (inputs[g].size() != m_groupSizes[g])
      throw std::invalid_argument("CompiledModel: input " + std::to_string(g) + " has " +
                                  std::to_string(inputs[g].size()) + " values, needs " +
                                  std::to_string(m_groupSizes[g]));
  std::vector<double> v(m_program.nodes.size());
  for (std::size_t k = 0; k < m_program.nodes.size(); ++k) {
    const Program::Node& n = m_program.nodes[k];
    double r = 0.0;
    switch (n.op) {
    case Program::Op::Input: r = inputs[n.group][n.index]; break;
    case Program::Op::Constant: r = n.value; break;
    case Program::Op::Add:
      for (int a : n.args)
        r += v[a];
      break;
    case Program::Op::Mul:
      r = 1.0;
      for (int a : n.args)
        r *= v[a];
      break;
    case Program::Op::PowInt: r = std::pow(v[n.args[0]], n.exponent); break;
    case Program::Op::Sqrt: r = std::sqrt(v[n.args[0]]); break;
    case Program::Op::PowReal: r = std::pow(v[n.args[0]], v[n.args[1]]); break;
    case Program::Op::Sin: r = std::sin(v[n.args[0]]); break;
    case Program::Op::Cos: r = std::cos(v[n.args[0]]); break;
    case Program::Op::Atan2: r = std::atan2(v[n.args[0]], v[n.args[1]]); break;
    case Program::Op::Abs: r = std::abs(v[n.args[0]]); break;
    }
    v[k] = r;
  }
  std::vector<double> out;
  out.reserve(m_program.outputs.size());
  for (int id : m_program.outputs)
    out.push_back(v[id]);
  return out;
}

} // namespace ms::symbolic
