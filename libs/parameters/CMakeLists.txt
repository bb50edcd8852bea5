# The SDK's typed parameter declarations and their checking, as plain C++: what a shape generator,
# a format or a modelling operator takes. No Qt, so libs/modelling stays plain C++.
fourveo_add_library(parameters SOURCES src/parameters.cpp)
