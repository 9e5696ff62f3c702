# The desktop application's library: Qt 6 Widgets models, windows and the VTK view.
set(CMAKE_AUTOMOC ON)
add_library(ms_ui STATIC
  project_document.cpp
  table_models.cpp
  units.hpp
  file_dialogs.cpp
  problem_text.cpp
  analysis_runner.cpp
  analysis_model.cpp
  analysis_panel.cpp
  design_overlay.cpp
  main_window.cpp
  vtk_host_widget.cpp
  robot_view.cpp
  design_controller.cpp
  design_panel.cpp
  design_tables.cpp
  live_plot.cpp
  comparison_view.cpp
  workspace_panel.cpp
  trajectory_panel.cpp
  drives_panel.cpp
  campaign_dialog.cpp
)
# URDF import/export and the symbolic model dialog, when those libraries are built.
if(TARGET ms_urdf)
  target_sources(ms_ui PRIVATE urdf_import_dialog.cpp)
  target_link_libraries(ms_ui PUBLIC ms_urdf)
  target_compile_definitions(ms_ui PUBLIC MS_HAVE_URDF)
endif()
if(TARGET ms_symbolic)
  target_sources(ms_ui PRIVATE symbolic_dialog.cpp)
  target_link_libraries(ms_ui PRIVATE ms_symbolic)
  target_compile_definitions(ms_ui PUBLIC MS_HAVE_SYMBOLIC)
endif()
target_include_directories(ms_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_ui PUBLIC ms_core Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts Qt6::Concurrent Qt6::Svg
                      PRIVATE ${VTK_LIBRARIES} ms_warnings)
vtk_module_autoinit(TARGETS ms_ui MODULES ${VTK_LIBRARIES})

# The robot presets, for Robot > Add Preset.
file(GLOB MS_PRESETS RELATIVE ${PROJECT_SOURCE_DIR}/resources/robots ${PROJECT_SOURCE_DIR}/resources/robots/*.json)
set(MS_PRESET_FILES)
foreach(f ${MS_PRESETS})
  set_source_files_properties(${PROJECT_SOURCE_DIR}/resources/robots/${f} PROPERTIES QT_RESOURCE_ALIAS ${f})
  list(APPEND MS_PRESET_FILES ${PROJECT_SOURCE_DIR}/resources/robots/${f})
endforeach()
qt_add_resources(ms_ui "presets" PREFIX "/presets" FILES ${MS_PRESET_FILES})
# The application icon, for the windows (the installed desktop entry uses the same file).
set_source_files_properties(${PROJECT_SOURCE_DIR}/resources/desktop/manipulator-studio.svg
                            PROPERTIES QT_RESOURCE_ALIAS manipulator-studio.svg)
qt_add_resources(ms_ui "icons" PREFIX "/icons"
                 FILES ${PROJECT_SOURCE_DIR}/resources/desktop/manipulator-studio.svg)

# Spanish translation, compiled into the library as :/i18n/manipulator-studio_es.qm.
# `cmake --build . --target update_translations` refreshes the .ts from the sources.
qt_add_translations(ms_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/manipulator-studio_es.ts
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations none)
