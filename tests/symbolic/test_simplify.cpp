// Exact numbers and the trigonometric rewrites: each rewrite on its textbook case, and soundness
// (simplified == original at random points) on random trigonometric polynomials.

#include "symbolic/exact.hpp"
#include "symbolic/simplify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace GiNaC;
using ms::symbolic::exactAngle;
using ms::symbolic::exactEntry;
using ms::symbolic::exactNumber;
using ms::symbolic::simplifyTrig;
using ms::symbolic::termCount;

double valueAt(const ex& e, const exmap& at) {
  const ex v = e.subs(at).evalf();
  EXPECT_TRUE(is_a<numeric>(v)) << e;
  return is_a<numeric>(v) ? ex_to<numeric>(v).to_double() : NAN;
}

TEST(ExactNumbers, ShortDecimalsBecomeRationals) {
  EXPECT_TRUE(exactNumber(0.4318).is_equal(numeric(2159, 5000)));
  EXPECT_TRUE(exactNumber(-9.81).is_equal(numeric(-981, 100)));
  EXPECT_TRUE(exactNumber(3.0).is_equal(numeric(3)));
  EXPECT_TRUE(exactNumber(1.5e-7).is_equal(numeric(15, 100000000)));
  const ex f = exactNumber(0.1234567890123456);
  ASSERT_TRUE(is_a<numeric>(f));
  EXPECT_FALSE(ex_to<numeric>(f).is_rational());
  EXPECT_EQ(ex_to<numeric>(f).to_double(), 0.1234567890123456);
  EXPECT_THROW(exactNumber(NAN), std::invalid_argument);
}

TEST(ExactNumbers, SpecialAnglesAreExactMultiplesOfPi) {
  EXPECT_TRUE(exactAngle(-1.5707963267948966).is_equal(-Pi / 2));
  EXPECT_TRUE(exactAngle(M_PI).is_equal(Pi));
  EXPECT_TRUE(exactAngle(0.0).is_zero());
  EXPECT_TRUE(ex(cos(exactAngle(M_PI / 2))).is_zero()); // not 6.1e-17
  EXPECT_TRUE(ex(sin(exactAngle(-M_PI / 2))).is_equal(ex(-1)));
  EXPECT_TRUE(exactAngle(1.9951).is_equal(numeric(19951, 10000)));
  EXPECT_TRUE(exactEntry(6.123233995736766e-17).is_zero());
  EXPECT_TRUE(exactEntry(-1.0 + 1e-16).is_equal(ex(-1)));
}

class Simplify : public ::testing::Test {
protected:
  symbol x{"x"}, y{"y"}, z{"z"}, m{"m"};
};

TEST_F(Simplify, Pythagoras) {
  EXPECT_TRUE(simplifyTrig(pow(sin(x), 2) + pow(cos(x), 2)).is_equal(ex(1)));
  EXPECT_TRUE(
      simplifyTrig(3 * m * pow(sin(x), 2) * y + 3 * m * pow(cos(x), 2) * y).is_equal(3 * m * y));
  EXPECT_TRUE(simplifyTrig(1 - pow(sin(x), 2)).is_equal(pow(cos(x), 2)));
  EXPECT_TRUE(simplifyTrig(pow(sin(x), 4) - pow(cos(x), 4) + 2 * pow(cos(x), 2)).is_equal(ex(1)));
}

TEST_F(Simplify, AngleSums) {
  EXPECT_TRUE(simplifyTrig(sin(x) * cos(y) + cos(x) * sin(y)).is_equal(sin(x + y)));
  EXPECT_TRUE(simplifyTrig(cos(x) * cos(y) - sin(x) * sin(y)).is_equal(cos(x + y)));
  // Which of x - y and y - x comes out depends on GiNaC's term order.
  const ex d = simplifyTrig(sin(x) * cos(y) - cos(x) * sin(y));
  EXPECT_TRUE(d.is_equal(sin(x - y)) || d.is_equal(-sin(y - x))) << d;
  const ex c = simplifyTrig(cos(x) * cos(y) + sin(x) * sin(y));
  EXPECT_TRUE(c.is_equal(cos(x - y)) || c.is_equal(cos(y - x))) << c;
  // Nested: cos(x + y + z) from its triple expansion.
  const ex expanded = (cos(x + y) * cos(z) - sin(x + y) * sin(z))
                          .subs(lst{cos(x + y) == cos(x) * cos(y) - sin(x) * sin(y),
                                    sin(x + y) == sin(x) * cos(y) + cos(x) * sin(y)})
                          .expand();
  EXPECT_EQ(termCount(expanded), 4u);
  EXPECT_TRUE(simplifyTrig(expanded).is_equal(cos(x + y + z))) << simplifyTrig(expanded);
  // A common factor survives: 3 m (s1 c2 + c1 s2) = 3 m sin(x + y).
  EXPECT_TRUE(
      simplifyTrig(3 * m * (sin(x) * cos(y) + cos(x) * sin(y))).is_equal(3 * m * sin(x + y)));
}

TEST_F(Simplify, LeavesWhatItCannotFoldAlone) {
  const ex e = 3 * sin(x) * cos(y) + 2 * cos(x) * sin(y);
  EXPECT_EQ(termCount(simplifyTrig(e)), 2u);
  EXPECT_TRUE((simplifyTrig(e) - e).expand().is_zero());
}

TEST_F(Simplify, SimplifiesInsideOpaqueFunctions) {
  const ex e = atan2(pow(sin(x), 2) + pow(cos(x), 2), sqrt(pow(sin(y), 2) + pow(cos(y), 2) + z));
  EXPECT_TRUE(simplifyTrig(e).is_equal(atan2(1, sqrt(1 + z)))) << simplifyTrig(e);
}

TEST_F(Simplify, IsSoundOnRandomTrigPolynomials) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, 7), coef(-3, 3), power(1, 3);
  const std::vector<ex> atoms{sin(x), cos(x), sin(y), cos(y), sin(x + z), cos(z), m, sin(z)};
  std::uniform_real_distribution<double> value(-3, 3);
  for (int trial = 0; trial < 60; ++trial) {
    ex e = 0;
    for (int t = 0; t < 8; ++t) {
      ex term = coef(rng);
      for (int f = 0; f < 3; ++f)
        term *= pow(atoms[pick(rng)], power(rng));
      e += term;
    }
    // Add some foldable structure on top of the noise.
    e += 2 * m * (pow(sin(y), 2) + pow(cos(y), 2)) * sin(x) +
         coef(rng) * (sin(x) * cos(y) + cos(x) * sin(y));
    const ex s = simplifyTrig(e);
    EXPECT_LE(termCount(s), termCount(e));
    for (int k = 0; k < 5; ++k) {
      const exmap at{{x, value(rng)}, {y, value(rng)}, {z, value(rng)}, {m, value(rng)}};
      EXPECT_NEAR(valueAt(s, at), valueAt(e, at), 1e-9 * (1 + std::abs(valueAt(e, at))))
          << "e = " << e << "\ns = " << s;
    }
  }
}

TEST_F(Simplify, CancelFlagStops) {
  std::atomic<bool> cancel{true};
  EXPECT_THROW(simplifyTrig(sin(x) * cos(y), &cancel), ms::symbolic::Cancelled);
}

} // namespace
