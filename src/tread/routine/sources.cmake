# Sources of the routine layer (Routine, RoutineRunner, NamedCommands).
target_sources(tread PRIVATE
  src/tread/routine/routine.cpp
  src/tread/routine/routine_runner.cpp
  src/tread/routine/run_routine.cpp)
