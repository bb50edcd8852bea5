# The formats plugin, used the way the programs use it: loaded by the registry from the build
# tree's plugin folder, then driven only through the SDK interfaces.
fourveo_add_test(formats_plugin
    SOURCES test_formats_plugin.cpp
    LIBS fourveo_sdk
    LABELS formats)
add_dependencies(test_formats_plugin fourveo_formats_plugin)
target_compile_definitions(test_formats_plugin PRIVATE
    FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")

# The tesserxel 4D OBJ importer, through the loaded plugin; the tesseract comes from shapes core.
fourveo_add_test(tesserxel_import
    SOURCES test_tesserxel_import.cpp
    LIBS fourveo_sdk fourveo_shapes_core
    LABELS formats)
add_dependencies(test_tesserxel_import fourveo_formats_plugin)
target_compile_definitions(test_tesserxel_import PRIVATE
    FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")

# The 4OFF importer, through the loaded plugin; the polychora of ../shared/data are read when
# that folder exists (FOURVEO_SHARED_DATA_DIR, set for every test; skipped otherwise).
fourveo_add_test(off4_import
    SOURCES test_off4_import.cpp
    LIBS fourveo_sdk
    LABELS formats)
add_dependencies(test_off4_import fourveo_formats_plugin)
target_compile_definitions(test_off4_import PRIVATE
    FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")

# The tesserxel and 4OFF exporters, read back through the plugin's own importers.
fourveo_add_test(tet_text_export
    SOURCES test_tet_text_export.cpp
    LIBS fourveo_sdk fourveo_shapes_core
    LABELS formats)
add_dependencies(test_tet_text_export fourveo_formats_plugin)
target_compile_definitions(test_tet_text_export PRIVATE
    FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")
