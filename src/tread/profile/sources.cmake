# Sources of the profile layer.
target_sources(tread PRIVATE
  src/tread/profile/scurve_profile.cpp
  src/tread/profile/trapezoid_profile.cpp)
