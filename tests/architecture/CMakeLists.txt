# The layers of docs/architecture.md hold: no #include and no link crosses a layer the wrong way.
add_test(NAME layers_follow_docs_architecture
    COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layers.py
        --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
# The same check with QtGui taken from the document's row must fail on the document's
# QUndoStack include and on its link to Qt Gui: the check sees both kinds of crossing.
add_test(NAME layer_check_catches_an_include_and_a_link_across_layers
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DBUILD_DIR=${CMAKE_BINARY_DIR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_catches_a_crossing.cmake)
set_tests_properties(layers_follow_docs_architecture
    layer_check_catches_an_include_and_a_link_across_layers PROPERTIES LABELS layers TIMEOUT 60
    RESOURCE_LOCK fourveo_ninja_logs) # build.ninja, which CPack's build may rewrite meanwhile
