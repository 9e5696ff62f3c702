// The symbolic models evaluated numerically against the numeric core (itself checked against
// Orocos KDL): FK, Jacobian, M, G and tau of every preset robot at 100 random states, of random
// robots (modified DH, prismatic joints, base and tool transforms, odd gravity), and with the
// constants kept as symbols; the thesis' printed FK of its 3-DOF arm; progress and cancellation.

#include "symbolic/program.hpp"
#include "symbolic/symbolic_model.hpp"

#include "dynamics/dynamics.hpp"
#include "kinematics/jacobian.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

namespace {

using namespace ms;
using symbolic::CompiledModel;
using symbolic::Model;
using symbolic::Quantity;

std::vector<std::string> presetFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::resource("robots")))
    if (e.path().extension() == ".json") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

Eigen::VectorXd randomJoints(std::mt19937_64& rng, const Robot& r) {
  Eigen::VectorXd q(r.dof());
  for (int i = 0; i < r.dof(); ++i)
    q(i) =
        r.joints[i].isRevolute() ? test::uniform(rng, -M_PI, M_PI) : test::uniform(rng, -0.5, 1.0);
  return q;
}

std::vector<double> toStd(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

/// Inputs of the model at (q, qd, qdd): q, [qd, qdd,] [constants].
std::vector<std::vector<double>> inputsFor(const Model& m, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  std::vector<std::vector<double>> in;
  for (const symbolic::InputGroup& g : m.inputs) {
    if (g.name == "q") in.push_back(toStd(q));
    if (g.name == "qd") in.push_back(toStd(qd));
    if (g.name == "qdd") in.push_back(toStd(qdd));
    if (g.name == "c") in.push_back(m.constantValues());
  }
  return in;
}

/// The outputs evaluated by GiNaC itself (subs + evalf), to check the compiled evaluation.
std::vector<double> ginacValues(const Model& m, const std::vector<std::vector<double>>& in) {
  const GiNaC::exmap at = m.substitution(in);
  std::vector<double> out;
  for (const symbolic::Output& o : m.outputs)
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j) {
        const GiNaC::ex v = o.value(i, j).subs(at).evalf();
        EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(v)) << o.value(i, j);
        out.push_back(GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double()
                                                     : NAN);
      }
  return out;
}

Eigen::MatrixXd block(const std::vector<double>& out, std::size_t offset, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      m(i, j) = out.at(offset + static_cast<std::size_t>(i * cols + j));
  return m;
}

double angleDifference(double a, double b) {
  return std::atan2(std::sin(a - b), std::cos(a - b));
}

