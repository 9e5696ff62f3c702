#include "symbolic/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ms::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

/// A monomial: (variable, exponent > 0) pairs sorted by variable.
using Monomial = std::vector<std::pair<int, int>>;
/// A polynomial: monomial -> non-zero coefficient.
using Poly = std::map<Monomial, numeric>;

int exponentOf(const Monomial& m, int var) {
  for (const auto& [v, e] : m)
    if (v == var) return e;
  return 0;
}

/// m times var^delta (delta may be negative); nullopt when an exponent would become negative.
std::optional<Monomial> times(const Monomial& m, int var, int delta) {
  Monomial r;
  r.reserve(m.size() + 1);
  bool placed = false;
  for (const auto& [v, e] : m) {
    if (!placed && v >= var) {
      placed = true;
      if (v == var) {
        const int n = e + delta;
        if (n < 0) return std::nullopt;
        if (n > 0) r.emplace_back(v, n);
        continue;
      }
      if (delta < 0) return std::nullopt;
      if (delta > 0) r.emplace_back(var, delta);
    }
    r.emplace_back(v, e);
  }
  if (!placed) {
    if (delta < 0) return std::nullopt;
    if (delta > 0) r.emplace_back(var, delta);
  }
  return r;
}

Monomial product(const Monomial& a, const Monomial& b) {
  Monomial r = a;
  for (const auto& [v, e] : b)
    r = *times(r, v, e);
  return r;
}

void accumulate(Poly& p, const Monomial& m, const numeric& c) {
  if (c.is_zero()) return;
  auto [it, inserted] = p.emplace(m, c);
  if (inserted) return;
  it->second += c;
  if (it->second.is_zero()) p.erase(it);
}

/// True when arg should be negated to get the canonical form of sin(arg), cos(arg): the term
/// of the alphabetically first symbol (or the number, if there is none) has a negative
/// coefficient. So cos(-q2) becomes cos(q2) and sin(q2 - q3) and sin(q3 - q2) share one form.
bool negativeArgument(const ex& arg) {
  const ex e = arg.expand();
  const std::size_t count = is_a<GiNaC::add>(e) ? e.nops() : 1;
  std::string bestName;
  bool bestNegative = false, found = false;
  for (std::size_t i = 0; i < count; ++i) {
    const ex term = is_a<GiNaC::add>(e) ? e.op(i) : e;
    numeric c(1);
    std::string name;
    const std::size_t factors = is_a<GiNaC::mul>(term) ? term.nops() : 1;
    for (std::size_t k = 0; k < factors; ++k) {
      const ex f = is_a<GiNaC::mul>(term) ? term.op(k) : term;
      if (is_a<numeric>(f))
        c = c * ex_to<numeric>(f);
      else if (is_a<GiNaC::symbol>(f) &&
               (name.empty() || ex_to<GiNaC::symbol>(f).get_name() < name))
        name = ex_to<GiNaC::symbol>(f).get_name();
    }
    if (!c.is_real()) return false;
    // A symbol-free term counts only when there is no symbol at all ("~" sorts last).
    const std::string key = name.empty() ? "~" : name;
    if (!found || key < bestName) {
      found = true;
      bestName = key;
      bestNegative = c.is_negative();
    }
  }
  return found && bestNegative;
}

/// sin(arg) or cos(arg) with the argument in canonical sign.
ex canonicalTrig(bool isSin, const ex& arg) {
  if (!negativeArgument(arg)) return isSin ? GiNaC::sin(arg) : GiNaC::cos(arg);
  return isSin ? -GiNaC::sin(-arg) : GiNaC::cos(-arg);
}

/// The variables of the polynomial view of an expression, and the conversions both ways.
class Ring {
public:
  explicit Ring(const std::atomic<bool>* cancel) : m_cancel(cancel) {}

  Poly fromEx(const ex& expanded) {
    Poly p;
    if (is_a<GiNaC::add>(expanded)) {
      for (std::size_t i = 0; i < expanded.nops(); ++i)
        addTerm(p, expanded.op(i));
    } else {
      addTerm(p, expanded);
    }
    return p;
  }

  ex toEx(const Poly& p) const {
    GiNaC::exvector terms;
    terms.reserve(p.size());
    for (const auto& [m, c] : p) {
      GiNaC::exvector factors;
      factors.reserve(m.size() + 1);
      factors.push_back(c);
      for (const auto& [v, e] : m)
        factors.push_back(GiNaC::pow(m_vars[v].value, e));
      terms.push_back(GiNaC::mul(factors));
    }
    return GiNaC::add(terms);
  }

