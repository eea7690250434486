# Tests of the profile layer.
target_sources(tread_tests PRIVATE
  tests/cpp/profile/trapezoid_profile_test.cpp)
