# ctest script (cmake -P): `fourveo-cli export` of SCENE writes the same bytes with --jobs 1 and
# --jobs 2, as an OBJ sequence and as one .usda, and exits 0. Under the tsan preset fourveo-cli is
# built with ThreadSanitizer, so this is also the race check of the export's threads: the QtTest
# suites that start the CLI through QProcess cannot run there (Clang 14's TSan fails a CHECK when Qt
# forks a threaded process with clone).
#
#   cmake -DCLI=fourveo-cli -DSCENE=scene.fourveo -DWORK=dir -P export_jobs_agree.cmake
foreach(variable CLI SCENE WORK)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "export_jobs_agree.cmake needs -D${variable}=...")
    endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(export_with jobs output)
    execute_process(
        COMMAND "${CLI}" export "${SCENE}" -o "${output}" --frames 30-41 --mode both --jobs ${jobs}
        RESULT_VARIABLE result
        OUTPUT_VARIABLE out
        ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "export --jobs ${jobs} -o ${output} exited with ${result}:\n${out}${err}")
    endif()
endfunction()

# The OBJ sequence: the same files, each the same bytes.
export_with(1 "${WORK}/one/frame.####.obj")
export_with(2 "${WORK}/two/frame.####.obj")
file(GLOB one RELATIVE "${WORK}/one" "${WORK}/one/*")
file(GLOB two RELATIVE "${WORK}/two" "${WORK}/two/*")
list(LENGTH one count)
if(count LESS 12)
    message(FATAL_ERROR "export --jobs 1 wrote ${count} files for 12 frames: ${one}")
endif()
if(NOT one STREQUAL two)
    message(FATAL_ERROR "--jobs 1 wrote [${one}], --jobs 2 wrote [${two}]")
endif()
foreach(name IN LISTS one)
    file(SHA256 "${WORK}/one/${name}" a)
    file(SHA256 "${WORK}/two/${name}" b)
    if(NOT a STREQUAL b)
        message(FATAL_ERROR "${name} differs between --jobs 1 and --jobs 2")
    endif()
endforeach()

# One .usda: the threads share each frame's slicing.
export_with(1 "${WORK}/one.usda")
export_with(2 "${WORK}/two.usda")
file(SHA256 "${WORK}/one.usda" a)
file(SHA256 "${WORK}/two.usda" b)
if(NOT a STREQUAL b)
    message(FATAL_ERROR "the .usda differs between --jobs 1 and --jobs 2")
endif()
message(STATUS "${count} OBJ files and the .usda are the same for --jobs 1 and 2")
