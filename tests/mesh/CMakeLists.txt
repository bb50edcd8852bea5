# Mesh data, validation, repair and file formats.
include(${CMAKE_CURRENT_SOURCE_DIR}/geometry.cmake)
# Cross-sections, projections and the acceleration structure.
include(${CMAKE_CURRENT_SOURCE_DIR}/slicing.cmake)
