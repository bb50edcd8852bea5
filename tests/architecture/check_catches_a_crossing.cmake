# cmake -DSOURCE_DIR=... -DBUILD_DIR=... -P this
# Runs tools/check-layers.py on a copy of docs/architecture.md whose libs/document row does not
# list QtGui, and expects it to report the document's Qt Gui include and link.
file(READ "${SOURCE_DIR}/docs/architecture.md" table)
string(REPLACE "| `libs/document` | `fourveo_document` | `fourveo_mesh`, `fourveo_anim`, `fourveo_rig`, QtCore, QtGui |"
               "| `libs/document` | `fourveo_document` | `fourveo_mesh`, `fourveo_anim`, `fourveo_rig`, QtCore |"
               changed "${table}")
if(changed STREQUAL table)
    message(FATAL_ERROR "docs/architecture.md has no libs/document row listing QtGui to take away")
endif()
set(copy "${BUILD_DIR}/tests/architecture/architecture-without-gui-in-document.md")
file(WRITE "${copy}" "${changed}")
include("${SOURCE_DIR}/tests/support/expect_failure.cmake")
expect_failure("QtGui is taken from the document's row"
    COMMAND "${SOURCE_DIR}/tools/check-layers.py" --source "${SOURCE_DIR}" --build "${BUILD_DIR}"
            --table "${copy}"
    MATCHES "libs/document/[^:]+:[0-9]+: includes <QUndoStack> \\(QtGui\\)"
            "fourveo_document links QtGui")
