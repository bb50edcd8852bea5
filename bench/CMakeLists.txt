# fourveo-bench: Google Benchmark suites for the hot paths, plus `fourveo-bench slice --mesh F`.
# Every bench_*.cpp here is part of the one executable.
file(GLOB FOURVEO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FOURVEO_BENCH_SOURCES)
    add_executable(fourveo-bench ${FOURVEO_BENCH_SOURCES})
    target_link_libraries(fourveo-bench PRIVATE fourveo_mesh fourveo_anim fourveo_rig fourveo_document fourveo_viz fourveo_shapes_core fourveo_formats_core
        fourveo_sdk benchmark::benchmark Threads::Threads)
    # bench_slice.cpp reports how many bytes the slicer reads, from the prepared layout.
    target_include_directories(fourveo-bench PRIVATE ${PROJECT_SOURCE_DIR}/libs/mesh/src)
    # The demo scenes are read from the source tree (__FILE__ is relative under ccache's basedir).
    target_compile_definitions(fourveo-bench PRIVATE FOURVEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # bench_read.cpp reads files through the formats plugin, as the programs do.
    add_dependencies(fourveo-bench fourveo_formats_plugin)
    target_compile_definitions(fourveo-bench PRIVATE
        FOURVEO_FORMATS_PLUGIN_DIR="$<TARGET_FILE_DIR:fourveo_formats_plugin>")
    fourveo_warnings(fourveo-bench)
endif()
