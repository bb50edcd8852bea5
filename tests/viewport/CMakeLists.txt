# libs/viewport under a real GL context: run under xvfb-run (./studio.sh test does), with the OpenGL
# renderer (the RHI one crashes on Xvfb with Qt 6.4, docs/architecture.md). Label gl.
fourveo_add_test(viewport_render
    SOURCES test_viewport_render.cpp
    LIBS fourveo_viewport fourveo_shapes_core Qt6::Widgets
    LABELS gl)
target_include_directories(test_viewport_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
set_tests_properties(viewport_render PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 120)

# The move tool's axis orientation and the rings seen edge-on, through the render window (gl).
fourveo_add_test(viewport_handles
    SOURCES test_viewport_handles.cpp
    LIBS fourveo_viewport fourveo_shapes_core Qt6::Widgets
    LABELS gl)
target_include_directories(test_viewport_handles PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
set_tests_properties(viewport_handles PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 120)

# Joints drawn as bones, picked and moved by the handles; the Joint Tool's placing mode (gl).
fourveo_add_test(viewport_joints
    SOURCES test_viewport_joints.cpp
    LIBS fourveo_viewport fourveo_shapes_core Qt6::Widgets
    LABELS gl)
target_include_directories(test_viewport_joints PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
set_tests_properties(viewport_joints PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 120)

# IK handles drawn (goal, root line, pole), picked, and the goal dragged with the chain following.
fourveo_add_test(viewport_ik
    SOURCES test_viewport_ik.cpp
    LIBS fourveo_viewport fourveo_shapes_core Qt6::Widgets
    LABELS gl)
target_include_directories(test_viewport_ik PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
set_tests_properties(viewport_ik PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 120)

# Vertex selection: clicks and rectangles on cross-sections, markers, the mode's keys (gl).
fourveo_add_test(viewport_vertex_select
    SOURCES test_viewport_vertex_select.cpp
    LIBS fourveo_viewport fourveo_shapes_core Qt6::Widgets
    LABELS gl)
target_include_directories(test_viewport_vertex_select PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
set_tests_properties(viewport_vertex_select PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl;FOURVEO_PLUGIN_PATH=;LC_ALL=C"
    TIMEOUT 120)
