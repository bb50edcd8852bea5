# sdk_install_and_build_examples: what a plugin developer does with an installed Fourveo.
#
#   1. cmake --install the (fully built) build tree into a fresh prefix outside it;
#   2. copy examples/plugin-shape and examples/plugin-exporter into empty folders and configure and
#      build each against the prefix alone (find_package(Fourveo) through CMAKE_PREFIX_PATH);
#   3. run the INSTALLED fourveo-cli with FOURVEO_PLUGIN_PATH naming the examples' plugin folders:
#      plugins (all loaded, the built-in ones from the prefix), shapes (the example shape and its
#      parameters), generate (the cubic pyramid, checked with info: counts, validity, 4-volume
#      size³·height/4) and slice -o .ply (the example exporter; the PLY header counts and every
#      vertex checked against the analytic cross-section).
#
# Run by CTest as
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DGENERATOR=... -DMAKE_PROGRAM=... -DCXX_COMPILER=...
#         [-DCOMPILER_LAUNCHER=...] [-DBUILD_TYPE=...] -P install_and_build_examples.cmake
# The work folder is removed when everything passes and kept (its path printed) when not.
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR SOURCE_DIR GENERATOR CXX_COMPILER)
    if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
        message(FATAL_ERROR "install_and_build_examples.cmake: -D${var}=... is required")
    endif()
endforeach()

# Outside the build tree: a program installed inside it would also search the build tree's
# plugin folder (plugin_registry.cpp) and the test would not see what an installed one sees.
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
    set(temp_root "$ENV{TMPDIR}")
else()
    set(temp_root "/tmp")
endif()
string(RANDOM LENGTH 10 ALPHABET "abcdefghijklmnopqrstuvwxyz0123456789" suffix)
set(work "${temp_root}/fourveo-sdk-test-${suffix}")
set(prefix "${work}/prefix")
file(MAKE_DIRECTORY "${work}")
message(STATUS "work folder: ${work}")

function(check condition_text)
    # check(<message> CONDITION <if-arguments>...)
    cmake_parse_arguments(ARG "" "" "CONDITION" ${ARGN})
    if(${ARG_CONDITION})
        return()
    endif()
    message(FATAL_ERROR "FAILED: ${condition_text}\n(work folder kept: ${work})")
endfunction()

# run(<what> OUTPUT <var> COMMAND <command>...): runs it, fails with everything it printed when
# it exits with an error, else stores stdout + stderr in <var>.
function(run what)
    cmake_parse_arguments(ARG "" "OUTPUT" "COMMAND" ${ARGN})
    execute_process(COMMAND ${ARG_COMMAND}
        RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        list(JOIN ARG_COMMAND " " shown)
        message(FATAL_ERROR "FAILED: ${what} (exit ${code})\n  command: ${shown}\n"
            "--- stdout ---\n${out}--- stderr ---\n${err}(work folder kept: ${work})")
    endif()
    if(ARG_OUTPUT)
        set(${ARG_OUTPUT} "${out}${err}" PARENT_SCOPE)
    endif()
endfunction()

# 1. Install.
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "FAILED: cmake --install ${BUILD_DIR} (exit ${code}). The test installs "
        "the whole build tree: build everything first (cmake --build ${BUILD_DIR}).\n${err}")
endif()
foreach(file
        lib/cmake/Fourveo/FourveoConfig.cmake
        lib/cmake/Fourveo/FourveoConfigVersion.cmake
        lib/cmake/Fourveo/FourveoSdkTargets.cmake
        lib/cmake/Fourveo/FourveoPlugin.cmake
        include/fourveo/sdk/plugin.h
        include/fourveo/sdk/interfaces.h
        include/fourveo/mesh/tetmesh4.h
        include/fourveo/math/types.h
        include/fourveo/parameters/parameters.h
        bin/fourveo-cli)
    check("the install has no ${file}" CONDITION EXISTS "${prefix}/${file}")
endforeach()
# A plugin needs only the SDK: the document and the animation curves are the programs' business.
foreach(folder include/fourveo/document include/fourveo/anim include/fourveo/session)
    check("the SDK install has ${folder}, which a plugin must not need"
        CONDITION NOT EXISTS "${prefix}/${folder}")
endforeach()
file(GLOB installed_plugins "${prefix}/lib/fourveo/plugins/*.so")
check("no plugins in ${prefix}/lib/fourveo/plugins" CONDITION installed_plugins)

# The installed program loads its libraries from the prefix (RPATH $ORIGIN/../lib), not from
# the build tree it was linked in.
find_program(LDD ldd)
if(LDD)
    run("ldd fourveo-cli" OUTPUT ldd_out COMMAND "${LDD}" "${prefix}/bin/fourveo-cli")
    string(REGEX MATCHALL "libfourveo_[a-z_]+\\.so[.0-9]* => [^ ]+" resolved "${ldd_out}")
    check("ldd finds no libfourveo_* for fourveo-cli:\n${ldd_out}" CONDITION resolved)
    foreach(line IN LISTS resolved)
        string(REGEX REPLACE ".* => " "" path "${line}")
        file(REAL_PATH "${path}" path)
        file(REAL_PATH "${prefix}/lib" libdir)
        check("installed fourveo-cli loads ${path}, not a library of ${prefix}"
            CONDITION path MATCHES "^${libdir}/")
    endforeach()
