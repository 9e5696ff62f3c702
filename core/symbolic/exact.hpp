#pragma once
/// \file
/// Exact GiNaC numbers from the doubles of a robot model.
///
/// A robot file stores decimals (0.4318 m, -9.81 m/s^2) and angles that are meant to be exact
/// (-1.5707963267948966 for -pi/2). Turning them into exact rationals and exact multiples of pi
/// lets GiNaC cancel terms exactly: cos(pi/2) is 0, not 6.1e-17, and no 1e-17 coefficients
/// survive a cancellation.

#include <ginac/ginac.h>

namespace ms::symbolic {

/// x as an exact rational when its shortest round-trip decimal form has at most 12 significant
/// digits (0.4318 -> 2159/5000, -9.81 -> -981/100, 3 -> 3); otherwise as a GiNaC floating-point
/// number equal to x. \throws std::invalid_argument if x is not finite.
GiNaC::ex exactNumber(double x);

/// An angle [rad]: k pi / 12 exactly when x is within 1e-12 of such a multiple (0, +-pi/2, pi,
/// pi/4, pi/6, ...), else exactNumber(x).
GiNaC::ex exactAngle(double x);

/// A rotation-matrix entry: the nearest integer when within 1e-14 of it (so 6.1e-17 becomes 0),
/// else exactNumber(x).
GiNaC::ex exactEntry(double x);

} // namespace ms::symbolic
