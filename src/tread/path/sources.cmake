target_sources(tread PRIVATE
  src/tread/path/arc_length.cpp
  src/tread/path/bezier.cpp
  src/tread/path/path.cpp
  src/tread/path/quintic_hermite.cpp
  src/tread/path/smoothing.cpp
  src/tread/path/symmetry.cpp
  src/tread/path/validate.cpp)
# The sampler's inner loops take many square roots of values that are never negative: without
# errno, each is one instruction (no check and library call for a negative argument), and a pair
# of them can share one vector instruction. Results are the same (sqrt is exact rounding either way).
set_source_files_properties(src/tread/path/arc_length.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno>")