  bool pythagoras(Poly& p) const {
    bool changed = false;
    for (bool again = true; again;) {
      again = false;
      for (const Monomial& key : keys(p)) {
        const auto it = p.find(key);
        if (it == p.end()) continue;
        const numeric c = it->second;
        for (const auto& [v, e] : key) {
          if (e < 2 || m_vars[v].arg < 0) continue;
          const int arg = m_vars[v].arg;
          const int other = m_vars[v].isSin ? m_cos[arg] : m_sin[arg];
          const Monomial rest = *times(key, v, -2);
          const Monomial otherSquared = *times(rest, other, 2);
          const auto jt = p.find(otherSquared);
          if (jt != p.end() && jt->second == c) { // c s^2 m + c c^2 m = c m
            p.erase(jt);
            p.erase(key);
            accumulate(p, rest, c);
            again = changed = true;
            break;
          }
          const auto kt = p.find(rest);
          if (kt != p.end() && kt->second == -c) { // c s^2 m - c m = -c c^2 m
            p.erase(kt);
            p.erase(key);
            accumulate(p, otherSquared, -c);
            again = changed = true;
            break;
          }
        }
      }
    }
    return changed;
  }

  /// Per argument, rewrites even powers of cos through sin or the other way when shorter.
  bool chooseDirections(Poly& p) const {
    bool changed = false;
    for (std::size_t arg = 0; arg < m_sin.size(); ++arg) {
      const int s = m_sin[arg], c = m_cos[arg];
      const bool hasEven = std::any_of(p.begin(), p.end(), [&](const auto& t) {
        return exponentOf(t.first, s) >= 2 || exponentOf(t.first, c) >= 2;
      });
      if (!hasEven) continue;
      Poly viaSin = rewriteEvenPowers(p, c, s);
      Poly viaCos = rewriteEvenPowers(p, s, c);
      pythagoras(viaSin);
      pythagoras(viaCos);
      Poly& shorter = viaSin.size() <= viaCos.size() ? viaSin : viaCos;
      if (shorter.size() < p.size()) {
        p = std::move(shorter);
        changed = true;
      }
    }
    return changed;
  }

  bool foldAngleSums(Poly& p) {
    bool changed = false;
    for (bool again = true; again;) {
      again = false;
      throwIfCancelled(m_cancel);
      for (const Monomial& key : keys(p)) {
        const auto it = p.find(key);
        if (it == p.end()) continue;
        const numeric c = it->second;
        if (foldOne(p, key, c)) again = changed = true;
      }
    }
    return changed;
  }

private:
  struct Variable {
    ex value;
    int arg = -1; // trigonometric argument index, -1 for other variables
    bool isSin = false;
  };

  static std::vector<Monomial> keys(const Poly& p) {
    std::vector<Monomial> k;
    k.reserve(p.size());
    for (const auto& t : p)
      k.push_back(t.first);
    return k;
  }

  /// from^(2h+r) -> from^r (1 - to^2)^h in every term.
  static Poly rewriteEvenPowers(const Poly& p, int from, int to) {
    Poly r;
    for (const auto& [m, c] : p) {
      const int e = exponentOf(m, from);
      if (e < 2) {
        accumulate(r, m, c);
        continue;
      }
      const int h = e / 2;
      const Monomial base = *times(m, from, -2 * h);
      numeric binomial(1);
      for (int j = 0; j <= h; ++j) {
        const numeric sign = j % 2 ? numeric(-1) : numeric(1);
        accumulate(r, *times(base, to, 2 * j), c * binomial * sign);
        binomial = binomial * numeric(h - j) / numeric(j + 1);
      }
    }
    return r;
  }

  /// One angle-sum fold starting at the term c * key, if its partner term exists.
  bool foldOne(Poly& p, const Monomial& key, const numeric& c) {
    for (const auto& [a, ea] : key) {
      if (m_vars[a].arg < 0) continue;
      for (const auto& [b, eb] : key) {
        const int x = m_vars[a].arg, y = m_vars[b].arg;
        if (y < 0 || x == y) continue;
        const bool sinA = m_vars[a].isSin, sinB = m_vars[b].isSin;
        if (sinB) continue;           // patterns start at sin(x)cos(y) or cos(x)cos(y)
        if (!sinA && a > b) continue; // cos(x)cos(y): once per pair
        const Monomial rest = *times(*times(key, a, -1), b, -1);
        const int pa = sinA ? m_cos[x] : m_sin[x];
        const int pb = m_sin[y];
        const Monomial partner = *times(*times(rest, pa, 1), pb, 1);
        const auto jt = p.find(partner);
        if (jt == p.end()) continue;
        const numeric c2 = jt->second;
        ex value;
        const ex& ax = m_args[x];
        const ex& ay = m_args[y];
        if (sinA) { // c sin(x)cos(y) +- c cos(x)sin(y)
          if (c2 == c)
            value = canonicalTrig(true, ax + ay);
          else if (c2 == -c)
            value = canonicalTrig(true, ax - ay);
          else
            continue;
        } else { // c cos(x)cos(y) -+ c sin(x)sin(y)
          if (c2 == -c)
            value = canonicalTrig(false, ax + ay);
          else if (c2 == c)
            value = canonicalTrig(false, ax - ay);
          else
            continue;
        }
        p.erase(partner);
        p.erase(key);
        const Poly v = fromEx(value.expand());
        for (const auto& [vm, vc] : v)
          accumulate(p, product(rest, vm), c * vc);
        return true;
      }
    }
    return false;
  }

