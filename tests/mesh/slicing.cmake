# Cross-sections, projections and the acceleration structure (owned by the slicing engineer).
# trimesh_measure.cpp is the shared helper that measures a TriMesh3 (watertight, outward, volume).
set(FOURVEO_SLICE_TEST_LIBS fourveo_mesh fourveo_shapes_core)
foreach(name slice_cases slice_tesseract slice_attributes prepared_mesh projection)
    fourveo_add_test(mesh_${name}
        SOURCES test_${name}.cpp trimesh_measure.cpp
        LIBS ${FOURVEO_SLICE_TEST_LIBS}
        LABELS mesh slicing)
    # White-box checks of the prepared layout read the private header.
    target_include_directories(test_mesh_${name} PRIVATE ${PROJECT_SOURCE_DIR}/libs/mesh/src)
endforeach()
