cmake_minimum_required(VERSION 3.25)
project(ManipulatorStudio VERSION 0.1.0 DESCRIPTION "Design serial robot manipulators for a task"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MS_BUILD_GUI "Build the desktop application (needs Qt 6 and VTK 9)" ON)
option(MS_BUILD_TESTS "Build the tests (needs GoogleTest and Orocos KDL)" ON)
option(MS_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark and Orocos KDL)" ON)
option(MS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MS_BUILD_URDF "Build URDF export and import (needs urdfdom)" ON)
option(MS_BUILD_SYMBOLIC "Build the symbolic models (needs GiNaC)" ON)

include(GNUInstallDirs)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Warnings for the project's own targets (not for third-party headers).
add_library(ms_warnings INTERFACE)
target_compile_options(ms_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${MS_WARNINGS_AS_ERRORS}>:-Werror>)
# GCC 12 reports -Wrestrict for "literal" + std::string at -O2/-O3 (GCC bug 105651) and
# -Wmaybe-uninitialized when copying a std::optional of an Eigen vector: false positives inside
# the standard and Eigen headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ms_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(MS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen turns its malloc-is-aligned assumption off under ASan; libpagmo (built without ASan)
  # frees Eigen storage that our code allocates and the other way round, so both must agree.
  # glibc's and ASan's malloc both return 16-byte aligned memory on x86-64.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

if(MS_BUILD_GUI)
  # Found here so that their imported targets are visible to ui/, app/ and tests/.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGLWidgets Charts Concurrent Svg LinguistTools Test)
  # Only the listed components: without COMPONENTS, Debian's VTK config pulls in Qt 5.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms FiltersCore
    FiltersSources IOXML InteractionStyle RenderingAnnotation RenderingCore RenderingFreeType
    RenderingOpenGL2 RenderingUI)
endif()

add_subdirectory(core)
if(MS_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)
# /usr/share/doc/<package>, as Debian has it (GNUInstallDirs would use the project's name).
set(MS_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/manipulator-studio)
install(FILES LICENSE README.md DESTINATION ${MS_DOC_DIR})
install(DIRECTORY docs/ DESTINATION ${MS_DOC_DIR}/docs PATTERN man EXCLUDE)

# A Debian package: `cpack -G DEB` in the build folder (scripts/package.sh builds and tries it).
set(CPACK_PACKAGE_NAME manipulator-studio)
set(CPACK_PACKAGE_VENDOR "Manipulator Studio developers")
set(CPACK_PACKAGE_CONTACT "Manipulator Studio developers <maintainers@users.noreply.manipulatorstudio.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Rates serial robot arms (Denavit-Hartenberg tables or URDF) on a task of end-effector waypoints
 with six kinematic and dynamic performance indices, compares them, and optimises their DH
 parameters and masses with evolutionary algorithms (EvoNorm, CMA-ES, NSGA-II). A desktop
 application with a 3D view and live plots, and a command-line program.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(MS_BUILD_GUI)
  # The Qt platform plugins and the OpenGL drivers are loaded at run time, not linked.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri")
endif()
include(CPack)

if(MS_BUILD_TESTS OR MS_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
