# The design core: no Qt, no VTK.
add_library(ms_core STATIC
  model/robot.cpp
  model/drive.cpp
  model/task.cpp
  model/validation.cpp
  search/evonorm.cpp
  search/statistics.cpp
  search/worker_pool.cpp
  kinematics/forward_kinematics.cpp
  kinematics/jacobian.cpp
  kinematics/pose_error.cpp
  kinematics/arm_geometry.cpp
  dynamics/dynamics.cpp
  indices/criteria.cpp
  indices/indices.cpp
  ik/ik_solver.cpp
  ik/closed_form_ik.cpp
  ik/evonorm_ik.cpp
  analysis/task_analysis.cpp
  workspace/workspace.cpp
  trajectory/time_law.cpp
  trajectory/trapezoid_law.cpp
  trajectory/quintic_law.cpp
  trajectory/trajectory.cpp
  design/design_space.cpp
  design/evaluation.cpp
  design/fitness.cpp
  design/design_optimizer.cpp
  design/pagmo_algorithms.cpp
  design/algorithms.cpp
  design/design_fields.cpp
  design/design_request.cpp
  design/design_service.cpp
  project/project.cpp
  io/atomic_file.cpp
  io/json_reader.cpp
  io/read_file.cpp
  io/project_file.cpp
  io/design_json.cpp
  io/table_export.cpp
  io/waypoint_csv.cpp
  io/workspace_export.cpp
  io/trajectory_export.cpp
  io/drive_catalogue.cpp
  io/drive_export.cpp
  io/structure_export.cpp
  io/campaign_file.cpp
  campaign/campaign.cpp
  campaign/campaign_merge.cpp
  drive/drive_check.cpp
  drive/sizing.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/bundled_drives.cpp
)
# The bundled drive catalogue, compiled in (bundledDriveCatalogue()); cmake re-reads it when it
# changes.
set(MS_BUNDLED_DRIVES ${PROJECT_SOURCE_DIR}/resources/drives/catalogue.json)
file(READ ${MS_BUNDLED_DRIVES} MS_BUNDLED_DRIVES_TEXT)
configure_file(io/bundled_drives.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/bundled_drives.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MS_BUNDLED_DRIVES})
target_include_directories(ms_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(Pagmo 2.18 REQUIRED)
find_package(Boost 1.72 REQUIRED) # Boost.Random's Sobol sequence (workspace sampling), headers only
target_link_libraries(ms_core PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json Pagmo::pagmo Boost::headers ms_warnings)

# A libFuzzer target for the project-file reader, built only by scripts/fuzz.sh (clang, with
# -fsanitize=fuzzer-no-link,address,undefined on everything), never in the normal build.
option(MS_PROJECT_FUZZER "Build the project reader's libFuzzer target (clang only)" OFF)
if(MS_PROJECT_FUZZER)
  add_executable(ms_project_fuzzer ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_project_file.cpp)
  target_link_libraries(ms_project_fuzzer PRIVATE ms_core ms_warnings)
  target_link_options(ms_project_fuzzer PRIVATE -fsanitize=fuzzer)
  # Campaign files, drive catalogues and timed paths, one target chosen by the first byte.
  add_executable(ms_inputs_fuzzer ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_inputs.cpp)
  target_link_libraries(ms_inputs_fuzzer PRIVATE ms_core ms_warnings)
  target_link_options(ms_inputs_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

# URDF export and import (urdfdom): a library of its own, so the core stays free of it.
if(MS_BUILD_URDF AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/urdf/CMakeLists.txt)
  add_subdirectory(urdf)
endif()
# Symbolic models (GiNaC): a library of its own.
if(MS_BUILD_SYMBOLIC AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/symbolic/CMakeLists.txt)
  add_subdirectory(symbolic)
endif()
