# The scripting C ABI (docs/architecture.md, "Scripting"): plain C functions over the document,
# the session's plugin-backed shapes and the viz geometry, for the Python package in python/
# (ctypes) and any language with a C FFI. Only the fv_ functions are exported.
file(GLOB FOURVEO_SCRIPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fourveo_add_library(script
    SOURCES ${FOURVEO_SCRIPT_SOURCES}
    PUBLIC_LIBS fourveo_session fourveo_viz Qt6::Core Qt6::Gui)
set_target_properties(fourveo_script PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(fourveo_script PRIVATE FOURVEO_VERSION_TEXT="${PROJECT_VERSION}")
