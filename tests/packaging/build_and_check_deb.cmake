# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DVERSION=... -DCPACK=... -DLINTIAN=... -P this
# Makes the .deb packages of the build tree with CPack and checks them as a user's apt would
# meet them: the files each holds, the Depends that dpkg-shlibdeps computed, the unpacked
# programs running from their own tree, and lintian without errors.
function(check what)
    cmake_parse_arguments(ARG "" "" "CONDITION" ${ARGN})
    if(NOT (${ARG_CONDITION}))
        message(FATAL_ERROR "FAIL: ${what}")
    endif()
    message(STATUS "ok: ${what}")
endfunction()

function(run out)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
                    ERROR_VARIABLE errors)
    if(NOT result EQUAL 0)
        list(JOIN ARGN " " command)
        message(FATAL_ERROR "FAIL: ${command} exited with ${result}:\n${output}${errors}")
    endif()
    set(${out} "${output}" PARENT_SCOPE)
endfunction()

set(packages "${BUILD_DIR}/packages")
file(REMOVE_RECURSE "${packages}")
run(out "${CPACK}" --config "${BUILD_DIR}/CPackConfig.cmake" -G DEB -B "${packages}")
set(runtime "${packages}/fourveo_${VERSION}_amd64.deb")
set(dev "${packages}/fourveo-dev_${VERSION}_amd64.deb")
check("CPack made fourveo_${VERSION}_amd64.deb" CONDITION EXISTS "${runtime}")
check("CPack made fourveo-dev_${VERSION}_amd64.deb" CONDITION EXISTS "${dev}")

# What each package holds.
run(runtime_files dpkg-deb --contents "${runtime}")
run(dev_files dpkg-deb --contents "${dev}")
foreach(path
        usr/bin/fourveo usr/bin/fourveo-cli usr/bin/fourveo-viewer
        usr/lib/libfourveo_sdk.so.0 usr/lib/libfourveo_viewport.so.0
        usr/lib/fourveo/plugins/fourveo_shapes_plugin.so
        usr/lib/fourveo/plugins/fourveo_formats_plugin.so
        usr/share/applications/fourveo.desktop
        usr/share/icons/hicolor/scalable/apps/fourveo.svg
        usr/share/mime/packages/fourveo.xml
        usr/share/man/man1/fourveo.1.gz usr/share/man/man1/fourveo-cli.1.gz
        usr/share/man/man1/fourveo-viewer.1.gz
        usr/share/fourveo/scenes/passing-through.fourveo
        usr/share/fourveo/scenes/shape-gallery.fourveo
        usr/share/fourveo/scenes/hyper-tentacle.fourveo
        usr/share/fourveo/demo/hypercube-demo.sh
        usr/share/fourveo/blender/fourveo_import.py
        usr/share/doc/fourveo/copyright usr/share/doc/fourveo/changelog.gz
        usr/share/doc/fourveo/user-guide.md)
    string(REPLACE "." "\\." pattern "${path}")
    check("fourveo holds /${path}" CONDITION runtime_files MATCHES " \\./${pattern}( |\n)")
endforeach()
foreach(path
        usr/include/fourveo/sdk/plugin.h usr/include/fourveo/math/vector4.h
        usr/lib/libfourveo_sdk.so usr/lib/cmake/Fourveo/FourveoConfig.cmake
        usr/lib/cmake/Fourveo/FourveoPlugin.cmake usr/lib/cmake/Fourveo/FourveoSdkTargets.cmake
        usr/share/doc/fourveo-dev/copyright)
    string(REPLACE "." "\\." pattern "${path}")
    check("fourveo-dev holds /${path}" CONDITION dev_files MATCHES " \\./${pattern}( |\n)")
endforeach()
check("fourveo has no headers or CMake files (they are fourveo-dev's)"
    CONDITION NOT runtime_files MATCHES "usr/include|usr/lib/cmake")
check("neither package has test programs, test plugins or benchmarks"
    CONDITION NOT "${runtime_files}${dev_files}" MATCHES "test_|fixture|fourveo-bench")

