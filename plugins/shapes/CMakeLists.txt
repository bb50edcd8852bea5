# The shape generators. fourveo_shapes_core holds the geometry (no Qt) so tests and benchmarks can
# link it directly; the plugin module wraps it in the SDK's ShapeGenerator interface.
file(GLOB FOURVEO_SHAPES_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp)
add_library(fourveo_shapes_core STATIC ${FOURVEO_SHAPES_CORE_SOURCES})
add_library(Fourveo::shapes_core ALIAS fourveo_shapes_core)
set_target_properties(fourveo_shapes_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fourveo_shapes_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(fourveo_shapes_core PUBLIC fourveo_mesh)
fourveo_warnings(fourveo_shapes_core)

# The plugin module the registry loads: shapes_plugin.cpp, the shared generator wrapper and one
# *_generators.cpp per family of shapes.
file(GLOB FOURVEO_SHAPES_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
fourveo_add_plugin(shapes
    SOURCES ${FOURVEO_SHAPES_PLUGIN_SOURCES}
    METADATA shapes.json.in
    NAME "Shapes"
    LIBS fourveo_shapes_core
    # The shape names, parameter labels and descriptions in German (generator.h).
    TRANSLATIONS ${PROJECT_SOURCE_DIR}/translations/shapes_de.ts)
