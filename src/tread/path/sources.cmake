target_sources(tread PRIVATE
  src/tread/path/arc_length.cpp
  src/tread/path/bezier.cpp
  src/tread/path/path.cpp
  src/tread/path/quintic_hermite.cpp
  src/tread/path/smoothing.cpp
  src/tread/path/symmetry.cpp
  src/tread/path/validate.cpp)
