// Exports: the C function is compiled by the system C compiler at test time, loaded and compared
// with the numeric core; the text export parses back (GiNaC's parser) to the same expressions;
// the LaTeX export has one equation per entry.

#include "symbolic/export.hpp"
#include "symbolic/program.hpp"

#include "dynamics/dynamics.hpp"
#include "kinematics/jacobian.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using namespace ms;
using symbolic::Model;
using symbolic::Quantity;

namespace fs = std::filesystem;

/// A fresh temporary folder, removed at the end of the test.
class TempDir {
public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "ms-symbolic-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    m_path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
  }
  const fs::path& path() const { return m_path; }

private:
  fs::path m_path;
};

bool haveCompiler() {
  return std::system("cc --version > /dev/null 2>&1") == 0;
}

/// Compiles `source` as a shared object with strict C99 flags and loads it.
class CompiledC {
public:
  CompiledC(const TempDir& dir, const std::string& source, const std::string& name) {
    const fs::path c = dir.path() / (name + ".c"), so = dir.path() / (name + ".so"),
                   log = dir.path() / (name + ".log");
    std::ofstream(c) << source;
    const std::string cmd = "cc -std=c99 -pedantic -Wall -Wextra -Werror -O0 -fPIC -shared -o '" +
                            so.string() + "' '" + c.string() + "' -lm > '" + log.string() +
                            "' 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::ifstream in(log);
      m_error = std::string(std::istreambuf_iterator<char>(in), {});
      return;
    }
    m_handle = ::dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!m_handle) m_error = ::dlerror();
  }
  ~CompiledC() {
    if (m_handle) ::dlclose(m_handle);
  }
  CompiledC(const CompiledC&) = delete;
  CompiledC& operator=(const CompiledC&) = delete;
  const std::string& error() const { return m_error; }
  void* symbol(const std::string& name) const {
    return m_handle ? ::dlsym(m_handle, name.c_str()) : nullptr;
  }

private:
  void* m_handle = nullptr;
  std::string m_error;
};

using Fn1 = void (*)(const double*, double*);
using Fn2 = void (*)(const double*, const double*, double*);
using Fn3 = void (*)(const double*, const double*, const double*, double*);
using Fn4 = void (*)(const double*, const double*, const double*, const double*, double*);

/// Calls the compiled function with the model's inputs.
std::vector<double> call(void* fn, const Model& m, const std::vector<std::vector<double>>& in) {
  std::vector<double> out(symbolic::outputSize(m), NAN);
  switch (in.size()) {
  case 1: reinterpret_cast<Fn1>(fn)(in[0].data(), out.data()); break;
  case 2: reinterpret_cast<Fn2>(fn)(in[0].data(), in[1].data(), out.data()); break;
  case 3: reinterpret_cast<Fn3>(fn)(in[0].data(), in[1].data(), in[2].data(), out.data()); break;
  case 4:
    reinterpret_cast<Fn4>(fn)(in[0].data(), in[1].data(), in[2].data(), in[3].data(), out.data());
    break;
  default: ADD_FAILURE() << "unexpected number of inputs";
  }
  return out;
}

Eigen::MatrixXd asMatrix(const std::vector<double>& v, int rows, int cols, std::size_t offset = 0) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      m(i, j) = v.at(offset + static_cast<std::size_t>(i * cols + j));
  return m;
}

