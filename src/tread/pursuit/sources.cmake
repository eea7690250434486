# Sources of the pursuit layer.
target_sources(tread PRIVATE
  src/tread/pursuit/lookahead.cpp
  src/tread/pursuit/path_cursor.cpp
  src/tread/pursuit/pure_pursuit.cpp
  src/tread/pursuit/trajectory_path.cpp)
