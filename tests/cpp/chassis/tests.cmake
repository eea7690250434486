# Tests of the chassis layer.
target_sources(tread_tests PRIVATE
  tests/cpp/chassis/chassis_estimator_test.cpp
  tests/cpp/chassis/chassis_test.cpp
  tests/cpp/chassis/driver_control_test.cpp
  tests/cpp/chassis/move_to_test.cpp)
