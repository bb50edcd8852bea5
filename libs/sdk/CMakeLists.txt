# Plugin interfaces and the plugin registry: all a plugin links. QtCore (QPluginLoader) and the
# mesh; never the document or Qt Gui (docs/architecture.md, layers).
fourveo_add_library(sdk
    SOURCES
        src/plugin_metadata.cpp
        src/plugin_registry.cpp
    PUBLIC_LIBS fourveo_parameters fourveo_mesh Qt6::Core)
# Where the registry looks besides FOURVEO_PLUGIN_PATH: the build tree (for programs that run from
# it), then the installed tree relative to the executable (<bindir>/../<plugin subdir>).
target_compile_definitions(fourveo_sdk PRIVATE
    FOURVEO_BUILD_DIR="${CMAKE_BINARY_DIR}"
    FOURVEO_BUILD_PLUGIN_DIR="${FOURVEO_BUILD_PLUGIN_DIR}"
    FOURVEO_INSTALL_PLUGIN_SUBDIR="${FOURVEO_PLUGIN_SUBDIR}")
