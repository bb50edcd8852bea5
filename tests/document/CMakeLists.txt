# The document: undo behaviour, tree edits, animation commands, evaluation, random edit sequences
# and scene files. The shapes core supplies real meshes through a test ShapeSource.
set(FOURVEO_DOCUMENT_TEST_LIBS fourveo_document fourveo_shapes_core)
fourveo_add_test(document_undo SOURCES test_document_undo.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_tree SOURCES test_document_tree.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_animation SOURCES test_document_animation.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_evaluate SOURCES test_document_evaluate.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_random SOURCES test_document_random.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_file SOURCES test_document_file.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_locks SOURCES test_document_locks.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_keying SOURCES test_document_keying.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
fourveo_add_test(document_skin SOURCES test_document_skin.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document rig)
fourveo_add_test(document_skin_weights SOURCES test_document_skin_weights.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document rig)
fourveo_add_test(document_ik SOURCES test_document_ik.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document rig)
fourveo_add_test(document_channel_edit SOURCES test_document_channel_edit.cpp
    LIBS ${FOURVEO_DOCUMENT_TEST_LIBS} LABELS document)
# Label threads (the tsan preset): shared meshes prepared and scenes evaluated on two threads.
set_property(TEST document_animation document_evaluate APPEND PROPERTY LABELS threads)
