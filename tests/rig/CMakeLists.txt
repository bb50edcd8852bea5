# Rigging maths: weights tables, joints, skinning, IK and automatic weights. The tests whose code
# runs on the mesh library's thread pool (skinning, the visibility tests of bone heat) also carry
# the label threads, for the tsan preset.
fourveo_add_test(rig_skin_weights SOURCES test_rig_skin_weights.cpp LIBS fourveo_rig LABELS rig)
fourveo_add_test(rig_skinning SOURCES test_rig_skinning.cpp LIBS fourveo_rig LABELS rig threads)
fourveo_add_test(rig_skinning_threads SOURCES test_rig_skinning_threads.cpp
    LIBS fourveo_rig Threads::Threads LABELS rig threads)
fourveo_add_test(rig_two_bone_ik SOURCES test_rig_two_bone_ik.cpp LIBS fourveo_rig LABELS rig)
fourveo_add_test(rig_automatic_weights SOURCES test_rig_automatic_weights.cpp LIBS fourveo_rig
    LABELS rig threads)
fourveo_add_test(rig_weight_paint SOURCES test_rig_weight_paint.cpp LIBS fourveo_rig LABELS rig)
