# fourveo-cli, the batch tool: QtCore only, never Widgets or Qt3D (docs/architecture.md, layers).

# fourveo_cli_options: the option parser and the transform flags as plain functions, so the fuzz
# target of the transform options (tests/fuzz) calls them without main.
add_library(fourveo_cli_options STATIC
    src/arguments.cpp
    src/transform_options.cpp)
target_include_directories(fourveo_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fourveo_cli_options PUBLIC fourveo_math)
fourveo_warnings(fourveo_cli_options)

add_executable(fourveo-cli
    src/main.cpp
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
    src/command_from3d.cpp
    src/command_pose.cpp)
target_link_libraries(fourveo-cli PRIVATE fourveo_cli_options fourveo_build_info fourveo_session fourveo_viz fourveo_mesh fourveo_modelling Qt6::Core Threads::Threads)
fourveo_warnings(fourveo-cli)
install(TARGETS fourveo-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
