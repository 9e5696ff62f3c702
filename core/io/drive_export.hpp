#pragma once
/// \file
/// The drive table of one robot (drive/drive_check.hpp's report) in any table format: per joint
/// its motor and gearbox, the drive's mass and armature, every check's utilisation in percent,
/// and the worst check; a last row with the total drive mass.

#include "drive/drive_check.hpp"
#include "io/table_export.hpp"

namespace ms {

std::string driveTable(const Robot& robot, const DriveReport& report, TableFormat format);

} // namespace ms
