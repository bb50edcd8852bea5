# The "formats" plugin: 4DO import/export (libs/mesh fourdo.h) and OBJ import (tinyobjloader)
# and export (libs/mesh obj.h), tesserxel 4D OBJ import.
fourveo_add_plugin(formats
    SOURCES
        src/formats_plugin.cpp
        src/fourdo_format.cpp
        src/obj_format.cpp
        src/obj_import.cpp
        src/obj_scan.cpp
        src/polygon_triangulation.cpp
        src/progress.cpp
        src/tesserxel_format.cpp
    METADATA formats.json.in
    ID formats
    NAME "4DO and OBJ formats"
    # The double-precision build keeps every digit our OBJ writer prints.
    LIBS tinyobjloader::tinyobjloader_double)
target_compile_definitions(fourveo_formats_plugin PRIVATE FOURVEO_VERSION="${PROJECT_VERSION}")
