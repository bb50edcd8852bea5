# The Qt3D viewport: draws what libs/viz computes (slices, projections, markers, handles, the grid)
# and turns mouse and keys into camera moves and document commands. The only library that links Qt3D
# and Widgets besides libs/ui (docs/architecture.md, layers).
file(GLOB FOURVEO_VIEWPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fourveo_add_library(viewport
    SOURCES ${FOURVEO_VIEWPORT_SOURCES} include/fourveo/viewport/viewport.h
        include/fourveo/viewport/viewport_pane.h include/fourveo/viewport/process_environment.h
    PUBLIC_LIBS fourveo_viz Qt6::Widgets
    PRIVATE_LIBS Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)
set_target_properties(fourveo_viewport PROPERTIES AUTOMOC ON)
