# URDF export and import, checked with urdfdom's parser, check_urdf (liburdfdom-tools) and
# kdl_parser (libkdl-parser-dev, a test-only dependency found by hand: its CMake config pulls in
# ROS packages).
find_library(MS_KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(MS_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
find_program(MS_CHECK_URDF check_urdf REQUIRED)

# One test program of the URDF library: its tests against urdfdom, check_urdf and kdl_parser.
function(ms_urdf_test target source)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
  target_include_directories(${target} SYSTEM PRIVATE ${MS_KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ms_urdf ms_kdl_oracle ${MS_KDL_PARSER_LIBRARY}
                        GTest::gtest_main ms_warnings)
  target_compile_definitions(${target} PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}"
                             MS_CHECK_URDF="${MS_CHECK_URDF}"
                             MS_REAL_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/real")
  gtest_discover_tests(${target} PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endfunction()

ms_urdf_test(ms_urdf_tests test_urdf.cpp)
# The URDF files of real arms (tests/urdf/real/README.md names their sources and licences).
ms_urdf_test(ms_real_urdf_tests test_real_urdf.cpp)
