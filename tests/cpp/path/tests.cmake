target_sources(tread_tests PRIVATE
  tests/cpp/path/bezier_test.cpp
  tests/cpp/path/path_test.cpp
  tests/cpp/path/path_query_test.cpp
  tests/cpp/path/quintic_hermite_test.cpp
  tests/cpp/path/quintic_interior_test.cpp
  tests/cpp/path/smoothing_test.cpp)
