# What a viewport shows and what an export writes, as plain geometry: slices, projections, OBJ
# frames, frame sets and sequence paths. No Widgets, no Qt3D (docs/architecture.md, layers).
file(GLOB FOURVEO_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fourveo_add_library(viz
    SOURCES ${FOURVEO_VIZ_SOURCES}
    PUBLIC_LIBS fourveo_document fourveo_mesh)
