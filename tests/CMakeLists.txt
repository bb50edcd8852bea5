# Tests mirror libs/ and plugins/. Every test is a QtTest executable registered with CTest.
add_subdirectory(math)
add_subdirectory(anim)
add_subdirectory(mesh)
add_subdirectory(document)
add_subdirectory(viz)
add_subdirectory(sdk)
add_subdirectory(plugins)
add_subdirectory(cli)
