# Tests of the control layer.
target_sources(tread_tests PRIVATE
  tests/cpp/control/pid_test.cpp
  tests/cpp/control/gain_schedule_test.cpp
  tests/cpp/control/feedforward_test.cpp
  tests/cpp/control/exit_conditions_test.cpp
  tests/cpp/control/slew_rate_limiter_test.cpp
  tests/cpp/control/doc_examples_test.cpp
  tests/cpp/control/range_gaps_test.cpp)
