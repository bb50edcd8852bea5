# fourveo-cli end to end: runs the real executable with the real plugins.
fourveo_add_test(cli SOURCES cli_test.cpp LIBS Qt6::Core)
target_compile_definitions(test_cli PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli fourveo-cli)

# The demo scenes of resources/scenes/ are written by this program (see its header comment).
add_executable(fourveo-make-demo-scenes make_demo_scenes.cpp)
target_link_libraries(fourveo-make-demo-scenes PRIVATE fourveo_sdk fourveo_document Qt6::Core)
fourveo_warnings(fourveo-make-demo-scenes)
