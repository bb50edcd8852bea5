add_subdirectory(build_info)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(studio)
