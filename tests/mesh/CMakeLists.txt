# Mesh data, validation, repair and file formats.
include(${CMAKE_CURRENT_SOURCE_DIR}/geometry.cmake)
# Cross-sections, projections and the acceleration structure.
include(${CMAKE_CURRENT_SOURCE_DIR}/slicing.cmake)
# Label threads: the tests that run code on several threads; the ThreadSanitizer build
# (the tsan preset, .ci/run) builds and runs these.
set_property(TEST mesh_slice_tesseract mesh_projection APPEND PROPERTY LABELS threads)
