# The Debian packages, made by CPack's DEB generator from this build tree (`cpack` in the build
# folder, or the CTest test debian_package, label `package`):
#   fourveo      the programs, the libraries, the plugins, the demo scenes, the Blender add-on,
#                the desktop entry, the icon and the man pages (install component runtime);
#   fourveo-dev  the plugin SDK: headers, development symlinks and the CMake package (dev).
# CPack rather than dpkg-buildpackage: it packages the tree that was just built and tested
# with the same install rules as `cmake --install`, so CI makes the package without building
# Fourveo a second time; a debian/ folder with debhelper would rebuild everything with Debian's
# own flags. The runtime package's Depends come from dpkg-shlibdeps over its binaries.
set(FOURVEO_DEB_DIR "${PROJECT_SOURCE_DIR}/packaging/debian")
set(FOURVEO_MAINTAINER "Fourveo maintainers <maintainers@users.noreply.fourveo.example>")

# The changelog's newest entry is the version being packaged: bump both together.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${FOURVEO_DEB_DIR}/changelog")
file(STRINGS "${FOURVEO_DEB_DIR}/changelog" _fourveo_changelog_top LIMIT_COUNT 1)
if(NOT _fourveo_changelog_top MATCHES "^fourveo \\(${PROJECT_VERSION}\\) ")
    message(FATAL_ERROR "packaging/debian/changelog starts with '${_fourveo_changelog_top}': "
                        "add an entry for ${PROJECT_VERSION}, the version in CMakeLists.txt")
endif()

# Every Debian package carries its copyright file and changelog (gzipped, no time stamp).
set(FOURVEO_DEB_CHANGELOG "${CMAKE_BINARY_DIR}/packaging/changelog.gz")
add_custom_command(OUTPUT "${FOURVEO_DEB_CHANGELOG}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/packaging"
    COMMAND ${FOURVEO_GZIP} -9 -n -c "${FOURVEO_DEB_DIR}/changelog" > "${FOURVEO_DEB_CHANGELOG}"
    DEPENDS "${FOURVEO_DEB_DIR}/changelog"
    COMMENT "Compressing the Debian changelog")
add_custom_target(fourveo_deb_changelog ALL DEPENDS "${FOURVEO_DEB_CHANGELOG}")
install(FILES "${FOURVEO_DEB_DIR}/copyright" "${FOURVEO_DEB_CHANGELOG}"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/fourveo" COMPONENT runtime)
install(FILES "${FOURVEO_DEB_DIR}/copyright" "${FOURVEO_DEB_CHANGELOG}"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/fourveo-dev" COMPONENT dev)
# The .fourveo file type that the desktop entry opens.
install(FILES "${PROJECT_SOURCE_DIR}/resources/fourveo-mime.xml"
    DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME fourveo.xml COMPONENT runtime)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fourveo)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "The Fourveo developers")
set(CPACK_PACKAGE_CONTACT "${FOURVEO_MAINTAINER}")
# Each package's synopsis is the first line of its own description (below). CPack would put
# the project's one-line description above both unless the summary is CPack's own default.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/packages")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME fourveo)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# The libraries are public (plugins link them), so the package says which versions provide
# them (shlibs) and lets ldconfig run once per dpkg run (the trigger).
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON) # CPack has no per-package form of this one
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA "${FOURVEO_DEB_DIR}/triggers")
# Qt's own texts in the studio's language (Cancel, Yes, No, the file dialog, key names such as
# "Entf"): without it a German studio still runs, with those in English.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS qt6-translations-l10n)
# The Python package `fourveo` (docs/python.md) is in /usr/lib/python3/dist-packages; CPack
# adds the libraries' dependencies (SHLIBDEPS) to this.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS python3)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "studio for animating objects in four spatial dimensions
Fourveo builds 4D scenes (hypercubes, hyperspheres, the regular polytopes,
curved solids and imported 4D meshes), keys them on animation curves, shows
them as 3D cross-sections and projections, and exports every frame as OBJ or
USD for Blender, Maya or Houdini.
.
This package has the studio (fourveo), the batch tool for render farms
(fourveo-cli), a bare scene viewer (fourveo-viewer), the shape and mesh-format
plugins, the demo scenes and the Blender add-on in /usr/share/fourveo.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME fourveo-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE amd64)
# Headers have no binaries to compute dependencies from: the SDK headers include Qt Core and
# Eigen, and the CMake package finds them (cmake/FourveoConfig.cmake.in).
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_COMPONENT_DEV_DEPENDS runtime)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "qt6-base-dev, libeigen3-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "plugin SDK for the Fourveo 4D animation studio
Headers, development links and the CMake package (find_package(Fourveo)) for
writing Fourveo plugins: shape generators, importers and exporters of 4D
meshes. fourveo_add_plugin() builds a plugin that the installed studio and
fourveo-cli load.")

include(CPack)
