# What every program that opens scenes shares, without a widget: the document session (files,
# autosave, recovery). Playback and the sequence export job are driven through the timeline and
# export dialog tests in tests/ui, as a user meets them.
fourveo_add_test(session_document_session SOURCES test_session_document_session.cpp
    LIBS fourveo_session fourveo_shapes_core LABELS session)
