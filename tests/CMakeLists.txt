find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

set(MS_RESOURCE_DIR "${PROJECT_SOURCE_DIR}/resources")

# KDL is a test-only oracle; its headers are not ours to warn about.
add_library(ms_kdl_oracle INTERFACE)
target_include_directories(ms_kdl_oracle SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ms_kdl_oracle INTERFACE ${orocos_kdl_LIBRARIES})

if(MS_BUILD_TESTS)
  add_executable(ms_core_tests
    core/test_validation.cpp
    core/test_kinematics.cpp
    core/test_dynamics.cpp
    core/test_indices.cpp
    core/test_criteria.cpp
    core/test_design_request.cpp
    core/test_design_fields.cpp
    core/test_project_file.cpp
    core/test_thesis_cases.cpp
    core/test_against_kdl.cpp
    core/test_ik.cpp
    core/test_closed_form_ik.cpp
    core/test_evonorm.cpp
    core/test_task_analysis.cpp
    core/test_design_optimizer.cpp
    core/test_design_service.cpp
    core/test_workspace.cpp
    core/test_trajectory.cpp
    core/test_drives.cpp
    core/test_structure.cpp
    core/test_campaign.cpp
  )
  target_link_libraries(ms_core_tests PRIVATE ms_core ms_kdl_oracle GTest::gtest_main ms_warnings)
  target_compile_definitions(ms_core_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
  gtest_discover_tests(ms_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

  # Replaces the global operator new, so it is an executable of its own.
  add_executable(ms_no_alloc_tests core/test_no_allocation.cpp)
  target_link_libraries(ms_no_alloc_tests PRIVATE ms_core GTest::gtest_main ms_warnings)
  target_compile_definitions(ms_no_alloc_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
  gtest_discover_tests(ms_no_alloc_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

  add_subdirectory(cli)
  if(MS_BUILD_URDF AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/urdf/CMakeLists.txt)
    add_subdirectory(urdf)
  endif()
  if(MS_BUILD_SYMBOLIC AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/symbolic/CMakeLists.txt)
    add_subdirectory(symbolic)
  endif()
  if(MS_BUILD_GUI)
    add_subdirectory(ui)
  endif()
endif()

if(MS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# The desktop application in batch use (a screenshot of a file it cannot open, --help without a
# display); the screenshot needs an X server (scripts/test.sh runs ctest under Xvfb).
if(MS_BUILD_TESTS AND TARGET manipulator-studio)
  add_test(NAME ms_gui_batch
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/test_gui_batch.sh
                   $<TARGET_FILE:manipulator-studio>)
  set_tests_properties(ms_gui_batch PROPERTIES LABELS ui TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")
endif()

# A campaign on a real single-node Slurm (munged, slurmctld and slurmd started and stopped by
# the test; needs root and the packages slurm-wlm and munge, else it reports itself skipped).
if(MS_BUILD_TESTS)
  add_test(NAME ms_slurm_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_campaign.sh
                   $<TARGET_FILE:manipulator-cli> ${MS_RESOURCE_DIR})
  set_tests_properties(ms_slurm_campaign PROPERTIES LABELS slurm TIMEOUT 600 RUN_SERIAL TRUE
                       SKIP_RETURN_CODE 77)
endif()
