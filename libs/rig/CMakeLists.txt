# Skeletal animation's maths: joints, skin weights, skinning, two-bone IK, automatic weights.
# Plain C++ and Eigen over the mesh library: no Qt here (docs/architecture.md, layers).
fourveo_add_library(rig
    SOURCES
        src/kd_tree.cpp
        src/skin_weights.cpp
        src/joint.cpp
        src/skinning.cpp
        src/skinning_avx2.cpp
        src/centres_of_rotation.cpp
        src/two_bone_ik.cpp
        src/tet_bvh.cpp
        src/automatic_weights.cpp
        src/weight_paint.cpp
    PUBLIC_LIBS fourveo_mesh)
