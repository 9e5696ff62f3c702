#pragma once
/// \file
/// The project: the document the desktop application edits and every verb of the command line
/// reads, its robots, its task and its design runs. Reading and writing it is io/'s
/// (io/project_file.hpp); what it is lives here, above the design layer whose runs it keeps.

#include "design/design_service.hpp"
#include "model/robot.hpp"
#include "model/task.hpp"

#include <map>
#include <string>
#include <vector>

namespace ms {

struct Project {
  std::vector<Robot> robots;
  Task task;
  /// The design runs, oldest first (each its settings, and its result once it has run): the
  /// "designs" section, read as strictly as the rest (io/design_json.hpp). A file of an earlier
  /// version holds at most one run as its "design" section, read as the only run.
  std::vector<DesignRun> designs;
  /// Top-level keys this version does not know, as JSON text, written back on save.
  std::map<std::string, std::string> extra;

  /// The robot called `nameOrIndex`, or the one at that 0-based index; throws
  /// std::invalid_argument listing the robots when there is none.
  const Robot& robot(const std::string& nameOrIndex) const;
};

} // namespace ms
