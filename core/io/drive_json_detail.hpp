#pragma once
/// \file
/// Motors, gearboxes and drives as JSON, for the catalogue and the project file (internal to io/).

#include "io/json_reader.hpp"
#include "model/drive.hpp"

namespace ms::io {

Motor readMotor(const Node& node);
Gearbox readGearbox(const Node& node);
/// A joint's "drive": {"motor", "gearbox", "viscous", "coulomb", "frame", "offset"}.
Drive readDrive(const Node& node);
json motorJson(const Motor& motor);
json gearboxJson(const Gearbox& gearbox);
json driveJson(const Drive& drive);

} // namespace ms::io
