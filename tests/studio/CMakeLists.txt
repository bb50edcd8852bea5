# The studio's main window driven as a user would: menus, dialogs, files. It shows Qt3D
# viewports, so it needs a GL context: run under xvfb-run (./studio.sh test does). Label gl.
fourveo_add_test(studio_window
    SOURCES test_studio_window.cpp studio_test_util.cpp
    LIBS fourveo_studio_window
    LABELS gl)
add_dependencies(test_studio_window fourveo_shapes_plugin fourveo_formats_plugin)
set_tests_properties(studio_window PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 180)
# The studio in German: Qt's buttons and dialogs (qt6-translations-l10n), the built-in plugins'
# texts, key names and numbers with a decimal comma.
fourveo_add_test(studio_german
    SOURCES test_studio_german.cpp studio_test_util.cpp
    LIBS fourveo_studio_window
    LABELS gl)
add_dependencies(test_studio_german fourveo_shapes_plugin fourveo_formats_plugin)
set_tests_properties(studio_german PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 180)
# The studio under faults: Save onto a full disk (a tmpfs it mounts as root, else a file size
# limit) and into a read-only folder, and a scene with a missing plug-in's shape.
fourveo_add_test(studio_faults
    SOURCES test_studio_faults.cpp studio_test_util.cpp
    LIBS fourveo_studio_window fourveo_shapes_core
    LABELS gl)
add_dependencies(test_studio_faults fourveo_shapes_plugin fourveo_formats_plugin)
set_tests_properties(studio_faults PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 180)
# Rigging as a rigger meets it: the Joint Tool's clicks, the joints in the outliner, the Skin
# menu (Bind Skin, Unbind Skin, Go to Bind Pose) and its refusals in the status bar.
fourveo_add_test(studio_rigging
    SOURCES test_studio_rigging.cpp studio_test_util.cpp
    LIBS fourveo_studio_window
    LABELS gl)
add_dependencies(test_studio_rigging fourveo_shapes_plugin fourveo_formats_plugin)
set_tests_properties(studio_rigging PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 180)
# IK as a rigger meets it: Skin > Create IK Handle by clicking the joints, the handle in the
# outliner with its icon, its goal dragged with the chain following, refusals in the status bar.
fourveo_add_test(studio_ik
    SOURCES test_studio_ik.cpp studio_test_util.cpp
    LIBS fourveo_studio_window
    LABELS gl)
add_dependencies(test_studio_ik fourveo_shapes_plugin fourveo_formats_plugin)
set_tests_properties(studio_ik PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 180)
