#include "project/project.hpp"

#include <charconv>
#include <stdexcept>

namespace ms {

const Robot& Project::robot(const std::string& nameOrIndex) const {
  for (const Robot& r : robots)
    if (r.name == nameOrIndex) return r;
  if (!nameOrIndex.empty() && nameOrIndex.find_first_not_of("0123456789") == std::string::npos) {
    std::size_t i = 0;
    const auto r = std::from_chars(nameOrIndex.data(), nameOrIndex.data() + nameOrIndex.size(), i);
    if (r.ec == std::errc() && i < robots.size()) return robots[i];
  }
  std::string names;
  for (std::size_t i = 0; i < robots.size(); ++i)
    names += (i ? ", " : "") + std::to_string(i) + " \"" + robots[i].name + "\"";
  throw std::invalid_argument("no robot \"" + nameOrIndex + "\" in the project (robots: " +
                              (names.empty() ? "none" : names) + ")");
}

} // namespace ms
