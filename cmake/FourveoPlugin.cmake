# fourveo_add_plugin(<name>
#     SOURCES <file>...
#     METADATA <file.json.in>
#     [LIBS <target>...]                 # linked privately, besides Fourveo::sdk
#     [TRANSLATIONS <name>_<lang>.ts...] # the plugin's texts in other languages
#     [TRANSLATION_SOURCES <file>...]    # more files whose marked texts the .ts files hold
#     [ID <id>] [NAME <display name>]    # default: <name>
#     [VERSION <x.y.z>] [COMPAT_VERSION <x.y.z>]   # default: PROJECT_VERSION
#     [OUTPUT_DIRECTORY <dir>]           # default: see below
#     [INSTALL_DIRECTORY <dir>]          # default: see below
#     [NO_INSTALL])                      # for plugins that exist only for tests
#
# Builds the Qt plugin module `fourveo_<name>_plugin` (file fourveo_<name>_plugin.so) that the
# plugin registry (libs/sdk) loads. The metadata file is configured (@ONLY) into the build tree
# as <file.json> (the METADATA name without ".in"); the plugin's source names it with
#     Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "<file.json>")
# and moc finds it because its folder is on the target's include path. The registry reads this
# metadata before it loads the library, so a plugin for another API version is refused unrun.
#
# This one file serves Fourveo's own tree (included by its CMakeLists.txt) and plugin projects
# built against an installed Fourveo (installed next to FourveoConfig.cmake, which includes it:
# `find_package(Fourveo)` is all a plugin project needs).
#
# Where the module goes, unless OUTPUT_DIRECTORY / INSTALL_DIRECTORY say otherwise:
#   built into   ${FOURVEO_PLUGIN_OUTPUT_DIRECTORY} if set, else ${CMAKE_BINARY_DIR}/plugins
#                (one folder with nothing but plugins, ready for FOURVEO_PLUGIN_PATH);
#   installed to ${FOURVEO_PLUGIN_INSTALL_DIRECTORY} if set, else
#                ${CMAKE_INSTALL_LIBDIR}/fourveo/plugins under the project's install prefix, which
#                is where an installed Fourveo looks when that prefix is Fourveo's own.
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
#
# TRANSLATIONS: Qt Linguist files (my_plugin_de.ts) of the texts the plugin's sources mark with
# QT_TRANSLATE_NOOP / QCoreApplication::translate. Each is compiled (lrelease) into the module as
# the resource :/fourveo/plugins/<ID>/translations/my_plugin_de.qm, which the studio's plugin
# registry installs when the studio speaks German (PluginRegistry::setLanguage). The target
# update_translations (or <target>_lupdate) refreshes the .ts files from the sources, and from
# TRANSLATION_SOURCES: code built elsewhere whose texts the plugin carries (the formats plugin
# carries the German of libs/mesh's reader messages, message_text.h). Needs Qt's
# LinguistTools (Debian: qt6-tools-dev and qt6-l10n-tools).
include(GNUInstallDirs)

# The API numbers come from the plugin.h the plugins compile against, so they cannot disagree:
# the installed header (FourveoConfig.cmake sets Fourveo_INCLUDE_DIR before including this
# file) or, in Fourveo's own tree, the source header.
if(DEFINED Fourveo_INCLUDE_DIR)
    set(_fourveo_plugin_header "${Fourveo_INCLUDE_DIR}/fourveo/sdk/plugin.h")
else()
    set(_fourveo_plugin_header "${CMAKE_CURRENT_LIST_DIR}/../libs/sdk/include/fourveo/sdk/plugin.h")
endif()
if(NOT EXISTS "${_fourveo_plugin_header}")
    message(FATAL_ERROR "FourveoPlugin.cmake: ${_fourveo_plugin_header} does not exist")
endif()
file(STRINGS "${_fourveo_plugin_header}"
    _fourveo_api_lines REGEX "constexpr int k(Compat)?ApiVersion = [0-9]+;")
