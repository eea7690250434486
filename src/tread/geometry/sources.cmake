target_sources(tread PRIVATE
  src/tread/error.cpp
  src/tread/geometry/angle.cpp
  src/tread/geometry/pose2.cpp)
