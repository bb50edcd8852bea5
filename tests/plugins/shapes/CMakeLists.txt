# The shape generators: topology, orientation and analytic 4-volumes.
fourveo_add_test(shapes_generators
    SOURCES test_shapes_generators.cpp
    LIBS fourveo_shapes_core fourveo_mesh
    LABELS shapes)
