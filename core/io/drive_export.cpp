#include "io/drive_export.hpp"

#include <cmath>

namespace ms {

std::string driveTable(const Robot& robot, const DriveReport& report, TableFormat format) {
  std::vector<std::string> header{"joint", "motor", "gearbox", "ratio", "mass [kg]",
                                  "armature"};
  for (DriveCheck c : kAllDriveChecks)
    header.push_back(std::string(driveCheckName(c)) + " [%]");
  header.push_back("worst");
  std::vector<std::vector<std::string>> rows;
  for (int j = 0; j < robot.dof(); ++j) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    std::vector<std::string> row{std::to_string(j + 1) + (joint.name.empty() ? "" : " " + joint.name)};
    const Drive* d = robot.drive(j);
    const auto& u = j < static_cast<int>(report.joints.size())
                        ? report.joints[static_cast<std::size_t>(j)]
                        : std::optional<DriveUtilisation>{};
    if (!d) {
      row.insert(row.end(), {"none", "", "", "", ""});
      row.resize(header.size());
      rows.push_back(std::move(row));
      continue;
    }
    row.insert(row.end(), {d->motor.name, d->gearbox.name, formatNumber(d->gearbox.ratio),
                           formatNumber(d->mass()), formatNumber(d->armature())});
    for (DriveCheck c : kAllDriveChecks) {
      const int i = static_cast<int>(c);
      row.push_back(!u || !std::isfinite(u->rating[i]) ? "-"
                                                        : utilisationText(u->utilisation[i], false));
    }
    row.push_back(u ? std::string(driveCheckName(u->worst)) : "");
    rows.push_back(std::move(row));
  }
  std::vector<std::string> total{"all", "", "", "", formatNumber(report.driveMass), ""};
  total.resize(header.size());
  rows.push_back(std::move(total));
  return plainTable(header, rows, format, 3);
}

} // namespace ms
