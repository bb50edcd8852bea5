# Helpers that give every Fourveo target the same layout, warnings and output folders.

function(fourveo_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(FOURVEO_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

# The libraries a plugin compiles against: plugin.h and interfaces.h include headers of sdk,
# parameters, mesh and math. Their headers
# are installed and their targets exported as Fourveo::<name> in the Fourveo CMake package
# (cmake/FourveoPackage.cmake). The other libraries are installed only as the programs' runtime
# libraries (no headers, no development symlink): they are not part of the SDK.
set(FOURVEO_SDK_LIBRARIES math mesh parameters sdk)

# fourveo_add_library(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Creates the shared library fourveo_<name> (alias Fourveo::<name>, the name the installed
# package exports too) with public headers in include/fourveo/<name>/.
function(fourveo_add_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
    set(target fourveo_${name})
    add_library(${target} SHARED ${ARG_SOURCES})
    add_library(Fourveo::${name} ALIAS ${target})
    # The source folder while building, <prefix>/include once installed.
    target_include_directories(${target} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
    # The headers use C++20 (defaulted comparisons): code that includes them needs it too.
    target_compile_features(${target} PUBLIC cxx_std_20)
    set_target_properties(${target} PROPERTIES
        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME ${name})
    fourveo_warnings(${target})
    if(name IN_LIST FOURVEO_SDK_LIBRARIES)
        # The library itself goes with the programs (component runtime, the fourveo package);
        # its development symlink and headers with the SDK (component dev, fourveo-dev).
        install(TARGETS ${target} EXPORT FourveoSdkTargets
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
                COMPONENT runtime NAMELINK_COMPONENT dev)
        install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
    else()
        install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
    endif()
endfunction()

# fourveo_add_test(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT <seconds>])
# A QtTest executable registered with CTest; tests run from the build tree. Every test has a
# time limit (default 300 s, twenty times the slowest test today) so a hung test fails instead
# of stopping the run. Under a sanitizer (the asan and tsan presets) the limits are four times
# as long: the code runs several times slower there by design (mesh_slice_cases took 237 s of
# its 300 under ASan on a loaded 2-core machine).
function(fourveo_add_test name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
        math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
    endif()
    set(target test_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE Qt6::Test ${ARG_LIBS})
    target_compile_definitions(${target} PRIVATE
        FOURVEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        FOURVEO_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    fourveo_warnings(${target})
    add_test(NAME ${name} COMMAND ${target})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
        LABELS "${ARG_LABELS}"
        TIMEOUT ${ARG_TIMEOUT})
endfunction()