endif()

# 2. The examples, copied where nothing of the source tree is near, built against the prefix.
set(configure_options -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    # The examples are ours: they must build without a warning against the installed headers.
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror")
if(MAKE_PROGRAM)
    list(APPEND configure_options "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(BUILD_TYPE)
    list(APPEND configure_options "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}")
endif()
if(COMPILER_LAUNCHER)
    list(APPEND configure_options "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
    # Paths below the random work folder hash the same from one run to the next.
    set(ENV{CCACHE_BASEDIR} "${work}")
    set(ENV{CCACHE_NOHASHDIR} "1")
endif()

set(plugin_path "")
foreach(example plugin-shape plugin-exporter)
    file(COPY "${SOURCE_DIR}/examples/${example}" DESTINATION "${work}/src")
    set(src "${work}/src/${example}")
    set(bin "${work}/build-${example}")
    run("configure examples/${example} against ${prefix}"
        COMMAND "${CMAKE_COMMAND}" -S "${src}" -B "${bin}" ${configure_options})
    run("build examples/${example}" COMMAND "${CMAKE_COMMAND}" --build "${bin}")

    file(STRINGS "${bin}/CMakeCache.txt" fourveo_dir REGEX "^Fourveo_DIR:")
    check("examples/${example} found Fourveo at '${fourveo_dir}', not in ${prefix}"
        CONDITION fourveo_dir STREQUAL "Fourveo_DIR:PATH=${prefix}/lib/cmake/Fourveo")
    # Nothing of Fourveo's source or build tree may leak into the example's build.
    file(GLOB_RECURSE build_files "${bin}/*.ninja" "${bin}/*.make" "${bin}/*Makefile"
        "${bin}/*.rsp")
    check("no build files (build.ninja, Makefile) in ${bin}" CONDITION build_files)
    foreach(build_file IN LISTS build_files)
        file(READ "${build_file}" text)
        foreach(tree "${SOURCE_DIR}" "${BUILD_DIR}")
            string(FIND "${text}" "${tree}/" at)
            check("${build_file} refers to ${tree}" CONDITION at EQUAL -1)
        endforeach()
    endforeach()
    file(GLOB plugin "${bin}/plugins/*.so")
    check("examples/${example} built no plugin in ${bin}/plugins" CONDITION plugin)
    if(example STREQUAL "plugin-shape")
        # fourveo_add_plugin(... TRANSLATIONS) works outside Fourveo's tree: lrelease ran, and its
        # .qm went into the module's resources.
        file(GLOB_RECURSE catalogue "${bin}/example_shape_de.qm")
        check("examples/plugin-shape compiled no German catalogue in ${bin}" CONDITION catalogue)
    endif()
    if(LDD)
        run("ldd ${plugin}" OUTPUT ldd_out COMMAND "${LDD}" ${plugin})
        check("examples/${example} links more than the SDK:\n${ldd_out}"
            CONDITION NOT ldd_out MATCHES "libfourveo_(document|anim|session|viz)|libQt6Gui")
    endif()
    list(APPEND plugin_path "${bin}/plugins")
endforeach()
list(JOIN plugin_path ":" plugin_path)

# 3. The installed fourveo-cli with the examples' plugins.
set(cli "${CMAKE_COMMAND}" -E env "FOURVEO_PLUGIN_PATH=${plugin_path}" LC_ALL=C
    "${prefix}/bin/fourveo-cli")

run("fourveo-cli plugins" OUTPUT out COMMAND ${cli} plugins)
check("a plugin is not loaded:\n${out}" CONDITION NOT out MATCHES "NOT LOADED")
check("fourveo-cli plugins does not list the example shape plugin as loaded:\n${out}"
    CONDITION out MATCHES "example\\.plugin-shape 1\\.0\\.0  loaded  ${work}/build-plugin-shape/")
check("fourveo-cli plugins does not list the example exporter plugin as loaded:\n${out}"
    CONDITION out MATCHES "example\\.plugin-exporter 1\\.0\\.0  loaded  ${work}/build-plugin-exp")
check("the installed fourveo-cli does not load its shapes plugin from ${prefix}:\n${out}"
    CONDITION out MATCHES "shapes [0-9.]+  loaded  ${prefix}/lib/fourveo/plugins/")
check("the installed fourveo-cli does not load its formats plugin from ${prefix}:\n${out}"
    CONDITION out MATCHES "formats [0-9.]+  loaded  ${prefix}/lib/fourveo/plugins/")
check("fourveo-cli plugins does not list the example PLY exporter:\n${out}"
    CONDITION out MATCHES "ASCII PLY \\(example plugin\\) \\(\\.ply\\)")

run("fourveo-cli shapes" OUTPUT out COMMAND ${cli} shapes)
foreach(line
        "example.cubic-pyramid  Cubic pyramid: a cube in w = 0 coned to an apex at w = height (example plugin)"
        "    size=  Size (number, default 1, 0.001..1000)"
        "    height=  Height (number, default 1, 0.001..1000)")
    string(FIND "${out}" "${line}\n" at)
    check("fourveo-cli shapes does not print the line\n'${line}'\n--- it printed ---\n${out}"
        CONDITION NOT at EQUAL -1)
endforeach()

# size 2, height 3: 9 vertices (8 corners, the apex), 18 tetrahedra (6 for the cube, 2 for each
# of the 6 pyramids), 7 cells, 20 feature edges, 4-volume 2³·3/4 = 6.
set(mesh "${work}/cubic-pyramid.4do")
run("fourveo-cli generate" OUTPUT out
    COMMAND ${cli} generate example.cubic-pyramid size=2 height=3 -o "${mesh}")
check("generate did not report 9 vertices and 18 tetrahedra:\n${out}"
    CONDITION out MATCHES "wrote .*: 9 vertices, 18 tetrahedra")
run("fourveo-cli info" OUTPUT info COMMAND ${cli} info "${mesh}" --json)
foreach(pair vertices=9 tetrahedra=18 cells=7 polylines=20 closed=ON oriented=ON outward=ON
        valid=ON degenerateTetrahedra=0)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 key)
    list(GET pair 1 expected)
    string(JSON value ERROR_VARIABLE json_error GET "${info}" ${key})
    check("info --json has no ${key} (${json_error}):\n${info}" CONDITION NOT json_error)
    check("info --json: ${key} is ${value}, expected ${expected}:\n${info}"
        CONDITION value STREQUAL expected)
endforeach()
string(JSON volume GET "${info}" volume4)
check("info --json: 4-volume ${volume}, expected size³·height/4 = 6"
    CONDITION volume GREATER 5.999999999 AND volume LESS 6.000000001)

# The cross-section at w = 3/2, half way up, is the cube [-1/2, 1/2]³: 8 vertices, and each of
# the six pyramid cells cut in a square of two triangles.
set(ply_file "${work}/cubic-pyramid.ply")
run("fourveo-cli slice -o .ply" OUTPUT out COMMAND ${cli} slice "${mesh}" --w 1.5 -o "${ply_file}")
check("slice did not report 8 vertices and 12 triangles:\n${out}"
    CONDITION out MATCHES "wrote .*: 8 vertices, 12 triangles")
check("the exporter left its temporary file ${ply_file}.tmp" CONDITION NOT EXISTS "${ply_file}.tmp")
file(STRINGS "${ply_file}" lines)
list(FIND lines "end_header" header_end)
check("${ply_file} has no end_header line" CONDITION NOT header_end EQUAL -1)
list(SUBLIST lines 0 ${header_end} header)
list(GET header 0 magic)
check("${ply_file} does not start with 'ply'" CONDITION magic STREQUAL "ply")
check("${ply_file} is not ASCII PLY 1.0" CONDITION "format ascii 1.0" IN_LIST header)
check("${ply_file} does not declare 8 vertices" CONDITION "element vertex 8" IN_LIST header)
check("${ply_file} does not declare 12 faces" CONDITION "element face 12" IN_LIST header)
check("${ply_file} has no comment from fourveo-cli" CONDITION header MATCHES "comment Fourveo ")
math(EXPR body_start "${header_end} + 1")
list(SUBLIST lines ${body_start} -1 body)
list(LENGTH body body_lines)
check("${ply_file} has ${body_lines} lines after the header, expected 8 vertices + 12 faces"
    CONDITION body_lines EQUAL 20)
list(SUBLIST body 0 8 vertices)
list(SUBLIST body 8 12 faces)
foreach(vertex IN LISTS vertices)
    check("${ply_file}: vertex '${vertex}' is not a corner of the cube [-1/2, 1/2]³"
        CONDITION vertex MATCHES "^-?0\\.5 -?0\\.5 -?0\\.5$")
endforeach()
list(REMOVE_DUPLICATES vertices)
list(LENGTH vertices distinct)
check("${ply_file}: ${distinct} distinct vertices, expected the cube's 8" CONDITION distinct EQUAL 8)
foreach(face IN LISTS faces)
    check("${ply_file}: face '${face}' is not a triangle of vertices 0..7"
        CONDITION face MATCHES "^3 [0-7] [0-7] [0-7]$")
endforeach()

file(REMOVE_RECURSE "${work}")
message(STATUS "installed, built both examples against the prefix, loaded them: all checks passed")
