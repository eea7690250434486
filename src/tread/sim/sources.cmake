# Sources of the sim layer.
target_sources(tread PRIVATE
  src/tread/sim/dc_motor.cpp
  src/tread/sim/drivetrain_sim.cpp
  src/tread/sim/random.cpp
  src/tread/sim/model_feedforward.cpp)
