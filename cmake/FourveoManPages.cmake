# Man pages for the three programs, made at build time by help2man from their own --help and
# --version (the text is written once, in the programs). fourveo-cli's page also has a section
# per command, from `fourveo-cli COMMAND --help`. Installed (gzipped) to share/man/man1.
find_program(FOURVEO_HELP2MAN help2man REQUIRED)
find_program(FOURVEO_GZIP gzip REQUIRED)

set(FOURVEO_MAN_DIR "${CMAKE_BINARY_DIR}/man")

# fourveo_man_page(<target> "<one-line description>")
function(fourveo_man_page target description)
    set(page "${FOURVEO_MAN_DIR}/${target}.1.gz")
    add_custom_command(OUTPUT "${page}"
        COMMAND ${CMAKE_COMMAND}
            -DPROGRAM=$<TARGET_FILE:${target}>
            -DNAME=${target}
            "-DDESCRIPTION=${description}"
            -DOUTPUT=${page}
            -DHELP2MAN=${FOURVEO_HELP2MAN}
            -DGZIP=${FOURVEO_GZIP}
            -P "${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake"
        DEPENDS ${target} "${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake"
        COMMENT "Writing the man page ${target}.1"
        VERBATIM)
    add_custom_target(${target}_man_page ALL DEPENDS "${page}")
    # The plugins are listed in fourveo-cli's help (shapes, formats): build them first.
    foreach(plugin fourveo_formats_plugin fourveo_shapes_plugin)
        if(TARGET ${plugin})
            add_dependencies(${target}_man_page ${plugin})
        endif()
    endforeach()
    install(FILES "${page}" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
endfunction()

if(FOURVEO_BUILD_GL)
    fourveo_man_page(fourveo "the 4D animation studio")
    fourveo_man_page(fourveo-viewer "two 4D viewports on one scene")
endif()
fourveo_man_page(fourveo-cli "Fourveo's batch tool for 4D meshes and scenes")
