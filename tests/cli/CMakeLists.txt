# fourveo-cli end to end: runs the real executable with the real plugins.
fourveo_add_test(cli SOURCES cli_test.cpp LIBS Qt6::Core)
target_compile_definitions(test_cli PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli fourveo-cli)
