target_sources(tread_tests PRIVATE
  tests/cpp/path/path_test.cpp)
