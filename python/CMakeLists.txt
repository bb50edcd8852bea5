# The Python package `fourveo` (docs/python.md): pure Python over libfourveo_script through
# ctypes, so one build loads in any CPython 3 (the system's, Blender's own). The build tree gets
# a copy in <build>/python (PYTHONPATH=<build>/python); the install puts it where Debian's
# python3 looks without anything set. _paths.py says where the library is, in each.
set(FOURVEO_PYTHON_SOURCES fourveo/__init__.py fourveo/_library.py fourveo/blender.py)
set(FOURVEO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package is installed, below the prefix (Debian's python3 reads lib/python3/dist-packages under /usr)")

set(build_package "${CMAKE_BINARY_DIR}/python/fourveo")
set(outputs "")
foreach(source IN LISTS FOURVEO_PYTHON_SOURCES)
    get_filename_component(name "${source}" NAME)
    add_custom_command(OUTPUT "${build_package}/${name}"
        COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/${source}"
            "${build_package}/${name}"
        DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${source}"
        COMMENT "Copying the Python package's ${name}")
    list(APPEND outputs "${build_package}/${name}")
endforeach()
# The library by its SONAME, which the build tree and the install both have.
set(FOURVEO_SCRIPT_LIBRARY_NAME
    "${CMAKE_SHARED_LIBRARY_PREFIX}fourveo_script${CMAKE_SHARED_LIBRARY_SUFFIX}.${PROJECT_VERSION_MAJOR}")
set(FOURVEO_SCRIPT_LIBRARY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${FOURVEO_SCRIPT_LIBRARY_NAME}")
configure_file(fourveo/_paths.py.in "${build_package}/_paths.py" @ONLY)
file(RELATIVE_PATH FOURVEO_SCRIPT_LIBRARY "/prefix/${FOURVEO_PYTHON_INSTALL_DIR}/fourveo"
    "/prefix/${CMAKE_INSTALL_LIBDIR}/${FOURVEO_SCRIPT_LIBRARY_NAME}")
configure_file(fourveo/_paths.py.in "${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py" @ONLY)
add_custom_target(fourveo_python ALL DEPENDS ${outputs} fourveo_script)

install(FILES ${FOURVEO_PYTHON_SOURCES} "${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py"
    DESTINATION "${FOURVEO_PYTHON_INSTALL_DIR}/fourveo" COMPONENT runtime)
