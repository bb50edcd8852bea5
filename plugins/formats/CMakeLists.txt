# The "formats" plugin: 4DO import/export (libs/mesh fourdo.h), OBJ import (obj_import.cpp) and
# export (libs/mesh obj.h), tesserxel 4D OBJ and 4OFF import and export (tet_text_export.cpp).

# fourveo_formats_core: the format code without Qt (the 4OFF reader; the polytope
# tetrahedraliser it feeds is libs/mesh's), so tests and benchmarks can link it directly.
add_library(fourveo_formats_core STATIC
    src/off4_reader.cpp)
set_target_properties(fourveo_formats_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fourveo_formats_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fourveo_formats_core PUBLIC fourveo_mesh)
fourveo_warnings(fourveo_formats_core)

# fourveo_formats_readers: the readers of text the plugin takes in (OBJ, tesserxel 4D OBJ) with
# their messages, over a file read in pieces or over text in memory. The plugin is these
# plus its format classes; the fuzz targets (tests/fuzz) call the readers directly.
add_library(fourveo_formats_readers STATIC
    src/messages.cpp
    src/obj_import.cpp
    src/progress.cpp
    src/tesserxel_format.cpp)
set_target_properties(fourveo_formats_readers PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fourveo_formats_readers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fourveo_formats_readers
    PUBLIC fourveo_formats_core fourveo_sdk Qt6::Core)
target_compile_definitions(fourveo_formats_readers PRIVATE FOURVEO_VERSION="${PROJECT_VERSION}")
fourveo_warnings(fourveo_formats_readers)

fourveo_add_plugin(formats
    SOURCES
        src/formats_plugin.cpp
        src/fourdo_format.cpp
        src/obj_format.cpp
        src/off4_format.cpp
        src/tet_text_export.cpp
    METADATA formats.json.in
    ID formats
    NAME "Mesh formats"
    LIBS fourveo_formats_readers
    # The format names, option labels and the importers' own messages in German (messages.h),
    # with the German of libs/mesh's reader messages (context fourveo::mesh, message_text.h):
    # those reach the user through this plugin's importers, which install the translator.
    TRANSLATIONS ${PROJECT_SOURCE_DIR}/translations/formats_de.ts
    TRANSLATION_SOURCES
        src/messages.cpp
        src/obj_import.cpp
        src/progress.cpp
        src/tesserxel_format.cpp
        src/tet_text_export.cpp
        src/off4_reader.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/file_io.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/float_range.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/fourdo.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/fourdo_parser.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/obj.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/polytope_tetrahedralise.cpp
        ${PROJECT_SOURCE_DIR}/libs/mesh/src/text_scanner.cpp)
target_compile_definitions(fourveo_formats_plugin PRIVATE FOURVEO_VERSION="${PROJECT_VERSION}")
