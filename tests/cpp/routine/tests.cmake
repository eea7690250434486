# Tests of the routine layer (Routine, RoutineRunner, the blocking waits of the PROS-task mode).
target_sources(tread_tests PRIVATE
  tests/cpp/routine/routine_test.cpp
  tests/cpp/routine/blocking_waits_test.cpp)
find_package(Threads REQUIRED)
target_link_libraries(tread_tests PRIVATE Threads::Threads)