/// Compares the model with the numeric core at `points` random states; the first `ginacPoints`
/// also compare the compiled evaluation with GiNaC's own.
void checkAgainstCore(const Robot& robot, const Model& model, int points, std::uint64_t seed,
                      int ginacPoints = 1) {
  std::mt19937_64 rng(seed);
  const CompiledModel compiled(model);
  const int n = robot.dof();
  DynamicsData data;
  for (int k = 0; k < points; ++k) {
    const Eigen::VectorXd q = randomJoints(rng, robot);
    const Eigen::VectorXd qd = test::randomVector(rng, n, 2.0);
    const Eigen::VectorXd qdd = test::randomVector(rng, n, 3.0);
    const auto in = inputsFor(model, q, qd, qdd);
    const std::vector<double> out = compiled.evaluate(in);
    if (k < ginacPoints) {
      const std::vector<double> viaGinac = ginacValues(model, in);
      ASSERT_EQ(viaGinac.size(), out.size());
      for (std::size_t i = 0; i < out.size(); ++i)
        ASSERT_NEAR(out[i], viaGinac[i], 1e-9 * (1 + std::abs(viaGinac[i]))) << "entry " << i;
    }
    SCOPED_TRACE("robot " + robot.name + ", state " + std::to_string(k));
    switch (model.what) {
    case Quantity::ForwardKinematics: {
      const Eigen::Isometry3d X = toolPose(robot, q);
      ASSERT_TRUE(test::compareMatrices(block(out, 0, 4, 4), X.matrix(), 1e-10));
      ASSERT_TRUE(test::compareMatrices(block(out, 16, 3, 1), X.translation(), 1e-10));
      const Eigen::Vector3d rpy = rpyFromRotation(X.linear());
      if (std::abs(std::cos(rpy.y())) > 1e-6) {
        for (int i = 0; i < 3; ++i)
          ASSERT_NEAR(angleDifference(out[19 + i], rpy(i)), 0.0, 1e-9) << "rpy " << i;
      }
      break;
    }
    case Quantity::Jacobian: {
      KinematicsData kin;
      Jacobian J;
      geometricJacobian(robot, q, kin, J);
      ASSERT_TRUE(test::compareMatrices(block(out, 0, 6, n), J, 1e-10));
      break;
    }
    case Quantity::MassMatrix:
      ASSERT_TRUE(test::compareMatrices(block(out, 0, n, n), massMatrix(robot, data, q), 1e-10));
      break;
    case Quantity::Gravity:
      ASSERT_TRUE(
          test::compareMatrices(block(out, 0, n, 1), gravityTorques(robot, data, q), 1e-10));
      break;
    case Quantity::Torques:
      ASSERT_TRUE(test::compareMatrices(block(out, 0, n, 1), rnea(robot, data, q, qd, qdd), 1e-10));
      break;
    }
  }
}

struct PresetCase {
  std::string file;
  Quantity what;
};

void PrintTo(const PresetCase& c, std::ostream* os) {
  *os << c.file << " " << symbolic::quantityName(c.what);
}

std::string caseName(const ::testing::TestParamInfo<PresetCase>& info) {
  std::string s = info.param.file.substr(0, info.param.file.size() - 5) + "_" +
                  symbolic::quantityName(info.param.what);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<PresetCase> presetCases() {
  std::vector<PresetCase> cases;
  for (const std::string& f : presetFiles())
    for (Quantity q : {Quantity::ForwardKinematics, Quantity::Jacobian, Quantity::MassMatrix,
                       Quantity::Gravity, Quantity::Torques})
      cases.push_back({f, q});
  return cases;
}

class PresetModel : public ::testing::TestWithParam<PresetCase> {};

TEST_P(PresetModel, EqualsTheNumericCoreAt100States) {
  const Robot robot = test::loadPreset(GetParam().file);
  const Model model = symbolic::generate(robot, GetParam().what);
  checkAgainstCore(robot, model, 100, 42);
}

/// Constants are exact, so no rounding leftovers (a 1e-17 coefficient) can appear.
TEST_P(PresetModel, HasNoTinyCoefficients) {
  const Robot robot = test::loadPreset(GetParam().file);
  const Model model = symbolic::generate(robot, GetParam().what);
  for (const symbolic::Output& o : model.outputs)
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j) {
        const GiNaC::ex e = o.value(i, j);
        for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
          if (GiNaC::is_a<GiNaC::numeric>(*it)) {
            const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(*it);
            EXPECT_TRUE(x.is_rational() || std::abs(x.to_double()) > 1e-12)
                << o.name << "(" << i + 1 << "," << j + 1 << ") = " << e;
          }
      }
}

INSTANTIATE_TEST_SUITE_P(Presets, PresetModel, ::testing::ValuesIn(presetCases()), caseName);

TEST(SymbolicModel, RandomRobotsWithEverythingTheCoreHandles) {
  std::mt19937_64 rng(2024);
  test::RandomRobotOptions options;
  options.maxDof = 4;
  options.prismaticProbability = 0.35;
  for (int trial = 0; trial < 6; ++trial) {
    const Robot robot = test::randomRobot(rng, options);
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (Quantity q : {Quantity::ForwardKinematics, Quantity::Jacobian, Quantity::MassMatrix,
                       Quantity::Gravity, Quantity::Torques})
      checkAgainstCore(robot, symbolic::generate(robot, q), 20, 100 + trial);
  }
}

