// libFuzzer target for the URDF importer: any input must give a robot or a UrdfError, never a
// crash, a hang or another exception. Built and run by scripts/fuzz.sh (CI runs it for a short fixed time).

#include "urdf/urdf_export.hpp"
#include "urdf/urdf_import.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const ms::Robot robot = ms::robotFromUrdf(xml, "fuzz");
    // What imports must export again and import to the same number of joints.
    const ms::Robot again = ms::robotFromUrdf(ms::robotToUrdf(robot), "re-export");
    if (again.dof() != robot.dof()) __builtin_trap();
  } catch (const ms::UrdfError&) {
  }
  return 0;
}
