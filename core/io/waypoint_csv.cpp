#include "io/waypoint_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ms {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string number(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  return std::string(buffer, r.ptr);
}

} // namespace

std::string waypointsToCsv(const Task& task) {
  std::string out = "x,y,z,roll,pitch,yaw\n";
  for (const Waypoint& w : task.waypoints) {
    for (int i = 0; i < 3; ++i)
      out += number(w.position(i)) + ',';
    for (int i = 0; i < 3; ++i)
      out += (w.rpy ? number((*w.rpy)(i)) : std::string()) + (i < 2 ? "," : "\n");
  }
  return out;
}

std::optional<Problem> waypointsFromCsv(const std::string& text, std::vector<Waypoint>& out) {
  out.clear();
  std::istringstream in(text);
  std::string raw;
  for (int n = 1; std::getline(in, raw); ++n) {
    const std::string line = trimmed(raw);
    if (line.empty() || line[0] == '#' || (n == 1 && line[0] == 'x')) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(trimmed(cell));
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    const std::string where = "line " + std::to_string(n);
    if (cells.size() != 3 && cells.size() != 6)
      return Problem{where, "expected x,y,z or x,y,z,roll,pitch,yaw", ProblemCode::CsvCells,
                     {static_cast<double>(n)}};
    const bool orientation = cells.size() == 6 && !cells[3].empty();
    double v[6] = {};
    for (std::size_t i = 0; i < (orientation ? 6u : 3u); ++i) {
      const std::string& c = cells[i];
      const auto r = std::from_chars(c.data(), c.data() + c.size(), v[i]);
      if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() || !std::isfinite(v[i]))
        return Problem{where + ", column " + std::to_string(i + 1),
                       "\"" + c + "\" is not a number", ProblemCode::NotANumber,
                       {static_cast<double>(n), static_cast<double>(i + 1)}};
    }
    Waypoint w;
    w.position = Eigen::Vector3d(v[0], v[1], v[2]);
    if (orientation) {
      w.rpy = Eigen::Vector3d(v[3], v[4], v[5]);
      w.constrained = ComponentMask::fullPose();
    }
    out.push_back(w);
  }
  if (out.empty()) return Problem{"", "no waypoints in the file", ProblemCode::NoWaypoints, {}};
  return std::nullopt;
}

} // namespace ms
