# A project that uses tread the way another team's code would, one of three ways:
#   -DTREAD_CONSUMER_MODE=find_package   tread installed to a prefix (-DCMAKE_PREFIX_PATH=...)
#   -DTREAD_CONSUMER_MODE=subdirectory   add_subdirectory(${TREAD_SOURCE_DIR})
#   -DTREAD_CONSUMER_MODE=fetchcontent   FetchContent from ${TREAD_SOURCE_DIR} (a URL in real use)
# Built by tests/consumer/run.cmake, which the test suite runs each way (issue 9, part 6).
cmake_minimum_required(VERSION 3.25)
project(tread_consumer LANGUAGES CXX)

set(TREAD_CONSUMER_MODE "find_package" CACHE STRING "find_package, subdirectory or fetchcontent")

if(TREAD_CONSUMER_MODE STREQUAL "find_package")
  find_package(tread 0.1 REQUIRED CONFIG)
elseif(TREAD_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${TREAD_SOURCE_DIR} tread)
elseif(TREAD_CONSUMER_MODE STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(tread SOURCE_DIR ${TREAD_SOURCE_DIR})
  FetchContent_MakeAvailable(tread)
else()
  message(FATAL_ERROR "unknown TREAD_CONSUMER_MODE '${TREAD_CONSUMER_MODE}'")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tread::tread)
