add_subdirectory(shapes)