unset(FOURVEO_API_VERSION)
unset(FOURVEO_COMPAT_API_VERSION)
foreach(_line IN LISTS _fourveo_api_lines)
    if(_line MATCHES "kApiVersion = ([0-9]+);")
        set(FOURVEO_API_VERSION "${CMAKE_MATCH_1}")
    elseif(_line MATCHES "kCompatApiVersion = ([0-9]+);")
        set(FOURVEO_COMPAT_API_VERSION "${CMAKE_MATCH_1}")
    endif()
endforeach()
if(NOT DEFINED FOURVEO_API_VERSION OR NOT DEFINED FOURVEO_COMPAT_API_VERSION)
    message(FATAL_ERROR
        "FourveoPlugin.cmake: cannot read kApiVersion/kCompatApiVersion from ${_fourveo_plugin_header}")
endif()
# The variables above serve the including folder and its subfolders; the function reads these,
# wherever it is called from.
set_property(GLOBAL PROPERTY FOURVEO_API_VERSION "${FOURVEO_API_VERSION}")
set_property(GLOBAL PROPERTY FOURVEO_COMPAT_API_VERSION "${FOURVEO_COMPAT_API_VERSION}")

function(fourveo_add_plugin name)
    cmake_parse_arguments(ARG "NO_INSTALL"
        "METADATA;ID;NAME;VERSION;COMPAT_VERSION;OUTPUT_DIRECTORY;INSTALL_DIRECTORY"
        "SOURCES;LIBS;TRANSLATIONS;TRANSLATION_SOURCES" ${ARGN})
    if(NOT ARG_SOURCES OR NOT ARG_METADATA)
        message(FATAL_ERROR "fourveo_add_plugin(${name}): SOURCES and METADATA are required")
    endif()
    if(ARG_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "fourveo_add_plugin(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
    endif()
    set(target fourveo_${name}_plugin)

    # Variables for configure_file.
    get_property(FOURVEO_API_VERSION GLOBAL PROPERTY FOURVEO_API_VERSION)
    get_property(FOURVEO_COMPAT_API_VERSION GLOBAL PROPERTY FOURVEO_COMPAT_API_VERSION)
    set(FOURVEO_PLUGIN_ID "${name}")
    set(FOURVEO_PLUGIN_NAME "${name}")
    set(FOURVEO_PLUGIN_VERSION "${PROJECT_VERSION}")
    set(FOURVEO_PLUGIN_COMPAT_VERSION "${PROJECT_VERSION}")
    foreach(field ID NAME VERSION COMPAT_VERSION)
        if(DEFINED ARG_${field})
            set(FOURVEO_PLUGIN_${field} "${ARG_${field}}")
        endif()
    endforeach()
    if(FOURVEO_PLUGIN_VERSION STREQUAL "" OR FOURVEO_PLUGIN_COMPAT_VERSION STREQUAL "")
        message(FATAL_ERROR "fourveo_add_plugin(${name}): no version: give VERSION and "
            "COMPAT_VERSION, or a VERSION to project()")
    endif()

    get_filename_component(metadata_in "${ARG_METADATA}" ABSOLUTE)
    if(NOT EXISTS "${metadata_in}")
        message(FATAL_ERROR "fourveo_add_plugin(${name}): METADATA ${metadata_in} does not exist")
    endif()
    get_filename_component(metadata_name "${ARG_METADATA}" NAME)
    string(REGEX REPLACE "\\.in$" "" metadata_name "${metadata_name}")
    set(metadata_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_metadata")
    configure_file("${metadata_in}" "${metadata_dir}/${metadata_name}" @ONLY)

    add_library(${target} MODULE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE Fourveo::sdk ${ARG_LIBS})
    # A symbol the plugin uses but nothing provides fails the build, not the user's next start.
    # Not in a sanitizer or fuzzing build (the asan and tsan presets): their runtimes are linked
    # into executables only, so a plugin leaves those symbols to the program that loads it.
    if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=" AND NOT FOURVEO_FUZZ)
        target_link_options(${target} PRIVATE "LINKER:--no-undefined")
    endif()
    # moc resolves Q_PLUGIN_METADATA(FILE ...) through the include path; AUTOMOC then also
    # re-runs moc when the generated JSON changes.
    target_include_directories(${target} PRIVATE "${metadata_dir}")

    if(ARG_OUTPUT_DIRECTORY)
        set(output_dir "${ARG_OUTPUT_DIRECTORY}")
        # A project that links its build tree with the install RPATH (Fourveo's own does) builds
        # modules outside the plugin folder (test fixtures) where "two up" is not the library
        # folder: they keep a build RPATH.
        if(CMAKE_BUILD_WITH_INSTALL_RPATH AND CMAKE_LIBRARY_OUTPUT_DIRECTORY)
            set_target_properties(${target} PROPERTIES
                BUILD_WITH_INSTALL_RPATH OFF
                BUILD_RPATH "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
        endif()
    elseif(FOURVEO_PLUGIN_OUTPUT_DIRECTORY)
        set(output_dir "${FOURVEO_PLUGIN_OUTPUT_DIRECTORY}")
    else()
        set(output_dir "${CMAKE_BINARY_DIR}/plugins")
    endif()

    if(ARG_INSTALL_DIRECTORY)
        set(install_dir "${ARG_INSTALL_DIRECTORY}")
    elseif(FOURVEO_PLUGIN_INSTALL_DIRECTORY)
        set(install_dir "${FOURVEO_PLUGIN_INSTALL_DIRECTORY}")
    else()
        set(install_dir "${CMAKE_INSTALL_LIBDIR}/fourveo/plugins")
    endif()
    # The installed module finds the libraries of its prefix (<prefix>/lib from lib/fourveo/
    # plugins: "$ORIGIN/../.."). Fourveo's own libraries are loaded by the host program before
    # any plugin, so this matters for those and for the plugin's own shared libraries.
    if(IS_ABSOLUTE "${install_dir}")
        set(install_rpath "${CMAKE_INSTALL_FULL_LIBDIR}")
    else()
        file(RELATIVE_PATH to_libdir "/root/${install_dir}" "/root/${CMAKE_INSTALL_LIBDIR}")
        string(REGEX REPLACE "/$" "" to_libdir "${to_libdir}")
        set(install_rpath "$ORIGIN")
        if(to_libdir)
            string(APPEND install_rpath "/${to_libdir}")
        endif()
    endif()

    set_target_properties(${target} PROPERTIES
        AUTOMOC ON
        PREFIX ""
        CXX_VISIBILITY_PRESET hidden
        VISIBILITY_INLINES_HIDDEN ON
        LIBRARY_OUTPUT_DIRECTORY "${output_dir}"
        INSTALL_RPATH "${install_rpath}")
    # Fourveo's warning flags, in its own tree only.
    if(COMMAND fourveo_warnings)
        fourveo_warnings(${target})
    endif()
    if(NOT ARG_NO_INSTALL)
        install(TARGETS ${target} LIBRARY DESTINATION "${install_dir}")
    endif()

    if(ARG_TRANSLATIONS)
        if(NOT COMMAND qt_add_translations)
            find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
        endif()
        # In the module itself, under the plugin's id, so two plugins' catalogues never meet.
        set(lupdate_sources)
        if(ARG_TRANSLATION_SOURCES)
            set(lupdate_sources SOURCES ${ARG_SOURCES} ${ARG_TRANSLATION_SOURCES})
        endif()
        qt_add_translations(${target}
            TS_FILES ${ARG_TRANSLATIONS}
            ${lupdate_sources}
            RESOURCE_PREFIX "/fourveo/plugins/${FOURVEO_PLUGIN_ID}/translations"
            LUPDATE_OPTIONS -no-obsolete -locations relative)
    endif()
endfunction()
