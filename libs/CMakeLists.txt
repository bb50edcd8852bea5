add_subdirectory(math)
add_subdirectory(mesh)
add_subdirectory(sdk)
