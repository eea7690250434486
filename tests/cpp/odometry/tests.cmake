# Tests of the odometry layer: target_sources(tread_tests PRIVATE tests/cpp/odometry/<file>_test.cpp ...)
