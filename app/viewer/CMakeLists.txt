# fourveo-viewer: two 4D viewports side by side on one scene, with a frame slider, playback and
# undo/redo. How the viewport (issue 4) is used and checked before the studio exists.
add_executable(fourveo-viewer src/main.cpp src/viewer_window.cpp src/viewer_window.h)
target_link_libraries(fourveo-viewer PRIVATE fourveo_build_info fourveo_viewport fourveo_session Qt6::Widgets)
set_target_properties(fourveo-viewer PROPERTIES AUTOMOC ON)
fourveo_warnings(fourveo-viewer)
install(TARGETS fourveo-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The viewer finds the shape generators in the build tree's plugin folder: build them with it.
if(TARGET fourveo_shapes_plugin)
    add_dependencies(fourveo-viewer fourveo_shapes_plugin)
endif()