TEST(SymbolicModel, ConstantsKeptAsSymbolsEvaluateToTheRobot) {
  std::mt19937_64 rng(5);
  test::RandomRobotOptions options;
  options.minDof = 3;
  options.maxDof = 3;
  Robot modified = test::randomRobot(rng, options);
  modified.convention = DhConvention::Modified;
  symbolic::Options symbols;
  symbols.symbolicConstants = true;
  for (const Robot& robot : {test::loadPreset("thesis-a-angular-3dof.json"),
                             test::loadPreset("thesis-b-scara.json"), modified}) {
    for (Quantity q : {Quantity::ForwardKinematics, Quantity::Jacobian, Quantity::MassMatrix,
                       Quantity::Gravity, Quantity::Torques}) {
      const Model model = symbolic::generate(robot, q, symbols);
      ASSERT_FALSE(model.constants.empty());
      ASSERT_EQ(model.inputs.back().name, "c");
      checkAgainstCore(robot, model, 20, 9);
    }
  }
  // The thesis' arm: a2 = a3 = 3 and the masses m2 = m3 = 1 become symbols; alpha1 = -pi/2
  // fixes the structure and stays a number.
  const Model m = symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"),
                                     Quantity::MassMatrix, symbols);
  std::vector<std::string> names;
  for (const symbolic::Constant& c : m.constants)
    names.push_back(c.symbol.get_name());
  EXPECT_EQ(names, (std::vector<std::string>{"a2", "m2", "a3", "m3"}));
  EXPECT_TRUE(m.outputs[0].value(2, 2).has(m.constants[3].symbol));  // m3 in M(3,3)
  EXPECT_FALSE(m.outputs[0].value(2, 2).has(m.constants[1].symbol)); // m2 is not
}

TEST(SymbolicModel, ModifiedDhNamesRowConstantsAsCraig) {
  Robot r = test::planar2R(1.0, 2.0);
  r.convention = DhConvention::Modified;
  symbolic::Options symbols;
  symbols.symbolicConstants = true;
  const Model m = symbolic::generate(r, Quantity::ForwardKinematics, symbols);
  ASSERT_EQ(m.constants.size(), 2u);
  EXPECT_EQ(m.constants[0].symbol.get_name(), "a0"); // a_{i-1} of row 1
  EXPECT_EQ(m.constants[1].symbol.get_name(), "a1");
}

