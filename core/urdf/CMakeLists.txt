# URDF export and import through urdfdom (and TinyXML, which urdfdom 3.0 uses).
find_package(urdfdom REQUIRED)
add_library(ms_urdf STATIC
  urdf_chain.cpp
  urdf_export.cpp
  urdf_import.cpp
  urdf_xml.cpp
)
target_link_libraries(ms_urdf PUBLIC ms_core urdfdom::urdfdom_model PRIVATE ms_warnings)
# urdfdom's headers are not ours to warn about.
target_include_directories(ms_urdf SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})

# A libFuzzer target for the importer, built only by scripts/fuzz.sh (clang, with
# -fsanitize=fuzzer-no-link,address,undefined on everything), never in the normal build.
option(MS_URDF_FUZZER "Build the URDF importer's libFuzzer target (clang only)" OFF)
if(MS_URDF_FUZZER)
  add_executable(ms_urdf_fuzzer ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_urdf_import.cpp)
  target_link_libraries(ms_urdf_fuzzer PRIVATE ms_urdf ms_warnings)
  target_link_options(ms_urdf_fuzzer PRIVATE -fsanitize=fuzzer)
  add_executable(ms_urdf_fuzz_seeds ${PROJECT_SOURCE_DIR}/tests/fuzz/export_seeds.cpp)
  target_link_libraries(ms_urdf_fuzz_seeds PRIVATE ms_urdf ms_warnings)
endif()
