# The desktop application's library: Qt 6 Widgets models, windows and the VTK view, in feature
# folders (scripts/check-layers.sh checks that each uses only those before it: common, view3d,
# robot, analysis, design, trajectory, drives, workspace, window).
set(CMAKE_AUTOMOC ON)
add_library(ms_ui STATIC
  common/file_dialogs.cpp
  common/live_plot.cpp
  common/problem_text.cpp
  common/project_document.cpp
  common/units.hpp
  view3d/robot_scene.cpp
  view3d/robot_view.cpp
  view3d/vtk_host_widget.cpp
  robot/table_models.cpp
  analysis/analysis_model.cpp
  analysis/analysis_panel.cpp
  analysis/analysis_runner.cpp
  analysis/comparison_view.cpp
  design/campaign_dialog.cpp
  design/design_controller.cpp
  design/design_overlay.cpp
  design/design_panel.cpp
  design/design_plots.cpp
  design/design_tables.cpp
  design/run_history.cpp
  design/settings_form.cpp
  design/structure_tab.cpp
  trajectory/trajectory_panel.cpp
  drives/drives_panel.cpp
  workspace/workspace_panel.cpp
  window/dock_registry.cpp
  window/file_actions.cpp
  window/main_window.cpp
)
# URDF import/export and the symbolic model dialog, when those libraries are built.
if(TARGET ms_urdf)
  target_sources(ms_ui PRIVATE robot/urdf_import_dialog.cpp)
  target_link_libraries(ms_ui PUBLIC ms_urdf)
  target_compile_definitions(ms_ui PUBLIC MS_HAVE_URDF)
endif()
if(TARGET ms_symbolic)
  target_sources(ms_ui PRIVATE robot/symbolic_dialog.cpp)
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

# The core's tables hold texts the window shows (marked MS_UI_TEXT, core/model/ui_text.hpp):
# the criteria's long names, the algorithms' labels, the design settings' labels. Listed here,
# not compiled here (ms_core compiles them), so that lupdate reads them.
set(MS_CORE_LABELS ${PROJECT_SOURCE_DIR}/core/indices/indices.hpp
                   ${PROJECT_SOURCE_DIR}/core/design/algorithms.cpp
                   ${PROJECT_SOURCE_DIR}/core/design/design_fields.cpp)
set_source_files_properties(${MS_CORE_LABELS} PROPERTIES HEADER_FILE_ONLY ON)
target_sources(ms_ui PRIVATE ${MS_CORE_LABELS})

# Spanish translation, compiled into the library as :/i18n/manipulator-studio_es.qm.
# `cmake --build . --target update_translations` refreshes the .ts from the sources.
qt_add_translations(ms_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/manipulator-studio_es.ts
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=MS_UI_TEXT)
