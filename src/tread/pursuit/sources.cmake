# Sources of the pursuit layer.
target_sources(tread PRIVATE
  src/tread/pursuit/chassis_tracker.cpp
  src/tread/pursuit/lookahead.cpp
  src/tread/pursuit/ltv_unicycle.cpp
  src/tread/pursuit/path_cursor.cpp
  src/tread/pursuit/pure_pursuit.cpp
  src/tread/pursuit/ramsete.cpp
  src/tread/pursuit/trajectory_path.cpp)
