# The VEX V5 example, compiled for the V5 brain in the cross build (cmake/arm-none-eabi.cmake).
# An object library: autonomous.cpp is compiled against tread's headers and robot_io.hpp's
# declarations only. robot_io's bodies belong to the robot program (PROS), so nothing is linked
# here; examples/vex_v5/README.md shows how the objects and libtread.a go into a PROS project.
add_library(tread_vex_v5_example OBJECT ${CMAKE_CURRENT_LIST_DIR}/autonomous.cpp)
target_link_libraries(tread_vex_v5_example PRIVATE tread tread_warnings)