std::vector<double> toStd(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

/// The numeric core's value of the model's quantity.
Eigen::MatrixXd core(const Robot& r, Quantity what, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  DynamicsData data;
  switch (what) {
  case Quantity::ForwardKinematics: return toolPose(r, q).matrix();
  case Quantity::Jacobian: {
    KinematicsData kin;
    Jacobian J;
    geometricJacobian(r, q, kin, J);
    return J;
  }
  case Quantity::MassMatrix: return massMatrix(r, data, q);
  case Quantity::Gravity: return gravityTorques(r, data, q);
  case Quantity::Torques: return rnea(r, data, q, qd, qdd);
  }
  return {};
}

struct CCase {
  Robot robot;
  Quantity what;
  bool constants;
};

TEST(CExport, CompilesWithTheSystemCompilerAndMatchesTheCore) {
  if (!haveCompiler()) GTEST_SKIP() << "no C compiler 'cc' on PATH";
  std::mt19937_64 rng(3);
  test::RandomRobotOptions options;
  options.minDof = 3;
  options.maxDof = 3;
  const Robot random = test::randomRobot(rng, options);
  const std::vector<CCase> cases{
      {test::loadPreset("thesis-a-angular-3dof.json"), Quantity::ForwardKinematics, false},
      {test::loadPreset("puma560.json"), Quantity::Jacobian, false},
      {test::loadPreset("puma560.json"), Quantity::MassMatrix, false},
      {test::loadPreset("thesis-b-scara.json"), Quantity::Torques, false},
      {test::loadPreset("stanford.json"), Quantity::Gravity, false},
      {test::loadPreset("thesis-a-angular-3dof.json"), Quantity::Torques, true},
      {random, Quantity::Torques, false},
      {random, Quantity::ForwardKinematics, true},
  };
  TempDir dir;
  int index = 0;
  for (const CCase& c : cases) {
    symbolic::Options o;
    o.symbolicConstants = c.constants;
    const Model m = symbolic::generate(c.robot, c.what, o);
    const std::string name = "model" + std::to_string(index++);
    const std::string source = symbolic::toC(m, name);
    SCOPED_TRACE(c.robot.name + " " + symbolic::quantityName(c.what));
    EXPECT_NE(source.find("const double t"), std::string::npos) << "no shared temporaries";
    const CompiledC lib(dir, source, name);
    ASSERT_TRUE(lib.error().empty()) << lib.error() << "\n" << source.substr(0, 3000);
    void* fn = lib.symbol(name);
    ASSERT_NE(fn, nullptr);
    const int n = c.robot.dof();
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = test::randomVector(rng, n, M_PI);
      const Eigen::VectorXd qd = test::randomVector(rng, n, 2.0);
      const Eigen::VectorXd qdd = test::randomVector(rng, n, 3.0);
      std::vector<std::vector<double>> in{toStd(q)};
      if (c.what == Quantity::Torques) {
        in.push_back(toStd(qd));
        in.push_back(toStd(qdd));
      }
      if (c.constants) in.push_back(m.constantValues());
      const std::vector<double> out = call(fn, m, in);
      const Eigen::MatrixXd expected = core(c.robot, c.what, q, qd, qdd);
      ASSERT_TRUE(test::compareMatrices(
          asMatrix(out, static_cast<int>(expected.rows()), static_cast<int>(expected.cols())),
          expected, 1e-10));
    }
  }
}

TEST(CExport, NamesCannotInjectCode) {
  Robot r = test::loadPreset("thesis-a-angular-3dof.json");
  r.name = "x */ int injected = 1; /*\n\\end{align*} \\input{evil}";
  const Model m = symbolic::generate(r, Quantity::ForwardKinematics);
  const std::string c = symbolic::toC(m);
  EXPECT_EQ(c.find("*/ int injected"), std::string::npos) << c.substr(0, 400);
  for (const std::string& text : {symbolic::toLatex(m), symbolic::toText(m)}) {
    // The name stays inside its one comment line.
    const auto at = text.find("int injected");
    ASSERT_NE(at, std::string::npos);
    const auto lineStart = text.rfind('\n', at);
    EXPECT_TRUE(text[lineStart + 1] == '%' || text[lineStart + 1] == '#') << text.substr(0, 300);
    EXPECT_EQ(text.find("\n\\input{evil}"), std::string::npos);
  }
  // The default function name is an identifier whatever the robot is called.
  EXPECT_NO_THROW(symbolic::requireCIdentifier(symbolic::defaultFunctionName(m)));
  for (const char* bad : {"", "2fast", "my-func", "int", "a b", "x;y"})
    EXPECT_THROW(symbolic::requireCIdentifier(bad), std::invalid_argument) << bad;
  EXPECT_NO_THROW(symbolic::requireCIdentifier("_model_2"));
  EXPECT_THROW(symbolic::toC(m, "evil(); int x"), std::invalid_argument);
  if (!haveCompiler()) GTEST_SKIP() << "no C compiler 'cc' on PATH";
  TempDir dir;
  const CompiledC lib(dir, c, "named");
  ASSERT_TRUE(lib.error().empty()) << lib.error();
  EXPECT_EQ(lib.symbol("injected"), nullptr); // nothing but the model was defined
  EXPECT_NE(lib.symbol(symbolic::defaultFunctionName(m)), nullptr);
}

TEST(CExport, DocumentsItsSignatureAndLayout) {
  const Model m = symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"),
                                     Quantity::ForwardKinematics);
  const std::string c = symbolic::toC(m);
  EXPECT_NE(c.find("void ms_angular_3dof_fk(const double q[3], double out[22])"), std::string::npos)
      << c;
  EXPECT_NE(c.find("out[16 .. 18] = p (3 x 1): px py pz"), std::string::npos) << c;
  EXPECT_NE(c.find("#include <math.h>"), std::string::npos);
}

