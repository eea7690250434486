# Tests of the sim layer.
target_sources(tread_tests PRIVATE
  tests/cpp/sim/dc_motor_test.cpp)