  void addTerm(Poly& p, const ex& term) {
    numeric coefficient(1);
    std::map<int, int> exponents;
    std::function<void(const ex&)> factor = [&](const ex& f) {
      // sin(-x)^k = (-1)^k sin(x)^k, cos(-x)^k = cos(x)^k
      const bool isPower = is_a<GiNaC::power>(f);
      const ex base = isPower ? f.op(0) : f;
      if ((is_ex_the_function(base, GiNaC::sin) || is_ex_the_function(base, GiNaC::cos)) &&
          negativeArgument(base.op(0))) {
        const ex flipped = canonicalTrig(is_ex_the_function(base, GiNaC::sin), base.op(0));
        const ex e = isPower ? GiNaC::pow(flipped, f.op(1)) : flipped;
        const ex x = e.expand();
        if (is_a<GiNaC::mul>(x)) {
          for (std::size_t i = 0; i < x.nops(); ++i)
            factor(x.op(i));
        } else {
          factor(x);
        }
        return;
      }
      if (is_a<numeric>(f)) {
        coefficient = coefficient * ex_to<numeric>(f);
        return;
      }
      if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) &&
          ex_to<numeric>(f.op(1)).is_pos_integer()) {
        exponents[variable(f.op(0))] += ex_to<numeric>(f.op(1)).to_int();
        return;
      }
      exponents[variable(f)] += 1;
    };
    if (is_a<GiNaC::mul>(term)) {
      for (std::size_t i = 0; i < term.nops(); ++i)
        factor(term.op(i));
    } else {
      factor(term);
    }
    accumulate(p, Monomial(exponents.begin(), exponents.end()), coefficient);
  }

  int trigArgument(const ex& arg) {
    const auto found = m_argIndex.find(arg);
    if (found != m_argIndex.end()) return found->second;
    const int k = static_cast<int>(m_args.size());
    m_args.push_back(arg);
    m_argIndex.emplace(arg, k);
    m_sin.push_back(newVariable(GiNaC::sin(arg), k, true));
    m_cos.push_back(newVariable(GiNaC::cos(arg), k, false));
    return k;
  }

  int newVariable(const ex& value, int arg, bool isSin) {
    const int v = static_cast<int>(m_vars.size());
    m_vars.push_back({value, arg, isSin});
    m_varIndex.emplace(value, v);
    return v;
  }

  int variable(const ex& f) {
    if (is_ex_the_function(f, GiNaC::sin)) return m_sin[trigArgument(f.op(0))];
    if (is_ex_the_function(f, GiNaC::cos)) return m_cos[trigArgument(f.op(0))];
    ex value = f;
    if (!is_a<GiNaC::symbol>(f)) value = simplifyInside(f);
    const auto found = m_varIndex.find(value);
    if (found != m_varIndex.end()) return found->second;
    return newVariable(value, -1, false);
  }

  /// An opaque part (sqrt, atan2, a negative power) with its arguments simplified.
  ex simplifyInside(const ex& f) const {
    if (is_a<GiNaC::power>(f))
      return GiNaC::pow(simplifyTrig(f.op(0), m_cancel), simplifyTrig(f.op(1), m_cancel));
    if (is_a<GiNaC::function>(f)) {
      const std::atomic<bool>* cancel = m_cancel;
      struct Simplifier : GiNaC::map_function {
        const std::atomic<bool>* cancel;
        explicit Simplifier(const std::atomic<bool>* c) : cancel(c) {}
        ex operator()(const ex& e) override { return simplifyTrig(e, cancel); }
      } simplifier(cancel);
      return f.map(simplifier);
    }
    return f;
  }

  const std::atomic<bool>* m_cancel;
  std::vector<Variable> m_vars;
  std::map<ex, int, GiNaC::ex_is_less> m_varIndex;
  std::vector<ex> m_args;
  std::map<ex, int, GiNaC::ex_is_less> m_argIndex;
  std::vector<int> m_sin, m_cos; // variable of sin(arg), cos(arg) per argument
};

void dropFloatNoise(Poly& p) {
  double largest = 0.0;
  for (const auto& t : p)
    largest = std::max(largest, std::abs(t.second.to_double()));
  const double threshold = 64.0 * std::numeric_limits<double>::epsilon() * largest;
  for (auto it = p.begin(); it != p.end();) {
    if (!it->second.is_rational() && std::abs(it->second.to_double()) < threshold)
      it = p.erase(it);
    else
      ++it;
  }
}

} // namespace

ex simplifyTrig(const ex& e, const std::atomic<bool>* cancel) {
  throwIfCancelled(cancel);
  Ring ring(cancel);
  Poly p = ring.fromEx(e.expand());
  for (int round = 0; round < 32; ++round) {
    throwIfCancelled(cancel);
    bool changed = ring.pythagoras(p);
    changed = ring.chooseDirections(p) || changed;
    changed = ring.foldAngleSums(p) || changed;
    if (!changed) break;
  }
  dropFloatNoise(p);
  return ring.toEx(p);
}

std::size_t termCount(const ex& e) {
  const ex x = e.expand();
  if (x.is_zero()) return 0;
  return is_a<GiNaC::add>(x) ? x.nops() : 1;
}

} // namespace ms::symbolic
