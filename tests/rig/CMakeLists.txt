# Rigging maths: weights tables, joints, skinning, IK and automatic weights.
fourveo_add_test(rig_skin_weights SOURCES test_rig_skin_weights.cpp LIBS fourveo_rig LABELS rig)
