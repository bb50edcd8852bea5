# The shape generators: topology, orientation and analytic 4-volumes.
fourveo_add_test(shapes_generators
    SOURCES test_shapes_generators.cpp
    LIBS fourveo_shapes_core fourveo_mesh
    LABELS shapes)
target_include_directories(test_shapes_generators PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)

# The plugin module, loaded through the SDK's registry from the build tree's plugin folder.
fourveo_add_test(shapes_plugin
    SOURCES test_shapes_plugin.cpp
    LIBS fourveo_sdk fourveo_shapes_core fourveo_mesh
    LABELS shapes)
add_dependencies(test_shapes_plugin fourveo_shapes_plugin)
target_compile_definitions(test_shapes_plugin PRIVATE
    FOURVEO_SHAPES_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_shapes_plugin>")

# Cross-sections of the shapes, measured with the slicing engineer's shared TriMesh3 helper.
fourveo_add_test(shapes_slices
    SOURCES test_shapes_slices.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
    LIBS fourveo_shapes_core fourveo_mesh
    LABELS shapes slicing)
target_include_directories(test_shapes_slices PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)

# The flat-celled polytopes (duoprism, 600-cell, 120-cell, hypercube grid): solids, slices, and
# the plugin's declarations through the registry.
fourveo_add_test(shapes_polytopes
    SOURCES test_shapes_polytopes.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
    LIBS fourveo_sdk fourveo_shapes_core fourveo_mesh
    LABELS shapes slicing)
target_include_directories(test_shapes_polytopes PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)
add_dependencies(test_shapes_polytopes fourveo_shapes_plugin)
target_compile_definitions(test_shapes_polytopes PRIVATE
    FOURVEO_SHAPES_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_shapes_plugin>")

# The curved solids (duocylinder ... torisphere): validity, inscribed vertices, 4-volumes and their
# convergence, slices, and the plugin's declarations of them.
fourveo_add_test(shapes_curved
    SOURCES test_shapes_curved.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
    LIBS fourveo_sdk fourveo_shapes_core fourveo_mesh
    LABELS shapes slicing)
target_include_directories(test_shapes_curved PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)
add_dependencies(test_shapes_curved fourveo_shapes_plugin)
target_compile_definitions(test_shapes_curved PRIVATE
    FOURVEO_SHAPES_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_shapes_plugin>")
