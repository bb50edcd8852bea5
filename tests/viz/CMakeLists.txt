# libs/viz: frame geometry (slices, projections, 3D objects), OBJ frames and materials, frame sets
# and sequence paths. Real meshes come from fourveo_shapes_core through a test ShapeSource;
# trimesh_measure (tests/mesh) measures what comes out.
set(FOURVEO_VIZ_TEST_LIBS fourveo_viz fourveo_shapes_core)
foreach(name frame_geometry obj_frame skinned_export skinned_frame)
    fourveo_add_test(viz_${name}
        SOURCES test_viz_${name}.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
        LIBS ${FOURVEO_VIZ_TEST_LIBS}
        LABELS viz)
    target_include_directories(test_viz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)
endforeach()
fourveo_add_test(viz_frame_set SOURCES test_viz_frame_set.cpp LIBS fourveo_viz LABELS viz)
# The viewport's GL-free parts: 3D camera and navigation, picking, GPU buffers.
foreach(name camera3 picking render_buffers skin_brush vertex_pick)
    fourveo_add_test(viz_${name} SOURCES test_viz_${name}.cpp LIBS ${FOURVEO_VIZ_TEST_LIBS} LABELS viz)
endforeach()
# Overlays: projected markers, transform handles and the axis indicator, handle drag maths,
# rings seen edge-on, joints and IK handles.
foreach(name markers handles handle_drag edge_on_ring joints ik_handles)
    fourveo_add_test(viz_${name} SOURCES test_viz_${name}.cpp LIBS ${FOURVEO_VIZ_TEST_LIBS} LABELS viz)
endforeach()
# The OBJ sequence engine of `fourveo-cli export`.
fourveo_add_test(viz_sequence_export
    SOURCES test_viz_sequence_export.cpp
    LIBS ${FOURVEO_VIZ_TEST_LIBS}
    LABELS viz)
# The single-file USD ASCII export of `fourveo-cli export -o shot.usda`.
fourveo_add_test(viz_usd_export SOURCES test_viz_usd_export.cpp LIBS ${FOURVEO_VIZ_TEST_LIBS} LABELS viz)
# Label threads (the tsan preset): the frame pipeline's pieces that run on several threads
# without GL (shapes side by side, render buffers split, centroids at once) and the sequence
# export's jobs, and a skinned shape evaluated and sliced on two threads at once.
set_property(TEST viz_frame_geometry viz_render_buffers viz_markers viz_sequence_export
    viz_skinned_frame APPEND PROPERTY LABELS threads)
