// libFuzzer target for the project-file reader: any input must give a project or a
// ProjectError, never a crash, a hang or another exception; what reads must write and read back
// to the same project. Built and run by scripts/fuzz.sh (CI runs it for a short fixed time).

#include "io/project_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ms::Project project = ms::parseProject(text, "fuzz");
    const std::string written = ms::serializeProject(project);
    const ms::Project again = ms::parseProject(written, "re-read");
    if (ms::serializeProject(again) != written) __builtin_trap();
  } catch (const ms::ProjectError&) {
  }
  return 0;
}
