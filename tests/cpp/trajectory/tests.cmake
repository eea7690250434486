# Tests of the trajectory layer.
target_sources(tread_tests PRIVATE
  tests/cpp/trajectory/trajectory_test.cpp
  tests/cpp/trajectory/trajectory_sweep_test.cpp
  tests/cpp/trajectory/trajectory_errors_test.cpp
  tests/cpp/trajectory/trajectory_reference_test.cpp
  tests/cpp/trajectory/from_samples_test.cpp
  tests/cpp/trajectory/trajectory_zone_boundaries_test.cpp
  tests/cpp/trajectory/symmetry_test.cpp
  tests/cpp/trajectory/plan_to_pose_test.cpp
  tests/cpp/trajectory/undivided_segments_test.cpp
  tests/cpp/trajectory/joint_step_test.cpp)
