# The numbered C++ examples: one executable per file, linked to tread with the project's
# warnings (errors), each registered as a test so the suite runs them and fails if one does not
# exit 0. Their Python twins are run by tests/python/test_examples.py.
set(TREAD_EXAMPLES 01_path 02_trajectory 03_pid 04_odometry 05_follow 06_routine 07_routine_queue)
foreach(example IN LISTS TREAD_EXAMPLES)
  add_executable(example_${example} ${CMAKE_CURRENT_LIST_DIR}/${example}.cpp)
  target_link_libraries(example_${example} PRIVATE tread tread_warnings)
  set_target_properties(example_${example} PROPERTIES
    OUTPUT_NAME ${example} RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
  add_test(NAME example_${example} COMMAND example_${example})
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 10 LABELS example)
endforeach()

# The VEX V5 skills autonomous on the host, its robot_io implemented on tread's simulator: it
# must end within 2 cm and 1 degree of its planned end, every motion as expected, each intake
# event on the first tick past its place, and no chassis tick may allocate; three noise seeds.
add_executable(example_vex_v5_sim
  ${CMAKE_CURRENT_LIST_DIR}/vex_v5/autonomous.cpp ${CMAKE_CURRENT_LIST_DIR}/vex_v5/robot_io_sim.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/support/allocation_counter.cpp)
target_include_directories(example_vex_v5_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/support)
target_link_libraries(example_vex_v5_sim PRIVATE tread tread_warnings)
set_target_properties(example_vex_v5_sim PROPERTIES
  OUTPUT_NAME vex_v5_sim RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples)
add_test(NAME example_vex_v5_sim COMMAND example_vex_v5_sim)
add_test(NAME example_vex_v5_sim_seed2 COMMAND example_vex_v5_sim 2)
add_test(NAME example_vex_v5_sim_seed3 COMMAND example_vex_v5_sim 3)
set_tests_properties(example_vex_v5_sim example_vex_v5_sim_seed2 example_vex_v5_sim_seed3
                     PROPERTIES TIMEOUT 10 LABELS example)
