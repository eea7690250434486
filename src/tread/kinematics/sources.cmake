# Sources of the kinematics layer.
target_sources(tread PRIVATE
  src/tread/kinematics/differential_kinematics.cpp)
