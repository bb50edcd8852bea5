# A shape generator plugin built against an installed Fourveo (docs/plugin-sdk.md):
#     cmake -S . -B build -DCMAKE_PREFIX_PATH=<fourveo prefix>
#     cmake --build build
#     FOURVEO_PLUGIN_PATH=$PWD/build/plugins <fourveo prefix>/bin/fourveo-cli shapes
cmake_minimum_required(VERSION 3.25)
project(FourveoExampleShape VERSION 1.0.0 LANGUAGES CXX)

find_package(Fourveo 0.1 REQUIRED)

fourveo_add_plugin(example_shape
    SOURCES cubic_pyramid_plugin.cpp
    METADATA example_shape.json.in
    ID example.plugin-shape
    NAME "Example: cubic pyramid"
    # Its texts in German, installed by the studio when it speaks German.
    TRANSLATIONS example_shape_de.ts)
