# Mesh data, validation, repair and the 4DO / OBJ formats (owned by the mesh I/O engineer).
fourveo_add_test(mesh_conventions SOURCES test_mesh_conventions.cpp LIBS fourveo_mesh LABELS mesh)
fourveo_add_test(mesh_validate SOURCES test_mesh_validate.cpp LIBS fourveo_mesh LABELS mesh)
fourveo_add_test(mesh_repair SOURCES test_mesh_repair.cpp LIBS fourveo_mesh LABELS mesh)
fourveo_add_test(mesh_fourdo SOURCES test_mesh_fourdo.cpp LIBS fourveo_mesh LABELS mesh)
fourveo_add_test(mesh_obj SOURCES test_mesh_obj.cpp LIBS fourveo_mesh LABELS mesh)
# The tetrahedraliser of polytopes given by faces and cells (4OFF files, the polytope generators).
fourveo_add_test(mesh_polytope_tetrahedralise SOURCES test_mesh_polytope_tetrahedralise.cpp
    LIBS fourveo_mesh LABELS mesh)
# The line and token scanner that every text reader (4DO here, 4OFF, tesserxel, OBJ) reads with.
fourveo_add_test(mesh_text_scanner SOURCES test_mesh_text_scanner.cpp LIBS fourveo_mesh LABELS mesh)
fourveo_add_test(mesh_message_text SOURCES test_mesh_message_text.cpp LIBS fourveo_mesh LABELS mesh)
# Input files: only regular ones, NUL bytes at their line, reading in pieces in little memory.
fourveo_add_test(mesh_input_files SOURCES test_mesh_input_files.cpp LIBS fourveo_mesh LABELS mesh)
