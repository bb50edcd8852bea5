# Plain C++ and Eigen: no Qt here (docs/architecture.md, layers).
fourveo_add_library(math
    SOURCES
        src/transform.cpp
        src/vector4.cpp
        src/view.cpp
        src/rotor4.cpp
        src/angle_continuity.cpp
    PUBLIC_LIBS Eigen3::Eigen)
