find_package(CLI11 2.1 REQUIRED)
# The command-line program as a library (cli_app.hpp: ms::cli::run), which the program's main()
# and the in-process CLI tests call.
add_library(ms_cli STATIC cli_app.cpp cli_common.cpp cli_output.cpp cli_model.cpp
                          cli_analysis.cpp cli_design.cpp cli_workspace.cpp
                          cli_trajectory.cpp cli_drives.cpp cli_campaign.cpp)
target_include_directories(ms_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ms_cli PUBLIC ms_core CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE ms_warnings)
if(TARGET ms_symbolic) # symbolic verb (core/symbolic)
  target_sources(ms_cli PRIVATE cli_symbolic.cpp)
  target_link_libraries(ms_cli PUBLIC ms_symbolic)
  target_compile_definitions(ms_cli PRIVATE MS_HAVE_SYMBOLIC)
endif()
if(TARGET ms_urdf) # URDF verbs (core/urdf)
  target_sources(ms_cli PRIVATE cli_urdf.cpp)
  target_link_libraries(ms_cli PUBLIC ms_urdf)
  target_compile_definitions(ms_cli PRIVATE MS_HAVE_URDF)
endif()
target_compile_definitions(ms_cli PRIVATE MS_VERSION="${PROJECT_VERSION}")

add_executable(manipulator-cli cli_main.cpp)
target_link_libraries(manipulator-cli PRIVATE ms_cli ms_warnings)
install(TARGETS manipulator-cli)

if(MS_BUILD_GUI)
  add_executable(manipulator-studio gui_main.cpp)
  target_link_libraries(manipulator-studio PRIVATE ms_ui ms_warnings)
  target_compile_definitions(manipulator-studio PRIVATE MS_VERSION="${PROJECT_VERSION}")
  install(TARGETS manipulator-studio)
endif()
