# The embedded Python of the studio's Script Editor (docs/architecture.md, "Scripting"): links
# libpython and is loaded with dlopen by fourveo::script::loadScriptRunner when the first script
# runs, so the studio starts without Python. Its one export is fourveo_script_host_runner.
find_package(Python3 3.9 REQUIRED COMPONENTS Development.Embed)
add_library(fourveo_script_host SHARED src/python_runner.cpp)
target_link_libraries(fourveo_script_host PRIVATE fourveo_script Python3::Python)
set_target_properties(fourveo_script_host PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_features(fourveo_script_host PRIVATE cxx_std_20)
fourveo_warnings(fourveo_script_host)
install(TARGETS fourveo_script_host LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
