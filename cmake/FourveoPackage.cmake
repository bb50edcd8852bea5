# The Fourveo CMake package that `cmake --install` puts in <prefix>/lib/cmake/Fourveo, so plugins
# build against an installed Fourveo with find_package(Fourveo) (docs/plugin-sdk.md). Included
# by the top-level CMakeLists.txt after the libraries are defined.
include(CMakePackageConfigHelpers)

set(FOURVEO_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Fourveo")

# The SDK libraries (FOURVEO_SDK_LIBRARIES in FourveoTargets.cmake) as Fourveo::<name>.
install(EXPORT FourveoSdkTargets
    NAMESPACE Fourveo::
    FILE FourveoSdkTargets.cmake
    DESTINATION "${FOURVEO_PACKAGE_DIR}"
    COMPONENT dev)

configure_package_config_file(
    "${CMAKE_CURRENT_LIST_DIR}/FourveoConfig.cmake.in"
    "${CMAKE_BINARY_DIR}/cmake/FourveoConfig.cmake"
    INSTALL_DESTINATION "${FOURVEO_PACKAGE_DIR}"
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR FOURVEO_PLUGIN_SUBDIR)

# SameMajorVersion, like the libraries' SOVERSION (the major version): find_package(Fourveo 0.1)
# accepts any installed 0.x at or after 0.1, exactly the versions whose libfourveo_*.so.0 a
# plugin links against. Whether a built plugin still fits a program is not the package
# version's business: that is the plugin API number (kApiVersion in plugin.h) which the
# registry checks before it loads a plugin, so a 0.x that changes an interface bumps it.
write_basic_package_version_file(
    "${CMAKE_BINARY_DIR}/cmake/FourveoConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}"
    COMPATIBILITY SameMajorVersion)

install(FILES
    "${CMAKE_BINARY_DIR}/cmake/FourveoConfig.cmake"
    "${CMAKE_BINARY_DIR}/cmake/FourveoConfigVersion.cmake"
    "${CMAKE_CURRENT_LIST_DIR}/FourveoPlugin.cmake"
    DESTINATION "${FOURVEO_PACKAGE_DIR}"
    COMPONENT dev)
