#include "io/waypoint_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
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
  std::string out = "x,y,z,roll,pitch,yaw,constrain,tolerance,orientation_tolerance\n";
  for (const Waypoint& w : task.waypoints) {
    for (int i = 0; i < 3; ++i)
      out += number(w.position(i)) + ',';
    for (int i = 0; i < 3; ++i)
      out += (w.rpy ? number((*w.rpy)(i)) : std::string()) + ',';
    std::string constrain;
    for (int c = 0; c < 6; ++c) {
      const auto component = static_cast<ComponentMask::Component>(c);
      if (w.constrained.has(component))
        constrain += (constrain.empty() ? "" : " ") + std::string(componentName(component));
    }
    out += constrain + ',' + number(w.tolerance) + ',' + number(w.orientationTolerance) + '\n';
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
    if (cells.size() != 3 && cells.size() != 6 && cells.size() != 9)
      return Problem{where,
                     "expected x,y,z or x,y,z,roll,pitch,yaw (then constrain, tolerance, "
                     "orientation_tolerance)",
                     ProblemCode::CsvCells,
                     {static_cast<double>(n)}};
    const bool orientation = cells.size() >= 6 && !cells[3].empty();
    double v[9] = {};
    auto read = [&](std::size_t i) -> std::optional<Problem> {
      const std::string& c = cells[i];
      const auto r = std::from_chars(c.data(), c.data() + c.size(), v[i]);
      if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() || !std::isfinite(v[i]))
        return Problem{where + ", column " + std::to_string(i + 1),
                       "\"" + c + "\" is not a number", ProblemCode::NotANumber,
                       {static_cast<double>(n), static_cast<double>(i + 1)}};
      return std::nullopt;
    };
    for (std::size_t i = 0; i < (orientation ? 6u : 3u); ++i)
      if (auto p = read(i)) return p;
    Waypoint w;
    w.position = Eigen::Vector3d(v[0], v[1], v[2]);
    if (orientation) {
      w.rpy = Eigen::Vector3d(v[3], v[4], v[5]);
      w.constrained = ComponentMask::fullPose();
    }
    if (cells.size() == 9) {
      if (!cells[6].empty()) {
        ComponentMask mask;
        std::istringstream names(cells[6]);
        for (std::string name; names >> name;) {
          const auto component = componentFromName(name);
          if (!component)
            return Problem{where + ", column 7",
                           "unknown component \"" + name + "\" (x, y, z, roll, pitch, yaw)",
                           ProblemCode::NoComponent,
                           {static_cast<double>(n), 7.0}};
          mask.set(*component);
        }
        w.constrained = mask;
      }
      if (!cells[7].empty()) {
        if (auto p = read(7)) return p;
        w.tolerance = v[7];
      }
      if (!cells[8].empty()) {
        if (auto p = read(8)) return p;
        w.orientationTolerance = v[8];
      }
    }
    // A waypoint rule (a constrained angle without rpy, a tolerance of 0) names its line.
    Task one;
    one.waypoints.push_back(w);
    if (std::vector<Problem> problems = validate(one); !problems.empty()) {
      Problem p = problems.front();
      const std::string rest = p.path.substr(p.path.find(']') + 1); // after "waypoints[0]"
      p.path = where + (rest.empty() ? "" : ", " + rest.substr(1));
      return p;
    }
    out.push_back(w);
  }
  if (out.empty()) return Problem{"", "no waypoints in the file", ProblemCode::NoWaypoints, {}};
  if (out.size() > kMaxWaypoints)
    return Problem{"", "the file has " + std::to_string(out.size()) + " waypoints; at most " +
                           std::to_string(kMaxWaypoints) + " are supported",
                   ProblemCode::TooManyWaypoints,
                   {static_cast<double>(out.size()), static_cast<double>(kMaxWaypoints)}};
  return std::nullopt;
}

} // namespace ms
