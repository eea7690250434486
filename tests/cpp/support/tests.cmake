# Shared test support: the allocation counter used by the no-allocation tests.
target_sources(tread_tests PRIVATE
  tests/cpp/support/allocation_counter.cpp
  tests/cpp/support/allocation_counter_test.cpp
  tests/cpp/support/sorted_search_test.cpp
  tests/cpp/support/ranges_test.cpp)
target_include_directories(tread_tests PRIVATE tests/cpp/support)
