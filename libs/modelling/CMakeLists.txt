# 3D-to-4D modelling operators (prism, pyramid, spin, product with a circle). Plain C++ over the
# mesh types; the SDK only for its parameter declarations. No Widgets, no Qt3D.
fourveo_add_library(modelling
    SOURCES
        src/closed_surface.cpp
        src/surface_features.cpp
        src/star_kernel.cpp
        src/sweep.cpp
        src/operators.cpp
    PUBLIC_LIBS fourveo_mesh fourveo_sdk)
