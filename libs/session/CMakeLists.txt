# What the studio does besides its widgets, for every program that opens scenes: the plugin-backed
# shape source, and (docs/architecture.md, layers) the document session, the sequence export job
# and playback timing. QtCore only: fourveo-cli and the Python package link it as the studio does.
file(GLOB FOURVEO_SESSION_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/include/fourveo/session/*.h)
fourveo_add_library(session
    SOURCES ${FOURVEO_SESSION_SOURCES}
    PUBLIC_LIBS fourveo_viz fourveo_sdk Qt6::Core)
set_target_properties(fourveo_session PROPERTIES AUTOMOC ON)
