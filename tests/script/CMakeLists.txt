# The Python package (docs/python.md) in the Python that runs the tests: every example of the
# page, and the API's behaviour against the document's (undo steps, refusals, located messages,
# sub-frames, geometry arrays). Through the #!/usr/bin/env python3 line, as a user runs it, with
# the PYTHONPATH the page documents.
foreach(test_name IN ITEMS python_doc_examples python_api)
    if(test_name STREQUAL "python_doc_examples")
        set(command ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_examples.py ${PROJECT_SOURCE_DIR}/docs/python.md)
    else()
        set(command ${CMAKE_CURRENT_SOURCE_DIR}/test_python_api.py -v)
    endif()
    add_test(NAME ${test_name} COMMAND ${command})
    set_tests_properties(${test_name} PROPERTIES
        LABELS "script"
        TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FOURVEO_PLUGIN_PATH=")
endforeach()

# The live Fourveo scene of the Blender add-on in a real Blender (blender_live_test.py): meshes
# equal to fourveo-cli's export, a farm-style Cycles render equal to the OBJ frames' render, the
# reload. Skipped (exit 77) without `blender` on PATH; run with ctest -L blender.
add_test(NAME blender_live_scene
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_live_test.py ${PROJECT_SOURCE_DIR}
        ${CMAKE_BINARY_DIR}/python $<TARGET_FILE:fourveo-cli>)
set_tests_properties(blender_live_scene PROPERTIES
    LABELS "blender;script"
    SKIP_RETURN_CODE 77
    TIMEOUT 1200)

# The Script Editor's embedded Python without a window (libs/script_host).
fourveo_add_test(script_runner SOURCES test_script_runner.cpp
    LIBS fourveo_script fourveo_session Qt6::Gui LABELS script)
target_compile_definitions(test_script_runner PRIVATE
    FOURVEO_PLUGIN_DIR="${FOURVEO_BUILD_PLUGIN_DIR}")
add_dependencies(test_script_runner fourveo_script_host fourveo_python fourveo_shapes_plugin)

# The Script Editor panel, driven as a user would (offscreen widgets).
fourveo_add_test(script_editor SOURCES test_script_editor.cpp
    LIBS fourveo_ui fourveo_session LABELS "script;ui")
target_compile_definitions(test_script_editor PRIVATE
    FOURVEO_PLUGIN_DIR="${FOURVEO_BUILD_PLUGIN_DIR}")
add_dependencies(test_script_editor fourveo_script_host fourveo_python fourveo_shapes_plugin)
