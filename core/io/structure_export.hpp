#pragma once
/// \file
/// The structures of a structure-free design run as a table in any format: one row per
/// structure, best first, with its joints, closed-form IK family, designs evaluated, fitness,
/// reach of the task (QEP, waypoints reached), the six indices, and its best dimensions (the
/// continuous quantities that mean something for it, lengths in m, angles in degrees).

#include "design/design_service.hpp"
#include "io/table_export.hpp"

#include <string>

namespace ms {

/// The best dimensions of one structure as text: "a1=0.31 d1=0 alpha2=90 mass1=1.2 ..." (the
/// continuous quantities active for it).
std::string structureDimensions(const DesignSpace& space, const Eigen::VectorXd& design);

/// The table of run.structures; `templ` is the run's template robot (for its design space).
std::string structureTable(const DesignRun& run, const Robot& templ, TableFormat format);

} // namespace ms
