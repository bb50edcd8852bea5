cmake_minimum_required(VERSION 3.25)
project(Fourveo VERSION 0.1.0 DESCRIPTION "Animation in four spatial dimensions" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FOURVEO_WERROR "Treat warnings as errors" OFF)
option(FOURVEO_BUILD_TESTS "Build the tests" ON)
option(FOURVEO_BUILD_BENCH "Build the benchmarks" ON)
# OFF leaves out what needs a GL context: the Qt3D viewport, the studio, the viewer and their
# tests (label gl), with their man pages and the package test. The sanitizer builds (the asan
# and tsan presets) run no GL test, so they need not build them.
option(FOURVEO_BUILD_GL "Build the Qt3D viewport, the studio and the viewer" ON)
# The libFuzzer targets of tests/fuzz (docs/fuzzing.md): Clang only, and every library is built
# with the fuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link), as the asan preset does.
option(FOURVEO_FUZZ "Build the libFuzzer targets (Clang)" OFF)
if(FOURVEO_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "FOURVEO_FUZZ needs Clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
# Two install components, the two Debian packages (cmake/FourveoDebianPackage.cmake): runtime
# (the programs, libraries, plugins and data: fourveo) and dev (the SDK headers and the CMake
# package: fourveo-dev). Install rules that name none are runtime.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
# Everything lands in one tree so the executables find the libraries and plugins without installing.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(FOURVEO_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/fourveo/plugins")
set(FOURVEO_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${FOURVEO_PLUGIN_SUBDIR}")
# Where fourveo_add_plugin() builds and installs the plugins of this tree.
set(FOURVEO_PLUGIN_OUTPUT_DIRECTORY "${FOURVEO_BUILD_PLUGIN_DIR}")
set(FOURVEO_PLUGIN_INSTALL_DIRECTORY "${FOURVEO_PLUGIN_SUBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
# The build tree has the install layout (bin/, lib/, lib/fourveo/plugins/), so it links with the
# install RPATH: no padded build RPATH, whose empty entries make the loader search the current
# folder first.
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Test)
# The viewport, the viewer and their GL tests only; libs below viz and fourveo-cli never link them.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets 3DCore 3DRender 3DExtras 3DInput)
# The studio: its SVG icons and its translations (translations/*.ts).
find_package(Qt6 6.4 REQUIRED COMPONENTS Svg LinguistTools)

include(cmake/FourveoTargets.cmake)
include(cmake/FourveoPlugin.cmake)

add_subdirectory(libs)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(python)
# The CMake package for plugins built against the installed SDK (examples/, docs/plugin-sdk.md).
include(cmake/FourveoPackage.cmake)

if(FOURVEO_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(FOURVEO_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()

install(DIRECTORY resources/demo DESTINATION ${CMAKE_INSTALL_DATADIR}/fourveo USE_SOURCE_PERMISSIONS)
install(DIRECTORY resources/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/fourveo)
install(DIRECTORY resources/blender DESTINATION ${CMAKE_INSTALL_DATADIR}/fourveo)
# Man pages from the programs' --help, and the .deb packages (`cpack` in the build folder).
include(cmake/FourveoManPages.cmake)
include(cmake/FourveoDebianPackage.cmake)
