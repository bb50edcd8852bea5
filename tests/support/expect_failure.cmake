# include() from a `cmake -P` test script:
#     expect_failure(<what it shows> COMMAND <program> <args>... MATCHES <regex>...)
# Runs the command, prints what it wrote, and fails the test unless it exits non-zero and its
# standard error matches every regex. For the tests that feed a check a broken input on purpose
# (tests/packaging, tests/architecture) to show that the check catches it.
function(expect_failure what)
    cmake_parse_arguments(ARG "" "" "COMMAND;MATCHES" ${ARGN})
    execute_process(COMMAND ${ARG_COMMAND}
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("${out}${err}")
    if(result EQUAL 0)
        message(FATAL_ERROR "the check passed although ${what}")
    endif()
    foreach(pattern IN LISTS ARG_MATCHES)
        if(NOT err MATCHES "${pattern}")
            message(FATAL_ERROR "${what}, but the check did not say so (no match for '${pattern}')")
        endif()
    endforeach()
endfunction()
