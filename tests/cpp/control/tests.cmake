# Tests of the control layer.
target_sources(tread_tests PRIVATE
  tests/cpp/control/pid_test.cpp
  tests/cpp/control/gain_schedule_test.cpp)
