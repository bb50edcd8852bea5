# Plain C++ and Eigen: no Qt here (docs/architecture.md, layers).
file(GLOB FOURVEO_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
fourveo_add_library(mesh
    SOURCES ${FOURVEO_MESH_SOURCES}
    PUBLIC_LIBS fourveo_math
    PRIVATE_LIBS Threads::Threads)
