// Writes every given project's first robot as URDF into a folder: the fuzzer's seed corpus.
//
//   ms_urdf_fuzz_seeds OUTDIR PROJECT.json...

#include "io/project_file.hpp"
#include "urdf/urdf_export.hpp"

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: ms_urdf_fuzz_seeds OUTDIR PROJECT.json...\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  try {
    for (int i = 2; i < argc; ++i) {
      const std::filesystem::path project = argv[i];
      const ms::Project p = ms::loadProject(project);
      ms::saveUrdf(p.robots.at(0), out / (project.stem().string() + ".urdf"));
    }
  } catch (const std::exception& e) {
    std::cerr << "ms_urdf_fuzz_seeds: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
