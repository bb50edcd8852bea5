# Keys, tangents, infinity, curve evaluation and rotation tracks. Plain C++ and Eigen: no Qt here
# (docs/architecture.md, layers).
fourveo_add_library(anim
    SOURCES
        src/key.cpp
        src/curve.cpp
        src/curve_evaluate.cpp
        src/segment.cpp
        src/tangents.cpp
        src/infinity.cpp
        src/euler_filter.cpp
        src/rotor_track.cpp
    PUBLIC_LIBS fourveo_math)
