# fourveo_add_plugin(<name>
#     SOURCES <file>...
#     METADATA <file.json.in>
#     [LIBS <target>...]                 # linked privately, besides fourveo_sdk
#     [ID <id>] [NAME <display name>]    # default: <name>
#     [VERSION <x.y.z>] [COMPAT_VERSION <x.y.z>]   # default: PROJECT_VERSION
#     [OUTPUT_DIRECTORY <dir>]           # default: ${FOURVEO_BUILD_PLUGIN_DIR}
#     [NO_INSTALL])                      # for plugins that exist only for tests
#
# Builds the Qt plugin module `fourveo_<name>_plugin` (file fourveo_<name>_plugin.so) that the
# plugin registry (libs/sdk) loads. The metadata file is configured (@ONLY) into the build tree
# as <file.json> (the METADATA name without ".in"); the plugin's source names it with
#     Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "<file.json>")
# and moc finds it because its folder is on the target's include path. The registry reads this
# metadata before it loads the library, so a plugin for another API version is refused unrun.
#
# Variables the .json.in can use:
#     @FOURVEO_PLUGIN_ID@ @FOURVEO_PLUGIN_NAME@ @FOURVEO_PLUGIN_VERSION@
#     @FOURVEO_PLUGIN_COMPAT_VERSION@ @FOURVEO_API_VERSION@ @FOURVEO_COMPAT_API_VERSION@
#     @PROJECT_VERSION@
# A typical file:
#     {
#         "id": "@FOURVEO_PLUGIN_ID@",
#         "name": "@FOURVEO_PLUGIN_NAME@",
#         "version": "@FOURVEO_PLUGIN_VERSION@",
#         "compatVersion": "@FOURVEO_PLUGIN_COMPAT_VERSION@",
#         "apiVersion": @FOURVEO_API_VERSION@,
#         "compatApiVersion": @FOURVEO_COMPAT_API_VERSION@,
#         "description": "What it provides"
#     }
# The host accepts the plugin iff compatApiVersion <= host API <= apiVersion.

# The API numbers come from the header the plugins compile against, so they cannot disagree.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../libs/sdk/include/fourveo/sdk/plugin.h"
    _fourveo_api_lines REGEX "constexpr int k(Compat)?ApiVersion = [0-9]+;")
foreach(_line IN LISTS _fourveo_api_lines)
    if(_line MATCHES "kApiVersion = ([0-9]+);")
        set(FOURVEO_API_VERSION "${CMAKE_MATCH_1}")
    elseif(_line MATCHES "kCompatApiVersion = ([0-9]+);")
        set(FOURVEO_COMPAT_API_VERSION "${CMAKE_MATCH_1}")
    endif()
endforeach()
if(NOT DEFINED FOURVEO_API_VERSION OR NOT DEFINED FOURVEO_COMPAT_API_VERSION)
    message(FATAL_ERROR "FourveoPlugin.cmake: cannot read kApiVersion/kCompatApiVersion from plugin.h")
endif()

function(fourveo_add_plugin name)
    cmake_parse_arguments(ARG "NO_INSTALL"
        "METADATA;ID;NAME;VERSION;COMPAT_VERSION;OUTPUT_DIRECTORY" "SOURCES;LIBS" ${ARGN})
    if(NOT ARG_SOURCES OR NOT ARG_METADATA)
        message(FATAL_ERROR "fourveo_add_plugin(${name}): SOURCES and METADATA are required")
    endif()
    set(target fourveo_${name}_plugin)

    # Variables for configure_file.
    set(FOURVEO_PLUGIN_ID "${name}")
    set(FOURVEO_PLUGIN_NAME "${name}")
    set(FOURVEO_PLUGIN_VERSION "${PROJECT_VERSION}")
    set(FOURVEO_PLUGIN_COMPAT_VERSION "${PROJECT_VERSION}")
    foreach(field ID NAME VERSION COMPAT_VERSION)
        if(DEFINED ARG_${field})
            set(FOURVEO_PLUGIN_${field} "${ARG_${field}}")
        endif()
    endforeach()

    get_filename_component(metadata_in "${ARG_METADATA}" ABSOLUTE)
    get_filename_component(metadata_name "${ARG_METADATA}" NAME)
    string(REGEX REPLACE "\\.in$" "" metadata_name "${metadata_name}")
    set(metadata_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_metadata")
    configure_file("${metadata_in}" "${metadata_dir}/${metadata_name}" @ONLY)

    add_library(${target} MODULE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE fourveo_sdk ${ARG_LIBS})
    # A symbol the plugin uses but nothing provides fails the build, not the user's next start.
    target_link_options(${target} PRIVATE "LINKER:--no-undefined")
    # moc resolves Q_PLUGIN_METADATA(FILE ...) through the include path; AUTOMOC then also
    # re-runs moc when the generated JSON changes.
    target_include_directories(${target} PRIVATE "${metadata_dir}")
    if(NOT ARG_OUTPUT_DIRECTORY)
        set(ARG_OUTPUT_DIRECTORY "${FOURVEO_BUILD_PLUGIN_DIR}")
    else()
        # Outside <libdir>/fourveo/plugins (test fixtures) "two up" is not the library folder.
        set_target_properties(${target} PROPERTIES
            BUILD_WITH_INSTALL_RPATH OFF
            BUILD_RPATH "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
    endif()
    set_target_properties(${target} PROPERTIES
        AUTOMOC ON
        PREFIX ""
        CXX_VISIBILITY_PRESET hidden
        VISIBILITY_INLINES_HIDDEN ON
        LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}"
        # Installed plugins live in <libdir>/fourveo/plugins and find libfourveo_sdk two up.
        INSTALL_RPATH "$ORIGIN/../..")
    fourveo_warnings(${target})
    if(NOT ARG_NO_INSTALL)
        install(TARGETS ${target} LIBRARY DESTINATION ${FOURVEO_PLUGIN_SUBDIR})
    endif()
endfunction()
