# What `cmake --install` puts beside the programs: example projects and robots, the desktop
# entry, the icon, the AppStream metadata and the man pages.
set(MS_DATA_DIR ${CMAKE_INSTALL_DATADIR}/manipulator-studio)
install(DIRECTORY examples/ DESTINATION ${MS_DATA_DIR}/examples)
install(DIRECTORY robots/ DESTINATION ${MS_DATA_DIR}/robots)
install(DIRECTORY drives/ DESTINATION ${MS_DATA_DIR}/drives)

configure_file(${PROJECT_SOURCE_DIR}/docs/man/manipulator-cli.1
               ${CMAKE_CURRENT_BINARY_DIR}/man/manipulator-cli.1 @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/manipulator-cli.1
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(MS_BUILD_GUI)
  configure_file(${PROJECT_SOURCE_DIR}/docs/man/manipulator-studio.1
                 ${CMAKE_CURRENT_BINARY_DIR}/man/manipulator-studio.1 @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/manipulator-studio.1
          DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES desktop/org.manipulatorstudio.ManipulatorStudio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES desktop/manipulator-studio.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  configure_file(desktop/org.manipulatorstudio.ManipulatorStudio.metainfo.xml
                 ${CMAKE_CURRENT_BINARY_DIR}/org.manipulatorstudio.ManipulatorStudio.metainfo.xml @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/org.manipulatorstudio.ManipulatorStudio.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()