// Section 4.2.1 of the thesis prints the 3-DOF arm's position (transcribed from the text):
//   Px = 3 cos(q1) cos(q2) + 3 cos(q1) cos(q2) cos(q3) - 3 cos(q1) sin(q2) sin(q3)
//   Py = 3 cos(q2) sin(q1) - 3 sin(q1) sin(q2) sin(q3) + 3 cos(q2) cos(q3) sin(q1)
//   Pz = -3 sin(q2) - 3 cos(q2) sin(q3) - 3 cos(q3) sin(q2)
TEST(SymbolicModel, ThesisArmPositionEqualsThePrintedFormulas) {
  const Model m = symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"),
                                     Quantity::ForwardKinematics);
  const auto& q = m.inputs[0].symbols;
  using GiNaC::cos;
  using GiNaC::sin;
  const GiNaC::ex px = 3 * cos(q[0]) * cos(q[1]) + 3 * cos(q[0]) * cos(q[1]) * cos(q[2]) -
                       3 * cos(q[0]) * sin(q[1]) * sin(q[2]);
  const GiNaC::ex py = 3 * cos(q[1]) * sin(q[0]) - 3 * sin(q[0]) * sin(q[1]) * sin(q[2]) +
                       3 * cos(q[1]) * cos(q[2]) * sin(q[0]);
  const GiNaC::ex pz = -3 * sin(q[1]) - 3 * cos(q[1]) * sin(q[2]) - 3 * cos(q[2]) * sin(q[1]);
  const symbolic::Output& p = m.outputs[1];
  ASSERT_EQ(p.name, "p");
  std::mt19937_64 rng(11);
  for (int k = 0; k < 100; ++k) {
    const GiNaC::exmap at{{q[0], test::uniform(rng, -M_PI, M_PI)},
                          {q[1], test::uniform(rng, -M_PI, M_PI)},
                          {q[2], test::uniform(rng, -M_PI, M_PI)}};
    const GiNaC::ex thesis[3] = {px, py, pz};
    for (unsigned i = 0; i < 3; ++i) {
      const double ours = GiNaC::ex_to<GiNaC::numeric>(p.value(i, 0).subs(at).evalf()).to_double();
      const double printed = GiNaC::ex_to<GiNaC::numeric>(thesis[i].subs(at).evalf()).to_double();
      ASSERT_NEAR(ours, printed, 1e-12) << "P"
                                        << "xyz"[i] << " = " << p.value(i, 0);
    }
  }
  // Ours is the folded form: Px = 3 cos(q1) (cos(q2) + cos(q2 + q3)), two terms, no q1 in Pz.
  EXPECT_EQ(symbolic::termCount(p.value(0, 0)), 2u) << p.value(0, 0);
  EXPECT_TRUE(p.value(0, 0).has(cos(q[1] + q[2]))) << p.value(0, 0);
  EXPECT_EQ(symbolic::termCount(p.value(2, 0)), 2u) << p.value(2, 0);
  EXPECT_FALSE(p.value(2, 0).has(q[0])) << p.value(2, 0);
  // And the bottom row of T is exactly (0, 0, 0, 1).
  const symbolic::Output& T = m.outputs[0];
  for (unsigned j = 0; j < 4; ++j)
    EXPECT_TRUE(T.value(3, j).is_equal(GiNaC::ex(j == 3 ? 1 : 0)));
}

// Section 4.2.1 also prints the arm's mass matrix in the link masses m2, m3 (transcribed):
//   M(1,1) = (81 m2 cos(q2)^2)/4 - 27 m3 + 9 m3 cos(q2)^2 + 27 m3 cos(q2 + q3/2)^2
//            + 27 m3 cos(q3/2)^2 + (81 m3 cos(q2 + q3)^2)/4
//   M(1,2) = M(1,3) = 0,  M(2,2) = (81 m2)/4 + (117 m3)/4 + 27 m3 cos(q3)
//   M(2,3) = (27 m3 (2 cos(q3) + 3))/4,  M(3,3) = (81 m3)/4
TEST(SymbolicModel, ThesisArmMassMatrixEqualsThePrintedFormulas) {
  symbolic::Options symbols;
  symbols.symbolicConstants = true;
  const Model m = symbolic::generate(test::loadPreset("thesis-a-angular-3dof.json"),
                                     Quantity::MassMatrix, symbols);
  std::map<std::string, GiNaC::symbol> c;
  for (const symbolic::Constant& k : m.constants)
    c.emplace(k.symbol.get_name(), k.symbol);
  ASSERT_EQ(c.size(), 4u);
  const GiNaC::symbol m2 = c.at("m2"), m3 = c.at("m3");
  const auto& q = m.inputs[0].symbols;
  using GiNaC::cos;
  using GiNaC::pow;
  const GiNaC::ex half = GiNaC::numeric(1, 2);
  const GiNaC::ex printed[3][3] = {
      {GiNaC::numeric(81, 4) * m2 * pow(cos(q[1]), 2) - 27 * m3 + 9 * m3 * pow(cos(q[1]), 2) +
           27 * m3 * pow(cos(q[1] + half * q[2]), 2) + 27 * m3 * pow(cos(half * q[2]), 2) +
           GiNaC::numeric(81, 4) * m3 * pow(cos(q[1] + q[2]), 2),
       0, 0},
      {0, GiNaC::numeric(81, 4) * m2 + GiNaC::numeric(117, 4) * m3 + 27 * m3 * cos(q[2]),
       GiNaC::numeric(27, 4) * m3 * (2 * cos(q[2]) + 3)},
      {0, GiNaC::numeric(27, 4) * m3 * (2 * cos(q[2]) + 3), GiNaC::numeric(81, 4) * m3}};
  std::mt19937_64 rng(12);
  for (int k = 0; k < 100; ++k) {
    const GiNaC::exmap at{{q[0], test::uniform(rng, -M_PI, M_PI)},
                          {q[1], test::uniform(rng, -M_PI, M_PI)},
                          {q[2], test::uniform(rng, -M_PI, M_PI)},
                          {m2, test::uniform(rng, 0.1, 5)},
                          {m3, test::uniform(rng, 0.1, 5)},
                          {c.at("a2"), 3},
                          {c.at("a3"), 3}};
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) {
        const double ours =
            GiNaC::ex_to<GiNaC::numeric>(m.outputs[0].value(i, j).subs(at).evalf()).to_double();
        const double thesis =
            GiNaC::ex_to<GiNaC::numeric>(printed[i][j].subs(at).evalf()).to_double();
        ASSERT_NEAR(ours, thesis, 1e-10) << "M(" << i + 1 << "," << j + 1 << ")";
      }
  }
}

