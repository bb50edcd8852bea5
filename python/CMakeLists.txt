# The Python package `fourveo` (docs/python.md): pure Python over libfourveo_script through
# ctypes, so one build loads in any CPython 3 (the system's, Blender's own). The build tree gets
# a copy in <build>/python (PYTHONPATH=<build>/python); the install puts it where Debian's
# python3 looks without anything set. _paths.py says where the library is, in each.
set(FOURVEO_PYTHON_SOURCES fourveo/__init__.py fourveo/_library.py fourveo/blender.py
    fourveo/geometry.py fourveo/scene.py)
# Where Debian's python3 looks without anything set: /usr/lib/python3/dist-packages for the
# system's packages (the .deb), <prefix>/lib/python3.<minor>/dist-packages elsewhere (the
# default /usr/local). The prefix is the one of the install, not of the configure (CPack
# installs under /usr), so the folder is chosen then (install(CODE) below); both are three
# folders below the prefix, so _paths.py's way to the library is the same.
find_package(Python3 3.9 COMPONENTS Development.Embed) # the version libs/script_host embeds
if(Python3_FOUND)
    set(python_minor "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
else()
    set(python_minor "3")
endif()
set(FOURVEO_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where to install the Python package, below the prefix (empty: lib/python3/dist-packages under /usr, lib/python3.<minor>/dist-packages elsewhere)")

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
file(RELATIVE_PATH FOURVEO_SCRIPT_LIBRARY "/prefix/lib/python3/dist-packages/fourveo"
    "/prefix/${CMAKE_INSTALL_LIBDIR}/${FOURVEO_SCRIPT_LIBRARY_NAME}")
configure_file(fourveo/_paths.py.in "${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py" @ONLY)
add_custom_target(fourveo_python ALL DEPENDS ${outputs} fourveo_script)

set(install_files "")
foreach(source IN LISTS FOURVEO_PYTHON_SOURCES)
    list(APPEND install_files "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
endforeach()
list(APPEND install_files "${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py")
install(CODE "
    set(folder \"${FOURVEO_PYTHON_INSTALL_DIR}\")
    if(NOT folder)
        if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
            set(folder lib/python3/dist-packages)
        else()
            set(folder lib/python${python_minor}/dist-packages)
        endif()
    endif()
    file(INSTALL ${install_files} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${folder}/fourveo\")
    " COMPONENT runtime)
