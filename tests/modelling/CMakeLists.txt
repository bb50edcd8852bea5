# The 3D-to-4D operators: closed, outward results with the analytic 4-volumes, their slices, and
# the refusals of inputs that bound no solid.
fourveo_add_test(modelling_operators
    SOURCES test_modelling_operators.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
    LIBS fourveo_modelling fourveo_mesh
    LABELS modelling)
target_include_directories(test_modelling_operators PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)
