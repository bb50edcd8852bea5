# The studio's panels, driven as a user would (QtTest, offscreen). One test per file
# test_ui_<panel>.cpp; the shapes core supplies real meshes through ui_test_util.h.
file(GLOB FOURVEO_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_ui_*.cpp)
foreach(source ${FOURVEO_UI_TESTS})
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${stem})
    fourveo_add_test(${name} SOURCES ${source} LIBS fourveo_ui fourveo_shapes_core LABELS ui)
endforeach()
# The Plug-in Manager test lists the SDK's fixture plugins (tests/sdk/fixtures).
if(TARGET test_ui_plugin_manager)
    target_compile_definitions(test_ui_plugin_manager PRIVATE
        FIXTURE_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/sdk/fixture-plugins")
    add_dependencies(test_ui_plugin_manager fourveo_sdk_fixtures)
endif()
