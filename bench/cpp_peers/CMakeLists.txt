# C++ against C++: tread beside WPILib's wpimath and Ruckig in one benchmark binary.
# Configured by bench/bench_cpp_peers.py, which locates the peers and passes them in:
#   WPIMATH_DIR, WPIUTIL_DIR   robotpy-native-wpimath / -wpiutil folders (include/, lib/)
#   RUCKIG_SOURCE_DIR          Ruckig's unpacked source distribution (include/, src/ruckig/)
# Everything is compiled here with the same compiler and flags (Release: -O3 -DNDEBUG);
# libwpimath.so itself is the binary robotpy ships.
cmake_minimum_required(VERSION 3.25)
project(tread_bench_cpp_peers LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

foreach(var WPIMATH_DIR WPIUTIL_DIR RUCKIG_SOURCE_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "${var} must be set (bench/bench_cpp_peers.py sets it)")
  endif()
endforeach()

# tread itself, from this checkout.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. tread EXCLUDE_FROM_ALL)

# Ruckig's community core (no cloud client), from its source.
add_library(bench_peer_ruckig STATIC
  ${RUCKIG_SOURCE_DIR}/src/ruckig/brake.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_first_step1.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_first_step2.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_second_step1.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_second_step2.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_third_step1.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/position_third_step2.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/velocity_second_step1.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/velocity_second_step2.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/velocity_third_step1.cpp
  ${RUCKIG_SOURCE_DIR}/src/ruckig/velocity_third_step2.cpp)
target_include_directories(bench_peer_ruckig SYSTEM PUBLIC ${RUCKIG_SOURCE_DIR}/include)

# WPILib's wpimath as robotpy ships it.
add_library(bench_peer_wpimath INTERFACE)
target_include_directories(bench_peer_wpimath SYSTEM INTERFACE ${WPIMATH_DIR}/include ${WPIUTIL_DIR}/include)
target_link_libraries(bench_peer_wpimath INTERFACE ${WPIMATH_DIR}/lib/libwpimath.so ${WPIUTIL_DIR}/lib/libwpiutil.so)

add_executable(bench_cpp_peers bench_cpp_peers.cpp)
target_link_libraries(bench_cpp_peers PRIVATE tread bench_peer_ruckig bench_peer_wpimath)
set_target_properties(bench_cpp_peers PROPERTIES BUILD_RPATH "${WPIMATH_DIR}/lib;${WPIUTIL_DIR}/lib")
