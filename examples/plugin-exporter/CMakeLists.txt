# An exporter plugin built against an installed Fourveo (docs/plugin-sdk.md):
#     cmake -S . -B build -DCMAKE_PREFIX_PATH=<fourveo prefix>
#     cmake --build build
#     FOURVEO_PLUGIN_PATH=$PWD/build/plugins <fourveo prefix>/bin/fourveo-cli slice shape.4do -o shape.ply
cmake_minimum_required(VERSION 3.25)
project(FourveoExampleExporter VERSION 1.0.0 LANGUAGES CXX)

find_package(Fourveo 0.1 REQUIRED)

fourveo_add_plugin(example_exporter
    SOURCES ply_exporter_plugin.cpp
    METADATA example_exporter.json.in
    ID example.plugin-exporter
    NAME "Example: ASCII PLY export")
