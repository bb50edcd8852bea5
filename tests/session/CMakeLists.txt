# What every program that opens scenes shares, without a widget: the document session (files,
# autosave, recovery). Playback and the sequence export job are driven through the timeline and
# export dialog tests in tests/ui, as a user meets them.
fourveo_add_test(session_document_session SOURCES test_session_document_session.cpp
    LIBS fourveo_session fourveo_shapes_core LABELS session)

# kill -9 in the middle of Save and of an autosave, 50 times each: the child process it kills
# saves through DocumentSession as the studio does.
add_executable(save_kill_child save_kill_child.cpp)
target_link_libraries(save_kill_child PRIVATE fourveo_session fourveo_shapes_core Qt6::Test)
fourveo_warnings(save_kill_child)
# About a minute on two idle cores, four under a loaded machine: 100 child processes each read,
# and the test parses, a 3.8 MB scene.
fourveo_add_test(session_kill_save SOURCES test_session_kill_save.cpp
    LIBS fourveo_session fourveo_shapes_core LABELS session TIMEOUT 900)
target_compile_definitions(test_session_kill_save PRIVATE
    SAVE_KILL_CHILD="$<TARGET_FILE:save_kill_child>")
add_dependencies(test_session_kill_save save_kill_child)
