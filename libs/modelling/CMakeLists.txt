# 3D-to-4D modelling operators (prism, pyramid, spin, product with a circle). Plain C++ over the
# mesh types and the SDK's parameter declarations (fourveo_parameters): no Qt.
fourveo_add_library(modelling
    SOURCES
        src/closed_surface.cpp
        src/surface_features.cpp
        src/star_kernel.cpp
        src/sweep.cpp
        src/operators.cpp
    PUBLIC_LIBS fourveo_mesh fourveo_parameters)
