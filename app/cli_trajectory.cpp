// manipulator-cli trajectory: the task as a timed path (core/trajectory/trajectory.hpp): joint
// motion, speeds and torques along it, the indices' statistics, every event with its time; exit
// status 3 when the path is infeasible.

#include "cli_common.hpp"
#include "cli_output.hpp"
#include "cli_path.hpp"

#include "io/trajectory_export.hpp"
#include "trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace ms::cli {

TaskPath pathOf(const Task& task, const PathCli& c) {
  TaskPath path = task.path.value_or(TaskPath{});
  if (!c.segments.empty()) {
    const std::vector<std::string> kinds = splitList(c.segments);
    const std::size_t needed = task.waypoints.size() < 2 ? 0 : task.waypoints.size() - 1;
    if (kinds.size() != 1 && kinds.size() != needed)
      throw std::invalid_argument("--segments: give one kind for every segment or " +
                                  std::to_string(needed) + " (one per pair of waypoints), not " +
                                  std::to_string(kinds.size()));
    path.segments.resize(needed);
    for (std::size_t i = 0; i < needed; ++i) {
      const std::string& name = kinds.size() == 1 ? kinds[0] : kinds[i];
      const auto kind = segmentKindFromName(name);
      if (!kind) throw std::invalid_argument("--segments: '" + name + "' is not ptp, lin or circ");
      if (*kind == SegmentKind::Circ && path.segments[i].kind != SegmentKind::Circ)
        throw std::invalid_argument("--segments: a circ segment needs its via point, which only "
                                    "the project file gives (task.path.segments[].via)");
      path.segments[i].kind = *kind;
    }
  }
  if (path.segments.empty())
    throw std::invalid_argument("the task has no path: give its segments in the project "
                                "(task.path) or with --segments ptp|lin");
  for (PathSegment& s : path.segments) {
    if (c.speed > 0.0) s.law.speed = c.speed;
    if (c.acceleration > 0.0) s.law.acceleration = c.acceleration;
  }
  if (!c.payload.empty()) {
    const std::vector<double> v = parseList(c.payload, "--payload");
    if ((v.size() != 1 && v.size() != 4) || v[0] < 0.0)
      throw std::invalid_argument("--payload takes MASS or MASS,cx,cy,cz (kg, m in the tool frame)");
    path.payload.mass = v[0];
    if (v.size() == 4) path.payload.com = {v[1], v[2], v[3]};
  }
  return path;
}

void addPathOptions(CLI::App* cmd, PathCli& c) {
  cmd->add_option("--dt", c.dt, "time step in seconds (default 0.01)")->check(kPositive);
  cmd->add_option("--segments", c.segments,
                  "ptp or lin for every segment, or one kind per segment (ptp,lin,...): replaces "
                  "the project's segment kinds");
  cmd->add_option("--speed", c.speed,
                  "peak speed of every segment (m/s for lin and circ, rad/s or m/s per joint "
                  "for ptp)")
      ->check(kPositive);
  cmd->add_option("--acceleration", c.acceleration, "peak acceleration of every segment")
      ->check(kPositive);
  cmd->add_option("--payload", c.payload, "MASS or MASS,cx,cy,cz: a point load at the tool (kg, m)");
  cmd->add_option("--max-step", c.maxStep,
                  "a joint moving more than this in one step is a branch jump (rad; default 0.25)")
      ->check(kPositive);
}