# Depends: computed by dpkg-shlibdeps from the binaries, so they name the Qt, Qt3D and C++
# runtime libraries the programs link; by hand only python3, for the Python package.
run(depends dpkg-deb --field "${runtime}" Depends)
string(STRIP "${depends}" depends)
message(STATUS "fourveo Depends: ${depends}")
foreach(library libc6 libstdc\\+\\+6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6svg6
                libqt63dcore6 libqt63drender6)
    check("fourveo depends on ${library} (versioned, from shlibdeps)"
        CONDITION depends MATCHES "(^|, )${library} \\(>= [^)]+\\)")
endforeach()
check("fourveo depends on python3 (its Python package)"
    CONDITION depends MATCHES "(^|, )python3($|,)")
check("fourveo does not depend on itself" CONDITION NOT depends MATCHES "fourveo")
# Qt's own texts (Cancel, Yes, "Entf") in the studio's language: recommended, as Debian's
# Qt programs do, since the studio runs without them.
run(recommends dpkg-deb --field "${runtime}" Recommends)
string(STRIP "${recommends}" recommends)
check("fourveo recommends qt6-translations-l10n ('${recommends}')"
    CONDITION recommends MATCHES "(^|, )qt6-translations-l10n($|,)")
run(dev_depends dpkg-deb --field "${dev}" Depends)
message(STATUS "fourveo-dev Depends: ${dev_depends}")
check("fourveo-dev depends on exactly this fourveo"
    CONDITION dev_depends MATCHES "fourveo \\(= ${VERSION}\\)")

# The unpacked programs run from their own tree and find their own plugins. Unpacked outside
# the build folder: programs inside it also look in the build's plugin folder.
if(DEFINED ENV{TMPDIR})
    set(tmp "$ENV{TMPDIR}")
else()
    set(tmp /tmp)
endif()
string(RANDOM LENGTH 8 suffix)
set(root "${tmp}/fourveo-deb-test-${suffix}")
run(out dpkg-deb --extract "${runtime}" "${root}")
foreach(program fourveo-cli fourveo fourveo-viewer)
    run(version "${root}/usr/bin/${program}" --version)
    string(STRIP "${version}" version)
    check("${program} --version prints the version and the commit ('${version}')"
        CONDITION version MATCHES "^${program} ${VERSION} \\(commit ([0-9a-f]+(-modified)?|unknown)\\)$")
endforeach()
run(out "${root}/usr/bin/fourveo-cli" plugins)
check("the unpacked fourveo-cli loads the unpacked plugins"
    CONDITION out MATCHES "loaded  ${root}/usr/lib/fourveo/plugins/fourveo_shapes_plugin.so")
run(out "${root}/usr/bin/fourveo-cli" generate hypercube -o "${root}/a.4do")
run(out "${root}/usr/bin/fourveo-cli" slice "${root}/a.4do" -o "${root}/a.obj")
file(STRINGS "${root}/a.obj" vertices REGEX "^v ")
check("the unpacked fourveo-cli slices a generated hypercube into an OBJ with vertices"
    CONDITION vertices)
# The Python package: where Debian's python3 finds it, and finding the library it was
# installed with from its own folder (the unpacked tree's here, /usr's once installed).
set(site "${root}/usr/lib/python3/dist-packages")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" --unset=FOURVEO_LIBRARY
        python3 -c
        "import fourveo, fourveo._paths as p; s = fourveo.new_scene(); b = s.create_shape('hypercube'); print(s.geometry(1, 'slice').triangle_count, p.LIBRARY)"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("the unpacked Python package loads its own library and slices a hypercube ('${out}${err}')"
    CONDITION result EQUAL 0 AND out MATCHES "^[1-9][0-9]* ${root}/usr/lib/")
file(REMOVE_RECURSE "${root}")

# lintian: no errors. Its warnings are printed for the record.
check("lintian is installed (deps/debian-packages.txt lists it)" CONDITION LINTIAN)
execute_process(COMMAND "${LINTIAN}" --tag-display-limit 0 "${runtime}" "${dev}"
    RESULT_VARIABLE result OUTPUT_VARIABLE report ERROR_VARIABLE lintian_errors)
message("lintian:\n${report}${lintian_errors}")
# lintian exits 1 on errors (its default --fail-on) and 2 when it could not check.
check("lintian reports no errors (exit ${result})"
    CONDITION result EQUAL 0 AND NOT report MATCHES "(^|\n)E: ")
