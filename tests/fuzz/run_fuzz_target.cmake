# One fuzz target's ctest: copies the seed corpus into WORK (so the run never writes the source
# tree), runs FUZZER for RUNS executions with seed 1, and fails on any crash, leak, sanitizer
# report, timeout (60 s for one input: generous, so that a loaded machine does not fail it) or
# broken invariant; the failing input is left in WORK/crashes.
foreach(var FUZZER CORPUS WORK RUNS)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "run_fuzz_target.cmake: ${var} is not set")
    endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/crashes")
file(GLOB seeds "${CORPUS}/*")
if(NOT seeds)
    message(FATAL_ERROR "no seed files in ${CORPUS}")
endif()
file(COPY ${seeds} DESTINATION "${WORK}/corpus")
set(dict_option)
if(DICT)
    set(dict_option "-dict=${DICT}")
endif()
execute_process(
    COMMAND "${FUZZER}" -runs=${RUNS} -seed=1 -timeout=60 -rss_limit_mb=2048 -max_len=8192
            -print_final_stats=1 ${dict_option} "-artifact_prefix=${WORK}/crashes/"
            "${WORK}/corpus"
    RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    file(GLOB found "${WORK}/crashes/*")
    message(FATAL_ERROR "${FUZZER} failed (${result}); the input: ${found}")
endif()
