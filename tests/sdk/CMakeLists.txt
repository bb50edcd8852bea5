# The SDK: typed parameters, plugin metadata checks and the plugin registry.
add_subdirectory(fixtures)

fourveo_add_test(sdk_parameters SOURCES test_sdk_parameters.cpp LIBS fourveo_sdk LABELS sdk)

# The metadata reader is internal to the library; its header sits in libs/sdk/src.
fourveo_add_test(sdk_metadata SOURCES test_sdk_metadata.cpp LIBS fourveo_sdk LABELS sdk)
target_include_directories(test_sdk_metadata PRIVATE ${PROJECT_SOURCE_DIR}/libs/sdk/src)

fourveo_add_test(sdk_registry SOURCES test_sdk_registry.cpp LIBS fourveo_sdk LABELS sdk)
target_compile_definitions(test_sdk_registry PRIVATE
    FIXTURE_PLUGIN_DIR="${FOURVEO_FIXTURE_PLUGIN_DIR}"
    FOURVEO_BUILD_PLUGIN_DIR="${FOURVEO_BUILD_PLUGIN_DIR}"
    FOURVEO_PLUGIN_SUBDIR="${FOURVEO_PLUGIN_SUBDIR}"
    FOURVEO_VERSION="${PROJECT_VERSION}")
# The test loads these files at run time, so building it builds them.
add_dependencies(test_sdk_registry fourveo_sdk_fixtures)
foreach(plugin fourveo_formats_plugin fourveo_shapes_plugin)
    if(TARGET ${plugin})
        add_dependencies(test_sdk_registry ${plugin})
    endif()
endforeach()

fourveo_add_test(sdk_registry_without_app
    SOURCES test_sdk_registry_without_app.cpp LIBS fourveo_sdk LABELS sdk)
target_compile_definitions(test_sdk_registry_without_app PRIVATE
    FIXTURE_PLUGIN_DIR="${FOURVEO_FIXTURE_PLUGIN_DIR}"
    FOURVEO_PLUGIN_SUBDIR="${FOURVEO_PLUGIN_SUBDIR}")
add_dependencies(test_sdk_registry_without_app fourveo_sdk_fixtures)

# Installs this build tree into a fresh prefix, builds examples/plugin-shape and
# examples/plugin-exporter out of tree against it and runs the installed fourveo-cli with them.
# It installs everything, so it needs the whole tree built (a plain `cmake --build`).
add_test(NAME sdk_install_and_build_examples
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DGENERATOR=${CMAKE_GENERATOR}
        -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
        -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_examples.cmake)
set_tests_properties(sdk_install_and_build_examples PROPERTIES
    LABELS sdk
    TIMEOUT 600
    # The plugins come from the prefix and FOURVEO_PLUGIN_PATH, which the script sets.
    ENVIRONMENT "FOURVEO_PLUGIN_PATH=;LC_ALL=C")
