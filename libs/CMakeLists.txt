add_subdirectory(math)
add_subdirectory(anim)
add_subdirectory(mesh)
add_subdirectory(sdk)
