# Curve maths against Maya/AnimX reference values, hand-derived values and invariants.
fourveo_add_test(anim_reference SOURCES test_anim_reference.cpp LIBS fourveo_anim LABELS anim)
fourveo_add_test(anim_tangents SOURCES test_anim_tangents.cpp LIBS fourveo_anim LABELS anim)
fourveo_add_test(anim_bezier SOURCES test_anim_bezier.cpp LIBS fourveo_anim LABELS anim)
fourveo_add_test(anim_infinity SOURCES test_anim_infinity.cpp LIBS fourveo_anim LABELS anim)
fourveo_add_test(anim_rotation SOURCES test_anim_rotation.cpp LIBS fourveo_anim LABELS anim)
