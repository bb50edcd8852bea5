# Math conventions (docs/conventions.md): each test pins some of them.
set(FOURVEO_MATH_TEST_LIBS fourveo_math)
fourveo_add_test(math_vector4 SOURCES test_math_vector4.cpp LIBS ${FOURVEO_MATH_TEST_LIBS} LABELS math)
fourveo_add_test(math_rotations SOURCES test_math_rotations.cpp LIBS ${FOURVEO_MATH_TEST_LIBS} LABELS math)
fourveo_add_test(math_transform SOURCES test_math_transform.cpp LIBS ${FOURVEO_MATH_TEST_LIBS} LABELS math)
fourveo_add_test(math_rotor SOURCES test_math_rotor.cpp LIBS ${FOURVEO_MATH_TEST_LIBS} LABELS math)
fourveo_add_test(math_view SOURCES test_math_view.cpp LIBS ${FOURVEO_MATH_TEST_LIBS} LABELS math)
