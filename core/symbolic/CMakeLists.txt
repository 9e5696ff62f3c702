# Symbolic models with GiNaC: a library of its own, so the core stays free of it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)

add_library(ms_symbolic STATIC
  exact.cpp
  simplify.cpp
  symbolic_model.cpp
  program.cpp
  export.cpp
)
# GiNaC's headers are not ours to warn about: SYSTEM for this target and its users.
target_include_directories(ms_symbolic SYSTEM PUBLIC ${GINAC_INCLUDE_DIRS})
target_link_libraries(ms_symbolic PUBLIC ms_core PkgConfig::GINAC PRIVATE ms_warnings)
