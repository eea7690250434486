target_sources(tread_tests PRIVATE
  tests/cpp/geometry/angle_test.cpp
  tests/cpp/geometry/compass_test.cpp
  tests/cpp/geometry/field_test.cpp
  tests/cpp/geometry/pose2_test.cpp
  tests/cpp/geometry/error_test.cpp)