namespace {

using nlohmann::json;

std::string limitText(double v) {
  return std::isfinite(v) ? text(v) : "-";
}

int runTrajectory(const Options& o, const PathCli& c) {
  if (!o.out.empty()) requireOutput(o.out, o.overwrite);
  Loaded l = load(o);
  requireTask(l, o);
  Task task = l.project.task;
  task.path = pathOf(task, c);
  TrajectoryOptions opt;
  opt.timeStep = c.dt;
  opt.maxJointStep = c.maxStep;
  if (o.length != "auto") {
    const std::vector<double> v = parseList(o.length, "--length");
    if (v.size() != 1 || !(v[0] > 0.0))
      throw std::invalid_argument("--length must be a positive length in metres or 'auto'");
    opt.characteristicLength = v[0];
  }
  const Robot& robot = *l.robot;
  const TrajectoryResult r = planTrajectory(robot, task, opt);
  if (!o.out.empty()) writeFileAtomically(o.out, trajectoryCsv(robot, r), outputMode(o.overwrite));
  const int status = r.feasible() ? 0 : 3;

  if (o.asJson) {
    json out = header(robot, "trajectory");
    out["duration"] = r.duration;
    out["time_step"] = c.dt;
    out["samples"] = r.samples.size();
    out["feasible"] = r.feasible();
    out["characteristic_length"] = r.characteristicLength;
    json segments = json::array();
    for (std::size_t k = 0; k < r.profiles.size(); ++k)
      segments.push_back({{"kind", std::string(segmentKindName(task.path->segments[k].kind))},
                          {"start", r.segmentStart[k]},
                          {"duration", r.profiles[k].duration},
                          {"distance", r.profiles[k].distance},
                          {"peak_speed", r.profiles[k].peakSpeed}});
    out["segments"] = std::move(segments);
    json joints = json::array();
    for (const JointPathStatistics& j : r.joints)
      joints.push_back({{"peak_speed", j.peakSpeed},
                        {"peak_effort", j.peakEffort},
                        {"rms_effort", j.rmsEffort},
                        {"velocity_limit", number(j.velocityLimit)},
                        {"effort_limit", number(j.effortLimit)},
                        {"speed_margin", j.speedMargin},
                        {"effort_margin", j.effortMargin}});
    out["joints"] = std::move(joints);
    json indices = json::object();
    for (std::size_t k = 0; k < kIndexCount; ++k)
      indices[std::string(indexName(kAllIndices[k]))] = {{"min", number(r.indices[k].min)},
                                                         {"mean", number(r.indices[k].mean)},
                                                         {"max", number(r.indices[k].max)}};
    out["indices"] = std::move(indices);
    out["worst_margin"] = {{"margin", r.worstMargin},
                           {"joint", r.worstJoint >= 0 ? json(r.worstJoint + 1) : json(nullptr)},
                           {"time", r.worstTime},
                           {"limit", r.worstIsEffort ? "effort" : "velocity"}};
    json events = json::array();
    for (const PathEvent& e : r.events)
      events.push_back({{"kind", std::string(pathEventName(e.kind))},
                        {"time", e.time},
                        {"end_time", e.endTime},
                        {"segment", e.segment + 1},
                        {"joint", e.joint >= 0 ? json(e.joint + 1) : json(nullptr)},
                        {"position", vectorJson(e.position)},
                        {"value", number(e.value)},
                        {"limit", number(e.limit)},
                        {"message", e.message}});
    out["events"] = std::move(events);
    out["velocity_consistency"] = r.velocityConsistency;
    out["csv"] = o.out.empty() ? json(nullptr) : json(o.out);
    std::cout << out.dump(2) << '\n';
    return status;
  }

  std::cout << describe(robot) << "\n" << r.samples.size() << " samples at dt = " << text(c.dt)
            << " s over " << text(r.duration, 4) << " s, " << r.profiles.size() << " segments";
  if (task.path->payload.mass > 0.0)
    std::cout << ", payload " << text(task.path->payload.mass) << " kg";
  std::cout << "\n\n";
  // Distances and speeds with their units: along the path for LIN and CIRC (m, or rad when only
  // the orientation turns); for PTP, whose profile is the normalised 0 to 1, the joint that
  // travels farthest, its travel and its peak speed (it printed "distance 1" without a unit).
  Table seg({"segment", "kind", "start [s]", "duration [s]", "distance", "peak speed"}, "llrrrr");
  // Each segment's samples, [begin, end) in one pass (they come in segment order): a segment
  // starts at the previous one's last sample.
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> begin(r.profiles.size(), kNone), end(r.profiles.size(), 0);
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto k = static_cast<std::size_t>(r.samples[i].segment);
    if (k >= begin.size()) continue;
    if (begin[k] == kNone) begin[k] = i;
    end[k] = i + 1;
  }
  for (std::size_t k = 0; k < r.profiles.size(); ++k) {
    const PathSegment& ps = task.path->segments[k];
    std::string distance, speed;
    if (ps.kind == SegmentKind::Ptp) {
      if (begin[k] != kNone) {
        const TrajectorySample& first = r.samples[begin[k] > 0 ? begin[k] - 1 : 0];
        const TrajectorySample& last = r.samples[end[k] - 1];
        Eigen::Index j = 0;
        (last.q - first.q).cwiseAbs().maxCoeff(&j);
        double peak = 0.0;
        for (std::size_t i = begin[k]; i < end[k]; ++i)
          peak = std::max(peak, std::abs(r.samples[i].qd(j)));
        const bool revolute = robot.joints[static_cast<std::size_t>(j)].isRevolute();
        distance = text(std::abs(last.q(j) - first.q(j)), 4) + (revolute ? " rad" : " m") +
                   " (joint " + std::to_string(j + 1) + ")";
        speed = text(peak, 4) + (revolute ? " rad/s" : " m/s");
      }
    } else {
      const bool turnOnly = r.profiles[k].distance > 0.0 && ps.kind == SegmentKind::Lin &&
                            (task.waypoints[k + 1].position - task.waypoints[k].position).norm() == 0.0;
      distance = text(r.profiles[k].distance, 4) + (turnOnly ? " rad" : " m");
      speed = text(r.profiles[k].peakSpeed, 4) + (turnOnly ? " rad/s" : " m/s");
    }
    seg.add({std::to_string(k + 1), std::string(segmentKindName(ps.kind)),
             text(r.segmentStart[k], 4), text(r.profiles[k].duration, 4), distance, speed});
  }
  std::cout << seg.str() << '\n';
  Table joints({"joint", "peak |qd|", "limit", "peak |tau|", "RMS tau", "limit"}, "lrrrrr");
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointPathStatistics& s = r.joints[j];
    joints.add({std::to_string(j + 1), text(s.peakSpeed, 4), limitText(s.velocityLimit),
                text(s.peakEffort, 4), text(s.rmsEffort, 4), limitText(s.effortLimit)});
  }
  std::cout << joints.str() << '\n';
  Table idx({"index", "min", "time mean", "max"}, "lrrr");
  for (std::size_t k = 0; k < kIndexCount; ++k)
    idx.add({std::string(indexName(kAllIndices[k])), text(r.indices[k].min),
             text(r.indices[k].mean), text(r.indices[k].max)});
  std::cout << idx.str() << '\n';
  if (r.worstJoint >= 0)
    std::cout << "worst limit margin: " << text(100.0 * r.worstMargin, 3) << " % ("
              << (r.worstIsEffort ? "effort" : "velocity") << " of joint " << r.worstJoint + 1
              << " at t = " << text(r.worstTime, 4) << " s)\n";
  std::cout << "velocity consistency |J qd - xdot| / max |xdot|: " << text(r.velocityConsistency, 3)
            << '\n';
  if (r.feasible()) {
    std::cout << "feasible: no branch jump, unreachable stretch, singularity or limit\n";
  } else {
    std::cout << "infeasible: " << r.events.size() << " event" << (r.events.size() == 1 ? "" : "s")
              << "\n";
    for (const PathEvent& e : r.events)
      std::cout << "  t = " << text(e.time, 4)
                << (e.endTime > e.time ? " to " + text(e.endTime, 4) : std::string()) << " s, segment "
                << e.segment + 1 << ": " << pathEventName(e.kind) << ": " << e.message << '\n';
  }
  if (!o.out.empty()) std::cout << "samples written to " << o.out << '\n';
  return status;
}

} // namespace

void addTrajectoryCommand(CLI::App& app, Options& o) {
  static PathCli c; // lives as long as the parse
  CLI::App* cmd = app.add_subcommand(
      "trajectory", "the task as a timed path: joint motion, speeds and torques along it, the "
                    "indices' statistics and every event; exit status 3 when infeasible");
  addCommonOptions(cmd, o, /*jointValues=*/false);
  addPathOptions(cmd, c);
  cmd->add_option("--length", o.length,
                  "characteristic length L in metres for mixed rows, or auto (default)");
  cmd->add_option("-o", o.out, "write every sample to a CSV file");
  cmd->add_flag("--force", o.overwrite, "replace an existing -o file");
  cmd->callback(verb([&o] { return runTrajectory(o, c); }));
}

} // namespace ms::cli
