# Tests of the kinematics layer: target_sources(tread_tests PRIVATE tests/cpp/kinematics/<file>_test.cpp ...)
