# Tests of the profile layer.
target_sources(tread_tests PRIVATE
  tests/cpp/profile/polynomial_roots_test.cpp
  tests/cpp/profile/profile_mirror_test.cpp
  tests/cpp/profile/scurve_profile_test.cpp
  tests/cpp/profile/time_left_until_test.cpp
  tests/cpp/profile/trapezoid_profile_test.cpp)
