# The studio's panels on top of the document (Tiled's editor layer): outliner, channel box,
# timeline and the rest. Widgets, no Qt3D: the viewports come from libs/viewport in app/studio.
# Each panel lives in its own files; the sources are collected so panels can be added alone.
file(GLOB FOURVEO_UI_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/include/fourveo/ui/*.h)
fourveo_add_library(ui
    SOURCES ${FOURVEO_UI_SOURCES}
    PUBLIC_LIBS fourveo_session Qt6::Widgets
    PRIVATE_LIBS fourveo_viz fourveo_modelling fourveo_script)
set_target_properties(fourveo_ui PROPERTIES AUTOMOC ON)
