#include "symbolic/exact.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ms::symbolic {

GiNaC::ex exactNumber(double x) {
  if (!std::isfinite(x))
    throw std::invalid_argument("symbolic model: the robot has a non-finite constant");
  if (x == 0.0) return 0;
  // The shortest decimal that reads back as x, e.g. "0.4318" or "1.2345678901234567e-05".
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  const std::string s(buf, res.ptr);
  std::string digits;
  int exponent = 0; // value = digits * 10^exponent
  bool negative = false, afterPoint = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '-') {
      negative = true;
    } else if (c == '.') {
      afterPoint = true;
    } else if (c == 'e' || c == 'E') {
      exponent += std::stoi(s.substr(i + 1));
      break;
    } else {
      digits += c;
      if (afterPoint) --exponent;
    }
  }
  const auto first = digits.find_first_not_of('0');
  digits = first == std::string::npos ? "0" : digits.substr(first);
  if (digits.size() > 12) return GiNaC::numeric(x);
  GiNaC::numeric value(std::stol(digits));
  if (negative) value = -value;
  const GiNaC::numeric ten(10);
  return exponent >= 0 ? value * GiNaC::pow(ten, exponent) : value / GiNaC::pow(ten, -exponent);
}

GiNaC::ex exactAngle(double x) {
  if (!std::isfinite(x))
    throw std::invalid_argument("symbolic model: the robot has a non-finite angle");
  const double step = M_PI / 12.0;
  const double k = std::round(x / step);
  if (std::abs(x - k * step) < 1e-12 && std::abs(k) < 1e6)
    return GiNaC::numeric(static_cast<long>(k), 12) * GiNaC::Pi;
  return exactNumber(x);
}

GiNaC::ex exactEntry(double x) {
  if (std::isfinite(x) && std::abs(x - std::round(x)) < 1e-14)
    return GiNaC::numeric(static_cast<long>(std::round(x)));
  return exactNumber(x);
}

} // namespace ms::symbolic
