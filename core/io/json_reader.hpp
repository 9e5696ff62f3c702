#pragma once
/// \file
/// The strict JSON reader of every file section (internal to io/): a value with the JSON path
/// that leads to it, whose accessors fail with a ProjectError naming that path ("design.
/// parameters[0].lower: expected a number, got a string"), and objects that reject unknown
/// keys. Non-finite numbers: see jsonNumber().

#include "io/limits.hpp"
#include "io/project_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace ms::io {

using json = nlohmann::json;

/// JSON has no inf or NaN: every JSON the program writes has null for a non-finite number
/// (read back with Node::numberOrNull()).
inline json jsonNumber(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

inline const char* typeName(const json& v) {
  switch (v.type()) {
  case json::value_t::null: return "null";
  case json::value_t::boolean: return "a boolean";
  case json::value_t::string: return "a string";
  case json::value_t::array: return "an array";
  case json::value_t::object: return "an object";
  case json::value_t::discarded: return "nothing";
  default: return "a number";
  }
}

/// A JSON value with the path that leads to it, for error messages.
class Node {
public:
  Node(const json& value, std::string path, const std::string& where)
      : m_value(value), m_path(std::move(path)), m_where(where) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw ProjectError(m_where, m_path, message);
  }
  const json& raw() const { return m_value; }
  const std::string& path() const { return m_path; }

  Node key(const std::string& k) const {
    return Node(m_value.at(k), m_path.empty() ? k : m_path + "." + k, m_where);
  }
  Node at(std::size_t i) const {
    return Node(m_value.at(i), m_path + "[" + std::to_string(i) + "]", m_where);
  }
  bool has(const std::string& k) const { return m_value.is_object() && m_value.contains(k); }
  /// key(k), failing with "missing \"k\"" when there is none.
  Node need(const std::string& k) const {
    if (!has(k)) fail("missing \"" + k + "\"");
    return key(k);
  }

  const Node& requireObject(std::initializer_list<const char*> allowed) const {
    return requireObjectOf(allowed);
  }
  /// requireObject() with the allowed keys from a table (a vector of names).
  const Node& requireObject(const std::vector<std::string_view>& allowed) const {
    return requireObjectOf(allowed);
  }
  template <typename Keys> const Node& requireObjectOf(const Keys& allowed) const {
    if (!m_value.is_object()) fail(std::string("expected an object, got ") + typeName(m_value));
    for (auto it = m_value.begin(); it != m_value.end(); ++it) {
      bool known = false;
      for (const auto& a : allowed)
        known = known || it.key() == a;
      if (!known) {
        std::string list;
        for (const auto& a : allowed)
          list += (list.empty() ? "" : ", ") + std::string(a);
        Node(it.value(), m_path.empty() ? it.key() : m_path + "." + it.key(), m_where)
            .fail("unknown key '" + it.key() + "' (expected one of: " + list + ")");
      }
    }
    return *this;
  }
  std::size_t arraySize() const {
    if (!m_value.is_array()) fail(std::string("expected an array, got ") + typeName(m_value));
    return m_value.size();
  }
  double number() const {
    if (!m_value.is_number()) fail(std::string("expected a number, got ") + typeName(m_value));
    const double v = m_value.get<double>();
    if (!std::isfinite(v)) fail("is not finite");
    return v;
  }
  std::string string() const {
    if (!m_value.is_string()) fail(std::string("expected a string, got ") + typeName(m_value));
    return m_value.get<std::string>();
  }
  Eigen::Vector3d vector3() const {
    if (arraySize() != 3) fail("expected 3 numbers, got " + std::to_string(m_value.size()));
    return {at(0).number(), at(1).number(), at(2).number()};
  }
  double numberOr(const std::string& k, double fallback) const {
    return has(k) ? key(k).number() : fallback;
  }
  std::string stringOr(const std::string& k, const std::string& fallback) const {
    return has(k) ? key(k).string() : fallback;
  }

  bool boolean() const {
    if (!m_value.is_boolean()) fail(std::string("expected true or false, got ") + typeName(m_value));
    return m_value.get<bool>();
  }
  /// An integer within [lowest, highest].
  long long integer(long long lowest, long long highest) const {
    if (!m_value.is_number_integer())
      fail(std::string("expected an integer, got ") +
           (m_value.is_number() ? m_value.dump() : typeName(m_value)));
    if (m_value.is_number_unsigned() && m_value.get<unsigned long long>() >
                                            static_cast<unsigned long long>(highest))
      fail("is " + m_value.dump() + "; it must be at most " + std::to_string(highest));
    const long long v = m_value.get<long long>();
    if (v < lowest || v > highest)
      fail("is " + m_value.dump() + "; it must be within [" + std::to_string(lowest) + ", " +
           std::to_string(highest) + "]");
    return v;
  }
  /// A non-negative integer of 64 bits (seeds).
  unsigned long long unsignedInteger() const {
    if (!m_value.is_number_unsigned() && !(m_value.is_number_integer() && m_value.get<long long>() >= 0))
      fail(std::string("expected a non-negative integer, got ") +
           (m_value.is_number() ? m_value.dump() : typeName(m_value)));
    return m_value.get<unsigned long long>();
  }
  /// A number that may be non-finite: null reads as `ifNull` (NaN for an undefined index, +inf
  /// for a fitness); the strings "inf", "-inf" and "nan" of older files are read too.
  double numberOrNull(double ifNull) const {
    if (m_value.is_null()) return ifNull;
    if (m_value.is_string()) {
      const std::string s = m_value.get<std::string>();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
      fail("'" + s + "' is not a number");
    }
    if (!m_value.is_number()) fail(std::string("expected a number or null, got ") + typeName(m_value));
    return m_value.get<double>();
  }

private:
  const json& m_value;
  std::string m_path;
  const std::string& m_where;
};


/// Parses JSON text strictly: at most kMaxFileBytes, nesting at most kMaxNestingDepth deep, no
/// duplicate key in an object, numbers within the range of a double. Throws ProjectError with
/// `sourceName` (and line:column where the text has one) and the JSON path of a duplicate key.
json parseJson(const std::string& text, const std::string& sourceName);

} // namespace ms::io
