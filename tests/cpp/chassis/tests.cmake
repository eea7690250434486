# Tests of the chassis layer.
target_sources(tread_tests PRIVATE
  tests/cpp/chassis/driver_control_test.cpp)
