# Curve maths against Maya/AnimX reference values, hand-derived values and invariants.
fourveo_add_test(anim_reference SOURCES test_anim_reference.cpp LIBS fourveo_anim LABELS anim)
