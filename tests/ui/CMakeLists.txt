# Desktop application tests; they need an X server (scripts/test.sh runs ctest under Xvfb).
set(CMAKE_AUTOMOC ON)

add_executable(ms_ui_tests test_ui.cpp)
target_link_libraries(ms_ui_tests PRIVATE ms_ui Qt6::Test ms_warnings)
target_compile_definitions(ms_ui_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
add_test(NAME ms_ui_tests COMMAND ms_ui_tests)
set_tests_properties(ms_ui_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_robot_view.cpp)
  add_executable(ms_robot_view_tests test_robot_view.cpp)
  target_link_libraries(ms_robot_view_tests PRIVATE ms_ui Qt6::Test ms_warnings)
  target_compile_definitions(ms_robot_view_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}"
                             MS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ms_robot_view_tests COMMAND ms_robot_view_tests)
  set_tests_properties(ms_robot_view_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")
endif()

# The robot scene rendered offscreen without a widget (VTK's own window; X with GLX).
add_executable(ms_robot_scene_tests test_robot_scene.cpp)
target_link_libraries(ms_robot_scene_tests PRIVATE ms_ui ${VTK_LIBRARIES} GTest::gtest_main ms_warnings)
vtk_module_autoinit(TARGETS ms_robot_scene_tests MODULES ${VTK_LIBRARIES})
target_compile_definitions(ms_robot_scene_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
gtest_discover_tests(ms_robot_scene_tests PROPERTIES LABELS "ui;rendering" DISCOVERY_TIMEOUT 60)

add_executable(ms_design_panel_tests test_design_panel.cpp)
target_link_libraries(ms_design_panel_tests PRIVATE ms_ui Qt6::Test ms_warnings)
target_compile_definitions(ms_design_panel_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
add_test(NAME ms_design_panel_tests COMMAND ms_design_panel_tests)
# Alone: it times the UI thread, which other tests running beside it would disturb.
set_tests_properties(ms_design_panel_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300 RUN_SERIAL TRUE
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")

add_executable(ms_ui_tools_tests test_tools.cpp)
target_link_libraries(ms_ui_tools_tests PRIVATE ms_ui Qt6::Test ms_warnings)
target_compile_definitions(ms_ui_tools_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}"
                           MS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME ms_ui_tools_tests COMMAND ms_ui_tools_tests)
set_tests_properties(ms_ui_tools_tests PROPERTIES LABELS "ui" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")

add_executable(ms_workspace_panel_tests test_workspace_panel.cpp)
target_link_libraries(ms_workspace_panel_tests PRIVATE ms_ui Qt6::Test VTK::IOXML ms_warnings)
target_compile_definitions(ms_workspace_panel_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
add_test(NAME ms_workspace_panel_tests COMMAND ms_workspace_panel_tests)
set_tests_properties(ms_workspace_panel_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")

add_executable(ms_trajectory_panel_tests test_trajectory_panel.cpp)
target_link_libraries(ms_trajectory_panel_tests PRIVATE ms_ui Qt6::Test ms_warnings)
target_compile_definitions(ms_trajectory_panel_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
add_test(NAME ms_trajectory_panel_tests COMMAND ms_trajectory_panel_tests)
set_tests_properties(ms_trajectory_panel_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")

add_executable(ms_drives_panel_tests test_drives_panel.cpp)
target_link_libraries(ms_drives_panel_tests PRIVATE ms_ui Qt6::Test ms_warnings)
target_compile_definitions(ms_drives_panel_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
add_test(NAME ms_drives_panel_tests COMMAND ms_drives_panel_tests)
set_tests_properties(ms_drives_panel_tests PROPERTIES LABELS "ui;rendering" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")
