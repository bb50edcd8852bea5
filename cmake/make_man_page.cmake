# cmake -DPROGRAM=... -DNAME=... -DDESCRIPTION=... -DOUTPUT=page.1.gz -DHELP2MAN=... -DGZIP=...
#       -P make_man_page.cmake
# Runs help2man on PROGRAM and gzips the page (gzip -n: no time stamp, the same bytes each time).
get_filename_component(out_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
set(include_file "${out_dir}/${NAME}.h2m")

# Sections help2man adds to what --help prints. Lines starting with '.' or "'" are roff
# requests, and '\' starts an escape: quote them so the help text shows as written.
function(roff_literal text out)
    string(REPLACE "\\" "\\e" text "${text}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
    set(${out} "${text}" PARENT_SCOPE)
endfunction()

set(sections "")
if(NAME STREQUAL "fourveo-cli")
    execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help RESULT_VARIABLE failed)
    if(failed)
        message(FATAL_ERROR "${PROGRAM} --help failed: ${failed}")
    endif()
    # The command list: the indented lines after "Commands:" up to the first empty line.
    string(REGEX MATCH "Commands:\n([^\n]+\n)+" listing "${help}")
    string(REGEX MATCHALL "\n  [a-z0-9]+ " words "${listing}")
    string(APPEND sections "[COMMANDS]\n")
    foreach(word IN LISTS words)
        string(STRIP "${word}" command)
        execute_process(COMMAND "${PROGRAM}" ${command} --help
            OUTPUT_VARIABLE command_help RESULT_VARIABLE failed)
        if(failed)
            message(FATAL_ERROR "${PROGRAM} ${command} --help failed: ${failed}")
        endif()
        roff_literal("${command_help}" command_help)
        string(APPEND sections ".SS ${command}\n.nf\n${command_help}.fi\n")
    endforeach()
endif()
string(APPEND sections "[SEE ALSO]\n")
foreach(page fourveo fourveo-cli fourveo-viewer)
    if(NOT page STREQUAL NAME)
        string(APPEND sections ".BR ${page} (1),\n")
    endif()
endforeach()
string(APPEND sections "and the user guide in /usr/share/doc/fourveo/user-guide.md.\n")
file(WRITE "${include_file}" "${sections}")

set(page "${out_dir}/${NAME}.1")
execute_process(
    COMMAND "${HELP2MAN}" --no-info "--name=${DESCRIPTION}"
            "--include=${include_file}" "--output=${page}" "${PROGRAM}"
    RESULT_VARIABLE failed)
if(failed)
    message(FATAL_ERROR "help2man ${PROGRAM} failed: ${failed}")
endif()
execute_process(COMMAND "${GZIP}" -9 -n -f "${page}" RESULT_VARIABLE failed)
if(failed)
    message(FATAL_ERROR "gzip ${page} failed: ${failed}")
endif()
