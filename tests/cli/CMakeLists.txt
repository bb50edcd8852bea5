# fourveo-cli end to end: runs the real executable with the real plugins.
fourveo_add_test(cli SOURCES cli_test.cpp cli_test_util.cpp LIBS Qt6::Core)
target_compile_definitions(test_cli PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli fourveo-cli)

# The demo scenes of resources/scenes/ are written by this program (see its header comment).
add_executable(fourveo-make-demo-scenes make_demo_scenes.cpp)
target_link_libraries(fourveo-make-demo-scenes PRIVATE fourveo_session Qt6::Core)
fourveo_warnings(fourveo-make-demo-scenes)

# export, eval and info SCENE; the demo scenes; Blender reading an exported sequence.
fourveo_add_test(cli_export SOURCES export_test.cpp cli_test_util.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(test_cli_export PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_export fourveo-cli)

# kill -9 at staggered moments of an export: only complete files under final names, and a rerun
# leaves no FILE.tmp (issue 16).
fourveo_add_test(cli_export_kill SOURCES export_kill_test.cpp cli_test_util.cpp LIBS Qt6::Core
    LABELS cli TIMEOUT 900)
target_compile_definitions(test_cli_export_kill PRIVATE
    FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_export_kill fourveo-cli)

# export -o FILE.usda: the frame range as one USD ASCII file.
fourveo_add_test(cli_usd_export SOURCES usd_export_test.cpp cli_test_util.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(test_cli_usd_export PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_usd_export fourveo-cli)

fourveo_add_test(cli_scenes SOURCES scenes_test.cpp LIBS fourveo_session LABELS cli)
target_compile_definitions(test_cli_scenes PRIVATE
    FOURVEO_MAKE_SCENES_PATH="$<TARGET_FILE:fourveo-make-demo-scenes>")
add_dependencies(test_cli_scenes fourveo-make-demo-scenes)

# Needs `blender` on PATH (skipped otherwise); run with ctest -L blender.
fourveo_add_test(cli_blender SOURCES blender_test.cpp cli_test_util.cpp LIBS Qt6::Core LABELS blender)
target_compile_definitions(test_cli_blender PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_blender fourveo-cli)

# The Blender add-on resources/blender/fourveo_import.py in Blender (skipped without `blender`).
fourveo_add_test(cli_blender_addon SOURCES blender_addon_test.cpp cli_test_util.cpp LIBS Qt6::Core
    LABELS blender)
target_compile_definitions(test_cli_blender_addon PRIVATE
    FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_blender_addon fourveo-cli)

# from3d: 4D solids from a 3D mesh (the operators of libs/modelling) through the real plugins.
fourveo_add_test(cli_from3d SOURCES from3d_test.cpp cli_test_util.cpp LIBS Qt6::Core LABELS cli)
target_compile_definitions(test_cli_from3d PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_from3d fourveo-cli fourveo_formats_plugin)
# export with --jobs 1 and 2 writes the same bytes (OBJ sequence and .usda). Label threads: the
# tsan preset's race check of the export (export_jobs_agree.cmake says why not the suites above).
add_test(NAME cli_export_jobs_agree
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:fourveo-cli>
        -DSCENE=${PROJECT_SOURCE_DIR}/resources/scenes/passing-through.fourveo
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/export_jobs_agree
        -P ${CMAKE_CURRENT_SOURCE_DIR}/export_jobs_agree.cmake)
set_tests_properties(cli_export_jobs_agree PROPERTIES LABELS "cli;threads" TIMEOUT 600)

# pose: a skinned shape's deformed mesh in world space, checked against the joints' transforms.
fourveo_add_test(cli_pose SOURCES pose_test.cpp cli_test_util.cpp LIBS Qt6::Core fourveo_math
    LABELS cli rig)
target_compile_definitions(test_cli_pose PRIVATE FOURVEO_CLI_PATH="$<TARGET_FILE:fourveo-cli>")
add_dependencies(test_cli_pose fourveo-cli fourveo_formats_plugin)
