# fourveo: the studio (issue 5). The main window puts the 4D viewports (libs/viewport) and the
# panels (libs/ui) together; everything it edits goes through the document's undo stack. The
# window is a static library of its own so tests/studio can drive it as a user would.
add_library(fourveo_studio_window STATIC
    src/main_window.cpp src/main_window.h
    src/paint_weights_controller.cpp src/paint_weights_controller.h
    src/translations.cpp src/translations.h
    src/svg_icon_engine.cpp src/svg_icon_engine.h
    ${PROJECT_SOURCE_DIR}/resources/studio.qrc)
target_include_directories(fourveo_studio_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fourveo_studio_window PUBLIC fourveo_ui fourveo_viewport fourveo_session
                                                   Qt6::Widgets)
target_link_libraries(fourveo_studio_window PUBLIC Qt6::Svg) # svg_icon_engine.cpp draws the icons
set_target_properties(fourveo_studio_window PROPERTIES
    AUTOMOC ON AUTORCC ON POSITION_INDEPENDENT_CODE ON)
fourveo_warnings(fourveo_studio_window)
target_compile_definitions(fourveo_studio_window PRIVATE
    FOURVEO_SOURCE_DOCS="${PROJECT_SOURCE_DIR}/docs")

# German (and later languages): translations/fourveo_<lang>.ts, compiled into :/i18n. The
# strings live in the panels, the viewport and the window: `cmake --build build/default
# --target update_translations` re-reads them all.
file(GLOB_RECURSE FOURVEO_TRANSLATED_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/libs/ui/*.cpp ${PROJECT_SOURCE_DIR}/libs/ui/*.h
    ${PROJECT_SOURCE_DIR}/libs/viewport/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libs/document/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libs/rig/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libs/session/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libs/viz/src/*.cpp
    ${PROJECT_SOURCE_DIR}/libs/modelling/src/operators.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
qt_add_translations(fourveo_studio_window
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/fourveo_de.ts
    RESOURCE_PREFIX /i18n
    SOURCES ${FOURVEO_TRANSLATED_SOURCES}
    LUPDATE_OPTIONS -no-obsolete -locations relative)

add_executable(fourveo src/main.cpp)
target_link_libraries(fourveo PRIVATE fourveo_studio_window fourveo_build_info)
set_target_properties(fourveo PROPERTIES AUTOMOC ON)
fourveo_warnings(fourveo)
target_compile_definitions(fourveo PRIVATE
    FOURVEO_SOURCE_SCENES="${PROJECT_SOURCE_DIR}/resources/scenes")
install(TARGETS fourveo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/fourveo.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/fourveo)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/fourveo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/fourveo.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The studio finds the shape generators in the build tree's plugin folder: build them with it.
if(TARGET fourveo_shapes_plugin)
    add_dependencies(fourveo fourveo_shapes_plugin)
endif()
