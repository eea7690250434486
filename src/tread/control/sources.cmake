# Sources of the control layer.
target_sources(tread PRIVATE
  src/tread/control/pid_gains.cpp
  src/tread/control/gain_schedule.cpp
  src/tread/control/pid.cpp
  src/tread/control/feedforward.cpp
  src/tread/control/exit_conditions.cpp
  src/tread/control/slew_rate_limiter.cpp)
