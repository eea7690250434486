# Sources of the pursuit layer.
# (pure_pursuit.cpp joins this list when the trajectory layer is on main.)
target_sources(tread PRIVATE
  src/tread/pursuit/lookahead.cpp
  src/tread/pursuit/path_cursor.cpp)
