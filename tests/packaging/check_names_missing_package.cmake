# cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DLEFT_OUT=<package> -P this
# Runs tools/check-debian-packages.py on deps/debian-packages.txt without LEFT_OUT and expects
# it to fail, naming LEFT_OUT and the line to add.
file(STRINGS "${SOURCE_DIR}/deps/debian-packages.txt" lines)
set(list_file "${BUILD_DIR}/tests/packaging/debian-packages-without-${LEFT_OUT}.txt")
set(text "")
set(found FALSE)
foreach(line IN LISTS lines)
    if(line MATCHES "^${LEFT_OUT}([ #]|$)")
        set(found TRUE)
    else()
        string(APPEND text "${line}\n")
    endif()
endforeach()
if(NOT found)
    message(FATAL_ERROR "${LEFT_OUT} is not in deps/debian-packages.txt: nothing to leave out")
endif()
file(WRITE "${list_file}" "${text}")
include("${SOURCE_DIR}/tests/support/expect_failure.cmake")
expect_failure("${LEFT_OUT} is left out of the list"
    COMMAND "${SOURCE_DIR}/tools/check-debian-packages.py"
            --build "${BUILD_DIR}" --source "${SOURCE_DIR}" --packages "${list_file}"
    MATCHES "belongs to the package ${LEFT_OUT}, which [^\n]* add the line '${LEFT_OUT}'")
