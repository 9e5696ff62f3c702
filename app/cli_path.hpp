#pragma once
// The path options that the trajectory and size verbs share (cli_trajectory.cpp).

#include "model/task.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace ms::cli {

struct PathCli {
  double dt = 0.01;
  std::string segments; ///< ptp|lin|circ, one for all or one per segment
  double speed = 0.0, acceleration = 0.0;
  std::string payload; ///< MASS[,cx,cy,cz]
  double maxStep = 0.25;
};

/// The path to plan: the project's, with what the command line changes. \throws
/// std::invalid_argument for bad options or a task without a path and without --segments.
TaskPath pathOf(const Task& task, const PathCli& c);

/// --dt, --segments, --speed, --acceleration, --payload and --max-step.
void addPathOptions(CLI::App* cmd, PathCli& c);

} // namespace ms::cli
