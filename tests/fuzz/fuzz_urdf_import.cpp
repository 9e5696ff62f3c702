// libFuzzer target for the URDF importer: any input must give a robot or a UrdfError, never a
// crash, a hang or another exception. Built and run by scripts/fuzz.sh (CI runs it for a short fixed time).
//
// Each input is imported as the importer chooses the chain, and again with every side branch
// carried and the tip being the tree's last link (a chain the user may pick by hand).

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
  try {
    const ms::UrdfTree tree = ms::urdfTree(xml, "fuzz");
    if (tree.links.empty()) return 0;
    ms::UrdfImportOptions options;
    options.tip = tree.links.back().name;
    options.carryBranches = true;
    const ms::UrdfImport imported = ms::importUrdf(xml, options, "fuzz");
    // The export keeps the tip's name for the tool frame: the same chain imports again.
    ms::UrdfImportOptions back;
    back.tip = imported.tip;
    const ms::UrdfImport again = ms::importUrdf(ms::robotToUrdf(imported.robot), back, "re-export");
    if (again.robot.dof() != imported.robot.dof()) __builtin_trap();
  } catch (const ms::UrdfError&) {
  }
  return 0;
}
