# The document: scene graph, attributes, undo commands, selection, scene files and evaluation.
# QtCore and QtGui (QUndoStack lives in QtGui in Qt 6); never Widgets (docs/architecture.md,
# layers).
file(GLOB FOURVEO_DOCUMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fourveo_add_library(document
    SOURCES
        ${FOURVEO_DOCUMENT_SOURCES}
        # QObject headers, listed so AUTOMOC finds them outside src/.
        include/fourveo/document/scene.h
        include/fourveo/document/selection_model.h
    PUBLIC_LIBS fourveo_math fourveo_mesh fourveo_anim fourveo_rig Qt6::Core Qt6::Gui)
set_target_properties(fourveo_document PROPERTIES AUTOMOC ON)
