target_sources(tread PRIVATE
  src/tread/path/path.cpp)
