# fourveo_build_info: the version and the commit a program was built from, for --version.
# write_build_info.cmake runs at every build and rewrites build_info.cpp only when the commit
# (or whether the tree had local changes) differs, so an unchanged tree recompiles nothing.
set(FOURVEO_BUILD_INFO_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp")
find_package(Git QUIET)
add_custom_target(fourveo_build_info_source
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DOUTPUT=${FOURVEO_BUILD_INFO_SOURCE}
        -DVERSION=${PROJECT_VERSION}
        -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/write_build_info.cmake
    BYPRODUCTS ${FOURVEO_BUILD_INFO_SOURCE}
    COMMENT "Reading the commit for --version"
    VERBATIM)
add_library(fourveo_build_info STATIC ${FOURVEO_BUILD_INFO_SOURCE})
add_dependencies(fourveo_build_info fourveo_build_info_source)
target_include_directories(fourveo_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
fourveo_warnings(fourveo_build_info)
