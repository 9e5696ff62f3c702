#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace ms::cli {

std::function<void()> verb(std::function<int()> run) {
  return [run = std::move(run)] {
    int status = 0;
    try {
      status = run();
    } catch (const CLI::ParseError&) {
      throw; // a command-line error found by the verb: main reports it and exits 2
    } catch (const std::exception& e) {
      std::cerr << "manipulator-cli: error: " << e.what() << '\n';
      throw CLI::RuntimeError(1);
    }
    if (status != 0) throw CLI::RuntimeError(status);
    throw CLI::Success();
  };
}

CLI::Validator unsignedNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string digits = !text.empty() && text[0] == '+' ? text.substr(1) : text;
        std::uint64_t v = 0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (r.ec == std::errc::result_out_of_range)
          return "must be at most 18446744073709551615, not " + text;
        if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
          return "must be a whole number from 0 to 18446744073709551615, not " + text;
        return {};
      },
      "NON-NEGATIVE");
}

CLI::Validator finiteNumber(bool zeroAllowed, const char* name) {
  return CLI::Validator(
      [zeroAllowed](std::string& text) -> std::string {
        const std::string digits = !text.empty() && text[0] == '+' ? text.substr(1) : text;
        double v = 0.0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
          return "expected a number, not '" + text + "'";
        if (!std::isfinite(v)) return "must be a finite number, not " + text;
        if (zeroAllowed ? v < 0.0 : !(v > 0.0))
          return std::string(zeroAllowed ? "must not be negative" : "must be positive") +
                 ", not " + text;
        return {};
      },
      name);
}

std::vector<double> parseList(const std::string& text, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    // A decimal number, as written in files: from_chars reads no hex, no locale, and keeps
    // subnormals such as 1e-320.
    const std::string digits = !item.empty() && item[0] == '+' ? item.substr(1) : item;
    double v = 0.0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    const std::string where =
        " (value " + std::to_string(values.size() + 1) + " of '" + text + "')";
    if (r.ec == std::errc::result_out_of_range)
      throw std::invalid_argument(std::string(option) + ": '" + item +
                                  "' is beyond the range of a double" + where);
    if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size() ||
        !std::isfinite(v))
      throw std::invalid_argument(std::string(option) + ": '" + item +
                                  "' is not a finite decimal number" + where);
    values.push_back(v);
  }
  return values;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

/// A joint-space vector from the command line: one value per joint, revolute values in degrees
/// when --deg; zeros when not given.
Eigen::VectorXd jointValues(const Robot& robot, const std::string& text, const char* option,
                            bool degrees) {
  const int n = robot.dof();
  if (text.empty()) return Eigen::VectorXd::Zero(n);
  const std::vector<double> values = parseList(text, option);
  if (static_cast<int>(values.size()) != n)
    throw std::invalid_argument(std::string(option) + " has " + std::to_string(values.size()) +
                                " values; robot '" + robot.name + "' has " + std::to_string(n) +
                                " joints");
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i)
    q(i) = values[i] * (degrees && robot.joints[i].isRevolute() ? kDeg : 1.0);
  return q;
}

void requireOutput(const std::string& out, bool force) {
  if (!force && std::filesystem::exists(out))
    throw std::invalid_argument(out + " exists; pass --force to replace it");
  requireWritableFolder(out);
}

const Robot& chooseRobot(const Project& project, const std::string& nameOrIndex,
                         const std::string& file) {
  if (project.robots.empty()) throw std::invalid_argument(file + ": the project has no robots");
  if (!nameOrIndex.empty()) return project.robot(nameOrIndex);
  if (project.robots.size() > 1) {
    std::string names;
    for (const Robot& r : project.robots)
      names += (names.empty() ? "" : ", ") + r.name;
    throw std::invalid_argument("the project has " + std::to_string(project.robots.size()) +
                                " robots (" + names + "); choose one with --robot NAME or INDEX");
  }
  return project.robots.front();
}

Loaded load(const Options& o) {
  Loaded l;
  l.project = loadProject(o.project);
  l.robot = &chooseRobot(l.project, o.robot, o.project);
  return l;
}

void requireTask(const Loaded& l, const Options& o) {
  if (l.project.task.waypoints.empty())
    throw std::invalid_argument(o.project + ": the project has no task waypoints to analyse");
}

std::string describe(const Robot& r) {
  std::string types;
  for (const Joint& j : r.joints)
    types += j.isRevolute() ? 'R' : 'P';
  return "robot '" + r.name + "': " + std::to_string(r.dof()) + " joints (" + types + "), " +
         (r.convention == DhConvention::Standard ? "standard" : "modified") + " DH";
}

void addCommonOptions(CLI::App* cmd, Options& o, bool jointValues) {
  cmd->add_option("project", o.project, "project file (JSON)")->required();
  cmd->add_option("--robot", o.robot,
                  "robot name or 0-based index (needed when the project has several)");
  if (jointValues) { // only where a verb reads them (trajectory --help listed a --q that did nothing)
    cmd->add_option("--q", o.q,
                    "joint values, comma separated (rad or m; deg with --deg); default 0");
    cmd->add_flag("--deg", o.degrees, "revolute joint values in degrees (prismatic stay in metres)");
  }
  cmd->add_flag("--json", o.asJson, "print a JSON document instead of tables");
}

nlohmann::json header(const Robot& r, const char* verb) {
  return nlohmann::json{{"verb", verb}, {"robot", r.name}, {"dof", r.dof()}};
}

ComponentMask parseRows(const std::string& text) {
  if (text == "position") return ComponentMask::position();
  if (text == "pose") return ComponentMask::fullPose();
  ComponentMask mask;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto c = componentFromName(item);
    if (!c)
      throw std::invalid_argument("--rows: '" + item +
                                  "' is not position, pose or one of x, y, z, roll, pitch, yaw");
    mask.set(*c);
  }
  if (mask.empty()) throw std::invalid_argument("--rows selects no component");
  return mask;
}

} // namespace ms::cli
