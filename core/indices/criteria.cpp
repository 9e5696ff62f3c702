#include "indices/criteria.hpp"

#include "indices/indices.hpp"

namespace ms {
namespace {

constexpr bool tableInOrder() {
  for (std::size_t k = 0; k < kIndexCount; ++k)
    if (slot(kAllIndices[k]) != k) return false;
  return true;
}
static_assert(tableInOrder(), "kAllIndices must list Index in order");

constexpr bool entriesInOrder() {
  for (std::size_t k = 0; k < kIndexCount; ++k)
    if (kCriteria[k].id != kAllIndices[k]) return false;
  return true;
}
static_assert(entriesInOrder(), "kCriteria must hold one entry per Index, in order");

} // namespace

const PerIndex<Criterion>& criteria() { return kCriteria; }

const Criterion& criterion(Index index) { return kCriteria[slot(index)]; }

std::string_view indexName(Index index) { return criterion(index).name; }

std::string_view indexLongName(Index index) { return criterion(index).longName; }

Better indexDirection(Index index) { return criterion(index).better; }

std::optional<Index> indexFromName(std::string_view name) {
  for (const Criterion& c : kCriteria)
    if (c.name == name) return c.id;
  return std::nullopt;
}

std::string_view betterName(Better better) {
  return better == Better::Lower ? "lower" : "higher";
}

std::optional<Better> betterFromName(std::string_view name) {
  if (name == "lower") return Better::Lower;
  if (name == "higher") return Better::Higher;
  return std::nullopt;
}

std::string indexNameList() {
  std::string out;
  for (const Criterion& c : kCriteria)
    out += (out.empty() ? "" : ", ") + std::string(c.name);
  return out;
}

PerIndex<Better> defaultDirections() {
  PerIndex<Better> d{};
  for (std::size_t k = 0; k < kIndexCount; ++k)
    d[k] = kCriteria[k].better;
  return d;
}

PerIndex<bool> defaultUse() {
  PerIndex<bool> u{};
  for (std::size_t k = 0; k < kIndexCount; ++k)
    u[k] = kCriteria[k].thesis;
  return u;
}

} // namespace ms