TEST(SymbolicModel, ReadableMassMatrixOfThePlanarArm) {
  // 2R with point masses m at the link ends: M(1,2) = m l2 (l2 + l1 cos q2) exactly; no sin^2.
  Robot r = test::planar2R(1.0, 2.0);
  for (Link& l : r.links)
    l.mass = 1.0;
  const Model m = symbolic::generate(r, Quantity::MassMatrix);
  const auto& q = m.inputs[0].symbols;
  const GiNaC::ex m12 = m.outputs[0].value(0, 1);
  EXPECT_TRUE((m12 - (4 + 2 * GiNaC::cos(q[1]))).expand().is_zero()) << m12;
  const GiNaC::ex m11 = m.outputs[0].value(0, 0);
  EXPECT_TRUE((m11 - (6 + 4 * GiNaC::cos(q[1]))).expand().is_zero()) << m11;
}

TEST(SymbolicModel, ReportsProgressAndStopsWhenCancelled) {
  const Robot robot = test::loadPreset("puma560.json");
  std::vector<double> fractions;
  std::vector<std::string> steps;
  symbolic::Options o;
  o.progress = [&](double f, const std::string& step) {
    fractions.push_back(f);
    steps.push_back(step);
  };
  symbolic::generate(robot, Quantity::Gravity, o);
  ASSERT_GE(fractions.size(), 6u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_EQ(steps.back(), "done");

  std::atomic<bool> cancel{false};
  int calls = 0;
  o.cancel = &cancel;
  o.progress = [&](double, const std::string&) {
    if (++calls == 3) cancel = true; // as a GUI's Stop button would, between steps
  };
  EXPECT_THROW(symbolic::generate(robot, Quantity::Torques, o), symbolic::Cancelled);
  EXPECT_EQ(calls, 3);
  cancel = true;
  EXPECT_THROW(symbolic::generate(robot, Quantity::ForwardKinematics, o), symbolic::Cancelled);
}

TEST(SymbolicModel, NamesAndErrors) {
  EXPECT_EQ(symbolic::quantityFromName("mass"), Quantity::MassMatrix);
  EXPECT_EQ(std::string(symbolic::quantityName(Quantity::Torques)), "tau");
  EXPECT_THROW(symbolic::quantityFromName("inertia"), std::invalid_argument);
  Robot empty;
  empty.name = "empty";
  EXPECT_THROW(symbolic::generate(empty, Quantity::ForwardKinematics), std::invalid_argument);
}

} // namespace
