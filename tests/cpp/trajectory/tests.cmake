# Tests of the trajectory layer.
target_sources(tread_tests PRIVATE
  tests/cpp/trajectory/trajectory_test.cpp)
