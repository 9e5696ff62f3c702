#pragma once
/// \file
/// Sound trigonometric simplification of polynomial expressions in sines and cosines.
///
/// The expression is expanded and read as a polynomial whose variables are the symbols and the
/// sines and cosines that occur in it (other non-polynomial parts, such as sqrt(...) or
/// atan2(...), are kept whole as opaque variables). Three exact rewrites are then applied until
/// none shortens the polynomial any more:
/// - Pythagoras: k s^2 m + k c^2 m -> k m, and k m - k s^2 m -> k c^2 m (and the same with s and
///   c swapped), where s = sin(x), c = cos(x) and m is any monomial;
/// - a global choice per argument x of writing even powers of cos(x) through sin(x) or the
///   other way round, kept only when it gives fewer terms;
/// - angle sums: k sin(x)cos(y)m + k cos(x)sin(y)m -> k sin(x+y)m, with the other three forms
///   sin(x-y), cos(x+y), cos(x-y).
/// Every rewrite replaces terms by an equal expression, so the result equals the input for every
/// value of the variables. Terms with exact (rational) coefficients cancel exactly; among
/// floating-point coefficients (from robot constants that are not short decimals) those below
/// 64 eps times the largest one are dropped as rounding noise.

#include <ginac/ginac.h>

#include <atomic>
#include <stdexcept>

namespace ms::symbolic {

/// Thrown by the symbolic algorithms when their cancel flag is set.
class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("symbolic generation cancelled") {}
};

/// Throws Cancelled when `cancel` is set.
inline void throwIfCancelled(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

/// The simplified, expanded form of e (see the file comment). Subexpressions inside opaque
/// functions are simplified too.
/// \param cancel optional flag, checked between passes; when set, Cancelled is thrown.
GiNaC::ex simplifyTrig(const GiNaC::ex& e, const std::atomic<bool>* cancel = nullptr);

/// Number of terms of e once expanded (1 for a monomial, 0 for zero): a size for progress
/// reports and tests.
std::size_t termCount(const GiNaC::ex& e);

} // namespace ms::symbolic
