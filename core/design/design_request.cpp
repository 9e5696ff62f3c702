#include "design/design_request.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace ms {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

bool isFree(std::string_view s) {
  return s.size() == 4 && std::equal(s.begin(), s.end(), "free", [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

/// The whole of `s` as a finite number, in the C locale.
bool readNumber(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
  return error == std::errc() && end == s.data() + s.size() && !s.empty() && std::isfinite(out);
}

bool readInteger(std::string_view s, int& out) {
  s = trimmed(s);
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
  return error == std::errc() && end == s.data() + s.size() && !s.empty();
}

} // namespace

BadTwist::BadTwist(std::string bad)
    : std::invalid_argument("the twist '" + bad + "' is not a number of degrees or \"free\""),
      item(std::move(bad)) {}

std::vector<double> parseTwistList(std::string_view text) {
  std::vector<double> out;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = trimmed(text.substr(0, comma));
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    if (item.empty()) continue;
    double degrees = 0.0;
    double twist = 0.0;
    if (isFree(item))
      twist = std::numeric_limits<double>::quiet_NaN();
    else if (readNumber(item, degrees))
      twist = degrees * M_PI / 180.0;
    else
      throw BadTwist(std::string(item));
    // Each twist is one option: one given twice would silently double its share.
    for (const double earlier : out)
      if (earlier == twist || (std::isnan(earlier) && std::isnan(twist)))
        throw std::invalid_argument("the twist '" + std::string(item) +
                                    "' is listed twice; each twist is one option");
    out.push_back(twist);
  }
  return out;
}

std::pair<int, int> parseJointRange(std::string_view text) {
  const std::size_t dots = text.find("..");
  int lo = 0, hi = 0;
  const bool ok = readInteger(text.substr(0, dots), lo) &&
                  (dots == std::string_view::npos ? (hi = lo, true)
                                                  : readInteger(text.substr(dots + 2), hi));
  if (!ok)
    throw std::invalid_argument(std::string(text) + ": expected MIN..MAX joints, e.g. 3..6");
  if (lo < 1 || hi < lo || hi > kMaxJoints)
    throw std::invalid_argument(std::string(text) + ": expected 1 <= MIN <= MAX <= " +
                                std::to_string(kMaxJoints));
  return {lo, hi};
}

double defaultReach(const Task& task) {
  double reach = 0.0;
  for (const Waypoint& w : task.waypoints)
    reach = std::max(reach, w.position.norm());
  return std::max(1.25 * reach, 0.1);
}

void setDriveChoices(DesignSettings& s, const Robot& templ) {
  if (!s.drives.catalogue)
    throw std::invalid_argument("drive choices need the run's drive catalogue");
  std::erase_if(s.choices, [](const DesignChoice& c) { return c.kind == ChoiceKind::Drive; });
  for (DesignChoice& c : driveChoices(templ, *s.drives.catalogue, s.choices))
    s.choices.push_back(std::move(c));
}

Robot designedRobotAt(const DesignSettings& settings, const Eigen::VectorXd& design, const Robot& templ,
                      const std::vector<Robot>& existing,
                      const std::vector<std::optional<Drive>>& drives) {
  const DesignSpace space = settings.space(templ);
  if (design.size() != space.size() || space.size() == 0)
    throw std::invalid_argument("the design run has no such design (" +
                                std::to_string(design.size()) + " values for a space of " +
                                std::to_string(space.size()) + ")");
  Robot designed = space.robotAt(design);
  if (drives.size() == designed.joints.size()) designed.drives = drives;
  for (Link& l : designed.links)
    l.shapes.clear();
  designed.name = uniqueRobotName(templ.name + "-designed", existing);
  designed.description = "Designed by " + std::string(algorithmTitle(settings.algorithm)) +
                         " from '" + templ.name + "' (seed " + std::to_string(settings.seed) +
                         ")";
  return designed;
}

} // namespace ms