TEST(TextExport, ParsesBackToTheSameExpressions) {
  symbolic::Options o;
  o.symbolicConstants = true;
  const Model m = symbolic::generate(test::loadPreset("thesis-b-scara.json"), Quantity::Torques, o);
  const std::string text = symbolic::toText(m);
  GiNaC::symtab table;
  for (const symbolic::InputGroup& g : m.inputs)
    for (const GiNaC::symbol& s : g.symbols)
      table[s.get_name()] = s;
  GiNaC::parser reader(table, true); // strict: an unknown name is an error
  std::istringstream lines(text);
  std::string line;
  int checked = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find(" = ");
    ASSERT_NE(eq, std::string::npos) << line;
    const std::string lhs = line.substr(0, eq);
    const unsigned i = static_cast<unsigned>(std::stoi(lhs.substr(lhs.find('(') + 1)) - 1);
    const GiNaC::ex parsed = reader(line.substr(eq + 3));
    EXPECT_TRUE((parsed - m.outputs[0].value(i, 0)).expand().is_zero()) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(LatexExport, OneEquationPerEntry) {
  const Model fk = symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"),
                                      Quantity::ForwardKinematics);
  const std::string tex = symbolic::toLatex(fk);
  EXPECT_NE(tex.find("\\begin{align*}"), std::string::npos);
  EXPECT_NE(tex.find("P_x &= "), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\cos(q_{1})"), std::string::npos) << tex;
  EXPECT_NE(tex.find("T_{34} &= "), std::string::npos) << tex;
  const Model mass =
      symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"), Quantity::MassMatrix);
  const std::string texM = symbolic::toLatex(mass);
  EXPECT_NE(texM.find("M_{23} &= "), std::string::npos) << texM;
  EXPECT_EQ(texM.find("M_{32}"), std::string::npos) << "symmetric: upper triangle only";
  EXPECT_THROW(symbolic::formatFromName("pdf"), std::invalid_argument);
}

TEST(Export, ConstantsThatAreNotShortDecimalsPrintWithTheirShortestDigits) {
  // 13 significant digits: kept as a floating-point number, not as a fraction. GiNaC's own print
  // wrote such constants with 17 to 20 digits (0.12345678901230000377).
  Robot r = test::loadPreset("thesis-a-angular-3dof.json");
  r.joints[1].a = 0.1234567890123;
  r.joints[2].a = -1.2345678901234e-7;
  const Model fk = symbolic::generate(r, Quantity::ForwardKinematics);
  const std::string tex = symbolic::toLatex(fk), text = symbolic::toText(fk);
  EXPECT_NE(tex.find("0.1234567890123"), std::string::npos) << tex;
  EXPECT_NE(tex.find("1.2345678901234 \\cdot 10^{-7}"), std::string::npos) << tex;
  EXPECT_NE(text.find("1.2345678901234e-07"), std::string::npos) << text;
  for (const std::string* out : {&tex, &text}) {
    int run = 0, longest = 0;
    for (char c : *out)
      longest = std::max(longest, run = std::isdigit(static_cast<unsigned char>(c)) ? run + 1 : 0);
    EXPECT_LE(longest, 14) << *out;
  }
  // The text still parses back to the model's expressions, to the last bit of each constant.
  GiNaC::symtab table;
  for (const symbolic::InputGroup& g : fk.inputs)
    for (const GiNaC::symbol& s : g.symbols)
      table[s.get_name()] = s;
  GiNaC::parser reader(table, true);
  const auto px = text.find("\npx = ") + 1;
  ASSERT_NE(px, 0u) << text;
  const std::string line = text.substr(px + 5, text.find('\n', px) - px - 5); // after "px = "
  GiNaC::exmap at;
  for (const symbolic::InputGroup& g : fk.inputs)
    for (std::size_t k = 0; k < g.symbols.size(); ++k)
      at[g.symbols[k]] = GiNaC::numeric(0.3 + 0.1 * static_cast<double>(k));
  const double parsed = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(reader(line).subs(at))).to_double();
  const double model = GiNaC::ex_to<GiNaC::numeric>(
                           GiNaC::evalf(fk.outputs[1].value(0, 0).subs(at))).to_double();
  EXPECT_NEAR(parsed, model, 1e-15 * (1.0 + std::abs(model))) << line;
}

} // namespace
