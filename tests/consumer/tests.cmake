# The consumer project (tests/consumer) built against tread each way a user can take it:
# find_package after an install to a temporary prefix, add_subdirectory, and FetchContent from
# this source directory. Each is a ctest that runs CMake (tests/consumer/run.cmake), so every
# `make test` covers it. Not repeated in the sanitizer build.
if(NOT TREAD_SANITIZE)
  foreach(mode IN ITEMS find_package subdirectory fetchcontent)
    add_test(NAME consumer_${mode}
      COMMAND ${CMAKE_COMMAND}
        -DMODE=${mode}
        -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/${mode}
        -DGENERATOR=${CMAKE_GENERATOR}
        -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
        -DVERSION=${PROJECT_VERSION}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/consumer/run.cmake)
    # Each builds the library once more: one at a time, on the machine's cores.
    set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 900 LABELS consumer
      RESOURCE_LOCK tread_consumer_build)
  endforeach()
endif()
