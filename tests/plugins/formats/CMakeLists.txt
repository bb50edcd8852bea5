# The formats plugin, used the way the programs use it: loaded by the registry from the build
# tree's plugin folder, then driven only through the SDK interfaces.
fourveo_add_test(formats_plugin
    SOURCES test_formats_plugin.cpp
    LIBS fourveo_sdk
    LABELS formats)
add_dependencies(test_formats_plugin fourveo_formats_plugin)
target_compile_definitions(test_formats_plugin PRIVATE
    FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")
