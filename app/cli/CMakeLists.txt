# fourveo-cli, the batch tool: QtCore only, never Widgets or Qt3D (docs/architecture.md, layers).
add_executable(fourveo-cli
    src/main.cpp
    src/arguments.cpp
    src/transform_options.cpp
    src/mesh_files.cpp
    src/command_shapes.cpp
    src/command_generate.cpp
    src/command_info.cpp
    src/command_slice.cpp
    src/command_convert.cpp
    src/command_plugins.cpp
    src/scene_files.cpp
    src/scene_info.cpp
    src/command_export.cpp
    src/command_eval.cpp
    src/command_from3d.cpp)
target_link_libraries(fourveo-cli PRIVATE fourveo_build_info fourveo_session fourveo_viz fourveo_mesh fourveo_modelling Qt6::Core Threads::Threads)
fourveo_warnings(fourveo-cli)
install(TARGETS fourveo-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
