# Tests of the kinematics layer.
target_sources(tread_tests PRIVATE
  tests/cpp/kinematics/differential_kinematics_test.cpp)
