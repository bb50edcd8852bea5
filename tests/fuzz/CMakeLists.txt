# libFuzzer targets, one per reader (docs/fuzzing.md). Built only with FOURVEO_FUZZ=ON, which
# needs Clang (the asan preset: ASan + UBSan as well). Each target is also a ctest (label fuzz)
# that runs a short campaign of a fixed number of runs and a fixed seed over a copy of its seed
# corpus corpus/<target>/, with the dictionary <target>.dict where there is one;
# tools/fuzz-long.sh runs the long campaigns.
set(FOURVEO_FUZZ_RUNS 20000 CACHE STRING "Executions of each fuzz target in its ctest")

set(FOURVEO_FUZZ_TARGETS)

# fourveo_add_fuzz_target(<name> SOURCES ... LIBS ...): the executable fuzz_<name> and its ctest.
function(fourveo_add_fuzz_target name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    set(target fuzz_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE ${ARG_LIBS})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    fourveo_warnings(${target})
    set(dict "${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict")
    if(NOT EXISTS "${dict}")
        set(dict "")
    endif()
    add_test(NAME ${target}
        COMMAND ${CMAKE_COMMAND}
            -DFUZZER=$<TARGET_FILE:${target}>
            -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            -DDICT=${dict}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name}
            -DRUNS=${FOURVEO_FUZZ_RUNS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.cmake)
    set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 600)
    set(FOURVEO_FUZZ_TARGETS ${FOURVEO_FUZZ_TARGETS} ${target} PARENT_SCOPE)
endfunction()

fourveo_add_fuzz_target(fourdo SOURCES fuzz_fourdo.cpp LIBS fourveo_mesh)
fourveo_add_fuzz_target(off4 SOURCES fuzz_off4.cpp LIBS fourveo_formats_core)
fourveo_add_fuzz_target(tesserxel SOURCES fuzz_tesserxel.cpp LIBS fourveo_formats_readers)
fourveo_add_fuzz_target(obj_import SOURCES fuzz_obj_import.cpp LIBS fourveo_formats_readers)
fourveo_add_fuzz_target(scene SOURCES fuzz_scene.cpp LIBS fourveo_document)
fourveo_add_fuzz_target(plugin_metadata SOURCES fuzz_plugin_metadata.cpp LIBS fourveo_sdk)
target_include_directories(fuzz_plugin_metadata PRIVATE ${PROJECT_SOURCE_DIR}/libs/sdk/src)
fourveo_add_fuzz_target(frame_set SOURCES fuzz_frame_set.cpp LIBS fourveo_viz)
fourveo_add_fuzz_target(cli_transform SOURCES fuzz_cli_transform.cpp LIBS fourveo_cli_options fourveo_mesh)

# `cmake --build --preset asan --target fuzz_targets` builds every target (tools/fuzz-long.sh).
add_custom_target(fuzz_targets DEPENDS ${FOURVEO_FUZZ_TARGETS})
